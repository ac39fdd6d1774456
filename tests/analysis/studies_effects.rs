//! The Section 6 studies with the scene's effects (the impacts), the
//! settling study's derived time limit, and where a continuation ends:
//! each cross-checked against an independent computation.

use stickslip::analysis::studies::settle::{cycle_envelope, settle, SettleOptions, LIMIT_CAP};
use stickslip::analysis::studies::spectrum::{doubling_scan, spectrum, SpectrumOptions};
use stickslip::analysis::{impact_regime, AnalysisOptions, ImpactOrbit, ImpactRegime};
use stickslip::model::{ImpactLaw, ParamName, Params};
use stickslip::scene::Scene;

/// The impact-regime scene: v 1, mu 0.3, gap 30 mm, r 0.5.
fn impact_scene() -> (Params, ImpactLaw) {
    let s = Scene::load("impact-regime").unwrap();
    (s.params, s.effects.impact.expect("the scene has impacts"))
}

/// The impacting orbit there, by shooting on the impact section (what
/// `classify --impact-gap` reports).
fn shot_orbit(p: &Params, law: &ImpactLaw) -> ImpactOrbit {
    match impact_regime(p, law, &AnalysisOptions::default()).unwrap() {
        ImpactRegime::Periodic { orbit, .. } => *orbit,
        other => panic!("not a periodic impacting orbit: {}", other.label()),
    }
}

/// At the impact-regime scene the spectrum study with the scene's impacts
/// reports the orbit that shooting finds: period-1 with its one impact per
/// period (not period-3, though the blows make x1' cross zero rising three
/// times a period) and the same period within 1e-5 s. Why 1e-5: the
/// study's period is the mean over the 31 whole periods of its 20 s window
/// between section events located to the integrator's tolerance, after a
/// 100 s transient that leaves 3e-6 of the start's offset (the largest
/// multiplier is 0.92 per period); the readout shows it to 0.1 ms. Every
/// line of the spectrum is a harmonic of 1/T within half a bin. Without
/// impacts the same point is the 0.214 s stick-slip cycle the panel used
/// to show.
#[test]
fn spectrum_with_impacts_is_the_impacting_orbit() {
    let (p, law) = impact_scene();
    let orbit = shot_orbit(&p, &law);
    let d = SpectrumOptions::default();
    let o = SpectrumOptions {
        run: d.run.with_impact(Some(law)),
        ..d
    };
    let r = spectrum(&p, &o).unwrap();
    let said = format!("{} {:?} {:?}", r.period, r.period_s, r.impacts_per_period);
    assert_eq!(r.period, "period-1", "{said}");
    assert_eq!(r.impacts_per_period, Some(orbit.impacts), "{said}");
    assert_eq!(orbit.impacts, 1);
    let t = r.period_s.expect("a period");
    assert!((t - orbit.period).abs() < 1e-5, "{t} vs {}", orbit.period);
    assert!(!r.peaks.is_empty());
    let f0 = 1.0 / orbit.period;
    for q in &r.peaks {
        let h = (q.freq_hz / f0).round();
        assert!(
            h >= 1.0 && (q.freq_hz - h * f0).abs() < 0.5 * r.resolution_hz,
            "line {} Hz is not a harmonic of {f0} Hz",
            q.freq_hz
        );
    }
    let plain = spectrum(&p, &d).unwrap();
    let t0 = plain.period_s.expect("the stick-slip cycle");
    assert!((t0 - 0.2144).abs() < 1e-3, "{t0}");
    assert_eq!(plain.impacts_per_period, None);
}

