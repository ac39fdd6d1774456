//! Branch switching at a period doubling: the orbit of twice the period
//! born where a multiplier passes -1.
//!
//! At the doubling the orbit, seen as a fixed point of the doubled map
//! P^2, is a pitchfork: DP^2 - I has the null vectors of both branches,
//! the old one's tangent t1 and (e, 0), e the eigenvector of DP for -1
//! (DP^2 e = e). The doubled branch leaves along (e, 0) made orthogonal to
//! t1 (in scaled coordinates), so its first point is corrected on the
//! plane a small distance along that direction, where only the doubled
//! branch crosses; it is then continued away from the doubling with the
//! one driver, as AUTO and MatCont do.

use nalgebra::{DVector, Matrix3, Vector3};

use super::branch::{Branch, BranchPoint};
use super::driver::{follow, BranchProblem, Legs};
use super::engine::Steps;
use super::multipliers::tests;
use super::specials::bisect;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// How far from the doubling the doubled branch's first point lies, in the
/// scaled arclength (a twentieth of the range is 1 in lambda): the branch
/// grows like the square root of the distance in lambda, so this is small
/// enough for its period to differ from twice the old one's by O(1e-4).
const OFFSET: f64 = 0.01;

/// A branch problem whose period can be doubled.
pub(crate) trait Doubling: BranchProblem + Sized {
    /// P(u) - u and DP at z.
    fn map_at(&self, z: &DVector<f64>) -> Result<(Vector3<f64>, Matrix3<f64>), AnalysisError>;
    /// The same orbits seen through the doubled map P^2.
    fn doubled(&self) -> Self;
    /// What its orbit is, for a note ("the 1-impact orbit").
    fn orbit_name(&self) -> String;
}

/// The doubling located between `za` and `zb` of `prob`'s branch, and the
/// doubled branch continued from it over `range`.
pub(crate) fn doubled_branch<P: Doubling>(
    prob: &P,
    param: &'static str,
    (za, zb): (&DVector<f64>, &DVector<f64>),
    w: &DVector<f64>,
    range: (f64, f64),
    control: Steps,
    opts: &AnalysisOptions,
) -> Result<(f64, Branch), String> {
    let pd = |p: &BranchPoint| tests(&p.multipliers)[1];
    let (z, _) = bisect(prob, za, zb, &pd, w).ok_or("its bisection failed")?;
    let (_, dp) = prob.map_at(&z).map_err(|e| e.to_string())?;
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
    let double = prob.doubled();
    let legs = Legs {
        z0: &z + &t2 * OFFSET,
        w: w.clone(),
        legs: vec![(t2.clone(), t2)],
    };
    let branch = follow(&double, param, legs, range, control, opts).map_err(|e| e.to_string())?;
    let first = branch
        .points
        .first()
        .ok_or("the first point of the doubled branch did not converge")?;
    // Landing back on the old orbit: P(u) = u there.
    let (back, _) = prob.map_at(&prob.z_of(first)).map_err(|e| e.to_string())?;
    let moved = back.component_div(&w.rows(0, 3).into_owned()).norm();
    if moved < 0.1 * OFFSET {
        return Err(format!(
            "the corrector fell back on the {}",
            prob.orbit_name()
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
