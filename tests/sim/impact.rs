//! The impact effect: closed forms, invariants and the event logic.

use crate::sim_common::*;
use stickslip::model::{energy, Params, State};
use stickslip::sim::effects::ImpactEvent;
use stickslip::sim::effects::{Effects, EnergyAudit, ImpactLaw, Impacting};
use stickslip::sim::{
    default_initial_state, Event, EventKind, Method, Mode, Observer, Recorder, Sample,
    SceneSimulator, SimConfig, Simulator,
};

fn law(gap: f64, restitution: f64) -> ImpactLaw {
    ImpactLaw { gap, restitution }
}

fn impacting(p: Params, l: ImpactLaw, x0: State, c: SimConfig) -> Simulator<Impacting, 4> {
    Simulator::new(Impacting::new(p, l), x0, c).expect("valid setup")
}

fn gap_of(l: &ImpactLaw, x: &State) -> f64 {
    l.gap - (x[2] - x[0])
}

fn count(events: &[Event], kind: EventKind) -> usize {
    events.iter().filter(|e| e.kind.same_kind(kind)).count()
}

/// Frictionless (mu = 0) and undamped, with springs so soft that over the
/// run the two masses fly free.
fn free_masses() -> Params {
    Params {
        k1: 1e-9,
        k2: 1e-9,
        c2: 0.0,
        mu: 0.0,
        v: 10.0,
        ..Params::default()
    }
}

/// The paper's machine at its stick-slip point (v = 1 m/s, mu = 0.3).
const PAPER_GAP: f64 = 1.5e-3;

/// Two free masses collide once: the velocities after, the time of the
/// impact and the energy lost, 1/2 m1 m2/(m1 + m2) (1 - r^2) w-^2, all as
/// the closed form says (to rounding, plus the 1e-9 N/m springs' drift).
#[test]
fn two_free_masses_collide() {
    let p = free_masses();
    let (m1, m2) = (p.m1, p.m2);
    for r in [0.0, 0.4, 1.0] {
        let l = law(1e-3, r);
        let x0 = [0.0, -0.3, 0.0, 0.5];
        let mut sim = impacting(p, l, x0, cfg(1e-10, Method::Dp8));
        let mut rec = Recorder::default();
        sim.advance_to(0.02, &mut rec).unwrap();
        let impacts: Vec<&Event> = rec
            .events
            .iter()
            .filter(|e| e.kind.impact().is_some())
            .collect();
        assert_eq!(impacts.len(), 1, "r {r}: {:?}", rec.events);
        let e = impacts[0];
        let w = 0.8;
        assert!((e.t - 1e-3 / w).abs() < 1e-14, "impact at {}", e.t);
        let [u1, u2] = e.kind.impact().expect("velocities before");
        assert!((u1 + 0.3).abs() < 1e-14 && (u2 - 0.5).abs() < 1e-14);
        let v1 = -0.3 + m2 * (1.0 + r) * w / (m1 + m2);
        let v2 = 0.5 - m1 * (1.0 + r) * w / (m1 + m2);
        assert!((e.x[1] - v1).abs() < 1e-14, "r {r}: {} vs {v1}", e.x[1]);
        assert!((e.x[3] - v2).abs() < 1e-14, "r {r}: {} vs {v2}", e.x[3]);
        assert!(gap_of(&l, &e.x).abs() < 1e-15);
        let loss = 0.5 * m1 * m2 / (m1 + m2) * (1.0 - r * r) * w * w;
        let t = sim.flow().tally();
        assert!(
            (t.dissipated - loss).abs() <= 1e-14 * loss.max(1.0),
            "r {r}"
        );
        let ke = |x: &State| 0.5 * (m1 * x[1] * x[1] + m2 * x[3] * x[3]);
        assert!((ke(&x0) - ke(&sim.state()) - loss).abs() < 1e-12);
        // r = 0: the two stay together only if something pushes them; here
        // nothing does, so they fly on at the common velocity.
        if r == 0.0 {
            assert!((sim.state()[1] - sim.state()[3]).abs() < 1e-14);
        }
    }
}

