//! The curve set of Fig. 3: Hopf (H), grazing-sliding (GS), switching-sliding (SS).
//!
//! H is the analytic-structure curve of [`hopf_mu`]. GS starts at small v
//! from the Hopf normal form (the cycle whose x1' amplitude equals v) and is
//! continued in (v, mu) by pseudo-arclength on the augmented shooting
//! system of the extended slip+ field. SS starts where a scan in v at fixed
//! mu sees F_s / (mu m1 g) - 1 at the first arrival on y = 0 change sign,
//! and is continued both ways (it is U-shaped: it turns at its lowest mu).
//! With the impact effect on, GI (grazing-impact, where the non-impacting
//! cycle's largest x2 - x1 reaches the gap) starts where a scan in mu sees
//! that largest x2 - x1 cross the gap, and is continued both ways on the
//! augmented shooting system of [`GiProblem`] with the same step control.

use std::cell::Cell;

use nalgebra::DVector;

use crate::model::{Params, State};

use super::grazing_impact::{max_gap, on_equilibrium, GiProblem};
use crate::analysis::classify::areas::attractor_orbit;
use crate::analysis::continuation::curves::{clipped as clip, curve_steps, trace_both};
use crate::analysis::continuation::{trace, Problem};
use crate::analysis::equilibria::hopf::hopf_cycle_guess;
use crate::analysis::orbits::problems::{GsProblem, SsProblem};
use crate::analysis::{hopf_mu, AnalysisError, AnalysisOptions, Curve, CurveKind};

/// Largest mu the curves are followed to.
pub(crate) const MU_MAX: f64 = 1.2;

/// The curves of Fig. 3 over the v range where they exist (mu <= 1.2).
pub fn fig3_curves(p: &Params, opts: &AnalysisOptions) -> Result<Vec<Curve>, AnalysisError> {
    p.validate()?;
    let n = opts.curve_points.max(2);
    let v_hi = p.vcr * 0.98;
    let mut h: Vec<[f64; 2]> = (0..n)
        .filter_map(|i| {
            let v = v_hi * (i as f64 + 0.5) / n as f64;
            hopf_mu(p, v).filter(|mu| *mu <= MU_MAX).map(|mu| [v, mu])
        })
        .collect();
    // H rises steeply to vcr: end it where it leaves the window (mu_H = MU_MAX).
    if let Some(&[v0, _]) = h.last() {
        let above = |v: f64| hopf_mu(p, v).is_none_or(|mu| mu > MU_MAX);
        if above(v_hi) {
            let (lo, _) = crate::sim::roots::bisect(|v| !above(v), v0, v_hi, 60, 0.0);
            if let Some(mu) = hopf_mu(p, lo) {
                h.push([lo, mu]);
            }
        }
    }
    let mut curves = vec![Curve {
        kind: CurveKind::H,
        points: h,
    }];
    curves.push(Curve {
        kind: CurveKind::GS,
        points: gs_curve(p, opts)?,
    });
    curves.push(Curve {
        kind: CurveKind::SS,
        points: ss_curve(p, opts).unwrap_or_default(),
    });
    if let Some(law) = &opts.impact {
        curves.push(Curve {
            kind: CurveKind::GI,
            points: gi_curve(p, law.gap, opts).unwrap_or_default(),
        });
    }
    Ok(curves)
}

fn in_window(p: &Params, z: &DVector<f64>) -> bool {
    z[3] > 0.01 && z[3] < 0.99 * p.vcr && z[4] > 0.0 && z[4] <= MU_MAX
}

