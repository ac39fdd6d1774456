//! The 3-D time-contained phase view (x1, x1', t) of the trace window
//! (Fig. 14a, live): drawn by wgpu (`shaders/phase3d.wgsl`), turned by
//! dragging and zoomed by scrolling with a glam orbit camera; the curve
//! scrolls along t as the simulation runs, newest points orange.

use glam::Vec3;

use super::Panel;
use crate::app::session::Session;
use crate::render::overlay::OverlayFrame;
use crate::render::phase3d::{vertices, Phase3dCallback, PhasePoint};
use crate::render::phase3d_camera::OrbitCamera;

/// Most points of the curve drawn.
const MAX_POINTS: usize = 4000;

/// The panel's own state: the camera (kept while the app runs).
#[derive(Debug, Default)]
pub struct Phase3dPanel {
    pub camera: OrbitCamera,
    /// Segments drawn in the last frame (tests and tools).
    pub segments: usize,
}

impl Panel for Phase3dPanel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

impl Phase3dPanel {
    fn show(&mut self, ui: &mut egui::Ui, s: &Session) {
        ui.heading("Time-contained phase view (x1, x1', t)");
        let side = ui.available_width().clamp(120.0, 420.0);
        let (rect, response) =
            ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::click_and_drag());
        if response.dragged() {
            let d = response.drag_delta();
            self.camera.orbit(d.x, d.y);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.camera.zoom(scroll);
            }
        }
        let t_now = s.live().map_or(0.0, |l| l.t);
        let window = s.view().trace_window;
        let points: Vec<PhasePoint> = s
            .history()
            .since_thinned(t_now - window, MAX_POINTS)
            .map(|q| (q.t, q.x[0], q.x[1]))
            .collect();
        let (verts, ranges) = vertices(&points, t_now, window);
        self.segments = verts.len() / 2 - 3;
        let aspect = rect.width() / rect.height().max(1.0);
        let clip = self.camera.clip_from_world(aspect);
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 2.0, egui::Color32::from_gray(18));
        painter.add(
            Phase3dCallback {
                clip,
                vertices: verts,
            }
            .paint_callback(rect),
        );
        // Axis names at the axes' far ends, projected like the curve.
        let font = egui::FontId::proportional(12.0);
        for (end, name) in [
            (Vec3::new(1.1, -1.0, -1.0), "x1"),
            (Vec3::new(-1.0, 1.1, -1.0), "x1'"),
            (Vec3::new(-1.0, -1.0, 1.15), "t"),
        ] {
            if let Some(p) = self.camera.project(end, aspect) {
                let at = egui::pos2(
                    rect.center().x + 0.5 * p.x * rect.width(),
                    rect.center().y - 0.5 * p.y * rect.height(),
                );
                painter.text(
                    at,
                    egui::Align2::CENTER_CENTER,
                    name,
                    font.clone(),
                    egui::Color32::LIGHT_GRAY,
                );
            }
        }
        let u = crate::units::quantity;
        ui.small(format!(
            "x1 {} +- {}, x1' {} +- {}, t {:.1} to {:.1} s; drag to turn, scroll to zoom",
            u(Some(ranges.x1.0), "m"),
            u(Some(ranges.x1.1), "m"),
            u(Some(ranges.v1.0), "m/s"),
            u(Some(ranges.v1.1), "m/s"),
            ranges.t.0,
            ranges.t.1
        ));
    }
}