/// Collects samples and events and the least gap seen.
#[derive(Default)]
struct GapWatch {
    gap: f64,
    least: f64,
    rec: Recorder,
}

impl GapWatch {
    fn new(gap: f64) -> Self {
        Self {
            gap,
            least: f64::INFINITY,
            rec: Recorder::default(),
        }
    }
    fn see(&mut self, x: &State) {
        self.least = self.least.min(self.gap - (x[2] - x[0]));
    }
}

impl Observer for GapWatch {
    fn sample(&mut self, s: &Sample) {
        self.see(&s.x);
        self.rec.sample(s);
    }
    fn event(&mut self, e: &Event) {
        self.see(&e.x);
        self.rec.event(e);
    }
}

/// With r = 1 the impacts are elastic: the energy audit's balance
/// E + W_f + W_d = E(0) holds through them, improving as the tolerance
/// tightens; with r < 1 it holds once the impacts' tallied losses are added.
#[test]
fn energy_balance_through_impacts() {
    let p = Params::paper(1.0, 0.3);
    let x0 = default_initial_state(p.v);
    let e0 = energy(&p, &x0);
    let mut errors = Vec::new();
    for (r, rtol) in [(1.0, 1e-7), (1.0, 1e-10), (0.5, 1e-10)] {
        let l = law(PAPER_GAP, r);
        let mut sim = Simulator::new(
            EnergyAudit::wrap(Impacting::new(p, l)),
            x0,
            cfg(rtol, Method::Dp8),
        )
        .unwrap();
        let mut rec = Recorder::default();
        sim.advance_to(10.0, &mut rec).unwrap();
        let y = *sim.full_state();
        let tally = sim.flow().inner().tally();
        assert!(tally.impacts > 5, "r {r}: {tally:?}");
        if r == 1.0 {
            assert_eq!(tally.dissipated, 0.0);
        }
        let x = sim.state();
        let balance = energy(&p, &x) + y[4] + y[5] + tally.dissipated - e0;
        let scale = y[4].abs() + y[5].abs();
        errors.push(balance.abs() / scale);
    }
    assert!(errors[1] < 1e-8, "{errors:?}");
    assert!(errors[2] < 1e-8, "{errors:?}");
    assert!(errors[1] < errors[0], "{errors:?}");
}

/// Through every run the gap stays closed to rounding: g >= -1e-12 m at
/// every sample (1 ms apart, by dense output) and event.
#[test]
fn gap_never_entered() {
    for (v, mu, gap, r) in [
        (1.0, 0.3, PAPER_GAP, 0.5),
        (1.0, 0.3, PAPER_GAP, 0.0),
        (0.6, 0.6, PAPER_GAP, 0.8),
        (1.0, 0.3, PAPER_GAP, 1.0),
        (1.0, 0.3, 0.056, 0.5),
        (1.0, 0.3, 0.058, 0.9),
        // A slow rebound (w+ = -1.5e-4 m/s) from a located zero a few
        // ulps inside the gap once stalled in a Zeno run of grazes.
        (1.0, 0.3, 0.00252, 0.1),
    ] {
        let p = Params::paper(v, mu);
        let l = law(gap, r);
        let c = SimConfig {
            output_dt: Some(1e-3),
            ..cfg(1e-8, Method::Dp8)
        };
        let mut sim = impacting(p, l, default_initial_state(p.v), c);
        let mut w = GapWatch::new(l.gap);
        sim.advance_to(10.0, &mut w).unwrap();
        assert!(
            w.least >= -1e-12,
            "v {v} mu {mu} gap {gap} r {r}: g = {}",
            w.least
        );
        assert!(
            count(
                &w.rec.events,
                EventKind::from(ImpactEvent::Impact { before: [0.0; 2] })
            ) > 0,
            "v {v} mu {mu} gap {gap} r {r}: no impacts"
        );
    }
}

