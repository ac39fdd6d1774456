//! The engine: Keller's pseudo-arclength predictor-corrector over any
//! [`Problem`], with step control.
//!
//! A problem is F(z) = 0 with z in R^n and F in R^(n-1). The corrector
//! solves [F(z); tau . (z - z_k) - ds] = 0 by Newton's method, tau the unit
//! tangent (null vector of DF) in scaled coordinates z / w.

use nalgebra::{DMatrix, DVector};

use crate::analysis::AnalysisError;

/// F and DF at z.
pub(crate) trait Problem {
    fn dim(&self) -> usize;
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError>;
}

/// How far the polyline of a two-parameter curve may stray: its chords
/// must stay within `tol[0]` of the curve in z[idx[0]] or `tol[1]` in z[idx[1]].
#[derive(Debug, Clone, Copy)]
pub(crate) struct ChordTol {
    pub idx: [usize; 2],
    pub tol: [f64; 2],
}

/// Step control of [`trace`]: the first and largest step (scaled arclength),
/// the number of points, and optionally the chord tolerance.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Steps {
    pub ds0: f64,
    pub ds_max: f64,
    pub points: usize,
    pub chord: Option<ChordTol>,
}

/// Newton iterations of the corrector above which the next step is
/// shorter and at or below which it may grow (a converged point is kept:
/// near non-smooth points the iteration count is noisy).
const NEWTON_SLOW: usize = 5;
const NEWTON_FAST: usize = 2;

/// The chord's distance from the curve in units of the tolerance, from the
/// predictor's miss `zn - pred` (a curve of curvature k misses the tangent
/// by k ds^2 / 2 and its chord by k ds^2 / 8): the part of the miss across
/// the chord, divided by 4, times sqrt 2 (the distance along either axis
/// is at most sqrt 2 times the distance across the chord in tolerance units).
fn chord_error(c: &ChordTol, z: &DVector<f64>, zn: &DVector<f64>, pred: &DVector<f64>) -> f64 {
    let at = |x: &DVector<f64>| [x[c.idx[0]] / c.tol[0], x[c.idx[1]] / c.tol[1]];
    let (a, b, q) = (at(z), at(zn), at(pred));
    let chord = [b[0] - a[0], b[1] - a[1]];
    let miss = [b[0] - q[0], b[1] - q[1]];
    let len = chord[0].hypot(chord[1]);
    let across = if len > 0.0 {
        (miss[0] * chord[1] - miss[1] * chord[0]).abs() / len
    } else {
        miss[0].hypot(miss[1])
    };
    std::f64::consts::SQRT_2 * across / 4.0
}

/// Newton's corrector plus tangent predictor along F(z) = 0, with the step
/// controlled by the corrector's work and, given `steps.chord`, by the
/// curvature (a step whose chord would stray more than half the tolerance
/// from the curve is retried shorter; one within 0.3 of it may grow).
pub(crate) fn trace(
    prob: &dyn Problem,
    z0: DVector<f64>,
    fix: DVector<f64>,
    dir: DVector<f64>,
    w: &DVector<f64>,
    steps: Steps,
    keep_going: &mut dyn FnMut(&DVector<f64>) -> bool,
) -> Vec<DVector<f64>> {
    let scaled = |z: &DVector<f64>| z.component_div(w);
    let unscaled = |s: &DVector<f64>| s.component_mul(w);
    let mut out = Vec::new();
    // Correct the start with the constraint "stay at fix . z = fix . z0",
    // then take the tangent oriented along `dir`.
    let fix = scaled(&fix).normalize();
    let Some((mut z, _)) = correct(prob, &scaled(&z0), &fix, &scaled(&z0), 0.0, w) else {
        return out;
    };
    let Some(mut tau) = tangent(prob, &z, &fix, w) else {
        return out;
    };
    if tau.dot(&scaled(&dir)) < 0.0 {
        tau = -tau;
    }
    out.push(unscaled(&z));
    let mut ds = steps.ds0;
    let ds_min = steps.ds0 * 1e-3;
    let mut fails = 0;
    while out.len() < steps.points && fails < 12 && ds >= ds_min {
        let pred = &z + &tau * ds;
        let Some((zn, iters)) = correct(prob, &pred, &tau, &z, ds, w) else {
            ds *= 0.5;
            fails += 1;
            continue;
        };
        let (zu, zpu, predu) = (unscaled(&zn), unscaled(&z), unscaled(&pred));
        let err = steps
            .chord
            .map_or(0.0, |c| chord_error(&c, &zpu, &zu, &predu));
        if err > 0.5 {
            // Too curved: shorter, by the error's square root (the chord
            // error grows like ds^2).
            ds *= (0.4 / err).sqrt().clamp(0.2, 0.8);
            fails += 1;
            continue;
        }
        let secant = (&zn - &z).normalize();
        tau = if secant.dot(&tau) < 0.0 {
            -secant
        } else {
            secant
        };
        z = zn;
        let go = keep_going(&zu);
        out.push(zu);
        if !go {
            break;
        }
        fails = 0;
        let grow: f64 = match iters {
            i if i <= NEWTON_FAST => 1.5,
            i if i > NEWTON_SLOW => 0.7,
            _ => 1.15,
        };
        let grow = if err > 0.0 {
            grow.min((0.3 / err).sqrt().max(1.0))
        } else {
            grow
        };
        ds = (ds * grow).min(steps.ds_max);
    }
    out
}

