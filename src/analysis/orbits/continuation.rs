//! Keller's pseudo-arclength continuation of shooting problems.
//!
//! A problem is F(z) = 0 with z in R^n and F in R^(n-1): z holds the
//! orbit's section point (x1, x2, x2') and one or two parameters. The
//! corrector solves [F(z); tau . (z - z_k) - ds] = 0 by Newton's method, tau
//! the unit tangent (null vector of DF) in scaled coordinates z / w.
//! Three problems use it:
//!
//! * [`CycleProblem`]: limit cycles in one parameter (v, mu or gamma), orbit block
//!   of DF from the saltation-corrected monodromy; folds and
//!   period-doublings are read off the return-map multipliers;
//! * GS (two parameters): slip cycles of the extended slip+ field with the
//!   defining condition min y = 0 added;
//! * SS (two parameters): stick-slip cycles with F_s = mu m1 g added at the
//!   first arrival on y = 0.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Mode, ParamName, Params, State};

use super::shooting::{map_jacobian, return_map};
use super::smooth::smooth_return;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// F and DF at z.
pub(crate) trait Problem {
    fn dim(&self) -> usize;
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError>;
}

/// `p` with `param` set to `lambda`, validated (v, beta and gamma must
/// stay positive).
fn params_in(param: ParamName, p: &Params, lambda: f64) -> Result<Params, AnalysisError> {
    if matches!(param, ParamName::Beta | ParamName::Gamma) && !(lambda.is_finite() && lambda > 0.0)
    {
        return Err(AnalysisError::NotFound(format!(
            "{} must stay positive",
            param.name()
        )));
    }
    let q = param.with(p, lambda);
    params_at(&q, q.v, q.mu)
}

fn params_at(p: &Params, v: f64, mu: f64) -> Result<Params, AnalysisError> {
    let q = Params { v, mu, ..*p };
    q.validate()?;
    if v <= 0.0 {
        return Err(AnalysisError::NotFound("v must stay positive".into()));
    }
    Ok(q)
}

fn section_state(z: &DVector<f64>) -> State {
    [z[0], 0.0, z[1], z[2]]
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

/// Limit cycles of the Filippov system in one parameter: z = (x1, x2, x2', lambda).
pub struct CycleProblem {
    pub p: Params,
    pub param: ParamName,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
    /// The parameter value and the error of the last failed return map
    /// (why the corrector gave up, where the branch ends early).
    pub last_failure: std::cell::RefCell<Option<(f64, String)>>,
}

impl CycleProblem {
    fn params(&self, lambda: f64) -> Result<Params, AnalysisError> {
        params_in(self.param, &self.p, lambda)
    }
    fn residual(
        &self,
        z: &DVector<f64>,
        lambda: f64,
    ) -> Result<(State, super::shooting::Return, Params), AnalysisError> {
        let r = self.params(lambda).and_then(|q| {
            let r = return_map(&q, section_state(z), self.rtol, self.t_guess.get())?;
            Ok((section_state(z), r, q))
        });
        if let Err(e) = &r {
            self.last_failure.replace(Some((lambda, e.to_string())));
        }
        r
    }
}

/// The scales of z = (x1, x2, x2', lambda) for the cycle through `x` on
/// the section, lambda's given.
pub(crate) fn cycle_scales(x: &State, lambda: f64) -> DVector<f64> {
    let scale_x = x[0].abs().max(x[2].abs()).max(1e-4);
    DVector::from_vec(vec![scale_x, scale_x, x[3].abs().max(1e-3), lambda])
}

impl CycleProblem {
    /// The cycles of `p` in `param`, the first return expected near `period`.
    pub(crate) fn new(p: &Params, param: ParamName, rtol: f64, period: f64) -> Self {
        CycleProblem {
            p: *p,
            param,
            rtol,
            t_guess: std::cell::Cell::new(period),
            last_failure: Default::default(),
        }
    }
    /// The parameters at lambda, validated.
    pub(crate) fn params_at(&self, lambda: f64) -> Result<Params, AnalysisError> {
        self.params(lambda)
    }
    /// The cycle's parameters and its return map at z (a branch's record).
    pub(crate) fn returned(
        &self,
        z: &DVector<f64>,
    ) -> Result<(Params, super::shooting::Return), AnalysisError> {
        let (_, r, q) = self.residual(z, z[3])?;
        Ok((q, r))
    }
}

/// The section state of z = (x1, x2, x2', lambda) (x1' = 0).
pub(crate) fn cycle_section(z: &DVector<f64>) -> State {
    section_state(z)
}

impl Problem for CycleProblem {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (x, r, q) = self.residual(z, z[3])?;
        self.t_guess.set(r.t);
        let f = DVector::from_vec(vec![r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3]]);
        let dp = map_jacobian(&q, &r);
        let mut j = DMatrix::zeros(3, 4);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] = dp[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
        }
        let h = 1e-6 * z[3].abs().max(1e-3);
        let (_, rh, _) = self.residual(z, z[3] + h)?;
        let fh = [rh.x[0] - x[0], rh.x[2] - x[2], rh.x[3] - x[3]];
        for a in 0..3 {
            j[(a, 3)] = (fh[a] - f[a]) / h;
        }
        Ok((f, j))
    }
}

