//! The signal tools of the Section 6 studies on signals with known answers.

use std::f64::consts::TAU;

use stickslip::analysis::studies::lobes::count_lobes;
use stickslip::analysis::studies::modes::{linear_modes, ModeKind};
use stickslip::analysis::studies::modulation::measure as modulation;
use stickslip::analysis::studies::settle::{
    cycle_envelope, measure as settled, measure_grouped as grouped,
};
use stickslip::analysis::studies::signal::{envelope, lag_and_ratio, spectrum};
use stickslip::analysis::studies::spectrum::motion_period;
use stickslip::analysis::studies::{periodicity, Periodicity};
use stickslip::model::Params;

fn sampled(n: usize, dt: f64, f: impl Fn(f64) -> f64) -> Vec<f64> {
    (0..n).map(|i| f(i as f64 * dt)).collect()
}

/// Three sines, frequencies off the bin grid: the peaks come out strongest
/// first, each within half the stated resolution (what bin picking alone
/// guarantees; the interpolation does better), amplitudes within 3% (the
/// Hann window's scalloping loss is up to 15% before the interpolation).
#[test]
fn fft_peaks_of_a_sum_of_sines() {
    let dt = 1e-3;
    let x = sampled(10_000, dt, |t| {
        0.4 * (TAU * 12.73 * t + 0.3).sin()
            + (TAU * 6.35 * t).sin()
            + 0.1 * (TAU * 20.05 * t).cos()
            + 3.0
    });
    let s = spectrum(&x, dt);
    assert!((s.resolution_hz - 0.1).abs() < 1e-12);
    let peaks = s.peaks(8, 0.05);
    assert_eq!(peaks.len(), 3, "{peaks:?}");
    for (p, (f, a)) in peaks.iter().zip([(6.35, 1.0), (12.73, 0.4), (20.05, 0.1)]) {
        assert!(
            (p.freq_hz - f).abs() < 0.5 * s.resolution_hz,
            "{p:?} vs {f}"
        );
        assert!((p.amplitude - a).abs() < 0.03 * a, "{p:?} vs {a}");
    }
}

/// Two shifted sines: the lag of y behind x and the amplitude ratio.
#[test]
fn phase_lag_of_two_shifted_sines() {
    let dt = 1e-3;
    for lag in [-170.0_f64, -90.0, 0.0, 30.0, 120.0, 180.0] {
        let phi = lag.to_radians();
        let x = sampled(10_000, dt, |t| (TAU * 6.3 * t).cos());
        let y = sampled(10_000, dt, |t| 0.5 * (TAU * 6.3 * t - phi).cos() + 0.01);
        let (got, ratio, f) = lag_and_ratio(&x, &y, dt).unwrap();
        let diff = (got - lag + 540.0).rem_euclid(360.0) - 180.0;
        assert!(diff.abs() < 0.5, "lag {lag}: got {got}");
        assert!((ratio - 0.5).abs() < 0.005, "ratio {ratio}");
        assert!((f - 6.3).abs() < 0.05, "f {f}");
    }
    assert_eq!(ModeKind::of_lag(44.0), ModeKind::InPhase);
    assert_eq!(ModeKind::of_lag(-44.0), ModeKind::InPhase);
    assert_eq!(ModeKind::of_lag(90.0), ModeKind::Mixed);
    assert_eq!(ModeKind::of_lag(136.0), ModeKind::AntiPhase);
    assert_eq!(ModeKind::of_lag(-179.0), ModeKind::AntiPhase);
}

