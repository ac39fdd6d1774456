//! The readout: regime, period, Floquet multipliers on the unit circle,
//! stick fraction, events per second and what the chosen accuracy costs;
//! below, on demand, the current point's coexisting attractors
//! ([`super::basins`]).

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoints, Points};

use super::basins::BasinsSection;
use super::Panel;
use crate::app::session::{Drive, Session};
use crate::units::{plain, quantity};

/// The readout's state: its Basins section's.
#[derive(Default)]
pub struct Readout {
    pub basins: BasinsSection,
}

impl Panel for Readout {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(app, ui);
        self.basins.ui(ui, app);
    }
}

fn show(app: &Session, ui: &mut egui::Ui) {
    // A low window: a smaller heading and the multipliers as text, so the
    // whole readout fits under the map without scrolling.
    let low = ui.ctx().content_rect().height() < 700.0;
    ui.separator();
    if low {
        ui.strong("Readout");
    } else {
        ui.heading("Readout");
    }
    // Side by side where there is room, else the multipliers below.
    if ui.available_width() >= 320.0 {
        ui.columns(2, |cols| {
            figures(app, &mut cols[0]);
            multipliers(app, &mut cols[1]);
        });
    } else {
        figures(app, ui);
        if low {
            moduli(app, ui);
        } else {
            multipliers(app, ui);
        }
    }
}

/// The multipliers' moduli, largest first (below 1: a stable cycle).
fn moduli(app: &Session, ui: &mut egui::Ui) {
    let Some(Ok(k)) = app.analysis().classification().map(|c| &c.result) else {
        return;
    };
    let mut m: Vec<f64> = k.multipliers.iter().map(|z| z.norm()).collect();
    m.sort_by(|a, b| b.total_cmp(a));
    let text = if m.is_empty() {
        "none".to_string()
    } else {
        m.iter().map(|&x| plain(x)).collect::<Vec<_>>().join(", ")
    };
    ui.label(format!("Floquet |z|: {text}"));
}

/// The classification and the cost: a few lines of text, then a table of
/// named figures.
fn figures(app: &Session, ui: &mut egui::Ui) {
    let t_now = app.live().map_or(0.0, |l| l.t);
    let mut rows: Vec<(&str, String)> = Vec::new();
    let here = app.params();
    let classification = app.analysis().classification();
    if let Some(c) = classification.filter(|c| c.params != here) {
        ui.small(format!(
            "for v = {}, mu = {} (the current point is being classified)",
            quantity(Some(c.params.v), "m/s"),
            plain(c.params.mu)
        ));
    }
    match classification {
        Some(c) => match &c.result {
            Ok(k) => {
                // The classification follows the impact effect; one made
                // before a switch says which model it is of.
                if c.impact != app.requested().effects.impact {
                    ui.small(match c.impact {
                        Some(_) => "with the previous impact settings:",
                        None => "without impacts:",
                    });
                }
                ui.label(format!("regime {} ({})", k.regime, k.detail));
                if !k.segments.is_empty() {
                    let cycle: Vec<&str> = k.segments.iter().map(|m| m.name()).collect();
                    ui.label(format!("cycle: {}", cycle.join(" -> ")));
                }
                rows.push(("period", quantity(k.period, "s")));
                rows.push(("stick", quantity(Some(100.0 * k.stick_fraction), "%")));
                rows.push(("min y", quantity(Some(k.min_y), "m/s")));
            }
            Err(e) => {
                ui.label(format!("classification failed: {e}"));
            }
        },
        None => {
            ui.label("classifying…");
        }
    }
    if let Some((lag, mode)) = super::spectrum::live_lag(app) {
        ui.label(format!("x2 behind x1: {lag:.0} deg ({})", mode.as_str()));
    }
    rows.push((
        "switches",
        quantity(Some(app.history().switch_rate(t_now, 5.0)), "/s"),
    ));
    if app.requested().effects.impact.is_some() {
        let p = app.params();
        let f = app
            .history()
            .impact_figures(t_now, 5.0, p.m1 * p.m2 / (p.m1 + p.m2));
        rows.push(("impacts", quantity(Some(f.per_second), "/s")));
        rows.push(("last w-", quantity(f.last_velocity, "m/s")));
        rows.push(("delivered", quantity(Some(f.delivered_power), "W")));
    }
    match app.cost().cost() {
        Some(c) => {
            rows.push(("steps", quantity(Some(c.steps_per_s), "/sim s")));
            rows.push(("RHS evals", quantity(Some(c.rhs_per_s), "/sim s")));
            rows.push(("rejected", quantity(Some(100.0 * c.rejected_fraction), "%")));
            let live = app.drive() == Drive::Live;
            let factor = c.real_time_factor.filter(|_| live);
            rows.push(("real time x", quantity(factor, "")));
            let cpu = c.cpu.filter(|_| live).map(|f| 100.0 * f);
            rows.push(("sim CPU", quantity(cpu, "% core")));
        }
        None => rows.push(("cost", "none yet".into())),
    }
    table(ui, &rows);
}

/// Name-value rows, two pairs a row where the panel is wide enough (a
/// small window's readout then fits without scrolling).
fn table(ui: &mut egui::Ui, rows: &[(&str, String)]) {
    let per_row = if ui.available_width() >= 240.0 { 2 } else { 1 };
    egui::Grid::new("readout_figures")
        .num_columns(2 * per_row)
        .spacing([6.0, 1.0])
        .show(ui, |ui| {
            for chunk in rows.chunks(per_row) {
                for (name, value) in chunk {
                    ui.label(egui::RichText::new(*name).weak());
                    ui.label(value);
                }
                ui.end_row();
            }
        });
}

/// The Floquet multipliers on the unit circle.
fn multipliers(app: &Session, ui: &mut egui::Ui) {
    {
        ui.label("Floquet multipliers");
        let mults: Vec<[f64; 2]> = app
            .analysis()
            .classification()
            .and_then(|c| c.result.as_ref().ok())
            .map(|k| k.multipliers.iter().map(|z| [z.re, z.im]).collect())
            .unwrap_or_default();
        let circle: Vec<[f64; 2]> = (0..=64)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 64.0;
                [a.cos(), a.sin()]
            })
            .collect();
        Plot::new("multipliers")
            .data_aspect(1.0)
            .height(150.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show_axes(false)
            .include_x(-1.2)
            .include_x(1.2)
            .include_y(-1.2)
            .include_y(1.2)
            .show(ui, |plot| {
                plot.line(Line::new("|z| = 1", PlotPoints::new(circle)).color(Color32::GRAY));
                if !mults.is_empty() {
                    let pts = PlotPoints::new(mults.clone());
                    plot.points(
                        Points::new("multipliers", pts)
                            .color(Color32::YELLOW)
                            .radius(3.5),
                    );
                }
            });
    }
}
