//! The central panel: the animated mechanism (a wgpu paint callback) with
//! its labels and the magnification shown.

use glam::Vec2;

use super::Panel;
use crate::app::session::Session;
use crate::render::{MechanismCallback, MechanismFrame, MechanismInput, View};
use crate::sim::Mode;

/// The mechanism panel keeps its shape buffers between frames.
#[derive(Default)]
pub struct MechanismPanel {
    frame: MechanismFrame,
}

impl Panel for MechanismPanel {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(&mut self.frame, app, ui);
    }
}

fn show(frame: &mut MechanismFrame, app: &Session, ui: &mut egui::Ui) {
    let rect = ui.available_rect_before_wrap();
    let _ = ui.allocate_rect(rect, egui::Sense::hover());
    let (x, mode, t) = match app.live {
        Some(l) => (l.x, l.mode, l.t),
        None => (app.scene.initial_state(), Mode::Stick, 0.0),
    };
    let input = MechanismInput {
        x,
        mode,
        v: app.params().v,
        t,
        magnification: app.view.magnification,
        striker: app.scene.effects.striker,
    };
    frame.build(&input);
    let view = View::fit(
        Vec2::new(rect.min.x, rect.min.y),
        Vec2::new(rect.width(), rect.height()),
    );
    let callback = MechanismCallback {
        view,
        shapes: frame.shapes.clone(),
    };
    let painter = ui.painter_at(rect);
    painter.add(egui_wgpu::Callback::new_paint_callback(rect, callback));
    let font = egui::FontId::proportional(13.0);
    for (at, text) in &frame.labels {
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
        "displacements drawn x{:.0}   body: blue stick, orange slip+, red slip-   x1 = {}, x2 = {}",
        app.view.magnification,
        crate::units::quantity(Some(x[0]), "m"),
        crate::units::quantity(Some(x[2]), "m")
    );
    painter.text(
        rect.left_top() + egui::vec2(8.0, 8.0),
        egui::Align2::LEFT_TOP,
        legend,
        font,
        egui::Color32::LIGHT_GRAY,
    );
}
