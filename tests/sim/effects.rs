//! Effects compose the simulator: an effect that is off adds no work, and the
//! real-time stepping API takes parameter changes between slices.

use crate::sim_common::*;
use stickslip::model::Params;
use stickslip::sim::effects::Effects;
use stickslip::sim::{
    default_initial_state, EventKind, Method, Mode, Recorder, SceneSimulator, Section, SimConfig,
};

/// A scene with only the striker on runs exactly the plain Eq. (1)
/// composition: identical counters and final state, nothing extra.
#[test]
fn scene_with_effects_off_equals_plain_composition() {
    let p = Params::paper(1.0, 0.3);
    let c = cfg(1e-9, Method::Dp8);
    let x0 = default_initial_state(p.v);
    let mut plain = full(p, x0, c);
    plain.advance_to(20.0, &mut ()).unwrap();
    let mut scene = SceneSimulator::new(p, Effects::default(), x0, c).unwrap();
    scene.advance_to(20.0, &mut ()).unwrap();
    assert_eq!(scene.dim(), 4);
    assert_eq!(scene.stats(), plain.stats());
    assert_eq!(scene.state(), plain.state());
}

/// Switching the striker off removes its two state components from every
/// evaluation: component work per RHS evaluation halves.
#[test]
fn striker_off_halves_component_work() {
    let p = Params::paper(1.0, 0.3);
    let c = cfg(1e-9, Method::Dp8);
    let x0 = default_initial_state(p.v);
    let off = Effects {
        striker: false,
        energy_audit: false,
        impact: None,
    };
    let mut alone = SceneSimulator::new(p, off, x0, c).unwrap();
    alone.advance_to(20.0, &mut ()).unwrap();
    let s = alone.stats();
    assert_eq!(alone.dim(), 2);
    assert_eq!(s.component_evals, 2 * s.rhs_evals);
    let mut with = SceneSimulator::new(p, Effects::default(), x0, c).unwrap();
    with.advance_to(20.0, &mut ()).unwrap();
    assert_eq!(with.stats().component_evals, 4 * with.stats().rhs_evals);
    // The body alone keeps x2 = x2' = 0 and still stick-slips.
    assert_eq!(alone.state()[2..], [0.0, 0.0]);
    assert!(s.switches > 10);
}

/// Without samples or a section, a step builds its continuous extension
/// only to locate a switch (or to rule out a dip below y = 0): output that is
/// off costs nothing, while sampling pays for dense output in every step.
#[test]
fn no_output_no_dense_work() {
    let p = Params::paper(1.0, 0.3);
    let mut quiet = full(p, default_initial_state(p.v), cfg(1e-9, Method::Dp8));
    quiet.advance_to(20.0, &mut ()).unwrap();
    let s = quiet.stats();
    assert_eq!(s.section_crossings, 0);
    assert!(
        s.dense_preparations <= s.switches + s.switches / 20 + 2,
        "{s:?}"
    );
    // Every evaluation is accounted for: 12 per accepted DOP853 step (11
    // stages + the end derivative), 11 per rejected one, 3 per continuous
    // extension, 1 per restart (initial point and each switch).
    let restarts = s.switches + 1;
    assert_eq!(
        s.rhs_evals,
        12 * s.accepted_steps + 11 * s.rejected_steps + 3 * s.dense_preparations + restarts + 1
    );
    let mut sampled = full(
        p,
        default_initial_state(p.v),
        SimConfig {
            output_dt: Some(1e-3),
            ..cfg(1e-9, Method::Dp8)
        },
    );
    sampled.advance_to(20.0, &mut ()).unwrap();
    let t = sampled.stats();
    assert_eq!(t.accepted_steps, s.accepted_steps);
    assert!(10 * t.dense_preparations >= 9 * t.accepted_steps, "{t:?}");
}

/// The Poincare section effect reports one rising crossing of x1' = 0 per
/// stick-slip cycle, interleaved with the cycle's stick events.
#[test]
fn section_once_per_cycle() {
    let p = Params::paper(1.0, 0.3);
    let c = SimConfig {
        section: Some(Section::body_velocity_rising()),
        ..cfg(1e-10, Method::Dp8)
    };
    let mut sim = full(p, default_initial_state(p.v), c);
    let mut rec = Recorder::default();
    sim.advance_to(30.0, &mut rec).unwrap();
    let sec = times(&rec.events, EventKind::Section);
    let sticks = times(&rec.events, EventKind::Stick);
    let (ps, pk) = (
        mean_period(&sec, 20.0, 30.0),
        mean_period(&sticks, 20.0, 30.0),
    );
    assert!(
        (ps - pk).abs() < 1e-9 * pk,
        "section period {ps} vs stick period {pk}"
    );
    for e in rec.events.iter().filter(|e| e.kind == EventKind::Section) {
        assert!(e.x[1].abs() < 1e-12);
    }
}

/// Parameter changes between slices apply at once and keep the state: a
/// stuck body follows a new belt speed, and a jump of mu above any spring
/// force freezes the body in stick.
#[test]
fn parameter_changes_between_slices() {
    let p = Params::paper(1.0, 0.3);
    let mut sim = SceneSimulator::new(
        p,
        Effects::default(),
        default_initial_state(1.0),
        cfg(1e-9, Method::Dp8),
    )
    .unwrap();
    sim.advance(0.001, &mut ()).unwrap();
    assert_eq!(sim.mode(), Mode::Stick);
    let before = sim.state();
    sim.set_params(Params::paper(0.5, 0.3)).unwrap();
    assert_eq!(sim.state()[0], before[0]);
    assert_eq!(sim.state()[1], -0.5);
    sim.advance(5.0, &mut ()).unwrap();
    // mu 1e4: friction 3e4 times the paper's, within the stiffness bound (1e6 is refused).
    sim.set_params(Params::paper(0.5, 1e4)).unwrap();
    let mut rec = Recorder::default();
    sim.advance(1.0, &mut rec).unwrap();
    let tail: Vec<_> = rec
        .events
        .iter()
        .filter(|e| e.kind != EventKind::Stick)
        .collect();
    assert!(tail.len() <= 2, "{tail:?}");
    assert_eq!(sim.mode(), Mode::Stick);
    // Invalid values are refused and the run goes on unchanged.
    let t = sim.t();
    assert!(sim.set_params(Params::paper(f64::NAN, 0.3)).is_err());
    assert!(sim.set_params(Params::paper(1.0, -1.0)).is_err());
    sim.advance(0.1, &mut ()).unwrap();
    assert!((sim.t() - t - 0.1).abs() < 1e-12);
}
