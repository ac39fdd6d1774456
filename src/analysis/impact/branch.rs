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
//! grazing, where a new impact is born (the near miss moves linearly in
//! the parameter there, so the last two points of the family place it by
//! linear extrapolation); the least y = x1' + v reaching 0 is the onset of
//! sticking, bisected on whether the orbit sticks.
//!
//! The driver ([`follow`]) takes any [`CycleMap`]: the impact map here, the
//! Filippov return map of the cycles without impacts (`branch_smooth`),
//! the doubled map after a period doubling (`branch_switch`).

use nalgebra::{DMatrix, DVector, Matrix3};
use num_complex::Complex64;
use serde::Serialize;

use super::branch_specials::{graze, graze_ahead, locate_specials, same_family};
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
    /// The short tag beside a special point on a branch plot (the PNG's
    /// and the app's).
    pub fn tag(self) -> &'static str {
        match self {
            SpecialKind::Fold => "F",
            SpecialKind::PeriodDoubling => "PD",
            SpecialKind::NeimarkSacker => "NS",
            SpecialKind::Grazing => "G",
            SpecialKind::StickOnset => "S",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            SpecialKind::Fold => "fold",
            SpecialKind::PeriodDoubling => "period doubling",
            SpecialKind::NeimarkSacker => "Neimark-Sacker",
            SpecialKind::Grazing => "grazing",
            SpecialKind::StickOnset => "stick onset (grazing-sliding)",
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
pub(crate) struct ImpactCycleProblem {
    pub machine: Machine,
    pub param: MachineParam,
    /// Impacts per period.
    pub k: usize,
    pub rtol: f64,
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
    pub(crate) fn residual(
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
    fn record(&self, z: &DVector<f64>) -> Result<ImpactBranchPoint, AnalysisError> {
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

/// A cycle problem a branch follows: F(z) = 0 with z = (three section
/// coordinates, lambda), and the record of the orbit at a point.
pub(crate) trait CycleMap: Problem {
    /// The orbit at z on the branch.
    fn point(&self, z: &DVector<f64>) -> Result<ImpactBranchPoint, AnalysisError>;
    /// The z of a recorded point (inverse of [`CycleMap::point`]).
    fn z_of(&self, p: &ImpactBranchPoint) -> DVector<f64>;
}

impl CycleMap for ImpactCycleProblem {
    fn point(&self, z: &DVector<f64>) -> Result<ImpactBranchPoint, AnalysisError> {
        self.record(z)
    }
    fn z_of(&self, p: &ImpactBranchPoint) -> DVector<f64> {
        DVector::from_vec(vec![p.x0[0], p.x0[1], p.x0[3], p.value])
    }
}

/// Where a branch starts and how it goes: from `z0`, one leg per
/// (fix, dir) pair (see [`trace`]); two legs are joined into one arc.
pub(crate) struct Legs {
    pub z0: DVector<f64>,
    /// Scales of z's components (the arclength is measured in z / w).
    pub w: DVector<f64>,
    pub legs: Vec<(DVector<f64>, DVector<f64>)>,
}

impl Legs {
    /// Both ways in lambda from `z0`.
    pub fn both_ways(z0: DVector<f64>, w: DVector<f64>) -> Self {
        let along = |d: f64| DVector::from_vec(vec![0.0, 0.0, 0.0, d]);
        let legs = vec![(along(-1.0), along(-1.0)), (along(1.0), along(1.0))];
        Legs { z0, w, legs }
    }
}

/// The step control of every branch: the first and largest steps in the
/// scaled arclength (lambda scaled by a twentieth of its range).
pub(crate) fn branch_steps(points: usize) -> Steps {
    Steps {
        ds0: 0.1,
        ds_max: 0.5,
        points: points.max(2),
        chord: None,
    }
}

/// The scale of lambda over the range [lo, hi].
pub(crate) fn lambda_scale((lo, hi): (f64, f64)) -> f64 {
    (hi - lo) / 20.0
}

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
    let lambda0 = start_value(machine, param, (lo, hi))?;
    let prob = ImpactCycleProblem {
        machine: *machine,
        param,
        k: start.impacts,
        rtol: opts.rtol,
    };
    let x = start.x0;
    let z0 = DVector::from_vec(vec![x[0], x[1], x[3], lambda0]);
    let w = impact_scales(&x, (lo, hi));
    follow(&prob, param, Legs::both_ways(z0, w), (lo, hi), steps, opts)
}

/// Scales of the impact section's coordinates and lambda.
pub(crate) fn impact_scales(x: &State, range: (f64, f64)) -> DVector<f64> {
    DVector::from_vec(vec![
        x[0].abs().max(1e-3),
        x[1].abs().max(1e-2),
        x[3].abs().max(1e-2),
        lambda_scale(range),
    ])
}

/// The machine's value of `param`, refused unless inside [lo, hi] with
/// lo < hi.
pub(crate) fn start_value(
    machine: &Machine,
    param: MachineParam,
    (lo, hi): (f64, f64),
) -> Result<f64, AnalysisError> {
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
    Ok(lambda0)
}

/// One leg traced from `z0`: its points (each watched as it comes), and
/// why it ended.
fn leg<P: CycleMap>(
    prob: &P,
    start: &Legs,
    (fix, dir): &(DVector<f64>, DVector<f64>),
    (lo, hi): (f64, f64),
    control: Steps,
    opts: &AnalysisOptions,
) -> (Vec<(DVector<f64>, ImpactBranchPoint)>, BranchEnd) {
    let inside = |z: &DVector<f64>| (lo..=hi).contains(&z[3]);
    // A leg stops where the family ends (a graze turns a near miss into
    // an impact, and the next point is another orbit).
    let mut leg: Vec<(DVector<f64>, ImpactBranchPoint)> = Vec::new();
    let mut jumped: Option<DVector<f64>> = None;
    let mut failed: Option<String> = None;
    let (z0, w) = (&start.z0, &start.w);
    trace(
        prob,
        z0.clone(),
        fix.clone(),
        dir.clone(),
        w,
        control,
        &mut |z| {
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
        },
    );
    let last = leg.last().map(|(z, _)| z[3]);
    let end = match (last, jumped, failed) {
        (None, _, why) => BranchEnd::Vanished {
            value: z0[3],
            why: why.unwrap_or_else(|| "the start did not converge".into()),
        },
        (Some(_), Some(zb), _) => BranchEnd::Grazed {
            value: graze(prob, &leg, &zb, w),
        },
        (Some(v), None, Some(why)) => BranchEnd::Vanished { value: v, why },
        (Some(v), None, None) if !(lo..=hi).contains(&v) => BranchEnd::LeftRange { value: v },
        (Some(v), None, None) if leg.len() >= control.points => BranchEnd::Budget { value: v },
        (Some(v), None, None) => match graze_ahead(&leg) {
            Some(value) => BranchEnd::Grazed { value },
            None => BranchEnd::Vanished {
                value: v,
                why: "the corrector failed with ever shorter steps".into(),
            },
        },
    };
    (leg, end)
}

/// The branch of `prob` from `start` over [lo, hi]: its legs joined into
/// one arc (two legs: from the first leg's end to the second's), the
/// special points located on it, and why each leg ended.
pub(crate) fn follow<P: CycleMap>(
    prob: &P,
    param: MachineParam,
    start: Legs,
    range: (f64, f64),
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<ImpactBranch, AnalysisError> {
    let control = branch_steps(steps);
    let mut legs = Vec::new();
    let mut ends = Vec::new();
    for fd in &start.legs {
        opts.cancel.check()?;
        let (l, end) = leg(prob, &start, fd, range, control, opts);
        opts.cancel.check()?;
        legs.push(l);
        ends.push(end);
    }
    let joined = legs.len() == 2;
    let mut legs = legs.into_iter();
    let first: Vec<_> = legs.next().unwrap_or_default();
    let (arc, points): (Vec<_>, Vec<_>) = if joined {
        first
            .into_iter()
            .rev()
            .chain(legs.next().unwrap_or_default().into_iter().skip(1))
            .unzip()
    } else {
        first.into_iter().unzip()
    };
    let mut specials = locate_specials(prob, &arc, &points, &start.w, opts)?;
    let last = points.len().saturating_sub(1);
    for (n, end) in ends.iter().enumerate() {
        let BranchEnd::Grazed { value } = end else {
            continue;
        };
        // A joined arc's first leg ends at its first point.
        let at = if joined && n == 0 { 0 } else { last };
        specials.push(ImpactSpecialPoint {
            kind: SpecialKind::Grazing,
            value: *value,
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