/// A gap wider than the motion reproduces the run without impacts: the
/// same steps, events and final state, bit for bit.
#[test]
fn wide_gap_reproduces_plain_run() {
    let p = Params::paper(1.0, 0.3);
    let x0 = default_initial_state(p.v);
    let c = SimConfig {
        output_dt: Some(1e-2),
        ..cfg(1e-9, Method::Dp8)
    };
    let mut plain = full(p, x0, c);
    let mut a = Recorder::default();
    plain.advance_to(20.0, &mut a).unwrap();
    let mut imp = impacting(p, law(0.1, 0.5), x0, c);
    let mut b = Recorder::default();
    imp.advance_to(20.0, &mut b).unwrap();
    assert_eq!(a.events, b.events);
    assert_eq!(a.samples, b.samples);
    assert_eq!(plain.state(), imp.state());
    assert_eq!(plain.stats().accepted_steps, imp.stats().accepted_steps);
    assert_eq!(imp.flow().tally().impacts, 0);
    // The effect did look at its guard, and only there is the work.
    assert!(imp.effect_guard_evals() > 0);
    assert_eq!(plain.effect_guard_evals(), 0);
}

/// With the effect off no impact code runs: no event function is evaluated
/// and the counters equal the plain composition's.
#[test]
fn effect_off_runs_no_impact_code() {
    let p = Params::paper(1.0, 0.3);
    let x0 = default_initial_state(p.v);
    let c = cfg(1e-9, Method::Dp8);
    let mut off = SceneSimulator::new(p, Effects::default(), x0, c).unwrap();
    off.advance_to(10.0, &mut ()).unwrap();
    assert_eq!(off.effect_guard_evals(), 0);
    assert!(off.impact_tally().is_none());
    let mut plain = full(p, x0, c);
    plain.advance_to(10.0, &mut ()).unwrap();
    assert_eq!(off.stats(), plain.stats());
    let on = Effects {
        impact: Some(law(PAPER_GAP, 0.5)),
        ..Effects::default()
    };
    let mut with = SceneSimulator::new(p, on, x0, c).unwrap();
    with.advance_to(10.0, &mut ()).unwrap();
    assert!(with.effect_guard_evals() > 0);
    assert!(with.impact_tally().unwrap().impacts > 0);
}

/// Cutting a run into slices, some ending exactly at impacts, changes
/// nothing: same events, same final state.
#[test]
fn impacts_on_slice_ends() {
    let p = Params::paper(1.0, 0.3);
    let l = law(PAPER_GAP, 0.5);
    let x0 = default_initial_state(p.v);
    let c = cfg(1e-9, Method::Dp8);
    let mut whole = impacting(p, l, x0, c);
    let mut a = Recorder::default();
    whole.advance_to(5.0, &mut a).unwrap();
    let cuts: Vec<f64> = a
        .events
        .iter()
        .filter(|e| e.kind.impact().is_some())
        .map(|e| e.t)
        .collect();
    assert!(cuts.len() > 3);
    let mut sliced = impacting(p, l, x0, c);
    let mut b = Recorder::default();
    for t in cuts {
        sliced.advance_to(t, &mut b).unwrap();
        assert_eq!(sliced.t(), t);
        sliced.advance_to(t + 1e-3 / 7.0, &mut b).unwrap();
    }
    sliced.advance_to(5.0, &mut b).unwrap();
    assert_eq!(a.events, b.events);
    assert_eq!(whole.state(), sliced.state());
}