/// x = cos t + (2 / n) cos(n t) winds n loops per period, each swinging x'
/// well across the abscissa: the counter finds n turns. A single turn
/// with n bumps on it has n lobes (Figs. 15, 16); bumps too shallow to see
/// are small loops.
#[test]
fn lobe_counter_on_curves_with_known_loops() {
    let per = 4000;
    for n in 1..=8 {
        let nf = n as f64;
        let r = 2.0 / nf;
        let ts: Vec<f64> = (0..2 * per).map(|i| TAU * i as f64 / per as f64).collect();
        let x: Vec<f64> = ts.iter().map(|t| t.cos() + r * (nf * t).cos()).collect();
        let xd: Vec<f64> = ts
            .iter()
            .map(|t| -t.sin() - r * nf * (nf * t).sin())
            .collect();
        let c = count_lobes(&x, &xd, per, 0.2, 0.02);
        assert_eq!(c.lobes, n, "n = {n}: {c:?}");
        assert_eq!(c.small_loops, 0, "n = {n}: {c:?}");
        // A cosine series is mirror-symmetric about the abscissa (t -> -t).
        assert!(c.symmetric, "n = {n}: {c:?}");
    }
    // Bumps on one turn: r = 1 + a cos(n t) shows n lobes where each dips
    // by 2a = 10% of the radius, however far x' stays from zero; bumps of
    // 0.4% dip less than LOBE_DEPTH and are counted apart, as small loops.
    let ts: Vec<f64> = (0..2 * per).map(|i| TAU * i as f64 / per as f64).collect();
    for n in [3usize, 10, 13] {
        for (a, lobes) in [(0.05, n), (0.002, 1)] {
            let rad = |t: f64| 1.0 + a * (n as f64 * t).cos();
            let x: Vec<f64> = ts.iter().map(|&t| rad(t) * t.cos()).collect();
            let xd: Vec<f64> = ts.iter().map(|&t| -rad(t) * t.sin()).collect();
            let c = count_lobes(&x, &xd, per, 0.2, 0.02);
            assert_eq!(c.lobes, lobes, "n = {n}, a = {a}: {c:?}");
            let small = if lobes == 1 { n } else { 0 };
            assert_eq!(c.small_loops, small, "n = {n}, a = {a}: {c:?}");
        }
    }
    // An oval is one lobe, with nothing left out.
    let x: Vec<f64> = ts.iter().map(|t| 0.01 * t.cos()).collect();
    let xd: Vec<f64> = ts.iter().map(|t| -t.sin()).collect();
    let c = count_lobes(&x, &xd, per, 0.2, 0.02);
    assert_eq!((c.lobes, c.small_loops), (1, 0), "{c:?}");
    // A sine term breaks the mirror symmetry.
    let x: Vec<f64> = ts.iter().map(|t| t.cos() + 0.5 * (2.0 * t).sin()).collect();
    let xd: Vec<f64> = ts.iter().map(|t| -t.sin() + (2.0 * t).cos()).collect();
    let c = count_lobes(&x, &xd, per, 0.2, 0.02);
    assert!(!c.symmetric, "{c:?}");
}

/// A sine whose amplitude grows logistically at rate s from A0 to As
/// reaches 0.95 As at t = ln((As/A0 - 1) / (1/0.95 - 1)) / s; the
/// envelope is read once per cycle, so the answer is good to one period.
#[test]
fn settling_time_of_a_known_growth() {
    let (a0, a_s, s, f) = (1e-3, 0.7, 0.5, 5.0);
    let dt = 1e-3;
    let amp = |t: f64| a_s / (1.0 + (a_s / a0 - 1.0) * (-s * t).exp());
    let t: Vec<f64> = (0..40_000).map(|i| i as f64 * dt).collect();
    let x: Vec<f64> = t.iter().map(|&t| amp(t) * (TAU * f * t).sin()).collect();
    let cycles = cycle_envelope(&t, &x);
    let r = settled(&cycles, 0.95, 3.0, 0.02).unwrap();
    let expect = ((a_s / a0 - 1.0) / (1.0 / 0.95 - 1.0)).ln() / s;
    assert!(
        (r.settling_time - expect).abs() < 1.0 / f,
        "{} vs {expect}",
        r.settling_time
    );
    assert!(
        (r.steady_amplitude - a_s).abs() < 1e-3 * a_s,
        "{}",
        r.steady_amplitude
    );
    // Still growing at the end: no steady amplitude.
    assert!(settled(&cycles[..cycles.len() / 3], 0.95, 3.0, 0.02).is_none());
}