/// The unit null vector of DF (scaled), normalised with fix . t = 1 first.
fn tangent(
    prob: &dyn Problem,
    s: &DVector<f64>,
    fix: &DVector<f64>,
    w: &DVector<f64>,
) -> Option<DVector<f64>> {
    let n = prob.dim();
    let (_, j) = prob.eval(&s.component_mul(w)).ok()?;
    let mut a = DMatrix::zeros(n, n);
    for i in 0..n - 1 {
        for k in 0..n {
            a[(i, k)] = j[(i, k)] * w[k];
        }
    }
    for k in 0..n {
        a[(n - 1, k)] = fix[k];
    }
    let mut e = DVector::zeros(n);
    e[n - 1] = 1.0;
    let t = a.lu().solve(&e)?;
    t.iter().all(|v| v.is_finite()).then(|| t.normalize())
}

/// Newton on [F(z); tau . (z - z_k) - ds] in scaled coordinates.
fn correct(
    prob: &dyn Problem,
    start: &DVector<f64>,
    tau: &DVector<f64>,
    zk: &DVector<f64>,
    ds: f64,
    w: &DVector<f64>,
) -> Option<(DVector<f64>, usize)> {
    let n = prob.dim();
    let mut s = start.clone();
    for it in 0..16 {
        let z = s.component_mul(w);
        let (f, j) = prob.eval(&z).ok()?;
        if f.iter().chain(j.iter()).any(|v| !v.is_finite()) {
            return None;
        }
        let mut a = DMatrix::zeros(n, n);
        let mut r = DVector::zeros(n);
        for i in 0..n - 1 {
            for k in 0..n {
                a[(i, k)] = j[(i, k)] * w[k];
            }
            r[i] = -f[i];
        }
        for k in 0..n {
            a[(n - 1, k)] = tau[k];
        }
        r[n - 1] = -(tau.dot(&(&s - zk)) - ds);
        let d = a.lu().solve(&r)?;
        s += &d;
        if !s.iter().all(|v| v.is_finite()) {
            return None;
        }
        if d.amax() < 1e-8 {
            return Some((s, it + 1));
        }
    }
    None
}

/// DF of an augmented section system, z = (x1, x2, x2', v, mu) and
/// F = (P(x) - x, condition) (SS, GI): the orbit block from the
/// saltation-corrected monodromy `dp` of the return map, the rest by
/// forward differences with steps 1e-6 |z_c| (floors 1e-4 m for the
/// state, 1e-3 for the parameters). `at(c, zh)` is F at z moved along
/// column c; for c < 3 only its last row (the condition) is read.
pub(crate) fn section_jacobian(
    dp: &nalgebra::Matrix3<f64>,
    f: &DVector<f64>,
    z: &DVector<f64>,
    mut at: impl FnMut(usize, &DVector<f64>) -> Result<DVector<f64>, AnalysisError>,
) -> Result<DMatrix<f64>, AnalysisError> {
    let mut j = DMatrix::zeros(4, 5);
    for a in 0..3 {
        for b in 0..3 {
            j[(a, b)] = dp[(a, b)] - if a == b { 1.0 } else { 0.0 };
        }
    }
    for c in 0..5 {
        let h = 1e-6 * z[c].abs().max(if c < 3 { 1e-4 } else { 1e-3 });
        let mut zh = z.clone();
        zh[c] += h;
        let fh = at(c, &zh)?;
        let rows = if c < 3 { 3..4 } else { 0..4 };
        for a in rows {
            j[(a, c)] = (fh[a] - f[a]) / h;
        }
    }
    Ok(j)
}
