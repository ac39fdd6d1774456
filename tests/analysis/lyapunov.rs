//! The Lyapunov spectrum of the nonsmooth flow, checked against independent
//! code paths: the equilibrium's eigenvalues, a periodic orbit's Floquet
//! multipliers (shooting), Liouville's formula along a simulated run, and
//! the divergence of two nearby trajectories.

use stickslip::analysis::{
    equilibrium, find_orbit, lyapunov_spectrum, AnalysisOptions, Exponent, LyapunovSettings,
};
use stickslip::model::{Field, Mode, Params};
use stickslip::sim::effects::{BodyStriker, ImpactLaw, Impacting};
use stickslip::sim::{default_initial_state, Recorder, Section, SimConfig, Simulator, Tolerance};

fn finite(e: &[Exponent; 4]) -> Vec<f64> {
    e.iter()
        .filter_map(|e| match e {
            Exponent::Finite(v) => Some(*v),
            Exponent::MinusInfinity => None,
        })
        .collect()
}

/// The impact law of the chaotic and the 9-impact points (gap 30 mm,
/// r 0.5) and the analysis options with it.
fn with_impacts() -> (ImpactLaw, AnalysisOptions) {
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    (law, opts)
}

/// The time average of tr J over `time` s after `transient` s of a plain
/// run of `flow` from the stuck start (trapezoid rule on 1 ms samples),
/// with the run's samples and events.
fn mean_trace<F: stickslip::sim::Flow<4>>(flow: F, transient: f64, time: f64) -> (f64, Recorder) {
    let p = *flow.params();
    let dt = 1e-3;
    let mut sim = Simulator::new(
        flow,
        default_initial_state(p.v),
        SimConfig {
            tol: Tolerance::new(1e-10),
            output_dt: Some(dt),
            ..SimConfig::default()
        },
    )
    .unwrap();
    sim.advance_to(transient, &mut ()).unwrap();
    let mut rec = Recorder::default();
    sim.advance_to(transient + time, &mut rec).unwrap();
    let field = Field::new(p);
    let tr: Vec<f64> = rec
        .samples
        .iter()
        .map(|x| field.jacobian(x.mode, &x.x).trace())
        .collect();
    let mean =
        tr.windows(2).map(|w| 0.5 * (w[0] + w[1]) * dt).sum::<f64>() / (dt * (tr.len() - 1) as f64);
    (mean, rec)
}

/// At a stable equilibrium (the paper's point I, v 2.5, mu 0.2) the
/// exponents are the real parts of the Jacobian's eigenvalues. The
/// estimate's error falls like 1/T (the ratio of the initial and final
/// frame norms over the counted time): 1000 s bound it by 5e-3 /s here
/// (400 s left 4.9e-3 on the faster pair).
#[test]
fn equilibrium_exponents_are_eigenvalue_real_parts() {
    let p = Params::paper(2.5, 0.2);
    let eq = equilibrium(&p).unwrap();
    assert!(eq.stable);
    let mut re: Vec<f64> = eq.eigenvalues.iter().map(|e| e.re).collect();
    re.sort_by(|a, b| b.total_cmp(a));
    let s = lyapunov_spectrum(
        &p,
        &LyapunovSettings {
            transient: 60.0,
            time: 1000.0,
            ..LyapunovSettings::default()
        },
        &AnalysisOptions::default(),
    )
    .unwrap();
    let got = finite(&s.exponents);
    assert_eq!(got.len(), 4, "{:?}", s.exponents);
    for (g, r) in got.iter().zip(&re) {
        assert!(
            (g - r).abs() < 5e-3,
            "exponents {got:?} vs Re(eigenvalues) {re:?}"
        );
    }
}