/// The logistic map: period 1 at r = 2.8, 2 at 3.2, 4 at 3.5, chaos at 3.9.
#[test]
fn period_detector_on_the_logistic_map() {
    for (r, expect) in [
        (2.8, Periodicity::Period(1)),
        (3.2, Periodicity::Period(2)),
        (3.5, Periodicity::Period(4)),
        (3.9, Periodicity::NotPeriodic),
    ] {
        let mut x = 0.3;
        for _ in 0..5000 {
            x = r * x * (1.0 - x);
        }
        let pts: Vec<[f64; 1]> = (0..64)
            .map(|_| {
                x = r * x * (1.0 - x);
                [x]
            })
            .collect();
        assert_eq!(periodicity(&pts, 1e-9, 16), expect, "r = {r}");
    }
}

/// A known period-2 stick-slip motion in cycles: the section is crossed
/// once per period (0.3 s) but the body sticks twice in it, so the motion
/// is period-2 in cycles and 0.3 s long; a motion that never sticks counts
/// one cycle per return; too few crossings give no period.
#[test]
fn motion_period_counts_cycles_not_only_returns() {
    let sections: Vec<f64> = (0..20).map(|i| 1.0 + 0.3 * i as f64).collect();
    let sticks: Vec<f64> = (0..40).map(|i| 1.05 + 0.15 * i as f64).collect();
    let m = motion_period(&sections, 1, &sticks, &[]).unwrap();
    assert_eq!((m.returns, m.cycles, m.impacts), (1, 2, 0));
    assert!((m.seconds - 0.3).abs() < 1e-12, "{}", m.seconds);
    // Period-2 in returns with one stick per return: still 2 cycles, 0.6 s.
    let m = motion_period(&sections, 2, &sticks[..20], &[]).map(|m| m.cycles);
    assert_eq!(m, Some(2));
    let slip_only = motion_period(&sections, 3, &[], &[]).unwrap();
    assert_eq!(slip_only.cycles, 3);
    assert!((slip_only.seconds - 0.9).abs() < 1e-12);
    assert_eq!(motion_period(&sections[..2], 2, &sticks, &[]), None);
}

/// An impacting orbit that never sticks, one blow per 0.9 s period and
/// three section returns in it (the blows reverse the body): one orbit,
/// period-1 with one impact per period, not period-3.
#[test]
fn impacting_motion_is_one_orbit_with_its_impacts() {
    let sections: Vec<f64> = (0..20).map(|i| 1.0 + 0.3 * i as f64).collect();
    let impacts: Vec<f64> = (0..7).map(|i| 1.1 + 0.9 * i as f64).collect();
    let m = motion_period(&sections, 3, &[], &impacts).unwrap();
    assert_eq!((m.returns, m.cycles, m.impacts), (3, 1, 1));
    assert!((m.seconds - 0.9).abs() < 1e-12, "{}", m.seconds);
}

/// Cycles whose amplitudes repeat 1.0, 0.5, 0.7 (what impacts within a
/// period do to the crossings of x1' = 0) never hold one amplitude, but
/// their 3-cycle envelope holds 1.0; growing first as 1 - e^(-t), it is
/// settled (within 5%) where the largest of three reaches 0.95, t = ln 20
/// (to the 0.1 s spacing of the cycles).
#[test]
fn differing_cycles_settle_by_their_envelope() {
    let pattern = [1.0, 0.5, 0.7];
    let cycles: Vec<_> = (0..300)
        .map(|i| {
            let t = 0.1 * i as f64;
            stickslip::analysis::studies::settle::Cycle {
                t,
                amplitude: pattern[i % 3] * (1.0 - (-t).exp()),
            }
        })
        .collect();
    assert!(settled(&cycles, 0.95, 3.0, 0.02).is_none());
    let (s, k) = grouped(&cycles, 0.95, 3.0, 0.02).unwrap();
    assert_eq!(k, 3);
    assert!((s.steady_amplitude - 1.0).abs() < 1e-3, "{s:?}");
    let expect = 20f64.ln();
    assert!((s.settling_time - expect).abs() <= 0.3, "{s:?} vs {expect}");
}