/// From the nudged equilibrium with the scene's impacts the growth ends
/// on the same impacting orbit the spectrum study reaches from the stuck
/// start: the settle study's steady amplitude (read over several cycles,
/// the blows making the cycles differ) is the largest per-cycle amplitude
/// of x1' on that orbit, within the 2% band that counts as steady.
#[test]
fn settle_with_impacts_reaches_the_impacting_orbit() {
    let (p, law) = impact_scene();
    let r = settle(
        &p,
        &SettleOptions {
            impact: Some(law),
            ..SettleOptions::default()
        },
    )
    .unwrap();
    let a = r.steady_amplitude.unwrap_or_else(|| panic!("{}", r.note));
    assert!(r.envelope_cycles.unwrap() > 1, "{:?}", r.envelope_cycles);
    let d = SpectrumOptions::default();
    let o = SpectrumOptions {
        run: d.run.with_impact(Some(law)),
        ..d
    };
    let tr = spectrum(&p, &o).unwrap().trace;
    let largest = cycle_envelope(&tr.t, &tr.component(1))
        .iter()
        .map(|c| c.amplitude)
        .fold(0.0, f64::max);
    assert!((a - largest).abs() < 0.02 * largest, "{a} vs {largest}");
}

/// v = 2.0, mu = 0.3 (beta 0.4, gamma 0.75) with the default options: the
/// limit derived from the linear estimate lets it settle (at 288 s, where
/// the old 120 s limit gave no answer), within 5% of the linear prediction
/// as everywhere away from the Hopf curve; the limit used lies past the
/// settling time and below the cap.
#[test]
fn settle_at_v2_with_the_default_limit() {
    let r = settle(&Params::paper(2.0, 0.3), &SettleOptions::default()).unwrap();
    let t = r.settling_time.unwrap_or_else(|| panic!("{}", r.note));
    let pred = r.predicted_time.unwrap();
    assert!(t > 120.0 && (t - pred).abs() < 0.05 * t, "{t} vs {pred}");
    let limit = r.t_max.unwrap();
    assert!(limit > t && limit <= LIMIT_CAP, "{limit}");
}

/// Fig. 11(a) over the whole v range of `stickslip figures` (0.6 to 2.0
/// m/s at gamma 0.8, mu 0.3) with the defaults: every point settles or
/// has a stable equilibrium; none runs out of time (v 1.6 and 1.7 did
/// with the old 120 s limit).
#[test]
fn fig11_v_range_works_with_the_defaults() {
    for i in 0..15 {
        let v = 0.6 + 1.4 * i as f64 / 14.0;
        let p = Params::paper(v, 0.3).with_ratios(Params::default().beta(), 0.8);
        let r = settle(&p, &SettleOptions::default()).unwrap();
        assert!(
            r.settling_time.is_some() || r.note.contains("stable"),
            "v = {v}: {}",
            r.note
        );
    }
}

/// The continuation in gamma from the default point for 200 steps ends
/// early: the scan keeps the branch up to there and says where (its last
/// gamma, and the gamma that failed beyond it) and why; the branch is the
/// one the first steps of the same continuation give.
#[test]
fn continuation_says_where_and_why_it_ended() {
    let opts = AnalysisOptions::default();
    let p = Params::default();
    let scan = doubling_scan(&p, ParamName::Gamma, 1.0, 200, &opts).unwrap();
    let s = scan.stopped.as_ref().expect("the branch ends early");
    let last = scan.branch.last().expect("a branch").lambda;
    assert!(scan.branch.len() > 1 && scan.branch.len() < 200);
    assert_eq!(s.last, last);
    assert!(!s.why.is_empty());
    if let Some(at) = s.at {
        assert!(at >= last, "failed at {at}, before the last point {last}");
    }
    let short = doubling_scan(&p, ParamName::Gamma, 1.0, 2, &opts).unwrap();
    assert!(short.stopped.is_none(), "{:?}", short.stopped);
    assert!((short.branch[1].lambda - scan.branch[1].lambda).abs() < 1e-12);
}

/// v 2.5, mu 0.2 sits in area I: there is no cycle to continue, and the
/// continuation says the attractor is the stable equilibrium (it used to
/// continue a 0.205 s "cycle" at the equilibrium).
#[test]
fn continuation_at_a_stable_equilibrium_says_so() {
    let e = doubling_scan(
        &Params::paper(2.5, 0.2),
        ParamName::Mu,
        1.0,
        5,
        &AnalysisOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("stable equilibrium"), "{e}");
}
