//! The Section 6 studies on the model: the paper's claims where this model
//! reproduces them, and cross-checks against independent computations.

use stickslip::analysis::studies::modes::{modes, ModeKind};
use stickslip::analysis::studies::settle::{settle, SettleOptions};
use stickslip::analysis::studies::spectrum::{doubling_scan, spectrum, SpectrumOptions};
use stickslip::analysis::studies::RunSpec;
use stickslip::analysis::{attractor_orbit_for, AnalysisOptions};
use stickslip::model::{ParamName, Params};
use stickslip::scene::Scene;

fn scene(name: &str) -> Params {
    Scene::load(name).unwrap().params
}

/// The paper's Section 6.2: anti-phase for gamma <= 1 (Fig. 12), in phase
/// for gamma > 1.1 (Fig. 13), at beta = 0.3 and the shipped scenes' (v, mu).
/// This model agrees; the motion sits near the second (anti-phase) and the
/// first (in-phase) linear mode respectively.
#[test]
fn mode_claim_at_the_section6_scenes() {
    let spec = Default::default();
    let a = modes(&scene("beta0.3-gamma1.0"), &spec).unwrap();
    assert_eq!(a.mode, Some(ModeKind::AntiPhase), "{a:?}");
    assert_eq!(a.nearest_linear_mode, Some(2));
    let b = modes(&scene("beta0.3-gamma1.2"), &spec).unwrap();
    assert_eq!(b.mode, Some(ModeKind::InPhase), "{b:?}");
    assert_eq!(b.nearest_linear_mode, Some(1));
}

/// Away from the Hopf curve the growth from the nudged equilibrium is
/// linear for most of the way, so the simulated settling time and the
/// linear prediction ln(A_s / A_0) / Re(lambda) agree to a few percent (the
/// nonlinear saturation takes the rest); tightening the integration
/// tolerance moves the simulated time by less than one cycle.
#[test]
fn settling_time_matches_the_linear_prediction() {
    let p = Params::paper(1.5, 0.3).with_ratios(0.4, 0.1);
    let r = settle(&p, &SettleOptions::default()).unwrap();
    let (t, pred) = (r.settling_time.unwrap(), r.predicted_time.unwrap());
    assert!((t - pred).abs() < 0.05 * t, "{t} vs {pred}");
    let tight = settle(
        &p,
        &SettleOptions {
            rtol: 1e-11,
            ..SettleOptions::default()
        },
    )
    .unwrap();
    let period = 1.0 / 4.7; // the slip cycle's ~4.7 Hz
    assert!(
        (tight.settling_time.unwrap() - t).abs() < period,
        "{tight:?}"
    );
    // A stable equilibrium: said plainly, no number.
    let stable = settle(&Params::paper(2.6, 0.2), &SettleOptions::default()).unwrap();
    assert!(stable.settling_time.is_none() && stable.note.contains("stable"));
}

/// At point III the spectrum's strongest line of x1' is the frequency of
/// the stick-slip cycle that shooting finds (to half the resolution), and
/// the Poincare section says period-1.
#[test]
fn spectrum_fundamental_is_the_shooting_period() {
    let p = scene("point-iii");
    let r = spectrum(&p, &SpectrumOptions::default()).unwrap();
    let orbit = attractor_orbit_for(&p, &AnalysisOptions::default()).unwrap();
    let f = 1.0 / orbit.period;
    assert!(
        (r.peaks[0].freq_hz - f).abs() < 0.5 * r.resolution_hz,
        "{:?} vs {f}",
        r.peaks
    );
    assert_eq!(r.period_count, Some(1), "{}", r.period);
}

