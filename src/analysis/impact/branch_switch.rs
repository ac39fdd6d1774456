//! Branch switching at a period doubling: the orbit of 2k impacts born
//! where a multiplier of the k-impact orbit passes -1.
//!
//! At the doubling the k-impact orbit, seen as a fixed point of the
//! 2k-impact map P^2, is a pitchfork: DP^2 - I has the null vectors of
//! both branches, the old one's tangent t1 and (e, 0), e the eigenvector of
//! DP for -1 (DP^2 e = e). The doubled branch leaves along (e, 0) made
//! orthogonal to t1 (in scaled coordinates), so its first point is
//! corrected on the plane a small distance along that direction, where
//! only the doubled branch crosses; it is then continued away from the
//! doubling with the shared driver, as AUTO and MatCont do.

use nalgebra::{DVector, Matrix3, Vector3};
use serde::Serialize;

use super::branch::{follow, CycleMap, ImpactBranch, ImpactBranchPoint, ImpactCycleProblem, Legs};
use super::branch_specials::{bisect, tests};
use crate::analysis::orbits::continuation::Problem;
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam};

/// How far from the doubling the doubled branch's first point lies, in the
/// scaled arclength (a twentieth of the range is 1 in lambda): the branch
/// grows like the square root of the distance in lambda, so this is small
/// enough for its period to differ from twice the old one's by O(1e-4).
const OFFSET: f64 = 0.01;

/// A branch continued from a period doubling of another.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SwitchedBranch {
    /// What it is and where it comes from.
    pub label: String,
    /// The parameter at the period doubling it starts from.
    pub from: f64,
    pub branch: ImpactBranch,
}

/// The doubled branch at every period doubling of `main` (a branch of
/// `k`-impact orbits of `machine`), each over [lo, hi] with at most
/// `steps` points, and a note for each doubling no branch could be
/// started from.
pub fn switch_at_doublings(
    machine: &Machine,
    main: &ImpactBranch,
    param: MachineParam,
    range: (f64, f64),
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<(Vec<SwitchedBranch>, Vec<String>), AnalysisError> {
    let mut out = Vec::new();
    let mut notes = Vec::new();
    let doublings = main
        .specials
        .iter()
        .filter(|s| s.kind == super::SpecialKind::PeriodDoubling);
    for s in doublings {
        opts.cancel.check()?;
        let (Some(a), Some(b)) = (main.points.get(s.between.0), main.points.get(s.between.1))
        else {
            continue;
        };
        if a.impacts == 0 {
            notes.push(format!(
                "--switch: the doubling at {} = {} is on the cycle without impacts; \
                 only impacting branches are switched",
                main.param, s.value
            ));
            continue;
        }
        let prob = ImpactCycleProblem {
            machine: *machine,
            param,
            k: a.impacts,
            rtol: opts.rtol,
        };
        let w = super::branch::impact_scales(&a.x0, range);
        match doubled(&prob, (&prob.z_of(a), &prob.z_of(b)), &w, range, steps, opts) {
            Ok((from, branch)) => out.push(SwitchedBranch {
                label: format!(
                    "period-doubled: {} impacts per period, from the period doubling at {} = {from}",
                    2 * a.impacts,
                    main.param
                ),
                from,
                branch,
            }),
            Err(why) => notes.push(format!(
                "--switch: no doubled branch from the doubling at {} = {}: {why}",
                main.param, s.value
            )),
        }
    }
    Ok((out, notes))
}

/// The doubling located between `za` and `zb` of `prob`'s branch, and the
/// doubled branch continued from it.
fn doubled(
    prob: &ImpactCycleProblem,
    (za, zb): (&DVector<f64>, &DVector<f64>),
    w: &DVector<f64>,
    range: (f64, f64),
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<(f64, ImpactBranch), String> {
    let pd = |p: &ImpactBranchPoint| tests(&p.multipliers)[1];
    let (z, _) = bisect(prob, za, zb, &pd, w).ok_or("its bisection failed")?;
    let (_, dp) = prob.residual(&z, z[3]).map_err(|e| e.to_string())?;
    let dp = dp.ok_or("no Jacobian there")?;
    let e = null_vector(&(dp + Matrix3::identity()));
    // The old branch's tangent (du/dlambda, 1): DP - I is regular at -1.
    let (_, j) = prob.eval(&z).map_err(|e| e.to_string())?;
    let a = Matrix3::from_fn(|r, c| j[(r, c)]);
    let f = Vector3::new(j[(0, 3)], j[(1, 3)], j[(2, 3)]);
    let du = a
        .lu()
        .solve(&(-f))
        .ok_or("singular DP - I at the doubling")?;
    let s1 = DVector::from_vec(vec![du[0], du[1], du[2], 1.0]).component_div(w);
    let s2 = DVector::from_vec(vec![e[0], e[1], e[2], 0.0]).component_div(w);
    let s2 = (&s2 - &s1 * (s2.dot(&s1) / s1.dot(&s1))).normalize();
    let t2 = s2.component_mul(w);
    let double = ImpactCycleProblem {
        k: 2 * prob.k,
        ..*prob
    };
    let legs = Legs {
        z0: &z + &t2 * OFFSET,
        w: w.clone(),
        legs: vec![(t2.clone(), t2)],
    };
    let branch =
        follow(&double, prob.param, legs, range, steps, opts).map_err(|e| e.to_string())?;
    let first = branch
        .points
        .first()
        .ok_or("the first point of the doubled branch did not converge")?;
    // Landing back on the k-impact orbit: P(u) = u there.
    let (back, _) = prob
        .residual(&prob.z_of(first), first.value)
        .map_err(|e| e.to_string())?;
    let moved = back.component_div(&w.rows(0, 3).into_owned()).norm();
    if moved < 0.1 * OFFSET {
        return Err(format!(
            "the corrector fell back on the {}-impact orbit",
            prob.k
        ));
    }
    Ok((z[3], branch))
}

/// The unit vector `m` maps nearest to 0 (its smallest singular value's).
fn null_vector(m: &Matrix3<f64>) -> Vector3<f64> {
    let svd = m.svd(false, true);
    let i = svd.singular_values.imin();
    svd.v_t
        .map(|vt| vt.row(i).transpose().into_owned())
        .unwrap_or_else(Vector3::x)
}
