//! The readout: regime, period, Floquet multipliers on the unit circle,
//! stick fraction, events per second and what the chosen accuracy costs.

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoints, Points};

use super::Panel;
use crate::app::session::{Drive, Session};
use crate::units::{plain, quantity};

#[derive(Debug, Default)]
pub struct Readout;

impl Panel for Readout {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(app, ui);
    }
}

fn show(app: &Session, ui: &mut egui::Ui) {
    ui.separator();
    ui.heading("Readout");
    // Side by side where there is room, else the multipliers below.
    if ui.available_width() >= 320.0 {
        ui.columns(2, |cols| {
            figures(app, &mut cols[0]);
            multipliers(app, &mut cols[1]);
        });
    } else {
        figures(app, ui);
        multipliers(app, ui);
    }
}

/// The classification and the cost, as text.
fn figures(app: &Session, ui: &mut egui::Ui) {
    let t_now = app.live.map_or(0.0, |l| l.t);
    {
        let here = app.params();
        let classification = app.analysis.classification();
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
                    if app.scene.effects.impact.is_some() {
                        ui.small("without impacts:");
                    }
                    ui.label(format!("regime {} ({})", k.regime, k.detail));
                    ui.label(format!("period: {}", quantity(k.period, "s")));
                    ui.label(format!(
                        "stick fraction: {}",
                        quantity(Some(100.0 * k.stick_fraction), "%")
                    ));
                    ui.label(format!("min y: {}", quantity(Some(k.min_y), "m/s")));
                    if !k.segments.is_empty() {
                        let cycle: Vec<&str> = k.segments.iter().map(|m| m.name()).collect();
                        ui.label(format!("cycle: {}", cycle.join(" -> ")));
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
        if let Some((lag, mode)) = super::spectrum::live_lag(app) {
            ui.label(format!("x2 behind x1: {lag:.0} deg ({})", mode.as_str()));
        }
        ui.label(format!(
            "switches: {}",
            quantity(Some(app.history.switch_rate(t_now, 5.0)), "/s")
        ));
        if app.scene.effects.impact.is_some() {
            let p = app.params();
            let f = app
                .history
                .impact_figures(t_now, 5.0, p.m1 * p.m2 / (p.m1 + p.m2));
            ui.label(format!(
                "impacts: {}, last w-: {}",
                quantity(Some(f.per_second), "/s"),
                quantity(f.last_velocity, "m/s")
            ));
            ui.label(format!(
                "delivered: {}",
                quantity(Some(f.delivered_power), "W")
            ));
        }
        match app.cost.cost() {
            Some(c) => {
                ui.label(format!(
                    "steps: {}",
                    quantity(Some(c.steps_per_s), "/sim s")
                ));
                ui.label(format!(
                    "RHS evals: {}",
                    quantity(Some(c.rhs_per_s), "/sim s")
                ));
                ui.label(format!(
                    "rejected: {}",
                    quantity(Some(100.0 * c.rejected_fraction), "%")
                ));
                let live = app.drive == Drive::Live;
                let factor = c.real_time_factor.filter(|_| live);
                ui.label(format!("real-time factor: {}", quantity(factor, "")));
                let cpu = c.cpu.filter(|_| live).map(|f| 100.0 * f);
                ui.label(format!("sim CPU: {}", quantity(cpu, "% of a core")));
            }
            None => {
                ui.label("cost: none yet");
            }
        }
    }
}

/// The Floquet multipliers on the unit circle.
fn multipliers(app: &Session, ui: &mut egui::Ui) {
    {
        ui.label("Floquet multipliers");
        let mults: Vec<[f64; 2]> = app
            .analysis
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
