//! Branches of impacting orbits continued in one parameter, with their
//! special points.
//!
//! # How it works
//!
//! The orbit is a fixed point of the impact map P (see [`super::orbit`]):
//! u = (x1, x1', x2') just before the first of its k impacts. Pseudo-
//! arclength continuation ([`trace`], shared with the smooth cycles) follows
//! F(u, lambda) = P(u, lambda) - u = 0, with DF = [DP - I | dP/dlambda]:
//! DP from the saltation-corrected monodromy, dP/dlambda by a forward
//! difference. Going around a turning point needs no special care.
//!
//! Along the branch, the multipliers (eigenvalues of DP) give the special
//! points: a real one through +1 (fold), through -1 (period doubling), a
//! complex pair through the unit circle (Neimark-Sacker). Each is located
//! by bisection along the arc to 1e-10 of the parameter's scale, on the
//! test functions prod(m - 1), prod(m + 1) and |m|^2 - 1 of the pair.
//! Two more are read off a sampled return: the least near miss (an
//! interior minimum of the gap function between impacts) reaching 0 is a
//! grazing, where a new impact is born; the least y = x1' + v reaching 0
//! is the onset of sticking. Both move linearly in the parameter near the
//! event, so the last two points place them by linear extrapolation.

use nalgebra::{DMatrix, DVector, Matrix3};
use num_complex::Complex64;
use serde::Serialize;

use super::orbit::{map_jacobian, on_section, watched_return, ImpactOrbit};
use crate::analysis::orbits::continuation::{trace, Problem, Steps};
use crate::analysis::orbits::shooting::sort_by_modulus;
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam, State};
use crate::sim::effects::ImpactLaw;

/// Samples per fastest period when watching for grazing and sticking.
const WATCH_PER_PERIOD: f64 = 400.0;

/// A point of a branch of impacting orbits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactBranchPoint {
    pub value: f64,
    /// The state just before the first impact.
    pub x0: State,
    pub period: f64,
    pub impacts: usize,
    /// Closing velocities w- of the period's impacts (m/s).
    pub impact_velocities: Vec<f64>,
    /// Eigenvalues of the impact map's Jacobian, largest modulus first.
    pub multipliers: Vec<Complex64>,
    pub stable: bool,
    /// Energy of the blows per second (W).
    pub delivered_power: f64,
    /// Least gap of a near miss between impacts (m; inf: none).
    pub near_miss: f64,
    /// Least y = x1' + v over the period (0 when the body sticks).
    pub min_y: f64,
}

/// What happens at a special point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecialKind {
    /// A real multiplier through +1.
    Fold,
    /// A real multiplier through -1.
    PeriodDoubling,
    /// A complex pair through the unit circle.
    NeimarkSacker,
    /// A near miss reaches the gap: a new impact is born.
    Grazing,
    /// The least y reaches 0: the body starts to stick.
    StickOnset,
}

impl SpecialKind {
    pub fn label(self) -> &'static str {
        match self {
            SpecialKind::Fold => "fold",
            SpecialKind::PeriodDoubling => "period doubling",
            SpecialKind::NeimarkSacker => "Neimark-Sacker",
            SpecialKind::Grazing => "grazing",
            SpecialKind::StickOnset => "stick onset",
        }
    }
}

/// A located special point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactSpecialPoint {
    pub kind: SpecialKind,
    pub value: f64,
    /// The branch points it lies between (indices into the branch).
    pub between: (usize, usize),
    /// The multipliers there (bisected points), or at the nearer branch
    /// point (grazing, stick onset).
    pub multipliers: Vec<Complex64>,
}

/// Why a leg of the branch ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BranchEnd {
    /// It left the range at this value.
    LeftRange { value: f64 },
    /// The corrector failed with ever shorter steps: the orbit vanishes or
    /// changes type (a graze, a contact) near this value.
    Vanished { value: f64, why: String },
    /// The step budget was spent.
    Budget { value: f64 },
    /// A near miss grazed at this value: a new impact is born and the
    /// orbit of this many impacts ends.
    Grazed { value: f64 },
}

