//! The GS and SS polylines stay within CURVE_TOL of the true curves: the
//! regime changes across every chord's midpoint within the tolerance.

use rayon::prelude::*;
use stickslip::analysis::{classify, fig3_curves, AnalysisOptions, CurveKind, Regime, CURVE_TOL};
use stickslip::model::Params;

fn regime(p: &Params, v: f64, mu: f64) -> Regime {
    classify(&Params { v, mu, ..*p }, &AnalysisOptions::default())
        .map(|c| c.regime)
        .unwrap_or(Regime::Other)
}

/// Bisects the regime change on the segment a-b (regimes differ at the
/// ends) to 1e-6 of its length; returns the crossing.
fn bisect(p: &Params, a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let ra = regime(p, a[0], a[1]);
    let (mut lo, mut hi) = (0.0, 1.0);
    let at = |t: f64| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    for _ in 0..20 {
        let m = 0.5 * (lo + hi);
        let q = at(m);
        if regime(p, q[0], q[1]) == ra {
            lo = m;
        } else {
            hi = m;
        }
    }
    at(0.5 * (lo + hi))
}

/// Every chord of GS and SS: at its midpoint the regime differs between
/// v -/+ 0.005 or between mu -/+ 0.002 (the true curve passes within the
/// tolerance); the SS branches at mu = 0.2 (the former corner, 0.05 m/s
/// off) are bisected and the distances printed.
#[test]
fn polylines_within_tolerance() {
    let p = Params::default();
    let curves = fig3_curves(&p, &AnalysisOptions::default()).unwrap();
    let [tv, tm] = CURVE_TOL;
    for kind in [CurveKind::GS, CurveKind::SS] {
        let c = curves.iter().find(|c| c.kind == kind).unwrap();
        assert!(c.points.len() >= 10, "{kind:?}: {} points", c.points.len());
        let misses: Vec<[f64; 2]> = c
            .points
            .par_windows(2)
            .filter_map(|w| {
                let m = [0.5 * (w[0][0] + w[1][0]), 0.5 * (w[0][1] + w[1][1])];
                let across_v = regime(&p, m[0] - tv, m[1]) != regime(&p, m[0] + tv, m[1]);
                let across_mu = regime(&p, m[0], m[1] - tm) != regime(&p, m[0], m[1] + tm);
                (!across_v && !across_mu).then_some(m)
            })
            .collect();
        println!(
            "{kind:?}: {} points, {} chord midpoints farther than the tolerance: {misses:?}",
            c.points.len(),
            misses.len()
        );
        assert!(misses.is_empty(), "{kind:?}: {misses:?}");
    }
    // The SS branches at mu = 0.2 against the bisected regime change.
    let ss = curves.iter().find(|c| c.kind == CurveKind::SS).unwrap();
    let mu = 0.2;
    for w in ss.points.windows(2) {
        let ([v0, m0], [v1, m1]) = (w[0], w[1]);
        if (m0 - mu) * (m1 - mu) > 0.0 || m0 == m1 {
            continue;
        }
        let v = v0 + (v1 - v0) * (mu - m0) / (m1 - m0);
        let x = bisect(&p, [v - 0.02, mu], [v + 0.02, mu]);
        println!(
            "SS at mu = {mu}: polyline v = {v:.5}, regime change at v = {:.5}, off by {:.5} m/s",
            x[0],
            (x[0] - v).abs()
        );
        assert!((x[0] - v).abs() < tv, "SS at mu 0.2 off by {}", x[0] - v);
    }
}
