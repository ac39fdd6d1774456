//! Shared by the app's egui_kittest tests: the harness around `App::frame`
//! (with or without the wgpu renderer) and the pointer gestures. (A folder
//! with `mod.rs`, so cargo does not build it as a test target of its own;
//! each test file uses part of it.)
#![allow(dead_code)]

use egui_kittest::Harness;
use stickslip::app::{App, Drive, WINDOW_SIZE};
use stickslip::render::headless::create_render_state;
use stickslip::scene::Scene;

/// The app on a shipped scene.
pub fn app(scene: &str, drive: Drive) -> App {
    App::new(Scene::load(scene).expect("a shipped scene"), scene, drive)
}

/// A window-sized harness without a GPU (the mechanism's and the 3-D
/// view's callbacks draw nothing), after `steps` frames.
pub fn harness_of(app: App, steps: usize) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(WINDOW_SIZE)
        .with_max_steps(16)
        .build_ui_state(|ui, app: &mut App| app.frame(ui), app);
    h.run_steps(steps);
    h
}

/// [`harness_of`] on a shipped scene, after 3 frames.
pub fn harness(scene: &str, drive: Drive) -> Harness<'static, App> {
    harness_of(app(scene, drive), 3)
}

/// A harness drawn by wgpu on the software adapter at `size`, 1 pixel a
/// point, with the app's pipelines installed (for snapshots).
pub fn rendered(app: App, size: [f32; 2]) -> Harness<'static, App> {
    let state = create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    )
    .expect("a wgpu adapter (Mesa lavapipe on CI)");
    Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(
            state,
        ))
        .build_ui_state(|ui, app: &mut App| app.frame(ui), app)
}

/// Press, move and release from `from` to `to` (through `via` points),
/// one frame between each; a click when `from == to` and `via` is empty.
pub fn drag(h: &mut Harness<'static, App>, from: egui::Pos2, via: &[egui::Pos2], to: egui::Pos2) {
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    for &p in via.iter().chain((from != to).then_some(&to)) {
        h.hover_at(p);
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(2);
}

/// A click at `pos` through the drag gesture (press and release there).
pub fn click(h: &mut Harness<'static, App>, pos: egui::Pos2) {
    drag(h, pos, &[], pos);
}