/// A branch: its points in order of the arc, the special points, and why
/// each leg (towards the range's start, towards its end) ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactBranch {
    pub param: &'static str,
    pub points: Vec<ImpactBranchPoint>,
    pub specials: Vec<ImpactSpecialPoint>,
    pub ends: Vec<BranchEnd>,
}

/// F(u, lambda) = P(u) - u on the impact section, k impacts per period.
struct ImpactCycleProblem {
    machine: Machine,
    param: MachineParam,
    k: usize,
    rtol: f64,
}

impl ImpactCycleProblem {
    fn at(&self, lambda: f64) -> Result<(Machine, ImpactLaw), AnalysisError> {
        let m = self.param.with(&self.machine, lambda).map_err(|e| {
            AnalysisError::NotFound(format!("{} = {lambda}: {e}", self.param.name()))
        })?;
        let law = m
            .impact
            .ok_or_else(|| AnalysisError::NotFound("impacting orbits need impacts on".into()))?;
        Ok((m, law))
    }

    /// The residual P(u) - u at (u, lambda) and, on request, DP.
    fn residual(
        &self,
        z: &DVector<f64>,
        lambda: f64,
    ) -> Result<(nalgebra::Vector3<f64>, Option<Matrix3<f64>>), AnalysisError> {
        let (m, law) = self.at(lambda)?;
        let u = [z[0], z[1], z[2]];
        let r = watched_return(
            &m.params,
            &law,
            on_section(&law, u),
            self.k,
            self.rtol,
            None,
        )?;
        let f = nalgebra::Vector3::new(r.x[0] - u[0], r.x[1] - u[1], r.x[3] - u[2]);
        Ok((f, Some(map_jacobian(&m.params, &law, &r))))
    }
}

impl Problem for ImpactCycleProblem {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, dp) = self.residual(z, z[3])?;
        let dp = dp.unwrap_or_else(Matrix3::identity);
        let h = 1e-6 * z[3].abs().max(1e-3);
        let (fh, _) = self.residual(z, z[3] + h)?;
        let mut j = DMatrix::zeros(3, 4);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] = dp[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
            j[(a, 3)] = (fh[a] - f[a]) / h;
        }
        Ok((DVector::from_iterator(3, f.iter().copied()), j))
    }
}

impl ImpactCycleProblem {
    /// The branch point at z: the orbit's record and its multipliers.
    fn point(&self, z: &DVector<f64>) -> Result<ImpactBranchPoint, AnalysisError> {
        let (m, law) = self.at(z[3])?;
        let x0 = on_section(&law, [z[0], z[1], z[2]]);
        let watch = m.params.fast_period() / WATCH_PER_PERIOD;
        let r = watched_return(&m.params, &law, x0, self.k, self.rtol, Some(watch))?;
        let dp = map_jacobian(&m.params, &law, &r);
        if dp.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::NotFound(
                "non-finite monodromy (a graze on the orbit)".into(),
            ));
        }
        let mut multipliers: Vec<Complex64> = dp.complex_eigenvalues().iter().copied().collect();
        sort_by_modulus(&mut multipliers);
        let reduced = m.params.m1 * m.params.m2 / (m.params.m1 + m.params.m2);
        let velocities: Vec<f64> = r.seen.velocities.iter().take(self.k).copied().collect();
        let power = velocities
            .iter()
            .map(|w| 0.5 * reduced * w * w)
            .sum::<f64>()
            / r.t;
        Ok(ImpactBranchPoint {
            value: z[3],
            x0,
            period: r.t,
            impacts: self.k,
            impact_velocities: velocities,
            stable: multipliers.iter().all(|m| m.norm() < 1.0),
            multipliers,
            delivered_power: power,
            near_miss: r.seen.near_miss,
            min_y: r.seen.min_y.max(0.0),
        })
    }
}

