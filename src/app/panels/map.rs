//! The (v, mu) bifurcation map: regime areas shaded, the H, GS and SS
//! curves, the current point; click or drag to move the point, hover to
//! read the regime there. The map itself is computed in the background.

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Polygon};

use super::Panel;
use crate::analysis::{CurveKind, MapCell, Regime};
use crate::app::session::Session;

/// An egui colour of the palette.
pub fn colour([r, g, b]: crate::theme::Rgb) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// Shading of each regime (the figures' too, see [`crate::theme`]).
pub fn regime_colour(r: Regime) -> Color32 {
    colour(crate::theme::regime(r))
}

fn curve_colour(k: CurveKind) -> (Color32, &'static str) {
    (colour(crate::theme::curve(k)), crate::theme::curve_label(k))
}

/// The map panel's own state: what the pointer reads and the plot's transform.
#[derive(Debug, Default)]
pub struct MapPanel {
    /// Hover read-out (regime under the pointer).
    pub hover: Option<String>,
    /// The plot's last transform (screen <-> (v, mu)), for tests and tools.
    pub transform: Option<egui_plot::PlotTransform>,
}

impl Panel for MapPanel {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        self.show(app, ui);
    }
}

impl MapPanel {
    fn show(&mut self, app: &mut Session, ui: &mut egui::Ui) {
        ui.heading("Regime map (v, mu)");
        let extent = app.scene.map;
        let (map, map_error) = match app.analysis.map() {
            Some(Ok(m)) => (Some(m), None),
            Some(Err(e)) => (None, Some(format!("regime map failed: {e}"))),
            None => (None, None),
        };
        if map.is_none() && map_error.is_none() {
            let (done, total) = app.analysis.map_progress();
            let frac = if total > 0 {
                done as f32 / total as f32
            } else {
                0.0
            };
            ui.add(egui::ProgressBar::new(frac).text(format!("computing map {done}/{total}")));
        }
        let (v0, v1, nv) = extent.v;
        let (m0, m1, nm) = extent.mu;
        let (dv, dm) = ((v1 - v0) / (nv - 1) as f64, (m1 - m0) / (nm - 1) as f64);
        let here = [app.params().v, app.params().mu];
        // Near square, within what a small or a large window leaves.
        let height = (ui.available_width() * 0.83).clamp(160.0, 420.0);
        let response = Plot::new("regime_map")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .default_x_bounds(v0 - 0.5 * dv, v1 + 0.5 * dv)
            .default_y_bounds(m0 - 0.5 * dm, m1 + 0.5 * dm)
            .x_axis_label("v (m/s)")
            .y_axis_label("mu")
            .show(ui, |plot| {
                if let Some(m) = map {
                    for c in &m.cells {
                        let (a, b) = (c.v - 0.5 * dv, c.mu - 0.5 * dm);
                        let quad = vec![[a, b], [a + dv, b], [a + dv, b + dm], [a, b + dm]];
                        let col = regime_colour(c.regime);
                        plot.polygon(
                            Polygon::new(c.regime.to_string(), PlotPoints::new(quad))
                                .fill_color(col)
                                .stroke(egui::Stroke::new(0.0, col))
                                .allow_hover(false),
                        );
                    }
                    for curve in &m.curves {
                        let (col, name) = curve_colour(curve.kind);
                        plot.line(
                            Line::new(name, PlotPoints::new(curve.points.clone()))
                                .color(col)
                                .width(2.0),
                        );
                    }
                }
                plot.points(
                    Points::new("current (v, mu)", PlotPoints::new(vec![here]))
                        .color(colour(crate::theme::ON_REGIME))
                        .radius(5.0)
                        .shape(egui_plot::MarkerShape::Diamond),
                );
            });
        let transform = response.transform;
        self.transform = Some(transform);
        let r = &response.response;
        if let Some(pos) = r.interact_pointer_pos() {
            if r.clicked() || r.dragged() {
                let PlotPoint { x, y } = transform.value_from_position(pos);
                let mut p = app.params();
                p.v = x.max(0.0);
                p.mu = y.max(0.0);
                app.apply_params(p);
            }
        }
        self.hover = r.hover_pos().map(|pos| {
            let PlotPoint { x, y } = transform.value_from_position(pos);
            let regime = app
                .analysis
                .map()
                .and_then(|m| m.as_ref().ok())
                .and_then(|m| nearest(&m.cells, x, y, dv, dm));
            match regime {
                Some(c) => format!(
                    "v = {x:.2}, mu = {y:.2}: regime {}{}",
                    c.regime,
                    c.period
                        .map_or(String::new(), |p| format!(", period {p:.3} s"))
                ),
                None => format!("v = {x:.2}, mu = {y:.2}"),
            }
        });
        ui.label(
            self.hover
                .clone()
                .unwrap_or_else(|| "click or drag to set (v, mu)".into()),
        );
        ui.horizontal_wrapped(|ui| {
            ui.spacing_mut().item_spacing.x = 6.0;
            for r in Regime::ALL {
                let text = egui::RichText::new(format!(" {r} "))
                    .background_color(regime_colour(r))
                    .color(colour(crate::theme::ON_REGIME));
                ui.label(text);
            }
            for k in CurveKind::ALL {
                let (col, name) = curve_colour(k);
                // On the regime I shade, as the curves are seen on the map.
                let on = regime_colour(Regime::I);
                ui.label(egui::RichText::new(name).color(col).background_color(on));
            }
        });
        let note = app.analysis.map().and_then(|m| match m {
            Ok(m) => m
                .curves_error
                .as_ref()
                .map(|e| format!("bifurcation curves failed: {e}")),
            Err(_) => map_error.clone(),
        });
        if let Some(note) = note {
            ui.small(note);
        }
    }
}

/// The cell whose centre is nearest, if (x, y) is inside the grid.
fn nearest(cells: &[MapCell], x: f64, y: f64, dv: f64, dm: f64) -> Option<&MapCell> {
    cells
        .iter()
        .filter(|c| (c.v - x).abs() <= 0.5 * dv + 1e-12 && (c.mu - y).abs() <= 0.5 * dm + 1e-12)
        .min_by(|a, b| {
            let da = ((a.v - x) / dv).powi(2) + ((a.mu - y) / dm).powi(2);
            let db = ((b.v - x) / dv).powi(2) + ((b.mu - y) / dm).powi(2);
            da.total_cmp(&db)
        })
}
