//! The chattering-and-contact attractor, and the classifier's settling of
//! long impacting transients, each checked against an independent long
//! simulation.
//!
//! At the paper's masses but gamma = 1.5 (the striker's spring 4x the
//! paper's), v = 1 m/s, mu = 0.6, a 3 mm gap and r = 0.2, the machine
//! without impacts settles to its stable slipping equilibrium (area I),
//! while with impacts it settles, from the same start, to a cycle in which
//! each period has a chattering sequence summed to its accumulation point,
//! a held contact and a release: the impacts change the regime. (At the
//! paper's own gamma = 0.75 no such attractor turned up: even plastic
//! impacts separate there at once.)

use crate::cli_common;
use stickslip::analysis::{classify, impact_regime, AnalysisOptions, ImpactRegime, Regime};
use stickslip::model::{Params, State};
use stickslip::sim::effects::ImpactEvent;
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{
    default_initial_state, Event, EventKind, Observer, Sample, SimConfig, Simulator, Tolerance,
};

fn chatter_point() -> (Params, ImpactLaw) {
    let p = Params::paper(1.0, 0.6).with_ratios(0.4, 1.5);
    let law = ImpactLaw {
        gap: 0.003,
        restitution: 0.2,
    };
    (p, law)
}

fn with(law: ImpactLaw) -> AnalysisOptions {
    AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    }
}

/// Events and the least gap over a run.
struct Watch {
    gap: f64,
    least: f64,
    events: Vec<Event>,
}

impl Watch {
    fn see(&mut self, x: &State) {
        self.least = self.least.min(self.gap - (x[2] - x[0]));
    }
}

impl Observer for Watch {
    fn sample(&mut self, s: &Sample) {
        self.see(&s.x);
    }
    fn event(&mut self, e: &Event) {
        self.see(&e.x);
        self.events.push(*e);
    }
}

/// Runs from the machine's start to `t_end` at rtol `rtol`, sampled every ms.
fn run(p: &Params, law: ImpactLaw, t_end: f64, rtol: f64) -> Watch {
    let cfg = SimConfig {
        tol: Tolerance::new(rtol),
        output_dt: Some(1e-3),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(*p, law), default_initial_state(p.v), cfg).unwrap();
    let mut w = Watch {
        gap: law.gap,
        least: f64::INFINITY,
        events: Vec::new(),
    };
    sim.advance_to(t_end, &mut w).unwrap();
    w
}

fn times(w: &Watch, kind: EventKind, after: f64) -> Vec<(f64, State)> {
    w.events
        .iter()
        .filter(|e| e.kind.same_kind(kind) && e.t > after)
        .map(|e| (e.t, e.x))
        .collect()
}

/// The attractor: from 150 s on, every release comes back to the same
/// state (the release section's return map at its fixed point, to 1e-9 of
/// the state's size), each period holds one contact and several impacts,
/// the gap is never entered (g >= -1e-12 m), and the classifier, which
/// watches only up to about 80 s, reports chatter-contact with the period
/// this run measures (to 1e-6 s: the release times are located to the
/// event tolerance, about 1e-10 s). The period converges as rtol tightens.
#[test]
fn chattering_and_contact_is_an_attractor() {
    let (p, law) = chatter_point();
    let plain = classify(&p, &AnalysisOptions::default()).unwrap();
    assert_eq!(plain.regime, Regime::I, "{plain:?}");

    let w = run(&p, law, 200.0, 1e-10);
    assert!(w.least >= -1e-12, "gap entered: g = {}", w.least);
    let rel = times(&w, EventKind::from(ImpactEvent::Release), 150.0);
    assert!(rel.len() >= 100, "{} releases", rel.len());
    let size = rel[0].1.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let periods: Vec<f64> = rel.windows(2).map(|r| r[1].0 - r[0].0).collect();
    for pair in rel.windows(2) {
        let d = (0..4)
            .map(|i| (pair[1].1[i] - pair[0].1[i]).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-9 * size, "release states differ by {d:e}");
    }
    let t = periods.iter().sum::<f64>() / periods.len() as f64;
    assert!(periods.iter().all(|q| (q - t).abs() < 1e-8), "{periods:?}");
    for pair in rel.windows(2) {
        let within = |k: EventKind| {
            w.events
                .iter()
                .filter(|e| e.kind.same_kind(k) && e.t > pair[0].0 && e.t <= pair[1].0)
                .count()
        };
        assert_eq!(within(EventKind::from(ImpactEvent::Contact)), 1);
        assert!(
            within(EventKind::from(ImpactEvent::Impact { before: [0.0; 2] })) >= 3,
            "{}",
            within(EventKind::from(ImpactEvent::Impact { before: [0.0; 2] }))
        );
    }

    let c = classify(&p, &with(law)).unwrap();
    assert_eq!(c.regime, Regime::ChatterContact, "{c:?}");
    let tc = c.period.expect("a chatter-contact period");
    assert!((tc - t).abs() < 1e-6, "classified {tc} against {t}");
    assert!(c.detail.contains("1 per period"), "{}", c.detail);

    let loose = run(&p, law, 200.0, 1e-7);
    let rel_loose = times(&loose, EventKind::from(ImpactEvent::Release), 150.0);
    let t_loose =
        (rel_loose[rel_loose.len() - 1].0 - rel_loose[0].0) / (rel_loose.len() - 1) as f64;
    assert!(
        (t_loose - t).abs() < 1e-5,
        "rtol 1e-7: {t_loose} against {t}"
    );
    eprintln!(
        "chatter-contact: period {t:.9} s (rtol 1e-7: {t_loose:.9}), classified {tc:.9}, least g {:e}",
        w.least
    );
}

