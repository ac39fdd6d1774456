#![cfg(feature = "app")]
//! Every slider shows the value in use (issue 18: a scene with mu = 3 drew
//! the mu slider at 1.50, its range's end, while the simulation ran mu = 3).
//! Two scenes put each slider beyond its usual range, one above and one
//! below (v, mu, c2 and the restitution start at the lowest value they
//! may take, magnification and speed span what a scene may hold, so those
//! only go beyond the top); each slider must report the scene's value and
//! a range that holds it, and the frames drawn must change nothing.

use crate::app_common;
use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT, Queryable};
use stickslip::app::{App, Drive};
use stickslip::model::Params;
use stickslip::scene::{Scene, ShownPanels};
use stickslip::sim::effects::{Effects, ImpactLaw};
use stickslip::sim::{SimConfig, Tolerance};

/// A scene at `p` with the impact law, integrator tolerance and view
/// settings given, without the map and the readout (nothing to compute).
fn scene(p: Params, law: ImpactLaw, rtol: f64, trace_window: f64, magnification: f64) -> Scene {
    Scene {
        params: p,
        effects: Effects {
            impact: Some(law),
            ..Effects::default()
        },
        sim: SimConfig {
            tol: Tolerance::new(rtol),
            ..SimConfig::default()
        },
        trace_window,
        magnification,
        panels: ShownPanels {
            map: false,
            readout: false,
            ..ShownPanels::default()
        },
        ..Scene::default()
    }
}

/// (slider label, the value in use) for every slider of the window.
fn expected(s: &Scene) -> Vec<(&'static str, f64)> {
    let p = &s.params;
    let law = s.effects.impact.expect("impacts on");
    vec![
        ("v (m/s)", p.v),
        ("mu", p.mu),
        ("beta = m2/m1", p.beta()),
        ("gamma = w2/w1", p.gamma()),
        ("c2 (N s/m)", p.c2),
        ("vcr (m/s)", p.vcr),
        ("m1 (kg)", p.m1),
        ("m2 (kg)", p.m2),
        ("k1 (N/m)", p.k1),
        ("k2 (N/m)", p.k2),
        ("rtol", s.sim.tol.rtol),
        ("gap (m)", law.gap),
        ("restitution", law.restitution),
        ("magnification", s.magnification),
        ("trace window (s)", s.trace_window),
        ("x real time", s.speed),
    ]
}

fn check(s: Scene) {
    let want = expected(&s);
    let app = App::new(s.clone(), "beyond", Drive::Headless);
    let mut h = app_common::harness_of(app, 3);
    h.get_by_label("Masses and stiffnesses").click();
    h.run_steps(3);
    for (label, value) in want {
        let node = h.get_by_role_and_label(Role::Slider, label);
        let node = node.accesskit_node();
        let shown = node.numeric_value().expect("a slider reports its value");
        let (lo, hi) = (node.min_numeric_value(), node.max_numeric_value());
        let (lo, hi) = (lo.expect("a minimum"), hi.expect("a maximum"));
        println!("{label}: {shown} in [{lo}, {hi}] (in use {value})");
        // The slider holds the very number (no clamping, no rounding).
        assert_eq!(shown, value, "{label} shows another value than in use");
        assert!(lo <= value && value <= hi, "{label}: range [{lo}, {hi}]");
    }
    // Drawing the controls edited nothing.
    let session = &h.state().session;
    assert_eq!(session.params(), s.params);
    assert_eq!(session.requested().effects, s.effects);
    assert_eq!(session.requested().config.tol, s.sim.tol);
    assert_eq!(session.view().trace_window, s.trace_window);
    assert_eq!(session.requested().speed, s.speed);
}

/// Each slider beyond the top of its range.
#[test]
fn sliders_reach_values_above_their_ranges() {
    let mut p = Params {
        v: 5.0,
        mu: 3.0,
        c2: 3000.0,
        vcr: 20.0,
        m1: 3000.0,
        k1: 2e7,
        ..Params::default()
    };
    p.set_ratios(3.0, 12.0);
    assert!(p.k2 > 1e7 && p.m2 > 2000.0, "{p:?}");
    let law = ImpactLaw {
        gap: 0.5,
        restitution: 1.0,
    };
    let mut s = scene(p, law, 0.01, 60.0, 1000.0);
    s.speed = 100.0;
    check(s);
}

/// Each slider below the bottom of its range, where its value may go.
#[test]
fn sliders_reach_values_below_their_ranges() {
    let mut p = Params {
        v: 0.0,
        mu: 0.0,
        c2: 0.0,
        vcr: 0.05,
        m1: 0.5,
        k1: 500.0,
        ..Params::default()
    };
    p.set_ratios(0.01, 0.05);
    assert!(p.k2 < 1e2 && p.m2 < 1.0, "{p:?}");
    let law = ImpactLaw {
        gap: 5e-5,
        restitution: 0.0,
    };
    let mut s = scene(p, law, 1e-13, 0.2, 1.0);
    s.speed = 0.01;
    check(s);
}
