//! Every impacting cell named: orbits of many impacts per period found as
//! such (they used to be "irregular"), and chaos named only where a long
//! run confirms that the impacts never repeat.

use stickslip::analysis::{classify, AnalysisOptions, MapCell, MapClass, Regime};
use stickslip::model::{Params, State};
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{default_initial_state, EventLog, SimConfig, Simulator, Tolerance};

pub(crate) fn law() -> ImpactLaw {
    ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    }
}

pub(crate) fn opts() -> AnalysisOptions {
    AnalysisOptions {
        impact: Some(law()),
        ..AnalysisOptions::default()
    }
}

/// The pre-impact states of a long run from the stuck start, after `from`
/// s (gap 30 mm, r 0.5; `claims_checked` uses it too).
pub(crate) fn impacts(p: &Params, until: f64, from: f64) -> Vec<(f64, State)> {
    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        ..SimConfig::default()
    };
    let mut sim =
        Simulator::new(Impacting::new(*p, law()), default_initial_state(p.v), cfg).unwrap();
    let mut log = EventLog::default();
    sim.advance_to(until, &mut log).unwrap();
    log.events
        .iter()
        .filter(|e| e.t > from)
        .filter_map(|e| {
            e.kind
                .impact()
                .map(|[u1, u2]| (e.t, [e.x[0], u1, e.x[2], u2]))
        })
        .collect()
}

/// The smallest k <= 64 with which every state of the second half of the
/// record repeats the one k before it (1e-6 of its size).
fn repeat(states: &[(f64, State)]) -> Option<usize> {
    let n = states.len();
    (1..=64.min(n / 2)).find(|&k| {
        (n / 2..n).all(|i| {
            let (a, b) = (states[i - k].1, states[i].1);
            let scale = 1e-3 + b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            (0..4).all(|j| (a[j] - b[j]).abs() < 1e-6 * scale)
        })
    })
}

/// Along v = 1.5 m/s (gap 30 mm, r 0.5) the classifier used to say
/// "irregular impacting" at mu 0.50 and 0.55. A 1000 s run from the same
/// start settles on a 9-impact orbit at mu 0.50 and a 17-impact orbit at
/// mu 0.55; the classifier now names each orbit, with the period the long
/// run repeats with (to 1e-6 s: shooting converges to 1e-10, the long run
/// repeats to 1e-9 of its size after 110 s).
#[test]
fn long_period_impacting_orbits_are_named() {
    for (mu, k) in [(0.50, 9), (0.55, 17)] {
        long_period_orbit_is_named(mu, k);
    }
}

fn long_period_orbit_is_named(mu: f64, k: usize) {
    let p = Params::paper(1.5, mu);
    let c = classify(&p, &opts()).unwrap();
    assert_eq!(c.regime, Regime::ImpactMany, "mu {mu}: {}", c.detail);
    assert!(
        c.detail.contains(&format!("{k} impacts per period")),
        "mu {mu}: {}",
        c.detail
    );
    let run = impacts(&p, 1000.0, 500.0);
    assert_eq!(repeat(&run), Some(k), "mu {mu}: the long run's own period");
    let n = run.len();
    let t_long = run[n - 1].0 - run[n - 1 - k].0;
    let period = c.period.unwrap();
    assert!(
        (period - t_long).abs() < 1e-6,
        "mu {mu}: period {period} vs {t_long} from the long run"
    );
    let cell = MapCell {
        v: p.v,
        mu,
        regime: c.regime,
        detail: c.detail.clone(),
        period: c.period,
        min_y: c.min_y,
        stick_fraction: c.stick_fraction,
        evidence: None,
    };
    assert_eq!(cell.kind(), format!("{k} impacts per period"));
}

/// At v 1.3, mu 0.2 the impacts are chaotic: the classifier says so (a
/// positive largest exponent beyond its spread), and a 1000 s run confirms
/// that they do not repeat with any period of up to 64 impacts.
#[test]
fn chaos_is_named_only_where_a_long_run_never_repeats() {
    let p = Params::paper(1.3, 0.2);
    let c = classify(&p, &opts()).unwrap();
    assert_eq!(c.regime, Regime::Other);
    assert!(c.detail.starts_with("chaotic impacting"), "{}", c.detail);
    let cell = MapCell {
        v: p.v,
        mu: p.mu,
        regime: c.regime,
        detail: c.detail.clone(),
        period: c.period,
        min_y: c.min_y,
        stick_fraction: c.stick_fraction,
        evidence: None,
    };
    assert_eq!(cell.class(), MapClass::Chaotic);
    assert_eq!(cell.kind(), "chaotic");
    let run = impacts(&p, 1000.0, 200.0);
    assert!(run.len() > 400, "{} impacts", run.len());
    assert_eq!(repeat(&run), None);
}