/// A point of a one-parameter branch of cycles.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    pub lambda: f64,
    pub x0: State,
    pub period: f64,
    pub map_multipliers: Vec<Complex64>,
    pub segments: Vec<Mode>,
    pub min_y: f64,
}

/// Bifurcations detected along a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum SpecialPoint {
    /// A real multiplier crossed +1 (between the two branch indices).
    Fold { index: usize },
    /// A real multiplier crossed -1.
    PeriodDoubling { index: usize },
    /// The segment sequence changed (a sliding bifurcation: GS, SS, ...).
    Sliding {
        index: usize,
        from: Vec<Mode>,
        to: Vec<Mode>,
    },
}

/// A continued branch of cycles, its special points, and why it ended
/// before the steps asked for (None: it took them all).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    pub points: Vec<BranchPoint>,
    pub special: Vec<SpecialPoint>,
    pub stop: Option<BranchStop>,
}

/// Where and why a branch ended early.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchStop {
    /// The parameter at the last point of the branch.
    pub last: f64,
    /// The parameter value that failed, where known.
    pub at: Option<f64>,
    pub why: String,
}

/// Continues a Filippov limit cycle from the orbit through `start` in
/// `param` from `lambda0` in direction `dir` (+1 or -1); returns the
/// branch and the special points found on it (see [`continue_branch`]
/// for why it ended).
pub fn continue_cycles(
    p: &Params,
    param: ParamName,
    start: State,
    t_guess: f64,
    dir: f64,
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<(Vec<BranchPoint>, Vec<SpecialPoint>), AnalysisError> {
    let b = continue_branch(p, param, start, t_guess, dir, steps, opts)?;
    Ok((b.points, b.special))
}

/// [`continue_cycles`], saying where and why the branch ended when it
/// took fewer than `steps` points: the points up to there are kept.
pub fn continue_branch(
    p: &Params,
    param: ParamName,
    start: State,
    t_guess: f64,
    dir: f64,
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<Branch, AnalysisError> {
    p.validate()?;
    let lambda0 = param.get(p);
    let orbit = crate::analysis::find_orbit(p, start, t_guess, opts)?;
    let prob = CycleProblem::new(p, param, opts.rtol, orbit.period);
    let x = orbit.x0;
    let z0 = DVector::from_vec(vec![x[0], x[2], x[3], lambda0]);
    let w = cycle_scales(&x, lambda0.abs().max(0.05));
    let d = DVector::from_vec(vec![0.0, 0.0, 0.0, dir.signum()]);
    let control = Steps {
        ds0: 0.05,
        ds_max: 0.2,
        points: steps,
        chord: None,
    };
    // A failure the corrector recovered from is not why the branch ends.
    let mut accepted = |_: &DVector<f64>| {
        prob.last_failure.take();
        true
    };
    let zs = trace(&prob, z0, d.clone(), d, &w, control, &mut accepted);
    if zs.is_empty() {
        return Err(AnalysisError::NoConvergence {
            what: "cycle continuation",
            why: "the first point did not converge".into(),
        });
    }
    let mut branch: Vec<BranchPoint> = Vec::new();
    let mut stop = None;
    for z in &zs {
        let end = |why: String| BranchStop {
            last: branch.last().map_or(lambda0, |b| b.lambda),
            at: Some(z[3]),
            why,
        };
        let q = prob.params(z[3])?;
        // The branch shrank onto the equilibrium (a Hopf point): no cycle beyond.
        if super::shooting::at_equilibrium(&q, &section_state(z)) {
            stop = Some(end(
                "the cycle shrank onto the equilibrium (a Hopf point): no cycle beyond".into(),
            ));
            break;
        }
        let r = match return_map(&q, section_state(z), opts.rtol, prob.t_guess.get()) {
            Ok(r) => r,
            Err(e) => {
                stop = Some(end(e.to_string()));
                break;
            }
        };
        let dp = map_jacobian(&q, &r);
        if dp.iter().any(|v| !v.is_finite()) {
            stop = Some(end("the return map's Jacobian is not finite".into()));
            break;
        }
        let mut mm: Vec<Complex64> = dp.complex_eigenvalues().iter().copied().collect();
        super::shooting::sort_by_modulus(&mut mm);
        branch.push(BranchPoint {
            lambda: z[3],
            x0: section_state(z),
            period: r.t,
            map_multipliers: mm,
            segments: r.segments.clone(),
            min_y: r.min_y,
        });
    }
    if stop.is_none() && branch.len() < steps {
        // The corrector gave up: say on what, if a return map failed.
        let last = branch.last().map_or(lambda0, |b| b.lambda);
        stop = Some(match prob.last_failure.take() {
            Some((at, why)) => BranchStop {
                last,
                at: Some(at),
                why: format!("the corrector failed: {why}"),
            },
            None => BranchStop {
                last,
                at: None,
                why: "the corrector did not converge, even with the shortest step".into(),
            },
        });
    }
    let special = special_points(&branch);
    Ok(Branch {
        points: branch,
        special,
        stop,
    })
}

fn special_points(branch: &[BranchPoint]) -> Vec<SpecialPoint> {
    let mut out = Vec::new();
    // Count real multipliers beyond +1 and below -1; a change is a crossing.
    let count = |b: &BranchPoint, pos: bool| {
        b.map_multipliers
            .iter()
            .filter(|m| m.im.abs() < 1e-9 && if pos { m.re > 1.0 } else { m.re < -1.0 })
            .count()
    };
    for k in 1..branch.len() {
        let (a, b) = (&branch[k - 1], &branch[k]);
        if count(a, true) != count(b, true) {
            out.push(SpecialPoint::Fold { index: k });
        }
        if count(a, false) != count(b, false) {
            out.push(SpecialPoint::PeriodDoubling { index: k });
        }
        if a.segments != b.segments {
            out.push(SpecialPoint::Sliding {
                index: k,
                from: a.segments.clone(),
                to: b.segments.clone(),
            });
        }
    }
    out
}

/// GS: z = (x1, x2, x2', v, mu); F = (P(x) - x, min y / v) for the extended slip+ field.
pub(crate) struct GsProblem {
    pub p: Params,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
}

impl GsProblem {
    fn f(
        &self,
        z: &DVector<f64>,
    ) -> Result<(DVector<f64>, super::smooth::SmoothReturn), AnalysisError> {
        let q = params_at(&self.p, z[3], z[4])?;
        let x = section_state(z);
        let r = smooth_return(&q, x, self.rtol, self.t_guess.get())?;
        let f = DVector::from_vec(vec![
            r.x[0] - x[0],
            r.x[2] - x[2],
            r.x[3] - x[3],
            (r.min_x1dot + q.v) / q.v,
        ]);
        Ok((f, r))
    }
}

impl Problem for GsProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, r) = self.f(z)?;
        self.t_guess.set(r.t);
        let mut j = DMatrix::zeros(4, 5);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] = r.jac[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
            j[(3, a)] = r.min_grad[a] / z[3];
        }
        for c in 3..5 {
            let h = 1e-6 * z[c].abs().max(1e-3);
            let mut zh = z.clone();
            zh[c] += h;
            let (fh, _) = self.f(&zh)?;
            for a in 0..4 {
                j[(a, c)] = (fh[a] - f[a]) / h;
            }
        }
        Ok((f, j))
    }
}