/// At a stable stick-slip orbit (v 1, mu 0.3) the flow direction gives an
/// exponent near 0, the stick phase one of -inf, and the others are
/// ln|rho| / T of the orbit's Floquet multipliers found by shooting (an
/// independent code path: Newton on the return map).
#[test]
fn periodic_orbit_exponents_match_floquet_multipliers() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    let settings = LyapunovSettings {
        transient: 60.0,
        time: 1000.0,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &settings, &opts).unwrap();
    // The orbit: shooting from the attractor's section point.
    let mut sim = Simulator::new(
        BodyStriker::new(p),
        default_initial_state(p.v),
        SimConfig {
            tol: Tolerance::new(1e-10),
            section: Some(Section::body_velocity_rising()),
            ..SimConfig::default()
        },
    )
    .unwrap();
    let mut rec = Recorder::default();
    sim.advance_to(60.0, &mut rec).unwrap();
    let last = rec
        .events
        .iter()
        .rev()
        .find(|e| e.kind == stickslip::sim::EventKind::Section)
        .unwrap();
    let orbit = find_orbit(&p, last.x, 0.5, &opts).unwrap();
    assert!(orbit.stable && orbit.stick_fraction > 0.0);
    let mut floquet: Vec<f64> = orbit
        .map_multipliers
        .iter()
        .map(|m| m.norm().ln() / orbit.period)
        .filter(|v| v.is_finite())
        .collect();
    floquet.sort_by(|a, b| b.total_cmp(a));
    assert_eq!(s.exponents[3], Exponent::MinusInfinity, "{:?}", s.exponents);
    let got = finite(&s.exponents);
    assert!(got[0].abs() < 1e-3, "flow direction: {got:?}");
    assert!(
        (got[1] - floquet[0]).abs() < 1e-3 * (1.0 + floquet[0].abs()),
        "largest non-trivial exponent {} vs ln|rho|/T {} ({floquet:?})",
        got[1],
        floquet[0]
    );
}

/// Without stick or jumps (the pure slip cycle at v 2, mu 0.3) the
/// exponents sum to the time average of tr J along the motion (Liouville),
/// computed here from a plain simulation's samples.
#[test]
fn exponents_sum_to_mean_divergence() {
    let p = Params::paper(2.0, 0.3);
    let settings = LyapunovSettings {
        transient: 60.0,
        time: 300.0,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &settings, &AnalysisOptions::default()).unwrap();
    let got = finite(&s.exponents);
    assert_eq!(got.len(), 4);
    assert_eq!(s.switches, 0, "a pure slip cycle switches nowhere");
    // tr J = -dFr/dy / m1 - c2 / m2.
    let (mean, _) = mean_trace(BodyStriker::new(p), settings.transient, s.time);
    let sum: f64 = got.iter().sum();
    assert!(
        (sum - mean).abs() < 1e-3 * mean.abs(),
        "sum {sum} vs mean tr J {mean}"
    );
}

/// Bad settings are refused with the setting's name, before any work.
#[test]
fn bad_settings_are_refused() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    for (s, name) in [
        (
            LyapunovSettings {
                time: 0.0,
                ..LyapunovSettings::default()
            },
            "time",
        ),
        (
            LyapunovSettings {
                transient: f64::NAN,
                ..LyapunovSettings::default()
            },
            "transient",
        ),
        (
            LyapunovSettings {
                impacts: Some(0),
                ..LyapunovSettings::default()
            },
            "impacts",
        ),
    ] {
        let e = lyapunov_spectrum(&p, &s, &opts).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
}

/// The chaotic impacting motion at v 1.3, mu 0.2 (gap 30 mm, r 0.5; no
/// stick, no contact). Its largest exponent is positive, well beyond its
/// spread, and agrees with the mean divergence rate of two nearby
/// trajectories of the plain impacting simulator (Benettin's two-orbit
/// method: separation 1e-9, rescaled every 0.1 s), a code path that never
/// sees a saltation matrix. Finite-time rates fluctuate, so both runs
/// count 600 s and agree to 10%.
#[test]
fn chaotic_exponent_matches_divergence_of_nearby_trajectories() {
    let p = Params::paper(1.3, 0.2);
    let (law, opts) = with_impacts();
    let settings = LyapunovSettings {
        transient: 60.0,
        time: 600.0,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &settings, &opts).unwrap();
    let l1 = s.largest();
    assert!(
        l1 > 0.1 && l1 > 10.0 * s.spread[0],
        "{:?} spread {:?}",
        s.exponents,
        s.spread
    );

    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        ..SimConfig::default()
    };
    let mut a = Simulator::new(Impacting::new(p, law), default_initial_state(p.v), cfg).unwrap();
    a.advance_to(settings.transient, &mut ()).unwrap();
    let d0 = 1e-9;
    let x = a.state();
    let mut b = Simulator::new(Impacting::new(p, law), [x[0], x[1] + d0, x[2], x[3]], cfg).unwrap();
    b.reset(a.t(), [x[0], x[1] + d0, x[2], x[3]]).unwrap();
    let (tau, n) = (0.1, 6000);
    let mut sum = 0.0;
    for k in 1..=n {
        let t = settings.transient + tau * k as f64;
        a.advance_to(t, &mut ()).unwrap();
        b.advance_to(t, &mut ()).unwrap();
        let (xa, xb) = (a.state(), b.state());
        let diff: Vec<f64> = (0..4).map(|i| xb[i] - xa[i]).collect();
        let d = diff.iter().map(|v| v * v).sum::<f64>().sqrt();
        sum += (d / d0).ln();
        let back: [f64; 4] = std::array::from_fn(|i| xa[i] + diff[i] * d0 / d);
        b.reset(t, back).unwrap();
    }
    let rate = sum / (tau * n as f64);
    assert!(
        (rate - l1).abs() < 0.1 * l1,
        "two-orbit divergence {rate} /s vs lambda1 {l1} /s"
    );
}