/// An impact at t = 0: the state starts at g = 0 closing; the first event
/// is the impact, with the closed-form velocities. A start inside the gap
/// is refused with a clear error.
#[test]
fn impact_at_time_zero() {
    let p = free_masses();
    let l = law(2e-3, 0.5);
    let x0 = [0.0, 0.1, 2e-3, 0.3];
    let mut sim = impacting(p, l, x0, cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    sim.advance_to(0.01, &mut rec).unwrap();
    let first = rec.events[0];
    assert!(first.kind.impact().is_some());
    assert_eq!(first.t, 0.0);
    assert_eq!(first.kind.impact(), Some([0.1, 0.3]));
    let (m1, m2) = (p.m1, p.m2);
    let w = 0.2;
    assert!((first.x[1] - (0.1 + m2 * 1.5 * w / (m1 + m2))).abs() < 1e-15);
    assert!((first.x[3] - (0.3 - m1 * 1.5 * w / (m1 + m2))).abs() < 1e-15);
    assert_eq!(
        count(
            &rec.events,
            EventKind::from(ImpactEvent::Impact { before: [0.0; 2] })
        ),
        1
    );

    let inside = [0.0, 0.0, 2.1e-3, 0.0];
    let err = Simulator::new(Impacting::new(p, l), inside, SimConfig::default())
        .err()
        .expect("refused");
    assert!(err.to_string().contains("inside"), "{err}");
}

/// An impact on a stuck body knocks it off the belt: with a 1.5 mm gap
/// the striker reaches the body while it still sticks from the start
/// (x1' = -v exactly before), and after the impact y = x1' + v > 0: slip+.
#[test]
fn impact_knocks_body_off_the_belt() {
    let p = Params::paper(1.0, 0.3);
    let l = law(PAPER_GAP, 0.5);
    let mut sim = impacting(p, l, default_initial_state(p.v), cfg(1e-10, Method::Dp8));
    let mut rec = Recorder::default();
    sim.advance_to(0.01, &mut rec).unwrap();
    let first = rec.events[0];
    assert!(first.kind.impact().is_some());
    let [u1, u2] = first.kind.impact().unwrap();
    assert_eq!(u1, -p.v, "stuck before");
    let y = first.x[1] + p.v;
    let expected = p.m2 * 1.5 * (u2 - u1) / (p.m1 + p.m2);
    assert!((y - expected).abs() < 1e-12, "y after {y} vs {expected}");
    let next = rec.events.get(1).map(|e| e.kind);
    assert_ne!(next, Some(EventKind::Stick));
    assert_eq!(sim.mode(), Mode::SlipPos);
}

/// An impact and a stick event 1 us apart, far inside one step: with the
/// gap placed so that the striker arrives just after the body sticks, the
/// run sticks exactly as without impacts, then the impact knocks the stuck
/// body off; placed just before, the impact comes first and the stick
/// never happens.
#[test]
fn impact_and_stick_in_one_step() {
    let p = Params::paper(1.0, 0.3);
    let c = cfg(1e-10, Method::Dp8);
    // The second stick of the run from rest (t ~ 1.07 s) is reached with
    // x2 - x1 growing; start 10 ms before it, in slip.
    let second = events(p, c, 1.2)
        .into_iter()
        .filter(|e| e.kind == EventKind::Stick)
        .nth(1)
        .unwrap();
    let mut lead = full(p, default_initial_state(p.v), c);
    lead.advance_to(second.t - 1e-2, &mut ()).unwrap();
    let x0 = lead.state();
    assert_eq!(lead.mode(), Mode::SlipPos);
    let mut sim0 = full(
        p,
        x0,
        SimConfig {
            output_dt: Some(1e-4),
            ..c
        },
    );
    let mut rec = Recorder::default();
    sim0.advance_to(2e-2, &mut rec).unwrap();
    let stick = *rec
        .events
        .iter()
        .find(|e| e.kind == EventKind::Stick)
        .expect("sticks");
    assert!(stick.x[3] > stick.x[1], "not closing at the stick");
    // Until the stick, x2 - x1 stays below its value there.
    let at_stick = stick.x[2] - stick.x[0];
    assert!(rec
        .samples
        .iter()
        .filter(|s| s.t < stick.t)
        .all(|s| s.x[2] - s.x[0] < at_stick));
    let separation = |t: f64| {
        let mut sim = full(p, x0, c);
        sim.advance_to(t, &mut ()).unwrap();
        sim.state()[2] - sim.state()[0]
    };
    let mut quiet = full(p, x0, c);
    quiet.advance_to(stick.t, &mut ()).unwrap();
    let mean_step = stick.t / quiet.stats().accepted_steps as f64;
    let dt = 1e-6;
    assert!(dt < 1e-2 * mean_step, "mean step {mean_step}");

    // Striker arrives after the stick.
    let l = law(separation(stick.t + dt), 0.5);
    let mut sim = impacting(p, l, x0, c);
    let mut rec = Recorder::default();
    sim.advance_to(stick.t + 1e-4, &mut rec).unwrap();
    let ev = &rec.events;
    assert_eq!(ev[0].kind, EventKind::Stick, "{ev:?}");
    assert_eq!(ev[0].t, stick.t);
    assert!(ev[1].kind.impact().is_some());
    assert!((ev[1].t - (stick.t + dt)).abs() < 1e-12, "{}", ev[1].t);
    assert_eq!(ev[1].kind.impact().unwrap()[0], -p.v, "stuck at the impact");
    assert!(ev[1].x[1] + p.v > 0.0);
    assert_eq!(sim.mode(), Mode::SlipPos);

    // Striker arrives before the stick.
    let l = law(separation(stick.t - dt), 0.5);
    let mut sim = impacting(p, l, x0, c);
    let mut rec = Recorder::default();
    sim.advance_to(stick.t + 1e-4, &mut rec).unwrap();
    let ev = &rec.events;
    assert!(ev[0].kind.impact().is_some(), "{ev:?}");
    assert!((ev[0].t - (stick.t - dt)).abs() < 1e-12);
    assert!(ev.iter().all(|e| e.kind != EventKind::Stick), "{ev:?}");
}

/// Pressed together by the springs with r < 1, the impacts chatter: each
/// rebound returns after 2 r w / a with velocity r w, and the run jumps to
/// the accumulation point t1 + 2 r w1 / (a (1 - r)) of the geometric series
/// (a the closing acceleration at the first impact), then holds contact
/// (g = 0) until the contact force turns tensile.
#[test]
fn chattering_accumulates_to_the_geometric_series() {
    let mut p = free_masses();
    p.k1 = 156_250.0;
    p.k2 = 35_156.0;
    let l = law(1e-3, 0.5);
    // Closing acceleration at contact, a = k1 x1/m1 - k2 delta (1/m1 + 1/m2).
    let x1 = 8.8e-3;
    let mut errors = Vec::new();
    for g0 in [1e-6, 1e-8] {
        let x0 = [x1, 0.0, x1 + l.gap - g0, 0.0];
        let c = SimConfig {
            output_dt: Some(1e-4),
            ..cfg(1e-11, Method::Dp8)
        };
        let mut sim = impacting(p, l, x0, c);
        let mut w = GapWatch::new(l.gap);
        sim.advance_to(0.2, &mut w).unwrap();
        let ev = &w.rec.events;
        let impacts: Vec<&Event> = ev.iter().filter(|e| e.kind.impact().is_some()).collect();
        assert!(impacts.len() >= 3, "{ev:?}");
        let vel = |e: &Event| {
            let [u1, u2] = e.kind.impact().unwrap();
            u2 - u1
        };
        for k in 1..impacts.len() {
            let ratio = vel(impacts[k]) / vel(impacts[k - 1]);
            assert!((ratio - l.restitution).abs() < 1e-2, "w ratio {ratio}");
        }
        let first = impacts[0];
        let probe = Impacting::new(p, l);
        let mut after = first.x;
        // The closing acceleration does not depend on the velocities here
        // (no friction, no dashpot).
        after[1] = 0.0;
        after[3] = 0.0;
        let a = probe.closing_acceleration(Mode::SlipPos, &after);
        assert!(a > 0.0);
        let w1 = vel(first);
        let r = l.restitution;
        let tau = 2.0 * r * w1 / (a * (1.0 - r));
        let contact = ev
            .iter()
            .find(|e| e.kind == EventKind::from(ImpactEvent::Contact))
            .expect("contact after chattering");
        let err = (contact.t - (first.t + tau)).abs() / tau;
        errors.push(err);
        assert!(
            err < 1e-2,
            "g0 {g0}: accumulation {} vs {}",
            contact.t,
            first.t + tau
        );
        assert!(
            count(ev, EventKind::from(ImpactEvent::Release)) == 1,
            "{ev:?}"
        );
        assert!(w.least >= -1e-12, "g = {}", w.least);
        // In contact the gap is held closed.
        let (tc, tr) = (
            contact.t,
            ev.iter()
                .find(|e| e.kind == EventKind::from(ImpactEvent::Release))
                .unwrap()
                .t,
        );
        for s in w.rec.samples.iter().filter(|s| s.t > tc && s.t < tr) {
            assert!(gap_of(&l, &s.x).abs() < 1e-12);
            assert_eq!(s.x[1], s.x[3]);
        }
    }
    // The series' error is its neglect of the varying acceleration: it
    // shrinks with the sequence's length.
    assert!(errors[1] < errors[0], "{errors:?}");
}

/// Flow map x0 -> x(T) with impacts (no variational equations).
fn impact_flow(p: &Params, l: ImpactLaw, x0: State, t: f64) -> State {
    let mut sim = impacting(*p, l, x0, cfg(1e-12, Method::Dp8));
    sim.advance_to(t, &mut ()).unwrap();
    sim.state()
}

/// Through impacts and friction switches, the fundamental matrix with the
/// impact saltation matrix equals central differences of the flow map.
#[test]
fn monodromy_through_impacts_matches_finite_differences() {
    use stickslip::sim::effects::variational::phi_of;
    use stickslip::sim::effects::{Impacting, Variational};
    // A 56 mm gap: the impacting stick-slip cycle (impact, cross-, stick,
    // slip+ each period).
    let p = Params::paper(1.0, 0.3);
    let l = law(0.056, 0.5);
    // Start in slip on the attractor, past the transient.
    let mut warm = impacting(p, l, default_initial_state(p.v), cfg(1e-12, Method::Dp8));
    warm.advance_to(27.2, &mut ()).unwrap();
    assert!(!warm.flow().in_contact());
    assert_eq!(warm.mode(), Mode::SlipPos);
    let x0 = warm.state();
    let t = 0.65;
    let mut var = Simulator::new(
        Variational::wrap(Impacting::new(p, l)),
        x0,
        cfg(1e-12, Method::Dp8),
    )
    .unwrap();
    let mut rec = Recorder::default();
    var.advance_to(t, &mut rec).unwrap();
    for kind in [
        EventKind::from(ImpactEvent::Impact { before: [0.0; 2] }),
        EventKind::Stick,
        EventKind::Unstick { to: Mode::SlipPos },
    ] {
        assert!(
            count(&rec.events, kind) >= 1,
            "no {kind:?} in the window: {:?}",
            rec.events
        );
    }
    let phi = phi_of(var.full_state());
    for c in 0..4 {
        let h = 1e-7 * x0[c].abs().max(1e-3);
        let (mut a, mut b) = (x0, x0);
        a[c] += h;
        b[c] -= h;
        let (fa, fb) = (impact_flow(&p, l, a, t), impact_flow(&p, l, b, t));
        for r in 0..4 {
            let fd = (fa[r] - fb[r]) / (2.0 * h);
            let m = phi[(r, c)];
            assert!(
                (fd - m).abs() < 1e-5 * (1.0 + m.abs()),
                "[{r}][{c}] fd {fd} vs {m}"
            );
        }
    }
}

/// The paper's springs without friction or damping: a linear two-mass
/// oscillator (v = 10 m/s keeps y > 0, mu = 0 makes friction vanish).
fn linear_oscillator() -> Params {
    let mut p = free_masses();
    p.k1 = 156_250.0;
    p.k2 = 35_156.0;
    p
}

/// A touch at g = 0 with a closing velocity below the graze threshold is a
/// graze, reported as such, counted apart and with no impact: pulled apart
/// (a < 0) the two fly on as without the effect; pushed together (a > 0)
/// they are joined at once and the run reports the contact.
#[test]
fn graze_is_an_event_of_its_own() {
    let p = linear_oscillator();
    let l = law(1e-3, 0.5);
    let c = cfg(1e-11, Method::Dp8);
    for (x1, pushed) in [(0.0, false), (8.8e-3, true)] {
        let x0 = [x1, 0.0, x1 + l.gap, 1e-12];
        let mut sim = impacting(p, l, x0, c);
        let mut rec = Recorder::default();
        sim.advance_to(0.01, &mut rec).unwrap();
        let ev = &rec.events;
        let t = sim.flow().tally();
        assert_eq!(t.impacts, 0, "{t:?}");
        assert_eq!(ev[0].t, 0.0);
        assert_eq!(ev[0].kind.impact(), None);
        if pushed {
            assert_eq!(ev[0].kind, EventKind::from(ImpactEvent::Contact), "{ev:?}");
            assert_eq!(t.contacts, 1);
            assert!(sim.flow().in_contact());
            assert_eq!(sim.state()[1], sim.state()[3]);
        } else {
            assert_eq!(ev[0].kind, EventKind::from(ImpactEvent::Graze), "{ev:?}");
            assert_eq!(t.grazes, 1);
            assert_eq!(ev.len(), 1, "{ev:?}");
            let mut plain = full(p, x0, c);
            plain.advance_to(0.01, &mut ()).unwrap();
            for (a, b) in sim.state().iter().zip(plain.state()) {
                assert!((a - b).abs() < 1e-12, "{a} vs {b}");
            }
        }
    }
}

/// A gap equal to the largest x2 - x1 of the motion (found as the section
/// x2' - x1' = 0 falling of the run without impacts) is touched
/// tangentially: no impact of any size the integration can resolve, and
/// the run goes on as without the effect.
#[test]
fn tangent_gap_gives_no_spurious_impact() {
    use stickslip::sim::Section;
    let p = linear_oscillator();
    let x0 = [0.0, 0.3, 0.0, -0.2];
    let c = cfg(1e-11, Method::Dp8);
    let mut plain = full(
        p,
        x0,
        SimConfig {
            section: Some(Section {
                normal: [0.0, -1.0, 0.0, 1.0],
                offset: 0.0,
                direction: -1,
            }),
            ..c
        },
    );
    let mut rec = Recorder::default();
    plain.advance_to(0.2, &mut rec).unwrap();
    let widest = rec
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Section)
        .map(|e| e.x[2] - e.x[0])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(widest > 1e-3);
    let l = law(widest, 0.5);
    let mut sim = impacting(p, l, x0, c);
    let mut w = GapWatch::new(l.gap);
    sim.advance_to(0.2, &mut w).unwrap();
    for e in w.rec.events.iter().filter(|e| e.kind.impact().is_some()) {
        let [u1, u2] = e.kind.impact().unwrap();
        assert!(u2 - u1 < 1e-6, "spurious impact at w = {}", u2 - u1);
    }
    assert!(w.least >= -1e-12);
    let mut quiet = full(p, x0, c);
    quiet.advance_to(0.2, &mut ()).unwrap();
    for (a, b) in sim.state().iter().zip(quiet.state()) {
        assert!((a - b).abs() < 1e-8, "{a} vs {b}");
    }
}

