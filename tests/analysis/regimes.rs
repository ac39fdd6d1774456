//! Fig. 3: curves, regimes and the map.

use stickslip::analysis::*;
use stickslip::model::Params;

/// The paper's points I-IV (one inside each area of Fig. 3).
const POINTS: [(f64, f64, Regime); 4] = [
    (2.45, 0.2, Regime::I),
    (2.1, 0.37, Regime::II),
    (0.3, 0.5, Regime::III),
    (1.2, 0.5, Regime::IV),
];

/// Each of the points I-IV classifies as its area, and the same under halved tolerances.
#[test]
fn points_classify_stably() {
    let opts = AnalysisOptions::default();
    let half = AnalysisOptions {
        rtol: opts.rtol / 2.0,
        sim_rtol: opts.sim_rtol / 2.0,
        ..opts.clone()
    };
    for (v, mu, want) in POINTS {
        let p = Params::paper(v, mu);
        let a = classify(&p, &opts).unwrap();
        let b = classify(&p, &half).unwrap();
        assert_eq!(a.regime, want, "({v},{mu}) {a:?}");
        assert_eq!(b.regime, want);
        if let (Some(ta), Some(tb)) = (a.period, b.period) {
            assert!((ta - tb).abs() < 1e-8 * ta);
        }
    }
}

/// H and GS meet tangentially as v -> 0: their mu gap shrinks faster than v.
#[test]
fn hopf_and_grazing_meet_tangentially() {
    let p = Params::default();
    let gs = gs_curve(&p, &AnalysisOptions::default()).unwrap();
    let gap = |v: f64| gs_mu(&gs, v).unwrap() - hopf_mu(&p, v).unwrap();
    let (g1, g2) = (gap(0.2), gap(0.8));
    assert!(g1 > 0.0 && g2 > 0.0);
    // gap/v decreases with v -> 0 (a quadratic contact gives gap ~ v^2).
    assert!(g1 / 0.2 < 0.5 * g2 / 0.8, "gap {g1} at 0.2, {g2} at 0.8");
}

/// Every map cell agrees with the continued curves except cells next to them.
#[test]
fn map_agrees_with_curves() {
    let p = Params::default();
    let opts = AnalysisOptions::default();
    let curves = fig3_curves(&p, &opts).unwrap();
    let grid = MapExtent {
        v: (0.1, 2.6, 11),
        mu: (0.05, 1.1, 8),
    };
    let cells = regime_map(&p, &grid, &opts).unwrap();
    let (dv, dm) = (0.25, 0.15);
    let near = |v: f64, mu: f64| {
        curves.iter().any(|c| {
            c.points.windows(2).any(|w| {
                // distance in grid units to the segment, sampled
                (0..=10).any(|k| {
                    let t = k as f64 / 10.0;
                    let (cv, cm) = (
                        w[0][0] + t * (w[1][0] - w[0][0]),
                        w[0][1] + t * (w[1][1] - w[0][1]),
                    );
                    ((cv - v) / dv).hypot((cm - mu) / dm) < 1.0
                })
            })
        })
    };
    let ss = curves.iter().find(|c| c.kind == CurveKind::SS).unwrap();
    let gs = curves.iter().find(|c| c.kind == CurveKind::GS).unwrap();
    let mut checked = 0;
    for c in &cells {
        if near(c.v, c.mu) {
            continue;
        }
        let expect = match hopf_mu(&p, c.v) {
            Some(mh) if c.mu < mh => Regime::I,
            None => Regime::I,
            _ => match gs_mu(&gs.points, c.v) {
                Some(mg) if c.mu < mg => Regime::II,
                // Right of the GS curve's end (it leaves the window at mu = 1.2).
                None if c.v > gs.points.last().unwrap()[0] => Regime::II,
                _ => {
                    // Inside the U of SS: between its two branches at this mu.
                    let vs: Vec<f64> = ss
                        .points
                        .windows(2)
                        .filter(|w| {
                            (w[0][1] - c.mu) * (w[1][1] - c.mu) <= 0.0 && w[0][1] != w[1][1]
                        })
                        .map(|w| {
                            w[0][0] + (w[1][0] - w[0][0]) * (c.mu - w[0][1]) / (w[1][1] - w[0][1])
                        })
                        .collect();
                    let inside = vs.len() >= 2
                        && c.v > vs.iter().cloned().fold(f64::INFINITY, f64::min)
                        && c.v < vs.iter().cloned().fold(0.0, f64::max);
                    if inside {
                        Regime::IV
                    } else {
                        Regime::III
                    }
                }
            },
        };
        assert_eq!(c.regime, expect, "cell ({}, {})", c.v, c.mu);
        checked += 1;
    }
    assert!(checked > 30, "only {checked} cells away from the curves");
}

/// Cancelling a map returns Err(Cancelled); a bad grid is an error, not a panic.
#[test]
fn map_cancel_and_bad_input() {
    let p = Params::default();
    let cancelled = AnalysisOptions {
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    cancelled.cancel.cancel();
    let grid = MapExtent {
        v: (0.1, 2.0, 4),
        mu: (0.1, 1.0, 4),
    };
    assert!(matches!(
        regime_map(&p, &grid, &cancelled),
        Err(AnalysisError::Cancelled)
    ));
    let bad = MapExtent {
        v: (f64::NAN, 2.0, 4),
        mu: (0.1, 1.0, 0),
    };
    assert!(regime_map(&p, &bad, &AnalysisOptions::default()).is_err());
    assert!(classify(&Params::paper(1.0, f64::NAN), &AnalysisOptions::default()).is_err());
}

/// A body stuck for the whole run (a crawling belt, or enormous friction)
/// has a stick fraction of 1, not 0, and the modes study finds no mode
/// for it (issue 18). (At mu 1e4 and v = 1 m/s the belt drags the body to
/// its break-away displacement mu m1 g / k1 within the run and it slips:
/// stick-slip, stick fraction 0.65; at 0.1 m/s it stays stuck. mu 1e10,
/// the case, is now refused as too stiff.)
#[test]
fn body_stuck_throughout_has_stick_fraction_one() {
    for (v, mu) in [(1e-6, 0.3), (0.1, 1e4)] {
        let p = stickslip::model::Params::paper(v, mu);
        let c = stickslip::analysis::classify(&p, &stickslip::analysis::AnalysisOptions::default())
            .expect("a stuck body is classified");
        assert!(
            (c.stick_fraction - 1.0).abs() < 1e-9,
            "v = {v}, mu = {mu}: stick fraction {}",
            c.stick_fraction
        );
    }
    let p = stickslip::model::Params::paper(1.0, 1e4);
    let spec = stickslip::analysis::studies::RunSpec {
        transient: 1.0,
        window: 2.0,
        ..Default::default()
    };
    let m = stickslip::analysis::studies::modes::modes(&p, &spec).expect("modes of a stuck body");
    assert!(m.mode.is_none() && m.freq_hz.is_none(), "{:?}", m.mode);
    assert!(m.note.contains("stuck"), "{}", m.note);
}
