//! The augmented shooting systems of the impacting orbits' curves in a
//! plane of two machine parameters (a, b): (v, mu) for the map, any two
//! of v, mu, beta, gamma, c2, vcr, gap, restitution for a design map.
//!
//! Unknowns z = (u, a, b), u = (x1, x1', x2') just before an impact
//! (x2 = x1 + delta); P is the k-impact map (see the impact module's
//! orbit shooting) and DP its saltation-corrected Jacobian. Each curve is
//!
//! ```text
//! F(z) = (P(u; a, b) - u, c(z)) = 0,   4 equations in 5 unknowns,
//! ```
//!
//! with the defining condition c:
//!
//! * fold: det(DP - I) = prod (m_i - 1). At a generic fold DP - I has a
//!   one-dimensional kernel, the parameter columns dP/d(v, mu) leave its
//!   range (a turning point) and c has a nonzero derivative along the
//!   kernel (the quadratic fold coefficient), so DF has full rank 4;
//! * period doubling: det(DP + I) = prod (m_i + 1). DP - I stays regular
//!   (no multiplier at +1) and c has a simple zero where a multiplier
//!   crosses -1 with nonzero speed (the transversality of the flip);
//! * Neimark-Sacker: det(adj(DP) - I). The adjugate's eigenvalues are the
//!   products m_i m_j (i < j) of pairs (det DP / m_k), so c = prod over
//!   the pairs of (m_i m_j - 1): a polynomial in DP's entries (smooth
//!   where the eigenvalues are not), zero where a complex pair has
//!   |m|^2 = 1, simple where |m| crosses 1 with nonzero speed. (It also
//!   vanishes at a neutral saddle, m_i m_j = 1 with both real; the curve
//!   is kept only where its seed was a complex pair on the circle.)
//! * grazing of a new impact: g_min / delta, the least gap at the near
//!   miss, on the map extended through the graze (see
//!   [`super::graze_return`]): a simple zero where the near miss moves
//!   through the gap with nonzero speed.
//!
//! The orbit block of DF is DP - I; the condition's row and the parameter
//! columns are forward differences ([`section_jacobian`]). The test
//! functions are those the one-parameter branches bisect (the same signs:
//! a complex pair adds the positive factor |m - 1|^2 or |m + 1|^2), so a
//! curve point and the branch's special point agree to the tolerances.

use nalgebra::{DMatrix, DVector, Matrix3};

use crate::model::{Machine, MachineParam, Params};
use crate::sim::effects::ImpactLaw;

use super::graze_return::graze_return;
use crate::analysis::continuation::multipliers::{
    multipliers_of, pair_on_circle as on_circle, tests,
};
use crate::analysis::continuation::{section_jacobian, Problem};
use crate::analysis::impact::orbit::{map_jacobian, on_section, watched_return};
use crate::analysis::AnalysisError;

/// Which special point a curve follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Condition {
    Fold,
    PeriodDoubling,
    NeimarkSacker,
    Grazing,
}

/// The multiplier condition's value at DP (None for the grazing, which
/// is not one): the one set of test functions.
pub(crate) fn multiplier_test(c: Condition, dp: &Matrix3<f64>) -> Option<f64> {
    let t = tests(&multipliers_of(dp));
    match c {
        Condition::Fold => Some(t[0]),
        Condition::PeriodDoubling => Some(t[1]),
        Condition::NeimarkSacker => Some(t[2]),
        Condition::Grazing => None,
    }
}

/// Whether DP has a complex pair on the unit circle (to 1e-3): the
/// Neimark-Sacker test's zeros that are the bifurcation, not a neutral
/// saddle (two real multipliers of product 1).
pub(crate) fn pair_on_circle(dp: &Matrix3<f64>) -> bool {
    on_circle(&multipliers_of(dp), 1e-6, 1e-3)
}

/// F(z) = (P(u) - u, condition) for one of the curves.
pub(crate) struct ImpactCurveProblem {
    /// The machine the plane's two parameters are set in (impacts on).
    pub base: Machine,
    /// The plane's parameters: z[3] sets the first, z[4] the second.
    pub axes: [MachineParam; 2],
    /// Impacts per period.
    pub k: usize,
    /// For the grazing: which maximum of x2 - x1 after the section's
    /// impact is the near miss (1, 2, ...).
    pub nth: usize,
    pub rtol: f64,
    pub condition: Condition,
}

impl ImpactCurveProblem {
    /// The parameters and the impact law at z (validated; every axis
    /// stays positive, as the scan's parameters do).
    pub(crate) fn machine(&self, z: &DVector<f64>) -> Result<(Params, ImpactLaw), AnalysisError> {
        if !(z[3] > 0.0 && z[4] > 0.0) {
            return Err(AnalysisError::NotFound(format!(
                "{} and {} must stay positive",
                self.axes[0].name(),
                self.axes[1].name()
            )));
        }
        let m = self.axes[0].with(&self.axes[1].with(&self.base, z[4])?, z[3])?;
        let law = m.impact.ok_or_else(|| AnalysisError::Setting {
            name: "impact-gap",
            why: "the impacting curves need impacts on".into(),
        })?;
        Ok((m.params, law))
    }

    /// F at z and the map's Jacobian there.
    pub(crate) fn f(
        &self,
        z: &DVector<f64>,
    ) -> Result<(DVector<f64>, Matrix3<f64>), AnalysisError> {
        let (q, law) = self.machine(z)?;
        let u = [z[0], z[1], z[2]];
        let (x, dp, c) = match self.condition {
            Condition::Grazing => {
                let r = graze_return(&q, &law, u, (self.k, self.nth), self.rtol)?;
                (r.x, r.dp, r.near_miss / law.gap)
            }
            c => {
                let x0 = on_section(&law, u);
                let r = watched_return(&q, &law, x0, self.k, self.rtol, None)?;
                let dp = map_jacobian(&q, &law, &r);
                (r.x, dp, multiplier_test(c, &dp).unwrap_or(f64::NAN))
            }
        };
        if dp.iter().chain([&c]).any(|v| !v.is_finite()) {
            return Err(AnalysisError::NotFound(
                "non-finite monodromy (a graze on the orbit)".into(),
            ));
        }
        let f = DVector::from_vec(vec![x[0] - u[0], x[1] - u[1], x[3] - u[2], c]);
        Ok((f, dp))
    }
}

impl Problem for ImpactCurveProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, dp) = self.f(z)?;
        let j = section_jacobian(&dp, &f, z, |_, zh| Ok(self.f(zh)?.0))?;
        Ok((f, j))
    }
}