/// beta = 0.4, gamma = 1.2, v = 0.45 m/s: continuing the stick-slip cycle
/// in mu from 0.8, a multiplier passes through -1 between mu = 0.9 and 1.05
/// (period doubling). Past it, at mu = 1.2, the simulated spectrum's
/// strongest line is half the frequency of the (now unstable) period-1
/// cycle that the continuation carries: the doubled period, seen
/// independently of the multipliers.
#[test]
fn period_doubling_at_beta_04_gamma_12() {
    let p = Params::paper(0.45, 0.8).with_ratios(0.4, 1.2);
    let opts = AnalysisOptions::default();
    let scan = doubling_scan(&p, ParamName::Mu, 1.0, 12, &opts).unwrap();
    assert_eq!(scan.period_doublings.len(), 1, "{scan:?}");
    let [a, b] = scan.period_doublings[0];
    assert!(a > 0.9 && b < 1.05, "{a}..{b}");
    let past = scan
        .branch
        .iter()
        .min_by(|x, y| (x.lambda - 1.2).abs().total_cmp(&(y.lambda - 1.2).abs()))
        .unwrap();
    assert!((past.lambda - 1.2).abs() < 0.1, "{}", past.lambda);
    let r = spectrum(
        &Params {
            mu: past.lambda,
            ..p
        },
        &SpectrumOptions::default(),
    )
    .unwrap();
    let half = 0.5 / past.period;
    assert!(
        (r.peaks[0].freq_hz - half).abs() < r.resolution_hz,
        "{:?} vs {half}",
        r.peaks
    );
}

/// A doubled orbit that crosses the section x1' = 0 rising once per
/// period (beta 0.4, gamma 1.2, v 0.45, mu 1.05, past the doubling at
/// mu ~ 0.97) reads period-2: two stick-slip cycles per period, one section
/// return. Its period in seconds is twice that of the parent period-1 cycle
/// at mu 0.8 to within 2%, and matches the strongest spectral line (the
/// subharmonic) to the resolution.
#[test]
fn doubled_orbit_reads_period_2() {
    let o = SpectrumOptions {
        run: RunSpec {
            transient: 100.0,
            window: 20.0,
            ..RunSpec::default()
        },
        ..SpectrumOptions::default()
    };
    let at = |mu: f64| spectrum(&Params::paper(0.45, mu).with_ratios(0.4, 1.2), &o).unwrap();
    let parent = at(0.8);
    assert_eq!(parent.period_count, Some(1), "{}", parent.period);
    let doubled = at(1.05);
    assert_eq!(doubled.period, "period-2");
    assert_eq!(doubled.section_returns, Some(1));
    let (t1, t2) = (parent.period_s.unwrap(), doubled.period_s.unwrap());
    assert!((t2 / t1 - 2.0).abs() < 0.04, "{t1} s, {t2} s");
    let f = 1.0 / t2;
    assert!(
        (doubled.peaks[0].freq_hz - f).abs() < doubled.resolution_hz,
        "{:?} vs {f}",
        doubled.peaks
    );
}

/// The continuation in gamma (beta 0.4, v 0.45, mu 0.95, from gamma 1.2
/// down) finds a multiplier through -1 between gamma 1.14 and 1.2. Cross-
/// check along another path: continuing in mu at the gamma just past that
/// crossing, the doubling comes at a mu below 0.95 (the cycle at
/// (mu 0.95, that gamma) is past it, as the gamma branch says).
#[test]
fn continuation_in_gamma_finds_the_doubling() {
    let opts = AnalysisOptions::default();
    let p = Params::paper(0.45, 0.95).with_ratios(0.4, 1.2);
    let scan = doubling_scan(&p, ParamName::Gamma, -1.0, 3, &opts).unwrap();
    let [a, b] = *scan.period_doublings.first().expect("a doubling");
    assert!(b > 1.14 && a <= 1.2 + 1e-9, "{a}..{b}: {scan:?}");
    // b: the first branch point past the crossing.
    let past = b;
    let mu_pd = |gamma: f64| {
        let q = Params::paper(0.45, 0.8).with_ratios(0.4, gamma);
        let s = doubling_scan(&q, ParamName::Mu, 1.0, 6, &opts).unwrap();
        s.period_doublings
            .first()
            .copied()
            .expect("a doubling in mu")
    };
    let [_, hi] = mu_pd(past);
    assert!(hi < 0.95, "at gamma {past}: doubling below mu {hi}");
}