/// SS: z = (x1, x2, x2', v, mu); F = (P(x) - x, F_s / (mu m1 g) - 1 at the
/// first arrival on y = 0) for the Filippov cycle.
pub(crate) struct SsProblem {
    pub p: Params,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
}

impl SsProblem {
    fn f(
        &self,
        z: &DVector<f64>,
    ) -> Result<(DVector<f64>, super::shooting::Return, Params), AnalysisError> {
        let q = params_at(&self.p, z[3], z[4])?;
        let x = section_state(z);
        let r = return_map(&q, x, self.rtol, self.t_guess.get())?;
        let td = r
            .touchdown
            .ok_or_else(|| AnalysisError::NotFound("the cycle does not reach y = 0".into()))?;
        let g = crate::model::spring_force(&q, &td) / q.static_friction() - 1.0;
        let f = DVector::from_vec(vec![r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3], g]);
        Ok((f, r, q))
    }
}

impl Problem for SsProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, r, q) = self.f(z)?;
        self.t_guess.set(r.t);
        let dp = map_jacobian(&q, &r);
        let j = section_jacobian(&dp, &f, z, |_, zh| Ok(self.f(zh)?.0))?;
        Ok((f, j))
    }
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

#[cfg(test)]
mod detector_tests {
    use super::*;