/// The GS curve as (v, mu) points, v increasing.
pub fn gs_curve(p: &Params, opts: &AnalysisOptions) -> Result<Vec<[f64; 2]>, AnalysisError> {
    let v0 = 0.02 * p.vcr;
    let (x, period, mu) = hopf_cycle_guess(p, v0, v0).ok_or_else(|| {
        AnalysisError::NotFound("no Hopf point to start the GS curve from".into())
    })?;
    let prob = GsProblem {
        p: *p,
        rtol: opts.rtol,
        t_guess: Cell::new(period),
    };
    let z0 = DVector::from_vec(vec![x[0], x[2], x[3], v0, mu]);
    let w = curve_weights(&x);
    let fix = DVector::from_vec(vec![0.0, 0.0, 0.0, 1.0, 0.0]);
    let zs = trace(
        &prob,
        z0,
        fix.clone(),
        fix,
        &w,
        curve_steps(opts),
        &mut |z| in_window(p, z),
    );
    if zs.is_empty() {
        return Err(AnalysisError::NoConvergence {
            what: "grazing-sliding continuation",
            why: "no grazing cycle near the Hopf point".into(),
        });
    }
    Ok(clipped(p, &zs))
}

/// The (v, mu) points of a traced curve inside the window, plus the chord's
/// crossing of mu = MU_MAX where the curve leaves through the top (so the
/// polyline reaches the edge of the diagram).
fn clipped(p: &Params, zs: &[DVector<f64>]) -> Vec<[f64; 2]> {
    let top = |a: &DVector<f64>, z: &DVector<f64>| {
        (z[4] > MU_MAX).then(|| {
            let mut c = a + (z - a) * ((MU_MAX - a[4]) / (z[4] - a[4]));
            c[4] = MU_MAX;
            c
        })
    };
    clip(zs, |z| in_window(p, z), top)
        .iter()
        .map(|z| [z[3], z[4]])
        .collect()
}

/// The SS curve as (v, mu) points along the curve.
pub fn ss_curve(p: &Params, opts: &AnalysisOptions) -> Result<Vec<[f64; 2]>, AnalysisError> {
    let mu_s = 0.5 * MU_MAX;
    let mut prev: Option<(f64, f64, crate::analysis::PeriodicOrbit)> = None;
    let mut start = None;
    for k in 1..40 {
        let v = p.vcr * k as f64 / 40.0;
        let q = Params { v, mu: mu_s, ..*p };
        let Some(o) = attractor_orbit(&q, opts) else {
            continue;
        };
        let Some(td) = o.touchdown else { continue };
        let g = crate::model::spring_force(&q, &td) / q.static_friction() - 1.0;
        if let Some((_, gp, ref op)) = prev {
            if gp < 0.0 && g >= 0.0 {
                start = Some((op.clone(), v - p.vcr / 40.0));
                break;
            }
        }
        prev = Some((v, g, o));
    }
    let (o, v) =
        start.ok_or_else(|| AnalysisError::NotFound("no switching-sliding point found".into()))?;
    let x = o.x0;
    let prob = SsProblem {
        p: *p,
        rtol: opts.rtol,
        t_guess: Cell::new(o.period),
    };
    let (up, down) = both_ways(p, &prob, &x, v, mu_s, opts);
    let mut pts: Vec<[f64; 2]> = clipped(p, &up);
    pts.reverse();
    pts.extend(clipped(p, &down).into_iter().skip(1));
    Ok(pts)
}

/// Where the scan for the GI curve starts: the stable non-impacting
/// cycle from the stuck start at (v, mu), with its largest x2 - x1.
fn gi_sample(p: &Params, v: f64, mu: f64, opts: &AnalysisOptions) -> Option<(State, f64, f64)> {
    let q = Params { v, mu, ..*p };
    let eq = crate::analysis::equilibrium(&q).ok()?;
    let o = attractor_orbit(&q, opts).filter(|o| o.stable)?;
    if on_equilibrium(&o.x0, &eq) {
        return None;
    }
    let g = max_gap(&q, o.x0, o.period, opts.rtol).ok()?;
    Some((o.x0, o.period, g))
}