/// (1 + m cos(W t)) cos(w t): the depth is m times the attenuation of the
/// one-carrier-period average, sinc(pi W / w), and the frequency W/2pi is
/// found to the envelope spectrum's resolution. An unmodulated wave with
/// a harmonic shows no depth.
#[test]
fn modulation_of_a_known_am_signal() {
    let dt = 1e-3;
    let (m, fm, fc) = (0.3, 0.7, 6.0);
    let x = sampled(20_000, dt, |t| {
        (1.0 + m * (TAU * fm * t).cos()) * (TAU * fc * t).cos()
    });
    let r = modulation(&x, dt, 0.02);
    let u = std::f64::consts::PI * fm / fc;
    let expect = m * u.sin() / u;
    assert!(
        (r.depth - expect).abs() < 0.02 * expect,
        "{} vs {expect}",
        r.depth
    );
    let res = 1.0 / (0.8 * 20.0);
    assert!(
        (r.mod_freq_hz.unwrap() - fm).abs() < 0.5 * res,
        "{:?}",
        r.mod_freq_hz
    );
    assert!((r.carrier_hz.unwrap() - fc).abs() < 0.05);
    let plain = sampled(20_000, dt, |t| {
        (TAU * fc * t).cos() + 0.3 * (TAU * 3.0 * fc * t).cos()
    });
    let r = modulation(&plain, dt, 0.02);
    assert!(r.depth < 0.01, "{}", r.depth);
    assert_eq!(r.mod_freq_hz, None);
    // The analytic-signal envelope itself is flat for a pure tone.
    let e = envelope(&sampled(1000, dt, |t| (TAU * 50.0 * t).sin()));
    assert!(e.iter().all(|v| (v - 1.0).abs() < 1e-9));
}

/// Two tones, 6 Hz and 14 Hz at 0.3 of its amplitude: the envelope beats
/// at their difference, 8 Hz (|1 + 0.3 e^{i 2 pi 8 t}|), above the 6 Hz
/// carrier. The one-period average leaves 0.3 |sinc(pi 8/6)| = 6 % of it,
/// a depth above the 2 % floor, but a line above the carrier is no
/// modulation (a modulation's sidebands sit at f_c +- f_m < 2 f_c): no
/// modulation frequency, the ripple's 8 Hz reported as such.
#[test]
fn an_envelope_line_above_the_carrier_is_no_modulation() {
    let dt = 1e-3;
    let x = sampled(20_000, dt, |t| {
        (TAU * 6.0 * t).cos() + 0.3 * (TAU * 14.0 * t).cos()
    });
    let r = modulation(&x, dt, 0.02);
    assert!(r.depth > 0.02, "{}", r.depth);
    assert!(
        (r.carrier_hz.unwrap() - 6.0).abs() < 0.05,
        "{:?}",
        r.carrier_hz
    );
    assert_eq!(r.mod_freq_hz, None);
    let res = 1.0 / (0.8 * 20.0);
    let ripple = r.ripple_hz.unwrap();
    assert!((ripple - 8.0).abs() < 0.5 * res, "{ripple}");
}

/// The linear modes solve (K - w^2 M) u = 0, are M-orthogonal, and at the
/// paper's parameters the first is in phase, the second anti-phase.
#[test]
fn linear_mode_shapes() {
    for p in [
        Params::default(),
        Params::default().with_ratios(0.3, 1.0),
        Params::default().with_ratios(0.4, 6.0),
    ] {
        let modes = linear_modes(&p);
        for m in &modes {
            let w2 = (TAU * m.freq_hz).powi(2);
            let r = m.shape_ratio;
            let row1 = (p.k1 + p.k2 - w2 * p.m1) - p.k2 * r;
            let row2 = -p.k2 + (p.k2 - w2 * p.m2) * r;
            assert!(
                row1.abs() < 1e-8 * p.k1 && row2.abs() < 1e-8 * p.k1,
                "{m:?}"
            );
        }
        let orth = p.m1 + p.m2 * modes[0].shape_ratio * modes[1].shape_ratio;
        assert!(orth.abs() < 1e-9 * p.m1, "{orth}");
        assert_eq!(modes[0].kind, ModeKind::InPhase);
        assert_eq!(modes[1].kind, ModeKind::AntiPhase);
    }
}