/// A long transient: at beta 1, gamma 2, v 1, mu 0.3, a 0.1 mm gap and
/// r 0.2 the run chatters with contacts until about 45 s, then moves
/// without impacts while its amplitude first decays and then grows, and
/// only from about 127 s settles to a cycle with one impact per period.
/// One window after the 20 s transient would call this chatter-contact
/// (as the classifier did before it watched further windows) and the
/// next one "no impacts"; the classifier now follows it until the halves
/// of a window agree and names the cycle a run to 300 s shows: impacts
/// 1 period apart from 250 s on, equal to the classified period.
#[test]
fn a_long_transient_is_followed_to_its_attractor() {
    let p = Params::paper(1.0, 0.3).with_ratios(1.0, 2.0);
    let law = ImpactLaw {
        gap: 1e-4,
        restitution: 0.2,
    };
    let w = run(&p, law, 300.0, 1e-10);
    assert!(w.least >= -1e-12, "gap entered: g = {}", w.least);
    let early = times(&w, EventKind::from(ImpactEvent::Contact), 20.0);
    assert!(early.iter().any(|(t, _)| *t < 60.0), "no contacts early");
    let late_contacts = times(&w, EventKind::from(ImpactEvent::Contact), 60.0);
    assert!(late_contacts.is_empty(), "{late_contacts:?}");
    let quiet = w
        .events
        .iter()
        .filter(|e| e.kind.impact().is_some() && e.t > 60.0 && e.t < 100.0)
        .count();
    assert_eq!(quiet, 0, "impacts in the quiet spell");
    let late = times(
        &w,
        EventKind::from(ImpactEvent::Impact { before: [0.0; 2] }),
        250.0,
    );
    let gaps: Vec<f64> = late.windows(2).map(|i| i[1].0 - i[0].0).collect();
    let t = gaps.iter().sum::<f64>() / gaps.len() as f64;
    assert!(gaps.iter().all(|g| (g - t).abs() < 1e-7), "{gaps:?}");

    let c = classify(&p, &with(law)).unwrap();
    assert_eq!(c.regime, Regime::Impact1, "{c:?}");
    let tc = c.period.expect("a period");
    assert!((tc - t).abs() < 1e-6, "classified {tc} against {t}");
    let r = impact_regime(&p, &law, &AnalysisOptions::default()).unwrap();
    assert!(
        matches!(&r, ImpactRegime::Periodic { orbit, .. } if orbit.stable),
        "{r:?}"
    );
}

/// The shipped scene of this attractor is this point, with these impacts.
#[test]
fn the_contact_cycle_scene_is_this_point() {
    let s = stickslip::scene::Scene::load("impact-contact-cycle").unwrap();
    let (p, law) = chatter_point();
    assert_eq!(s.params, p);
    assert_eq!(s.effects.impact, Some(law));
}

/// `classify --impact-gap` reads the same attractor, with its period, in
/// its JSON; impact flags without a gap or out of range are usage errors.
#[test]
fn classify_cli_with_impacts() {
    let (code, out, err) = cli_common::run(&[
        "classify",
        "--gamma",
        "1.5",
        "--v",
        "1",
        "--mu",
        "0.6",
        "--impact-gap",
        "0.003",
        "--restitution",
        "0.2",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["regime"], "chatter-contact", "{out}");
    let t = j["period"].as_f64().unwrap();
    assert!((t - 0.3097).abs() < 1e-4, "{t}");
    for bad in [
        &["classify", "--restitution", "0.5"][..],
        &["classify", "--impact-gap", "0.003", "--restitution", "1.5"],
        &["classify", "--impact-gap", "nan"],
    ] {
        let (code, _, err) = cli_common::run(bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
