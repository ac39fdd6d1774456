//! Phase portraits (x1, x1') and (x2, x2') with fading trails; the
//! discontinuity surface x1' = -v dotted, stick segments highlighted.

use egui::Color32;
use egui_plot::{HLine, Line, LineStyle, Plot, PlotPoints, Points};

use super::Panel;
use crate::app::session::Session;
use crate::sim::Mode;

/// Seconds of trail shown; older parts fade out in [`FADE_STEPS`] steps.
const TRAIL: f64 = 2.0;
const FADE_STEPS: usize = 4;

/// One phase portrait: which coordinate pair it shows.
#[derive(Debug, Default)]
pub struct Phase {
    /// Index of the displacement in the state (0: body, 2: striker).
    k: usize,
}

impl Phase {
    pub fn body() -> Self {
        Self { k: 0 }
    }
    pub fn striker() -> Self {
        Self { k: 2 }
    }
}

impl Panel for Phase {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        if self.k == 0 {
            ui.label("body phase portrait");
            let v = app.params().v;
            portrait(app, ui, "phase_body", 0, Some(-v));
        } else {
            ui.label("striker phase portrait");
            portrait(app, ui, "phase_striker", 2, None);
        }
    }
}

fn portrait(app: &Session, ui: &mut egui::Ui, id: &str, k: usize, surface: Option<f64>) {
    let t_now = app.live().map_or(0.0, |l| l.t);
    let t0 = t_now - TRAIL;
    let pts: Vec<(f64, [f64; 2], Mode)> = app
        .history()
        .since_thinned(t0, 4000)
        .map(|s| (s.t, [s.x[k] * 1e3, s.x[k + 1]], s.mode))
        .collect();
    let n = k / 2 + 1;
    Plot::new(id)
        .height(ui.available_height() - 4.0)
        .width(ui.available_width())
        .x_axis_label(format!("x{n} (mm)"))
        .y_axis_label(format!("x{n}' (m/s)"))
        .allow_scroll(false)
        .show(ui, |plot| {
            if let Some(y) = surface {
                plot.hline(
                    HLine::new("x1' = -v", y)
                        .style(LineStyle::dotted_dense())
                        .color(Color32::GRAY),
                );
            }
            // Fading trail: FADE_STEPS chunks, older ones fainter.
            for c in 0..FADE_STEPS {
                let a = t0 + TRAIL * c as f64 / FADE_STEPS as f64;
                let b = t0 + TRAIL * (c + 1) as f64 / FADE_STEPS as f64;
                let chunk: Vec<[f64; 2]> = pts
                    .iter()
                    .filter(|(t, _, _)| *t >= a - 1e-9 && *t <= b + 0.01)
                    .map(|(_, p, _)| *p)
                    .collect();
                if chunk.len() > 1 {
                    let alpha = (40 + 215 * (c + 1) / FADE_STEPS) as u8;
                    let col = Color32::from_rgba_unmultiplied(220, 220, 230, alpha);
                    plot.line(
                        Line::new("trail", PlotPoints::new(chunk))
                            .color(col)
                            .width(1.5),
                    );
                }
            }
            if k == 0 {
                let stuck: Vec<[f64; 2]> = pts
                    .iter()
                    .filter(|(_, _, m)| m.is_stick())
                    .map(|(_, p, _)| *p)
                    .collect();
                if !stuck.is_empty() {
                    let blue = Color32::from_rgb(60, 120, 220);
                    plot.points(
                        Points::new("stick", PlotPoints::new(stuck))
                            .color(blue)
                            .radius(2.0),
                    );
                }
            }
            if let Some(&(_, p, m)) = pts.last() {
                let col = crate::app::panels::top_bar::colour(m);
                plot.points(
                    Points::new("now", PlotPoints::new(vec![p]))
                        .color(col)
                        .radius(4.0),
                );
            }
        });
}