    fn point(lambda: f64, multipliers: &[[f64; 2]], segments: &[Mode]) -> BranchPoint {
        BranchPoint {
            lambda,
            x0: [0.0; 4],
            period: 0.2,
            map_multipliers: multipliers
                .iter()
                .map(|&[re, im]| Complex64::new(re, im))
                .collect(),
            segments: segments.to_vec(),
            min_y: 0.1,
        }
    }

    /// A real multiplier passing -1 is a period doubling, one passing +1 a
    /// fold, a change of segments a sliding bifurcation; a complex pair
    /// moving inside the unit circle is none of them. (No fold or
    /// period doubling occurs on the paper's branches, so the detector is
    /// checked on branches whose multipliers are given.)
    #[test]
    fn special_points_from_multipliers_and_segments() {
        let slip = [Mode::SlipPos];
        let branch = [
            point(1.0, &[[-0.8, 0.0], [0.3, 0.2], [0.3, -0.2]], &slip),
            point(1.1, &[[-0.95, 0.0], [0.2, 0.2], [0.2, -0.2]], &slip),
            point(1.2, &[[-1.05, 0.0], [0.2, 0.1], [0.2, -0.1]], &slip),
            point(1.3, &[[-1.1, 0.0], [0.9, 0.0], [0.1, 0.0]], &slip),
            point(1.4, &[[-1.1, 0.0], [1.2, 0.0], [0.1, 0.0]], &slip),
            point(
                1.5,
                &[[-1.1, 0.0], [1.2, 0.0], [0.0, 0.0]],
                &[Mode::SlipPos, Mode::Stick],
            ),
        ];
        let found = special_points(&branch);
        assert_eq!(
            found,
            vec![
                SpecialPoint::PeriodDoubling { index: 2 },
                SpecialPoint::Fold { index: 4 },
                SpecialPoint::Sliding {
                    index: 5,
                    from: vec![Mode::SlipPos],
                    to: vec![Mode::SlipPos, Mode::Stick],
                },
            ]
        );
    }
}
