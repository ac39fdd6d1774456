//! The one one-parameter driver: follows any [`BranchProblem`] over a
//! range, one leg per direction, each point recorded as it comes; the legs
//! joined into one arc, the special points located on it (see
//! [`super::specials`]) and why each leg ended.
//!
//! A leg stops where it leaves the range, where its steps are spent,
//! where the corrector fails with ever shorter steps, or where the family
//! ends (a graze turns a near miss into an impact, and the next point is
//! another orbit).

use nalgebra::DVector;

use super::branch::{Branch, BranchEnd, BranchPoint, SpecialKind, SpecialPoint};
use super::engine::{trace, Problem, Steps};
use super::specials::{graze, graze_ahead, locate_specials, same_family};
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam};

/// A cycle problem a branch follows: F(z) = 0 with z = (three section
/// coordinates, lambda), and the record of the orbit at a point.
pub(crate) trait BranchProblem: Problem {
    /// The orbit at z on the branch.
    fn point(&self, z: &DVector<f64>) -> Result<BranchPoint, AnalysisError>;
    /// The z of a recorded point (inverse of [`BranchProblem::point`]).
    fn z_of(&self, p: &BranchPoint) -> DVector<f64>;
    /// Why the corrector last failed and at which lambda, where the
    /// problem knows (what a leg that the corrector gave up on reports).
    fn why_failed(&self) -> Option<(f64, String)> {
        None
    }
}

/// The most points a branch takes each way (a budget, not a default):
/// the CLI's `--steps` and the app's branch view alike.
pub const MAX_BRANCH_STEPS: usize = 5000;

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
fn leg<P: BranchProblem>(
    prob: &P,
    start: &Legs,
    (fix, dir): &(DVector<f64>, DVector<f64>),
    (lo, hi): (f64, f64),
    control: Steps,
    opts: &AnalysisOptions,
) -> (Vec<(DVector<f64>, BranchPoint)>, BranchEnd) {
    let inside = |z: &DVector<f64>| (lo..=hi).contains(&z[3]);
    // A leg stops where the family ends (a graze turns a near miss into
    // an impact, and the next point is another orbit).
    let mut leg: Vec<(DVector<f64>, BranchPoint)> = Vec::new();
    let mut jumped: Option<DVector<f64>> = None;
    let mut failed: Option<String> = None;
    let (z0, w) = (&start.z0, &start.w);
    let zs = trace(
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
    // The watch sees the points after the start; the corrected start (the
    // first point `trace` returns) heads the leg, so that the legs meet
    // there and a leg's count is the trace's. Why the corrector last
    // failed is read first: recording a point forgets it.
    let failure = prob.why_failed();
    if let Some(z) = zs.first() {
        if let Ok(p) = prob.point(z) {
            leg.insert(0, (z.clone(), p));
        }
    }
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
                why: failure.map_or_else(
                    || "the corrector failed with ever shorter steps".into(),
                    |(_, why)| format!("the corrector failed: {why}"),
                ),
            },
        },
    };
    (leg, end)
}

/// The branch of `prob` from `start` over [lo, hi]: its legs joined into
/// one arc (two legs: from the first leg's end to the second's), the
/// special points located on it, and why each leg ended.
pub(crate) fn follow<P: BranchProblem>(
    prob: &P,
    param: &'static str,
    start: Legs,
    range: (f64, f64),
    control: Steps,
    opts: &AnalysisOptions,
) -> Result<Branch, AnalysisError> {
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
        specials.push(SpecialPoint {
            kind: SpecialKind::Grazing,
            value: *value,
            between: (at, at),
            multipliers: points
                .get(at)
                .map(|p| p.multipliers.clone())
                .unwrap_or_default(),
        });
    }
    Ok(Branch {
        param,
        points,
        specials,
        ends,
    })
}