/// The GI curve for the gap `gap` (m) as (v, mu) points along the curve.
/// The largest x2 - x1 grows about in proportion to v and only slowly with
/// mu, so a scan in v (24 points up to 0.96 vcr) at mu = p.mu, then at a
/// few other mu, finds where it crosses the gap; the continuation starts
/// there, mu held for the first correction, and goes both ways.
pub fn gi_curve(
    p: &Params,
    gap: f64,
    opts: &AnalysisOptions,
) -> Result<Vec<[f64; 2]>, AnalysisError> {
    p.validate()?;
    if !(gap.is_finite() && gap > 0.0) {
        return Err(AnalysisError::Setting {
            name: "gap",
            why: format!("the grazing-impact curve needs a gap > 0, got {gap}"),
        });
    }
    let frictions = [p.mu, 0.3, 0.6, 0.9];
    let mut start = None;
    'scan: for mu in frictions.into_iter().filter(|m| *m > 0.0 && *m <= MU_MAX) {
        let mut prev: Option<(f64, State, f64, f64)> = None;
        for k in 1..=24 {
            let v = 0.96 * p.vcr * k as f64 / 24.0;
            let Some((x, t, g)) = gi_sample(p, v, mu, opts) else {
                prev = None;
                continue;
            };
            if let Some((v0, x0, t0, g0)) = prev {
                if (g0 - gap) * (g - gap) <= 0.0 {
                    // Start from the nearer end, v interpolated linearly.
                    let v_s = v0 + (v - v0) * (gap - g0) / (g - g0);
                    let (xs, ts) = if (g0 - gap).abs() < (g - gap).abs() {
                        (x0, t0)
                    } else {
                        (x, t)
                    };
                    start = Some((v_s, mu, xs, ts));
                    break 'scan;
                }
            }
            prev = Some((v, x, t, g));
        }
    }
    let (v, mu, x, t) = start.ok_or_else(|| {
        AnalysisError::NotFound(format!(
            "no non-impacting cycle whose largest x2 - x1 crosses the gap {gap} m"
        ))
    })?;
    let prob = GiProblem {
        p: *p,
        gap,
        rtol: opts.rtol,
        t_guess: Cell::new(t),
    };
    let (up, down) = both_ways(p, &prob, &x, v, mu, opts);
    if up.is_empty() {
        return Err(AnalysisError::NoConvergence {
            what: "grazing-impact continuation",
            why: format!("no grazing-impact cycle near v = {v}, mu = {mu:.3}"),
        });
    }
    let mut pts: Vec<[f64; 2]> = clipped(p, &down);
    pts.reverse();
    pts.extend(clipped(p, &up).into_iter().skip(1));
    Ok(pts)
}

/// mu on the GS curve at belt speed v, interpolated on the continued curve.
pub fn gs_mu(curve: &[[f64; 2]], v: f64) -> Option<f64> {
    curve.windows(2).find_map(|w| {
        let ([v0, m0], [v1, m1]) = (w[0], w[1]);
        ((v0 - v) * (v1 - v) <= 0.0 && v0 != v1).then(|| m0 + (m1 - m0) * (v - v0) / (v1 - v0))
    })
}

/// Continues an augmented section system (SS, GI) from the section point
/// x at (v, mu) both ways, mu held for the first correction, with the
/// curves' step control, while inside the window: the branch of rising mu
/// first.
fn both_ways(
    p: &Params,
    prob: &dyn Problem,
    x: &State,
    v: f64,
    mu: f64,
    opts: &AnalysisOptions,
) -> (Vec<DVector<f64>>, Vec<DVector<f64>>) {
    let z0 = DVector::from_vec(vec![x[0], x[2], x[3], v, mu]);
    let w = curve_weights(x);
    trace_both(prob, z0, &w, 4, curve_steps(opts), &mut |z| in_window(p, z))
}

/// Scales of the unknowns (x1, x2, x2', v, mu) of a two-parameter curve,
/// for the pseudo-arclength step length.
fn curve_weights(x: &State) -> DVector<f64> {
    DVector::from_vec(vec![
        x[0].abs().max(1e-4),
        x[0].abs().max(1e-4),
        x[3].abs().max(1e-3),
        0.1,
        0.05,
    ])
}
