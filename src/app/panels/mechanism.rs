//! The central panel: the animated mechanism (a wgpu paint callback) with
//! its labels and the magnification shown.

use glam::Vec2;

use crate::app::App;
use crate::render::{MechanismCallback, MechanismInput, View};
use crate::sim::Mode;

pub fn show(app: &mut App, ui: &mut egui::Ui) {
    let rect = ui.available_rect_before_wrap();
    let _ = ui.allocate_rect(rect, egui::Sense::hover());
    let (x, mode, t) = match app.live {
        Some(l) => (l.x, l.mode, l.t),
        None => (app.scene.initial_state(), Mode::Stick, 0.0),
    };
    let input = MechanismInput {
        x,
        mode,
        v: app.live.map_or(app.params.v, |l| l.params.v),
        t,
        magnification: app.magnification,
        striker: app.scene.effects.striker,
    };
    app.mechanism.build(&input);
    let view = View::fit(
        Vec2::new(rect.min.x, rect.min.y),
        Vec2::new(rect.width(), rect.height()),
    );
    let callback = MechanismCallback {
        view,
        shapes: app.mechanism.shapes.clone(),
    };
    let painter = ui.painter_at(rect);
    painter.add(egui_wgpu::Callback::new_paint_callback(rect, callback));
    let font = egui::FontId::proportional(13.0);
    for (at, text) in &app.mechanism.labels {
        let p = view.to_screen(*at);
        painter.text(
            egui::pos2(p.x, p.y),
            egui::Align2::CENTER_CENTER,
            *text,
            font.clone(),
            egui::Color32::WHITE,
        );
    }
    let legend = format!(
        "displacements drawn x{:.0}   body: blue stick, orange slip+, red slip-   x1 = {:+.2} mm, x2 = {:+.2} mm",
        app.magnification,
        x[0] * 1e3,
        x[2] * 1e3
    );
    painter.text(
        rect.left_top() + egui::vec2(8.0, 8.0),
        egui::Align2::LEFT_TOP,
        legend,
        font,
        egui::Color32::LIGHT_GRAY,
    );
}