/// What the impact scenes say they show: the regime scene never sticks
/// after its transient and hits once per period; the chattering scene sums
/// a sequence whose closing velocities fall by r, then holds contact for
/// about 30 ms.
#[test]
fn impact_scenes_show_what_they_say() {
    use stickslip::scene::Scene;
    let run = |name: &str, t: f64| {
        let s = Scene::load(name).unwrap();
        let mut sim = SceneSimulator::new(s.params, s.effects, s.initial_state(), s.sim).unwrap();
        let mut rec = Recorder::default();
        sim.advance_to(t, &mut rec).unwrap();
        (rec.events, sim.impact_tally().unwrap())
    };
    let (ev, _) = run("impact-regime", 30.0);
    let late: Vec<&Event> = ev.iter().filter(|e| e.t > 20.0).collect();
    assert!(late.iter().all(|e| e.kind.impact().is_some()), "{late:?}");
    let gaps: Vec<f64> = late.windows(2).map(|w| w[1].t - w[0].t).collect();
    assert!(gaps.iter().all(|g| (g - 0.626).abs() < 2e-3), "{gaps:?}");

    let (ev, _) = run("impact-stick-slip", 30.0);
    let late: Vec<&Event> = ev.iter().filter(|e| e.t > 20.0).collect();
    assert!(count(&ev, EventKind::Stick) > 10);
    let impacts = late.iter().filter(|e| e.kind.impact().is_some()).count();
    let sticks = late.iter().filter(|e| e.kind == EventKind::Stick).count();
    assert!(
        impacts.abs_diff(sticks) <= 1,
        "{impacts} impacts, {sticks} sticks"
    );

    let (ev, tally) = run("impact-chatter", 0.4);
    assert_eq!(tally.chatter_sums, 1);
    let contact = ev
        .iter()
        .find(|e| e.kind == EventKind::from(ImpactEvent::Contact))
        .unwrap();
    let release = ev
        .iter()
        .find(|e| e.kind == EventKind::from(ImpactEvent::Release))
        .unwrap();
    assert!((contact.t - 0.2992).abs() < 1e-3, "{}", contact.t);
    assert!((release.t - contact.t - 0.030).abs() < 2e-3);
    let w: Vec<f64> = ev
        .iter()
        .filter(|e| e.kind.impact().is_some() && e.t > 0.27 && e.t < contact.t)
        .map(|e| e.kind.impact().unwrap()[1] - e.kind.impact().unwrap()[0])
        .collect();
    assert!(w.len() >= 5, "{w:?}");
    for k in 2..w.len() {
        assert!((w[k] / w[k - 1] - 0.2).abs() < 0.03, "{w:?}");
    }
}

