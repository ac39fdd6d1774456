//! Hard cases of the event-driven simulator that must stay numerically stable.

use crate::sim_common::*;
use stickslip::model::{spring_force, Params};
use stickslip::sim::{
    default_initial_state, EventKind, Method, Mode, Recorder, SimConfig, SimError,
};

const PAPER: fn(f64, f64) -> Params = Params::paper;

/// Stuck at y = 0 inside the sticking region, the body alone unsticks exactly
/// when k1 v t = mu m1 g (closed form), and slips forward (slip+).
#[test]
fn starts_stuck_and_unsticks_at_closed_form_time() {
    let p = PAPER(1.0, 0.3);
    let mut sim = body(p, [0.0, -1.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    assert_eq!(sim.mode(), Mode::Stick);
    let mut rec = Recorder::default();
    sim.advance_to(0.01, &mut rec).unwrap();
    let first = rec.events.first().expect("an unstick event");
    assert_eq!(first.kind, EventKind::Unstick { to: Mode::SlipPos });
    let t_star = p.static_friction() / (p.k1 * p.v);
    assert!(
        (first.t - t_star).abs() <= 1e-12 * t_star,
        "{} vs {t_star}",
        first.t
    );
}

/// Exactly on the edge |F_s| = mu m1 g with the force moving outwards, the
/// body slips at once; on the edge moving inwards it sticks.
#[test]
fn starts_exactly_on_the_stick_boundary() {
    let p = PAPER(1.0, 0.3);
    let edge = p.static_friction() / p.k1;
    // F_s = -mu m1 g, belt drags x1 further negative: leaves into slip+.
    let out = body(p, [-edge, -1.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    assert_eq!(out.mode(), Mode::SlipPos);
    // F_s = +mu m1 g, belt carries x1 back inside: stays stuck.
    let mut inward = body(p, [edge, -1.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    assert_eq!(inward.mode(), Mode::Stick);
    let mut rec = Recorder::default();
    inward.advance_to(0.5, &mut rec).unwrap();
    // It stays stuck until x1 = -edge: t = 2 edge / v.
    let first = rec.events.first().expect("unstick");
    assert!((first.t - 2.0 * edge / p.v).abs() < 1e-12);
    // And the edge-started slip run neither chatters nor stalls.
    let mut out = out;
    out.advance_to(5.0, &mut Recorder::default()).unwrap();
}

/// A slip trajectory that dips below y = 0 for a sliver of one step (mu = 0,
/// a harmonic body, closed form y = v - A w sin(w t)) reports both crossings,
/// at the closed-form times.
#[test]
fn double_crossing_inside_one_step_is_found() {
    let mut p = PAPER(1.0, 0.0);
    p.v = 1.0;
    let w = (p.k1 / p.m1).sqrt();
    let a = (p.v * (1.0 + 1e-6)) / w; // min y = -1e-6 v
    let mut sim = body(p, [a, 0.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    sim.advance_to(0.2, &mut rec).unwrap();
    let stats = sim.stats();
    let s = p.v / (a * w);
    let t1 = s.asin() / w;
    let t2 = (std::f64::consts::PI - s.asin()) / w;
    // The dip lasts far less than one step.
    let mean_step = 0.2 / stats.accepted_steps as f64;
    assert!(
        t2 - t1 < 0.05 * mean_step,
        "dip {} vs step {mean_step}",
        t2 - t1
    );
    let kinds: Vec<_> = rec.events.iter().map(|e| e.kind).collect();
    assert_eq!(
        kinds,
        [
            EventKind::Cross { to: Mode::SlipNeg },
            EventKind::Cross { to: Mode::SlipPos }
        ]
    );
    assert!(
        (rec.events[0].t - t1).abs() < 1e-9,
        "{} vs {t1}",
        rec.events[0].t
    );
    assert!(
        (rec.events[1].t - t2).abs() < 1e-9,
        "{} vs {t2}",
        rec.events[1].t
    );
}

/// A near-graze that stays above y = 0 reports nothing.
#[test]
fn graze_without_crossing_reports_nothing() {
    let p = PAPER(1.0, 0.0);
    let w = (p.k1 / p.m1).sqrt();
    let a = (p.v * (1.0 - 1e-6)) / w;
    let mut sim = body(p, [a, 0.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    sim.advance_to(0.5, &mut rec).unwrap();
    assert!(rec.events.is_empty(), "{:?}", rec.events);
}

/// An event that falls exactly on a slice end (the closed-form unstick
/// time) is reported once, at that time.
#[test]
fn event_on_a_slice_end_is_reported_once() {
    let p = PAPER(1.0, 0.3);
    let t_star = p.static_friction() / (p.k1 * p.v);
    let mut sim = body(p, [0.0, -1.0, 0.0, 0.0], cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    sim.advance_to(t_star, &mut rec).unwrap();
    sim.advance_to(2.0 * t_star, &mut rec).unwrap();
    let unsticks = times(&rec.events, EventKind::Unstick { to: Mode::SlipPos });
    assert_eq!(unsticks.len(), 1);
    assert!((unsticks[0] - t_star).abs() <= 1e-12 * t_star);
}

/// Starting on y = 0 with the springs beyond the static limit is an event at
/// t0: the body slips at once in the direction of the net force.
#[test]
fn event_at_start_time() {
    let p = PAPER(1.0, 0.3);
    let beyond = 2.0 * p.static_friction() / p.k1;
    assert_eq!(
        body(p, [beyond, -1.0, 0.0, 0.0], cfg(1e-9, Method::Dp8)).mode(),
        Mode::SlipNeg
    );
    assert_eq!(
        body(p, [-beyond, -1.0, 0.0, 0.0], cfg(1e-9, Method::Dp8)).mode(),
        Mode::SlipPos
    );
}

/// v -> 0 (1e-3 m/s): stick-slip with tiny slips completes without chatter,
/// and the stick phases respect the static limit.
#[test]
fn very_slow_belt() {
    let p = PAPER(1e-3, 0.3);
    let mut sim = full(
        p,
        default_initial_state(p.v),
        SimConfig {
            output_dt: Some(1e-3),
            ..cfg(1e-10, Method::Dp8)
        },
    );
    let mut rec = Recorder::default();
    sim.advance_to(20.0, &mut rec).unwrap();
    let bound = p.static_friction();
    assert!(rec.events.iter().any(|e| e.kind == EventKind::Stick));
    for s in rec.samples.iter().filter(|s| s.mode == Mode::Stick) {
        assert!(spring_force(&p, &s.x).abs() <= bound * (1.0 + 1e-12));
    }
}

/// For v >= vcr the friction slope at y = v is >= 0 (no negative damping):
/// every start settles onto the equilibrium x1 = x2 = -Fr(v)/k1.
#[test]
fn belt_at_and_beyond_critical_velocity_settles() {
    for v in [2.8, 4.0] {
        let p = PAPER(v, 0.3);
        let fr = p.static_friction() * p.friction_law().magnitude(v);
        let x_eq = -fr / p.k1;
        let a0 = 1e-3;
        let mut sim = full(p, [x_eq + a0, 0.0, x_eq, 0.0], cfg(1e-10, Method::Dp8));
        // At v = vcr only the dashpot damps (zero friction slope): slow decay.
        sim.advance_to(150.0, &mut ()).unwrap();
        let x = sim.state();
        // Distance from the equilibrium in position units (velocities / omega1).
        let w = p.omega1();
        let dist = (x[0] - x_eq).abs() + (x[2] - x_eq).abs() + (x[1].abs() + x[3].abs()) / w;
        assert!(dist < 1e-5 * a0, "v = {v}: {x:?} vs {x_eq}");
        assert_eq!(sim.mode(), Mode::SlipPos);
    }
}

/// mu = 0: no friction at all, so Eq. (1) is linear and the run must match
/// the matrix exponential exp(A t) x0 (independent cross-check).
#[test]
fn frictionless_matches_matrix_exponential() {
    let p = PAPER(1.0, 0.0);
    let x0 = [0.01, -0.2, -0.005, 0.1];
    let mut sim = full(p, x0, cfg(1e-12, Method::Dp8));
    let t = 3.0;
    sim.advance_to(t, &mut ()).unwrap();
    let a = nalgebra::Matrix4::new(
        0.0,
        1.0,
        0.0,
        0.0,
        -(p.k1 + p.k2) / p.m1,
        0.0,
        p.k2 / p.m1,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        p.k2 / p.m2,
        0.0,
        -p.k2 / p.m2,
        -p.c2 / p.m2,
    );
    let exact = (a * t).exp() * nalgebra::Vector4::from(x0);
    let x = sim.state();
    for i in 0..4 {
        assert!(
            (x[i] - exact[i]).abs() < 1e-9,
            "component {i}: {} vs {}",
            x[i],
            exact[i]
        );
    }
}

/// mu so large the springs never reach the static limit within the run (x1 = 157 m, at 157 s; mu = 1e4 stays under the stiffness bound, which counts mu g phi'): the body stays
/// stuck, carried by the belt (x1 = -v t exactly), with no events.
#[test]
fn huge_friction_never_slips() {
    let p = PAPER(1.0, 1e4);
    let mut sim = full(
        p,
        default_initial_state(p.v),
        SimConfig {
            output_dt: Some(0.01),
            ..cfg(1e-10, Method::Dp8)
        },
    );
    let mut rec = Recorder::default();
    sim.advance_to(10.0, &mut rec).unwrap();
    assert!(rec.events.is_empty());
    for s in &rec.samples {
        assert_eq!(s.mode, Mode::Stick);
        assert_eq!(s.x[1], -p.v);
        assert!((s.x[0] + p.v * s.t).abs() <= 1e-12 * s.t.max(1.0));
    }
}

/// A stiff striker (gamma = 10, beta = 0.05) stays stable and both pairs
/// agree on the stick-slip events at tight tolerance (two integrators).
#[test]
fn stiff_striker_two_integrators_agree() {
    let p = PAPER(0.3, 0.3).with_ratios(0.05, 10.0);
    let e5 = events(p, cfg(1e-12, Method::Dp5), 3.0);
    let e8 = events(p, cfg(1e-12, Method::Dp8), 3.0);
    assert!(e8.len() > 10);
    assert_eq!(e5.len(), e8.len());
    for (a, b) in e5.iter().zip(&e8) {
        assert_eq!(a.kind, b.kind);
        assert!((a.t - b.t).abs() < 1e-8, "{} vs {}", a.t, b.t);
    }
}

/// Stick phases obey |F_s| <= mu m1 g to 1e-12 relative at every sample and
/// at every event, and F_s reaches the limit at each unstick.
#[test]
fn stick_respects_static_limit() {
    let p = PAPER(1.0, 0.3);
    let mut sim = full(
        p,
        default_initial_state(p.v),
        SimConfig {
            output_dt: Some(1e-4),
            ..cfg(1e-10, Method::Dp8)
        },
    );
    let mut rec = Recorder::default();
    sim.advance_to(10.0, &mut rec).unwrap();
    let bound = p.static_friction();
    let stuck: Vec<_> = rec
        .samples
        .iter()
        .filter(|s| s.mode == Mode::Stick)
        .collect();
    assert!(stuck.len() > 10);
    for s in stuck {
        assert!(spring_force(&p, &s.x).abs() <= bound * (1.0 + 1e-12));
        assert_eq!(s.x[1], -p.v);
    }
    // At an unstick the state is taken just past the root, so |F_s| exceeds
    // the limit by at most |dF_s/dt| times the time resolution at t.
    let dfs_max = (p.k1 + p.k2) * p.v + p.k2 * 2.0;
    for e in rec
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::Unstick { .. }))
    {
        let rel = (spring_force(&p, &e.x).abs() - bound).abs() / bound;
        let resolution = 8.0 * f64::EPSILON * e.t.max(1.0) * dfs_max / bound;
        assert!(
            rel < 1e-12 + resolution,
            "unstick at |F_s| off the limit by {rel:e}"
        );
    }
}

/// Cutting a run into many uneven slices changes nothing: same events and
/// bitwise the same final state (the integrator's steps do not depend on
/// where the caller stops).
#[test]
fn slicing_does_not_change_results() {
    let p = PAPER(1.0, 0.3);
    let c = cfg(1e-9, Method::Dp8);
    let mut whole = full(p, default_initial_state(p.v), c);
    let mut rec_whole = Recorder::default();
    whole.advance_to(5.0, &mut rec_whole).unwrap();
    let mut sliced = full(p, default_initial_state(p.v), c);
    let mut rec_sliced = Recorder::default();
    let mut t = 0.0;
    let mut k = 0u64;
    while t < 5.0 {
        k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        t = (t + 1e-4 + (k >> 40) as f64 / (1u64 << 24) as f64 * 0.03).min(5.0);
        sliced.advance_to(t, &mut rec_sliced).unwrap();
    }
    assert_eq!(whole.state(), sliced.state());
    assert_eq!(rec_whole.events, rec_sliced.events);
    assert_eq!(whole.stats().accepted_steps, sliced.stats().accepted_steps);
}

/// Energy balance along stick-slip: E(t) + W_friction + W_damping = E(0)
/// to ~1e-9 of the energy exchanged per cycle.
#[test]
fn energy_balance_closes() {
    let p = PAPER(1.0, 0.3);
    let x0 = default_initial_state(p.v);
    let mut sim = audited(p, x0, cfg(1e-12, Method::Dp8));
    let e0 = stickslip::model::energy(&p, &x0);
    let mut worst: f64 = 0.0;
    let mut swing: f64 = 0.0;
    for k in 1..=400 {
        sim.advance_to(k as f64 * 0.005, &mut ()).unwrap();
        let y = sim.full_state();
        let e = stickslip::model::energy(&p, &sim.state());
        swing = swing.max((e - e0).abs());
        worst = worst.max((e + y[4] + y[5] - e0).abs());
    }
    assert!(swing > 10.0, "cycle energy {swing} J");
    assert!(
        worst < 1e-9 * swing,
        "energy balance off by {worst:e} of {swing:e} J"
    );
}

/// A long run (1e4 s): the stick-slip period and stick time per cycle at the
/// end equal those at the start (no numerical drift).
#[test]
fn long_run_does_not_drift() {
    let p = PAPER(1.0, 0.3);
    let ev = events(p, cfg(1e-10, Method::Dp8), 10_000.0);
    let sticks = times(&ev, EventKind::Stick);
    let early = mean_period(&sticks, 100.0, 200.0);
    let late = mean_period(&sticks, 9_900.0, 10_000.0);
    assert!(
        (early - late).abs() < 1e-8 * early,
        "period {early} -> {late}"
    );
    let stick_time = |a: f64, b: f64| {
        let mut total = 0.0;
        let mut n = 0;
        for w in ev.windows(2) {
            if w[0].kind == EventKind::Stick && w[0].t >= a && w[1].t <= b {
                total += w[1].t - w[0].t;
                n += 1;
            }
        }
        total / n as f64
    };
    let (s0, s1) = (stick_time(100.0, 200.0), stick_time(9_900.0, 10_000.0));
    assert!((s0 - s1).abs() < 1e-8 * early, "stick time {s0} -> {s1}");
}

/// The error of the first 20 event times falls in proportion to rtol (the
/// tolerance proportionality of error-per-step control), for both pairs,
/// over the range where the tolerance (not the step cap) sets the step.
#[test]
fn event_times_converge_as_rtol_tightens() {
    let p = PAPER(1.0, 0.3);
    let reference = events(p, cfg(1e-13, Method::Dp8), 3.0);
    for (method, loose, tight) in [(Method::Dp5, 1e-6, 1e-10), (Method::Dp8, 1e-9, 1e-12)] {
        let err = |rtol: f64| {
            let ev = events(p, cfg(rtol, method), 3.0);
            assert_eq!(ev.len(), reference.len());
            ev.iter()
                .zip(&reference)
                .take(20)
                .map(|(a, b)| (a.t - b.t).abs())
                .fold(0.0, f64::max)
        };
        let (e_loose, e_tight) = (err(loose), err(tight));
        let slope = (e_loose / e_tight).log10() / (loose / tight).log10();
        assert!(
            slope > 0.8 && slope < 1.3,
            "{method:?}: {e_loose:e} -> {e_tight:e}, slope {slope}"
        );
        assert!(e_tight < 100.0 * tight, "{method:?}: {e_tight:e}");
    }
}

/// With a fixed step the pairs show their classical orders: halving h divides
/// the global error of a harmonic oscillator by 2^5 (DP5) and 2^8 (DP8).
#[test]
fn fixed_step_orders() {
    use stickslip::sim::rk::{Dp5, Dp8, Pair, Rhs, Tolerance};
    fn global_error<P: Pair<2>>(steps: usize) -> f64 {
        let mut rhs = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
            dy[0] = y[1];
            dy[1] = -y[0];
        };
        let mut pair = P::default();
        let (mut t, mut y, h) = (0.0, [1.0, 0.0], 4.0 / steps as f64);
        let tol = Tolerance::new(1e-6);
        for _ in 0..steps {
            let mut f = [0.0; 2];
            rhs.eval(t, &y, &mut f);
            let mut y1 = [0.0; 2];
            pair.attempt(&mut rhs, t, &y, &f, h, &tol, &mut y1);
            y = y1;
            t += h;
        }
        ((y[0] - 4f64.cos()).powi(2) + (y[1] + 4f64.sin()).powi(2)).sqrt()
    }
    let order = |e1: f64, e2: f64| (e1 / e2).log2();
    let p5 = order(global_error::<Dp5<2>>(40), global_error::<Dp5<2>>(80));
    let p8 = order(global_error::<Dp8<2>>(10), global_error::<Dp8<2>>(20));
    assert!((p5 - 5.0).abs() < 0.3, "DP5 order {p5}");
    assert!((p8 - 8.0).abs() < 0.4, "DP8 order {p8}");
}

/// Chattering is reported, not stalled on: a deliberately inconsistent
/// field that bounces across y = 0 ends in a Zeno error.
#[test]
fn zeno_sequence_is_reported() {
    use stickslip::model::State;
    use stickslip::sim::{Flow, Simulator};
    /// Both slip fields push towards y = 0 while F_s is far outside the
    /// sticking region, so each crossing is followed by another at once.
    #[derive(Clone)]
    struct Bouncer(Params);
    impl Flow<2> for Bouncer {
        fn params(&self) -> &Params {
            &self.0
        }
        fn set_params(&mut self, p: Params) {
            self.0 = p;
        }
        fn rhs(&self, mode: Mode, _y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = 0.0;
            dy[1] = match mode {
                Mode::SlipPos => -1.0,
                Mode::SlipNeg => 1.0,
                Mode::Stick => 0.0,
            };
        }
        fn mechanical(&self, y: &[f64; 2]) -> State {
            [y[0], y[1], 0.0, 0.0]
        }
        fn lift(&self, x: &State) -> [f64; 2] {
            [x[0], x[1]]
        }
        fn spring_force(&self, _x: &State) -> f64 {
            1e9
        }
        fn spring_gradient(&self) -> State {
            [0.0; 4]
        }
    }
    let p = PAPER(1.0, 0.3);
    let mut sim =
        Simulator::new(Bouncer(p), [0.0, -0.9, 0.0, 0.0], cfg(1e-9, Method::Dp8)).unwrap();
    let err = sim.advance_to(10.0, &mut ()).unwrap_err();
    assert!(matches!(err, SimError::Zeno { .. }), "{err}");
    assert!(sim.t() < 1.0);
}

/// v = 0: the belt is at rest, nothing drives the body. From rest it stays
/// stuck; from a displacement beyond the static limit it rings down and
/// sticks for good with |F_s| <= mu m1 g.
#[test]
fn belt_at_rest() {
    let p = PAPER(0.0, 0.3);
    let mut rest = full(p, [0.0; 4], cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    rest.advance_to(5.0, &mut rec).unwrap();
    assert!(rec.events.is_empty() && rest.mode() == Mode::Stick);
    assert_eq!(rest.state(), [0.0; 4]);
    let x0 = 3.0 * p.static_friction() / p.k1;
    let mut ring = full(p, [x0, 0.0, x0, 0.0], cfg(1e-10, Method::Dp8));
    ring.advance_to(30.0, &mut ()).unwrap();
    // The striker may still swing, but the body ends stuck inside the limit.
    assert_eq!(ring.mode(), Mode::Stick);
    assert!(spring_force(&p, &ring.state()).abs() <= p.static_friction());
}

/// Coulomb friction, body alone: after unsticking at F_s = -mu m1 g the body
/// oscillates about x = -mu m1 g / k1 with y = v (1 - cos w t) >= 0, grazing
/// y = 0 once per period (closed form). The run follows it through ten grazes.
#[test]
fn coulomb_grazing_orbit_follows_closed_form() {
    let mut p = PAPER(0.5, 0.3);
    p.friction = stickslip::model::FrictionKind::Coulomb;
    let w = (p.k1 / p.m1).sqrt();
    let n = p.static_friction();
    let t_star = n / (p.k1 * p.v);
    let mut sim = body(p, [0.0, -p.v, 0.0, 0.0], cfg(1e-11, Method::Dp8));
    for k in 1..=10 {
        let t = t_star + (k as f64 + 0.37) * std::f64::consts::TAU / w;
        sim.advance_to(t, &mut ()).unwrap();
        let s = w * (t - t_star);
        let x = -n / p.k1 - p.v / w * s.sin();
        let dx = -p.v * s.cos();
        let got = sim.state();
        assert!(
            (got[0] - x).abs() < 1e-9 && (got[1] - dx).abs() < 1e-8,
            "period {k}: {got:?} vs [{x}, {dx}]"
        );
    }
}