/// Motion without stick through impacts (the 9-impact periodic orbit at
/// v 1.5, mu 0.5, gap 30 mm, r 0.5): the exponents sum to the mean of tr J
/// plus the impacts' ln|det S| per second, and for Newton's law
/// det S = r^2 in closed form (det R = -r, and the time correction scales
/// by n.f+ / n.f- = -r). The sum carries no 1/T error (QR keeps det Phi),
/// so the bound is the quadrature's.
#[test]
fn exponents_sum_through_impacts() {
    let p = Params::paper(1.5, 0.5);
    let (law, opts) = with_impacts();
    let settings = LyapunovSettings {
        transient: 60.0,
        time: 300.0,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &settings, &opts).unwrap();
    let got = finite(&s.exponents);
    assert_eq!(got.len(), 4, "no stick here: {:?}", s.exponents);
    let (mean, rec) = mean_trace(Impacting::new(p, law), settings.transient, s.time);
    assert!(rec.samples.iter().all(|x| x.mode != Mode::Stick));
    let impacts = rec
        .events
        .iter()
        .filter(|e| e.kind.impact().is_some())
        .count();
    assert!(
        impacts as u64 == s.impacts && impacts > 100,
        "{impacts} vs {}",
        s.impacts
    );
    let jumps = impacts as f64 * (law.restitution * law.restitution).ln() / s.time;
    let sum: f64 = got.iter().sum();
    assert!(
        (sum - (mean + jumps)).abs() < 2e-3 * (mean + jumps).abs(),
        "sum {sum} vs mean tr J {mean} + jumps {jumps}"
    );
}

/// Stuck throughout (v 0, mu 0.3: the belt at rest, the body held by
/// static friction): a nudge of the body's velocity is stuck again at
/// once, so that direction collapses (-inf); a nudge of its position stays
/// (0); the striker is a damped oscillator on k2 against the held body,
/// both of its exponents at -c2 / (2 m2) = -1.25 /s in closed form. The
/// error falls like 1/T, as at the equilibrium: 200 s bound it by 5e-3.
#[test]
fn stuck_throughout_collapses_the_body_velocity() {
    let p = Params::paper(0.0, 0.3);
    let s = lyapunov_spectrum(
        &p,
        &LyapunovSettings::default(),
        &AnalysisOptions::default(),
    )
    .unwrap();
    assert_eq!(s.exponents[3], Exponent::MinusInfinity, "{:?}", s.exponents);
    let got = finite(&s.exponents);
    assert_eq!(got.len(), 3, "{:?}", s.exponents);
    let striker = -p.c2 / (2.0 * p.m2);
    assert!(got[0].abs() < 5e-3, "the held position: {got:?}");
    for g in &got[1..] {
        assert!((g - striker).abs() < 5e-3, "{got:?} vs {striker}");
    }
}

/// A count shorter than 10 periods of the fastest mode is refused naming
/// the time (0.01 s read +177.6 /s with a "spread" of 0 from its one
/// estimate); at the bound itself the count runs and its spread is taken
/// over at least two estimates (nonzero where the estimate moves).
#[test]
fn too_short_a_count_is_refused() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    let short = LyapunovSettings {
        transient: 0.0,
        time: 0.01,
        ..LyapunovSettings::default()
    };
    let e = lyapunov_spectrum(&p, &short, &opts)
        .unwrap_err()
        .to_string();
    assert!(e.contains("time") && e.contains("fastest mode"), "{e}");
    let least = LyapunovSettings::min_time(&p);
    assert!((least - 10.0 * p.fast_period()).abs() < 1e-12);
    let just = LyapunovSettings {
        transient: 0.0,
        time: least,
        ..LyapunovSettings::default()
    };
    let s = lyapunov_spectrum(&p, &just, &opts).unwrap();
    assert!(s.running.len() >= 8, "{}", s.running.len());
    assert!(s.spread[0] > 0.0, "{:?}", s.spread);
}
