//! The readout: regime, period, Floquet multipliers on the unit circle,
//! stick fraction, events per second and what the chosen accuracy costs.

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoints, Points};

use crate::app::{App, Drive};

pub fn show(app: &mut App, ui: &mut egui::Ui) {
    ui.separator();
    ui.heading("Readout");
    let t_now = app.live.map_or(0.0, |l| l.t);
    ui.columns(2, |cols| {
        let ui = &mut cols[0];
        match &app.analysis.classification {
            Some(c) => match &c.result {
                Ok(k) => {
                    ui.label(format!("regime {} ({})", k.regime, k.detail));
                    ui.label(format!(
                        "period: {}",
                        k.period.map_or("-".to_string(), |p| format!("{p:.4} s"))
                    ));
                    ui.label(format!("stick fraction: {:.3}", k.stick_fraction));
                    ui.label(format!("min y: {:.4} m/s", k.min_y));
                    if !k.segments.is_empty() {
                        ui.label(format!("cycle: {}", k.segments.join(" -> ")));
                    }
                }
                Err(e) => {
                    ui.label(format!("classification failed: {e}"));
                }
            },
            None => {
                ui.label("classifying…");
            }
        }
        ui.label(format!(
            "switches: {:.2} /s",
            app.history.switch_rate(t_now, 5.0)
        ));
        match app.cost.cost() {
            Some(c) => {
                ui.label(format!("steps: {:.0} /sim s", c.steps_per_s));
                ui.label(format!("RHS evals: {:.0} /sim s", c.rhs_per_s));
                ui.label(format!("rejected: {:.1} %", 100.0 * c.rejected_fraction));
                let live = app.drive == Drive::Live;
                ui.label(match (live, c.real_time_factor) {
                    (true, Some(f)) => format!("real-time factor: {f:.2}"),
                    _ => "real-time factor: -".into(),
                });
                ui.label(match (live, c.cpu) {
                    (true, Some(f)) => format!("sim CPU: {:.1} % of a core", 100.0 * f),
                    _ => "sim CPU: -".into(),
                });
            }
            None => {
                ui.label("cost: -");
            }
        }
        let ui = &mut cols[1];
        ui.label("Floquet multipliers");
        let mults: Vec<[f64; 2]> = app
            .analysis
            .classification
            .as_ref()
            .and_then(|c| c.result.as_ref().ok())
            .map(|k| k.multipliers.clone())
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
    });
}