/// Stops the run once it has seen `nth` events that `pick` picks.
struct StopAt {
    pick: fn(&Event) -> bool,
    nth: usize,
    seen: Vec<Event>,
}

impl Observer for StopAt {
    fn event(&mut self, e: &Event) {
        if (self.pick)(e) {
            self.seen.push(*e);
        }
    }
    fn control(&self) -> std::ops::ControlFlow<()> {
        if self.seen.len() >= self.nth {
            std::ops::ControlFlow::Break(())
        } else {
            std::ops::ControlFlow::Continue(())
        }
    }
}

/// An observer's `Break` ends the run at the event: on a section, where a
/// run to the crossing's time ends, bit for bit; after an impact, at the
/// state after it, the one before it as a run to the impact's time leaves
/// it (so no run needs to be cut in chunks, cloned and run again).
#[test]
fn an_observer_stops_the_run_at_an_event() {
    use stickslip::sim::{Section, Stop};
    let p = Params::paper(1.0, 0.3);
    let l = law(PAPER_GAP, 0.5);
    let x0 = default_initial_state(p.v);
    let c = SimConfig {
        section: Some(Section::body_velocity_rising()),
        output_dt: Some(1e-3),
        ..cfg(1e-9, Method::Dp5)
    };
    let mut a = impacting(p, l, x0, c);
    let mut on_section = StopAt {
        pick: |e| e.kind == EventKind::Section,
        nth: 3,
        seen: Vec::new(),
    };
    a.advance_to(100.0, &mut on_section).unwrap();
    assert_eq!(a.stop(), Stop::AtEvent);
    let ts = on_section.seen[2].t;
    assert_eq!(a.t(), ts);
    let mut b = impacting(p, l, x0, c);
    b.advance_to(ts, &mut ()).unwrap();
    assert_eq!(a.full_state(), b.full_state());
    assert_eq!(b.stop(), Stop::No);

    let mut a = impacting(p, l, x0, c);
    let mut on_impact = StopAt {
        pick: |e| e.kind.impact().is_some(),
        nth: 4,
        seen: Vec::new(),
    };
    a.advance_to(100.0, &mut on_impact).unwrap();
    assert_eq!(on_impact.seen.len(), 4, "{:?}", on_impact.seen);
    let hit = on_impact.seen[3];
    let Stop::AfterSwitch { t, mode, y } = a.stop() else {
        panic!("not stopped at the impact: {:?}", a.stop());
    };
    assert_eq!((t, a.t(), a.state()), (hit.t, hit.t, hit.x));
    let mut b = impacting(p, l, x0, c);
    b.advance_to(t, &mut ()).unwrap();
    assert_eq!((b.full_state(), b.mode()), (&y, mode));
    // The run goes on from the stop as it would have without it.
    a.advance_to(2.0 * t, &mut ()).unwrap();
    b.advance_to(2.0 * t, &mut ()).unwrap();
    assert_eq!(a.full_state(), b.full_state());
}
