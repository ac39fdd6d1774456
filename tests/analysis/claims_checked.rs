//! Every name on a map is a checked claim (issue 24): each class here is
//! confirmed by something the classifier did not use, a run several times
//! longer, an independent estimate, or a closed form.

use stickslip::analysis::{
    basins, cell_basin_spec, classify, contact_held_eigenvalues, equilibrium, lyapunov_spectrum,
    AnalysisOptions, AttractorClass, BasinSpec, Classification, LongRun, LyapunovSettings, Regime,
    SectionKind, SettleBudget,
};
use stickslip::model::{Machine, Params, State};
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{SimConfig, Simulator, Tolerance};

use crate::impact_naming::{impacts, law, opts};

fn at(v: f64, mu: f64) -> Params {
    Params {
        v,
        mu,
        ..Params::default()
    }
}

/// Largest relative gap between each of the last `m` states and the one
/// `k` impacts before it.
fn repeat_error(states: &[(f64, State)], k: usize, m: usize) -> f64 {
    let n = states.len();
    (n - m..n)
        .map(|i| {
            let (a, b) = (states[i - k].1, states[i].1);
            let scale = 1e-3 + b.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            (0..4).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max) / scale
        })
        .fold(0.0, f64::max)
}

/// The `basins` command's default study with `starts` starts.
fn basin_spec(starts: usize) -> BasinSpec {
    BasinSpec {
        starts,
        seed: 1,
        half: [0.03, 1.0, 0.03, 1.0],
        section: SectionKind::Impact,
        budget: SettleBudget {
            transient: 100.0,
            time: 600.0,
            points: 20_000,
        },
        lyapunov_time: 100.0,
    }
}

fn evidence(c: &Classification) -> &stickslip::analysis::Evidence {
    c.evidence
        .as_ref()
        .expect("the classification shows its evidence")
}

/// At v 0.86, mu 0.25 (gap 30 mm, r 0.5) the period-1 impacting orbit is
/// approached slowly (|rho| 0.994, near its Neimark-Sacker point): one
/// short window used to call it quasi-periodic. It is periodic, with how
/// long it still takes to settle; a run ten times as long as the
/// classifier's window, past that time, repeats after one impact to 1e-6
/// with the classifier's period.
#[test]
fn a_slowly_converging_period_one_cell_is_periodic_and_says_how_slowly() {
    let p = at(0.8603174603174603, 0.25);
    let c = classify(&p, &opts()).unwrap();
    assert_eq!(c.regime, Regime::Impact1, "{}", c.detail);
    let e = evidence(&c);
    assert_eq!(e.class, LongRun::Periodic);
    assert!(e.consistent);
    let a = e.approach.expect("an approach");
    assert!(a.max_multiplier > 0.95 && a.max_multiplier < 1.0, "{a:?}");
    assert!(a.settle_time > 100.0, "{a:?}");
    // The measured approach fits the multipliers' prediction.
    assert!(
        a.measured_rate < 0.0 && a.measured_rate <= a.predicted_rate / 4.0,
        "{a:?}"
    );
    let until = 600.0 + 2.0 * a.settle_time;
    let run = impacts(&p, until, until - 100.0);
    assert!(
        repeat_error(&run, 1, 20) < 1e-6,
        "{}",
        repeat_error(&run, 1, 20)
    );
    let n = run.len();
    let t = run[n - 1].0 - run[n - 2].0;
    let period = c.period.unwrap();
    assert!((t - period).abs() < 1e-6 * period, "{t} vs {period}");
}

/// A long locked orbit beyond the old 64-impact search: at v 0.530, mu
/// 0.321 (gap 30 mm, r 0.5) the map used to say quasi-periodic; the
/// impacts close on an orbit of 95 impacts per period (19.3 s). A run
/// from the stuck start, past the settling time the evidence gives,
/// repeats after that many impacts to 1e-6, with the classifier's period.
#[test]
fn a_long_locked_orbit_is_periodic_beyond_the_old_search() {
    let p = at(0.53015873015873, 0.3214285714285714);
    let c = classify(&p, &opts()).unwrap();
    assert_eq!(c.regime, Regime::ImpactMany, "{}", c.detail);
    let e = evidence(&c);
    assert_eq!(e.class, LongRun::Periodic);
    assert!(e.consistent);
    let k = e.impacts_per_period.unwrap();
    assert!(k > 64, "{k} impacts per period");
    let a = e.approach.unwrap();
    let until = 600.0 + 2.0 * a.settle_time + 4.0 * c.period.unwrap();
    let run = impacts(&p, until, until - 4.0 * c.period.unwrap());
    assert!(
        repeat_error(&run, k, k) < 1e-6,
        "{}",
        repeat_error(&run, k, k)
    );
    // No shorter lag repeats: k is the least period.
    for d in (1..k).filter(|d| k % d == 0) {
        assert!(repeat_error(&run, d, k) > 1e-4, "lag {d}");
    }
    let n = run.len();
    let t = run[n - 1].0 - run[n - 1 - k].0;
    let period = c.period.unwrap();
    assert!((t - period).abs() < 1e-6 * period, "{t} vs {period}");
}

