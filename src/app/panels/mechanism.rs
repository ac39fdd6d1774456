//! The central panel: the animated mechanism (a wgpu paint callback) with
//! its labels and the magnification shown.

use glam::Vec2;

use super::Panel;
use crate::app::session::Session;
use crate::render::overlay::OverlayFrame;
use crate::render::{ImpactView, MechanismCallback, MechanismFrame, MechanismInput, View};
use crate::sim::Mode;

/// How long an impact's flash lasts on screen (wall seconds at the
/// playback speed: a slowed-down scene keeps it visible).
const FLASH_WALL: f64 = 0.15;

/// The anvil's state at time t: the gap, a flash fading over FLASH_WALL
/// after the last impact, and whether the two are held in contact.
fn impact_view(app: &Session, t: f64) -> Option<ImpactView> {
    let law = app.requested().effects.impact?;
    let span = FLASH_WALL * app.requested().speed.max(1e-6);
    let last = app
        .history()
        .events
        .iter()
        .rev()
        .find(|e| e.kind.impact().is_some() && e.t <= t);
    let flash = last.map_or(0.0, |e| (1.0 - (t - e.t) / span).clamp(0.0, 1.0)) as f32;
    Some(ImpactView {
        gap: law.gap,
        flash,
        contact: app.live().is_some_and(|l| l.in_contact),
    })
}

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
    let (x, mode, t) = match app.live() {
        Some(l) => (l.x, l.mode, l.t),
        None => (app.scene().initial_state(), Mode::Stick, 0.0),
    };
    let input = MechanismInput {
        x,
        mode,
        v: app.params().v,
        t,
        magnification: app.view().magnification,
        striker: app.requested().effects.striker,
        impact: impact_view(app, t),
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
    painter.add(callback.paint_callback(rect));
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
    let mut legend = format!(
        "displacements drawn x{:.0}   body: blue stick, orange slip+, red slip-   x1 = {}, x2 = {}",
        app.view().magnification,
        crate::units::quantity(Some(x[0]), "m"),
        crate::units::quantity(Some(x[2]), "m")
    );
    if let Some(law) = app.requested().effects.impact {
        legend += &format!(
            "\nanvil on the body: the striker hits it at x2 - x1 = {} (flash), red while held in contact",
            crate::units::quantity(Some(law.gap), "m")
        );
    }
    painter.text(
        rect.left_top() + egui::vec2(8.0, 8.0),
        egui::Align2::LEFT_TOP,
        legend,
        font,
        egui::Color32::LIGHT_GRAY,
    );
}
