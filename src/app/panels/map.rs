//! The (v, mu) bifurcation map: regime areas shaded, the H, GS and SS
//! curves, the current point; click or drag to move the point, hover to
//! read the regime there. The map itself is computed in the background.

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Polygon};

use crate::analysis::{CurveKind, MapCell, Regime};
use crate::app::App;

/// Shading of each regime.
pub fn regime_colour(r: Regime) -> Color32 {
    match r {
        Regime::I => Color32::from_rgb(70, 90, 80),
        Regime::II => Color32::from_rgb(50, 90, 140),
        Regime::III => Color32::from_rgb(150, 130, 40),
        Regime::IV => Color32::from_rgb(160, 80, 40),
        Regime::Other => Color32::from_rgb(110, 60, 130),
    }
}

fn curve_colour(k: CurveKind) -> (Color32, &'static str) {
    match k {
        CurveKind::H => (Color32::from_rgb(240, 240, 240), "H (Hopf)"),
        CurveKind::GS => (Color32::from_rgb(80, 220, 120), "GS (grazing-sliding)"),
        CurveKind::SS => (Color32::from_rgb(255, 110, 110), "SS (switching-sliding)"),
    }
}

pub fn show(app: &mut App, ui: &mut egui::Ui) {
    ui.heading("Regime map (v, mu)");
    let extent = app.scene.map;
    let map = app.analysis.map.clone();
    if map.is_none() {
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
    let here = [app.params.v, app.params.mu];
    let response = Plot::new("regime_map")
        .height(260.0)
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
            if let Some(m) = &map {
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
                    .color(Color32::WHITE)
                    .radius(5.0)
                    .shape(egui_plot::MarkerShape::Diamond),
            );
        });
    let transform = response.transform;
    app.map_transform = Some(transform);
    let r = &response.response;
    if let Some(pos) = r.interact_pointer_pos() {
        if r.clicked() || r.dragged() {
            let PlotPoint { x, y } = transform.value_from_position(pos);
            let mut p = app.params;
            p.v = x.max(0.0);
            p.mu = y.max(0.0);
            app.apply_params(p);
        }
    }
    app.map_hover = r.hover_pos().map(|pos| {
        let PlotPoint { x, y } = transform.value_from_position(pos);
        let regime = map.as_ref().and_then(|m| nearest(&m.cells, x, y, dv, dm));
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
        app.map_hover
            .clone()
            .unwrap_or_else(|| "click or drag to set (v, mu)".into()),
    );
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        for r in [
            Regime::I,
            Regime::II,
            Regime::III,
            Regime::IV,
            Regime::Other,
        ] {
            let text = egui::RichText::new(format!(" {r} "))
                .background_color(regime_colour(r))
                .color(Color32::WHITE);
            ui.label(text);
        }
        for k in [CurveKind::H, CurveKind::GS, CurveKind::SS] {
            let (col, name) = curve_colour(k);
            ui.colored_label(col, name);
        }
    });
    if let Some(note) = map.as_ref().and_then(|m| m.note.clone()) {
        ui.small(note);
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
