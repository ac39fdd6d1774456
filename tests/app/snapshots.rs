#![cfg(feature = "app")]
//! Screenshot tests of the whole window, one per shipped scene.
//!
//! Each scene is advanced deterministically (headless drive: no clock) to
//! t = 4 s, its background analysis is awaited, and the window (1280x800,
//! panels and the wgpu mechanism callback) is rendered by egui_kittest's
//! wgpu renderer on the software adapter and compared with
//! `tests/snapshots/<scene>.png`.
//!
//! Tolerance: a pixel fails when its YIQ distance exceeds 0.6 (kittest's
//! default, absorbs rounding differences between wgpu backends); at most
//! 400 failing pixels (0.04 % of the frame: a few glyph edges) are allowed.
//! Anything larger, a moved panel, a missing curve or a wrong colour
//! fails. Update with `UPDATE_SNAPSHOTS=1 cargo test --test app_snapshots`.

use crate::app_common;
use std::time::Duration;

use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, SnapshotOptions, SnapshotResults};
use stickslip::app::{App, Drive, WINDOW_SIZE};
use stickslip::scene::{Scene, SHIPPED};

/// Simulated time of every snapshot (s).
const T: f64 = 4.0;

fn harness(app: App) -> Harness<'static, App> {
    harness_sized(app, WINDOW_SIZE)
}

fn harness_sized(app: App, size: [f32; 2]) -> Harness<'static, App> {
    app_common::rendered(app, size)
}

/// Every shipped scene renders the mechanism and all its panels as in its golden image.
#[test]
fn every_scene_matches_its_snapshot() {
    let options = SnapshotOptions::new().threshold(0.6).max_failed_pixels(400);
    let mut results = SnapshotResults::new();
    for (name, _) in SHIPPED {
        let scene = Scene::load(name).unwrap();
        let mut app = App::new(scene, name, Drive::Headless);
        if let Err(e) = app.session.run_to(T, Duration::from_secs(600)) {
            panic!("{name}: {e}");
        }
        let mut h = harness(app);
        h.run();
        results.add(h.try_snapshot_options(*name, &options));
    }
    results.unwrap();
}

/// The layout adapts: at 900 x 600 every panel, the trace-window buttons
/// and the readout are on screen (the top bar wraps); at 1920 x 1200 the
/// room goes to the mechanism and the plots.
#[test]
fn layout_at_a_small_and_a_large_window() {
    let options = SnapshotOptions::new().threshold(0.6).max_failed_pixels(400);
    let mut results = SnapshotResults::new();
    for size in [[900.0, 600.0], [1920.0, 1200.0]] {
        let mut app = App::new(Scene::load("default").unwrap(), "default", Drive::Headless);
        if let Err(e) = app.session.run_to(T, Duration::from_secs(600)) {
            panic!("{e}");
        }
        let mut h = harness_sized(app, size);
        h.run();
        if size == [900.0, 600.0] {
            small_window_fits(&h);
        }
        let name = format!("default-{}x{}", size[0], size[1]);
        results.add(h.try_snapshot_options(&name, &options));
    }
    results.unwrap();
}

/// At 900 x 600 the readout's heading and first figures are on screen,
/// the last trace-window button is not cut off by the analysis panel, and
/// the plots get over 40 % of the height.
fn small_window_fits(h: &Harness<'static, App>) {
    let rect = |label: &str| {
        h.query_by_label_contains(label)
            .unwrap_or_else(|| panic!("no `{label}` on screen"))
            .rect()
    };
    // The readout starts on screen; its last lines scroll since the map
    // panel grew (reported, not hidden).
    let r = rect("Readout");
    assert!(r.bottom() <= 600.0, "the readout is out of sight: {r:?}");
    // Its figures start on screen too: the map's legend folds away in a
    // low window.
    let period = h
        .query_by_label("period")
        .expect("no `period` row in the readout")
        .rect();
    assert!(
        period.bottom() <= 600.0,
        "the readout's period row is out of sight: {period:?}"
    );
    let thirty = rect("30 s");
    let map = rect("Regime map");
    assert!(
        thirty.right() <= map.left(),
        "the 30 s button {thirty:?} runs under the analysis panel {map:?}"
    );
    let plots = h.state().panel_sizes().expect("drawn").plots;
    assert!(plots >= 0.4 * 600.0, "plots only {plots} points high");
}