/// The test functions of the multiplier crossings: their signs change at
/// a fold, a period doubling and a Neimark-Sacker point.
fn tests(ms: &[Complex64]) -> [f64; 3] {
    let real = |m: &Complex64| m.im.abs() < 1e-9 * m.norm().max(1.0);
    let fold = ms
        .iter()
        .filter(|m| real(m))
        .map(|m| m.re - 1.0)
        .product::<f64>();
    let pd = ms
        .iter()
        .filter(|m| real(m))
        .map(|m| m.re + 1.0)
        .product::<f64>();
    // One factor per conjugate pair (both factors of a pair are equal).
    let ns = ms
        .iter()
        .filter(|m| !real(m) && m.im > 0.0)
        .map(|m| m.norm_sqr() - 1.0)
        .product::<f64>();
    [fold, pd, ns]
}

const KINDS: [SpecialKind; 3] = [
    SpecialKind::Fold,
    SpecialKind::PeriodDoubling,
    SpecialKind::NeimarkSacker,
];

/// Continues the orbit `start` in `param` over [lo, hi] both ways from the
/// machine's value, with at most `steps` points per leg.
pub fn continue_impact_orbit(
    machine: &Machine,
    start: &ImpactOrbit,
    param: MachineParam,
    (lo, hi): (f64, f64),
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<ImpactBranch, AnalysisError> {
    let lambda0 = param.get(machine).ok_or_else(|| AnalysisError::Setting {
        name: "continue",
        why: format!(
            "`{}` is the impact law's, but impacts are off",
            param.name()
        ),
    })?;
    if !(lo < hi && (lo..=hi).contains(&lambda0)) {
        return Err(AnalysisError::Setting {
            name: "range",
            why: format!(
                "needs A < B around the start's {} = {lambda0}, got {lo}:{hi}",
                param.name()
            ),
        });
    }
    let prob = ImpactCycleProblem {
        machine: *machine,
        param,
        k: start.impacts,
        rtol: opts.rtol,
    };
    let x = start.x0;
    let z0 = DVector::from_vec(vec![x[0], x[1], x[3], lambda0]);
    let w = DVector::from_vec(vec![
        x[0].abs().max(1e-3),
        x[1].abs().max(1e-2),
        x[3].abs().max(1e-2),
        (hi - lo) / 20.0,
    ]);
    let control = Steps {
        ds0: 0.1,
        ds_max: 0.5,
        points: steps.max(2),
        chord: None,
    };
    let mut legs: Vec<Vec<(DVector<f64>, ImpactBranchPoint)>> = Vec::new();
    let mut ends = Vec::new();
    let mut grazings = Vec::new();
    for dir in [-1.0, 1.0] {
        opts.cancel.check()?;
        let d = DVector::from_vec(vec![0.0, 0.0, 0.0, dir]);
        let inside = |z: &DVector<f64>| (lo..=hi).contains(&z[3]);
        // Each point is watched as it comes: a leg stops where the family
        // ends (a graze turns a near miss into an impact, and the next
        // point is another orbit).
        let mut leg: Vec<(DVector<f64>, ImpactBranchPoint)> = Vec::new();
        let mut jumped: Option<DVector<f64>> = None;
        let mut failed: Option<String> = None;
        trace(&prob, z0.clone(), d.clone(), d, &w, control, &mut |z| {
            if opts.cancel.check().is_err() {
                return false;
            }
            match prob.point(z) {
                Ok(p) if leg.last().is_none_or(|(_, a)| same_family(a, &p)) => {
                    leg.push((z.clone(), p));
                    inside(z)
                }
                Ok(_) => {
                    jumped = Some(z.clone());
                    false
                }
                Err(e) => {
                    failed = Some(e.to_string());
                    false
                }
            }
        });
        opts.cancel.check()?;
        let last = leg.last().map(|(z, _)| z[3]);
        let end = match (last, jumped, failed) {
            (None, _, why) => BranchEnd::Vanished {
                value: lambda0,
                why: why.unwrap_or_else(|| "the start did not converge".into()),
            },
            (Some(_), Some(zb), _) => {
                let value = graze(&prob, &leg, &zb, &w);
                grazings.push((value, dir));
                BranchEnd::Grazed { value }
            }
            (Some(v), None, Some(why)) => BranchEnd::Vanished { value: v, why },
            (Some(v), None, None) if !(lo..=hi).contains(&v) => BranchEnd::LeftRange { value: v },
            (Some(v), None, None) if leg.len() >= control.points => BranchEnd::Budget { value: v },
            (Some(v), None, None) => BranchEnd::Vanished {
                value: v,
                why: "the corrector failed with ever shorter steps".into(),
            },
        };
        ends.push(end);
        legs.push(leg);
    }
    // One arc from the range's start side to its end side.
    let (arc, points): (Vec<_>, Vec<_>) = legs
        .remove(0)
        .into_iter()
        .rev()
        .chain(legs.remove(0).into_iter().skip(1))
        .unzip();
    let mut specials = locate_specials(&prob, &arc, &points, &w, opts)?;
    for (value, dir) in grazings {
        // The down leg's last point is the arc's first.
        let at = if dir < 0.0 {
            0
        } else {
            points.len().saturating_sub(1)
        };
        specials.push(ImpactSpecialPoint {
            kind: SpecialKind::Grazing,
            value,
            between: (at, at),
            multipliers: points
                .get(at)
                .map(|p| p.multipliers.clone())
                .unwrap_or_default(),
        });
    }
    Ok(ImpactBranch {
        param: param.name(),
        points,
        specials,
        ends,
    })
}

/// Every special point between consecutive branch points.
fn locate_specials(
    prob: &ImpactCycleProblem,
    arc: &[DVector<f64>],
    points: &[ImpactBranchPoint],
    w: &DVector<f64>,
    opts: &AnalysisOptions,
) -> Result<Vec<ImpactSpecialPoint>, AnalysisError> {
    let mut out = Vec::new();
    for i in 1..points.len() {
        let (a, b) = (&points[i - 1], &points[i]);
        let (ta, tb) = (tests(&a.multipliers), tests(&b.multipliers));
        for (n, kind) in KINDS.into_iter().enumerate() {
            if ta[n].signum() != tb[n].signum() && ta[n] != 0.0 {
                opts.cancel.check()?;
                let (value, multipliers) = bisect(prob, &arc[i - 1], &arc[i], n, w)
                    .unwrap_or_else(|| (0.5 * (a.value + b.value), b.multipliers.clone()));
                out.push(ImpactSpecialPoint {
                    kind,
                    value,
                    between: (i - 1, i),
                    multipliers,
                });
            }
        }
        // The body starts to stick: the least y reaches 0 (a stick event
        // sets it to 0 exactly).
        if a.min_y > 1e-12 && b.min_y <= 1e-12 {
            let value = extrapolated_zero(points, i - 1, |p| p.min_y);
            out.push(ImpactSpecialPoint {
                kind: SpecialKind::StickOnset,
                value: value.clamp(a.value.min(b.value), a.value.max(b.value)),
                between: (i - 1, i),
                multipliers: a.multipliers.clone(),
            });
        }
    }
    Ok(out)
}

/// Where `f` (positive at point `i`, 0 beyond it) reaches 0: the line
/// through points i - 1 and i (it moves linearly near the event), or the
/// midpoint to the next point when there is no point before.
fn extrapolated_zero(
    points: &[ImpactBranchPoint],
    i: usize,
    f: fn(&ImpactBranchPoint) -> f64,
) -> f64 {
    let b = &points[i];
    let mid = 0.5 * (b.value + points.get(i + 1).map_or(b.value, |n| n.value));
    let Some(a) = i.checked_sub(1).map(|j| &points[j]) else {
        return mid;
    };
    let (fa, fb) = (f(a), f(b));
    if fa.is_finite() && fa > fb && fb > 0.0 {
        b.value + (b.value - a.value) * fb / (fa - fb)
    } else {
        mid
    }
}

/// Whether `b` continues `a`'s orbit: the period moves by less than a
/// fifth and a near miss does not vanish (it became an impact).
fn same_family(a: &ImpactBranchPoint, b: &ImpactBranchPoint) -> bool {
    (b.period - a.period).abs() < 0.2 * a.period
        && (a.near_miss.is_infinite() || b.near_miss.is_finite())
}

/// Where the leg's family ends, between its last point and `zb` (another
/// orbit). Steps from the last point of the family towards `zb`, halving
/// the step after each one that lands off the family (Newton near a graze
/// may land on the other orbit even before it, so a miss only shortens
/// the step), down to 1e-9 of the scaled arc; then the near miss of the
/// last two points of the family, extrapolated linearly to 0.
fn graze(
    prob: &ImpactCycleProblem,
    leg: &[(DVector<f64>, ImpactBranchPoint)],
    zb: &DVector<f64>,
    w: &DVector<f64>,
) -> f64 {
    let n = leg.len() - 1;
    let (mut a, mut pa) = leg[n].clone();
    let mut prev = (n > 0).then(|| leg[n - 1].1.clone());
    let dir = zb - &a;
    let mut ds = dir.component_div(w).norm() / 2.0;
    // At most 40 trials: each miss halves the step, so 40 reach 1e-12 of it.
    for _ in 0..40 {
        if ds < 1e-9 {
            break;
        }
        let steps = Steps {
            ds0: ds,
            ds_max: ds,
            points: 2,
            chord: None,
        };
        let zs = trace(
            prob,
            a.clone(),
            dir.clone(),
            dir.clone(),
            w,
            steps,
            &mut |_| true,
        );
        let next = zs
            .get(1)
            .and_then(|z| prob.point(z).ok().map(|p| (z.clone(), p)));
        match next {
            Some((z, p)) if same_family(&pa, &p) && p.near_miss < pa.near_miss => {
                prev = Some(std::mem::replace(&mut pa, p));
                a = z;
            }
            _ => ds /= 2.0,
        }
    }
    match prev {
        Some(q) if q.near_miss > pa.near_miss && pa.near_miss.is_finite() => {
            pa.value + (pa.value - q.value) * pa.near_miss / (q.near_miss - pa.near_miss)
        }
        _ => pa.value,
    }
}

/// Bisection along the arc between `za` and `zb` on test function `n`,
/// each trial point corrected onto the branch by one continuation step.
fn bisect(
    prob: &ImpactCycleProblem,
    za: &DVector<f64>,
    zb: &DVector<f64>,
    n: usize,
    w: &DVector<f64>,
) -> Option<(f64, Vec<Complex64>)> {
    let (mut a, mut b) = (za.clone(), zb.clone());
    let mut ta = tests(&prob.point(&a).ok()?.multipliers)[n];
    let mut last = None;
    for _ in 0..60 {
        let ds = (&b - &a).component_div(w).norm() / 2.0;
        if ds < 1e-10 {
            break;
        }
        let dir = &b - &a;
        let steps = Steps {
            ds0: ds,
            ds_max: ds,
            points: 2,
            chord: None,
        };
        let zs = trace(prob, a.clone(), dir.clone(), dir, w, steps, &mut |_| true);
        let mid = zs.get(1)?.clone();
        let p = prob.point(&mid).ok()?;
        let tm = tests(&p.multipliers)[n];
        if tm.signum() == ta.signum() {
            a = mid;
            ta = tm;
        } else {
            b = mid;
        }
        last = Some((p.value, p.multipliers));
    }
    last
}
