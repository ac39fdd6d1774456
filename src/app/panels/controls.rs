//! The controls: parameters (each a slider with a numeric field), the
//! integrator's tolerance and method, magnification and trace window.

use super::Panel;
use crate::app::session::Session;
use crate::model::Params;
use crate::sim::effects::ImpactLaw;
use crate::sim::{Method, Tolerance};

/// Slider ranges (the numeric field accepts the same range). A value in
/// use beyond one (a scene's mu = 3) widens that slider to reach it, so a
/// control never shows another value than the one the simulation runs.
pub const V_RANGE: (f64, f64) = (0.0, 4.0);
pub const MU_RANGE: (f64, f64) = (0.0, 1.5);
/// The impact gap's slider (m, logarithmic) and the restitution's.
pub const GAP_RANGE: (f64, f64) = (1e-4, 0.2);
pub const RESTITUTION_RANGE: (f64, f64) = (0.0, 1.0);
pub const BETA_RANGE: (f64, f64) = (0.05, 2.0);
pub const GAMMA_RANGE: (f64, f64) = (0.1, 10.0);
pub const C2_RANGE: (f64, f64) = (0.0, 2000.0);
pub const VCR_RANGE: (f64, f64) = (0.1, 10.0);
pub const MASS_RANGE: (f64, f64) = (1.0, 2000.0);
pub const K1_RANGE: (f64, f64) = (1e3, 1e7);
pub const K2_RANGE: (f64, f64) = (1e2, 1e7);
pub const RTOL_RANGE: (f64, f64) = (1e-12, 1e-3);
pub const MAGNIFICATION_RANGE: (f64, f64) = (1.0, 1000.0);
pub const TRACE_WINDOW_RANGE: (f64, f64) = (0.5, 60.0);
/// The gap and restitution the switch turns the impacts on with when the
/// scene has none (the impact-regime scene's values).
pub const DEFAULT_LAW: ImpactLaw = ImpactLaw {
    gap: 0.03,
    restitution: 0.5,
};

/// The controls hold no state of their own: every value is the session's.
#[derive(Debug, Default)]
pub struct Controls;

impl Panel for Controls {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(app, ui);
    }
}

fn show(app: &mut Session, ui: &mut egui::Ui) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        // Sliders share the panel's width with their value and label.
        ui.spacing_mut().slider_width = (ui.available_width() - 165.0).clamp(50.0, 240.0);
        ui.heading("Parameters");
        let mut p = app.params();
        let mut changed = false;
        changed |= slider(ui, "v (m/s)", &mut p.v, V_RANGE, false);
        changed |= slider(ui, "mu", &mut p.mu, MU_RANGE, false);
        let (mut beta, mut gamma) = (p.beta(), p.gamma());
        let b = slider(ui, "beta = m2/m1", &mut beta, BETA_RANGE, false);
        let g = slider(ui, "gamma = w2/w1", &mut gamma, GAMMA_RANGE, false);
        if b || g {
            p.set_ratios(beta, gamma);
            changed = true;
        }
        changed |= slider(ui, "c2 (N s/m)", &mut p.c2, C2_RANGE, false);
        changed |= slider(ui, "vcr (m/s)", &mut p.vcr, VCR_RANGE, false);
        egui::CollapsingHeader::new("Masses and stiffnesses")
            .default_open(false)
            .show(ui, |ui| {
                changed |= slider(ui, "m1 (kg)", &mut p.m1, MASS_RANGE, true);
                changed |= slider(ui, "m2 (kg)", &mut p.m2, MASS_RANGE, true);
                changed |= slider(ui, "k1 (N/m)", &mut p.k1, K1_RANGE, true);
                changed |= slider(ui, "k2 (N/m)", &mut p.k2, K2_RANGE, true);
            });
        if ui
            .button("Paper values")
            .on_hover_text("Section 5 parameters, keeping v and mu")
            .clicked()
        {
            p = Params::paper(p.v, p.mu);
            changed = true;
        }
        if changed && p != app.params() {
            app.apply_params(p);
        }
        ui.separator();
        ui.heading("Integrator");
        let mut cfg = app.requested().config;
        let mut rtol = cfg.tol.rtol;
        let (lo, hi) = reach(RTOL_RANGE, rtol);
        let mut cfg_changed = ui
            .add(
                egui::Slider::new(&mut rtol, lo..=hi)
                    .logarithmic(true)
                    .text("rtol"),
            )
            .on_hover_text("relative tolerance; atol = rtol * 1e-3")
            .changed();
        if cfg_changed {
            cfg.tol = Tolerance::new(rtol);
        }
        ui.horizontal(|ui| {
            for m in [Method::Dp5, Method::Dp8] {
                cfg_changed |= ui.radio_value(&mut cfg.method, m, m.name()).changed();
            }
        });
        if cfg_changed {
            app.apply_config(cfg);
        }
        let effects = app.requested().effects;
        ui.label(format!(
            "effects: striker {}, energy audit {}",
            on_off(effects.striker),
            on_off(effects.energy_audit)
        ));
        impact_controls(app, ui);
        ui.separator();
        ui.heading("View");
        let view = app.view_mut();
        let m = &mut view.magnification;
        slider(ui, "magnification", m, MAGNIFICATION_RANGE, true);
        let w = &mut view.trace_window;
        slider(ui, "trace window (s)", w, TRACE_WINDOW_RANGE, true);
    });
}

/// The impact switch (needs the striker) and, when on, the gap and
/// restitution sliders; a change reaches the simulation and the analysis.
fn impact_controls(app: &mut Session, ui: &mut egui::Ui) {
    let mut effects = app.requested().effects;
    let mut on = effects.impact.is_some();
    let switch = ui.add_enabled(effects.striker, egui::Checkbox::new(&mut on, "impacts"));
    let mut changed = switch.changed();
    let mut law = effects.impact.unwrap_or(DEFAULT_LAW);
    if on {
        changed |= slider(ui, "gap (m)", &mut law.gap, GAP_RANGE, true);
        changed |= slider(
            ui,
            "restitution",
            &mut law.restitution,
            RESTITUTION_RANGE,
            false,
        );
    }
    effects.impact = on.then_some(law);
    if changed && effects != app.requested().effects {
        app.apply_effects(effects);
    }
}

fn on_off(b: bool) -> &'static str {
    if b {
        "on"
    } else {
        "off"
    }
}

/// `range` widened to reach `value` when the value in use lies beyond it
/// (a non-finite value leaves it as it is).
pub fn reach((lo, hi): (f64, f64), value: f64) -> (f64, f64) {
    if value.is_finite() {
        (lo.min(value), hi.max(value))
    } else {
        (lo, hi)
    }
}

/// A labelled slider with a numeric field over `range` (widened to reach
/// the value in use, see [`reach`]); true when the value changed.
fn slider(ui: &mut egui::Ui, label: &str, value: &mut f64, range: (f64, f64), log: bool) -> bool {
    let before = *value;
    let (lo, hi) = reach(range, *value);
    let r = ui.add(
        egui::Slider::new(value, lo..=hi)
            .logarithmic(log)
            .text(label)
            .clamping(egui::SliderClamping::Always),
    );
    r.changed() && *value != before
}