/// A chaotic cell (v 1.24, mu 0.23, gap 30 mm, r 0.5): the two windows of
/// its spectrum agree, and a spectrum
/// from the stuck start over three times the classifier's longer window
/// (an independent run) is positive by more than three spreads too.
#[test]
fn a_chaotic_cell_holds_up_over_a_longer_independent_count() {
    let p = at(1.24, 0.23);
    let c = classify(&p, &opts()).unwrap();
    let e = evidence(&c);
    assert_eq!(e.class, LongRun::Chaotic, "{}", c.detail);
    assert!(e.consistent);
    let w = e.exponents.expect("two windows");
    let (a, b) = (w.short.exponents[0].unwrap(), w.long.exponents[0].unwrap());
    assert!(
        b > 3.0 * w.long.spread[0] && a > 3.0 * w.short.spread[0],
        "{w:?}"
    );
    let settings = LyapunovSettings {
        transient: 200.0,
        time: 3.0 * w.long.time,
        rtol: 1e-8,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &settings, &opts()).unwrap();
    let l = s.exponents[0].value();
    assert!(
        l > 3.0 * s.spread[0] && l > 0.05,
        "lambda1 {l} spread {}",
        s.spread[0]
    );
}

/// Below the Hopf curve with impacts possible (v 0.2, mu 0.05) every start
/// decays to the stable equilibrium: the spiral into it (period 2 pi / Im
/// of its slowest eigenvalue, 0.214 s) used to pass for a periodic
/// attractor, sometimes for two. Now one attractor: the equilibrium, with
/// its eigenvalue, which is negative.
#[test]
fn a_decaying_spiral_is_the_equilibrium_not_a_cycle() {
    let p = at(0.2, 0.05);
    let m = Machine::new(p, Some(law()));
    let spec = basin_spec(16);
    let (r, _) = basins(&m, &spec, &opts()).unwrap();
    let eq = equilibrium(&p).unwrap();
    assert!(eq.stable);
    assert_eq!(r.attractors.len(), 1, "{:#?}", r.attractors);
    let a = &r.attractors[0];
    assert_eq!(a.class, AttractorClass::Equilibrium);
    assert_eq!(a.starts, 16);
    assert!(a.consistent);
    let l = a.lambda1.unwrap().value();
    assert!((l - eq.eigenvalues[0].re).abs() < 1e-12 && l < 0.0);
}

/// The map's own per-cell study (`map --starts 8`) at cells the named map
/// used to call coexisting "periodic 0.2141 s 0 impacts | equilibrium":
/// every start ends at the equilibrium.
#[test]
fn the_named_map_finds_no_spiral_cycles_below_the_hopf_curve() {
    for mu in [0.10714285714285714, 0.07857142857142857] {
        let p = at(0.2, mu);
        let m = Machine::new(p, Some(law()));
        let (r, _) = basins(&m, &cell_basin_spec(8, true), &opts()).unwrap();
        assert!(
            r.attractors
                .iter()
                .all(|a| a.class == AttractorClass::Equilibrium),
            "mu {mu}: {:#?}",
            r.attractors
        );
    }
}

/// With the gap closed (v 1, mu 0.3, gap 0) the striker rests on the body
/// and both slip as one: the rest's exponent is the contact-held state's,
/// negative, not the free equilibrium's +0.19 /s. Cross-check: a run from
/// that rest, nudged, decays.
#[test]
fn a_contact_held_rest_has_the_contact_held_eigenvalue() {
    let p = at(1.0, 0.3);
    let closed = ImpactLaw {
        gap: 0.0,
        restitution: 0.5,
    };
    let o = AnalysisOptions {
        impact: Some(closed),
        ..AnalysisOptions::default()
    };
    let m = Machine::new(p, Some(closed));
    let spec = basin_spec(4);
    let (r, _) = basins(&m, &spec, &o).unwrap();
    let held = contact_held_eigenvalues(&p).unwrap();
    assert!(equilibrium(&p).unwrap().eigenvalues[0].re > 0.0);
    for a in &r.attractors {
        assert!(a.consistent, "{a:?}");
        if a.class == AttractorClass::Equilibrium {
            let l = a.lambda1.unwrap().value();
            assert!((l - held[0].re).abs() < 1e-12 && l < 0.0, "{l}");
        }
    }
    assert!(r
        .attractors
        .iter()
        .any(|a| a.class == AttractorClass::Equilibrium));
    // A nudge from the rest (both masses shifted 10 um, which presses the
    // striker on the anvil) decays: the rest is stable. It lies on the
    // contact boundary with no contact force, so each swing is partly free
    // and the nudge dies at least as fast as the contact-held mode alone.
    let rest = r.attractors[0].state;
    let x0 = [rest[0] + 1e-5, rest[1], rest[2] + 1e-5, rest[3]];
    let cfg = SimConfig {
        tol: Tolerance::new(1e-11),
        output_dt: Some(1e-3),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(p, closed), x0, cfg).unwrap();
    let mut log = stickslip::sim::Recorder::default();
    sim.advance_to(20.0, &mut log).unwrap();
    let amp = |t0: f64, t1: f64| {
        log.samples
            .iter()
            .filter(|s| s.t >= t0 && s.t < t1)
            .map(|s| (s.x[0] - rest[0]).abs())
            .fold(0.0, f64::max)
    };
    let (a0, a1) = (amp(0.0, 2.0), amp(10.0, 12.0));
    let rate = (a1 / a0).ln() / 10.0;
    assert!(
        rate < 0.0 && rate <= held[0].re,
        "measured {rate}, contact-held eigenvalue {}",
        held[0].re
    );
}
