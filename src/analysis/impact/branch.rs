//! Branches of impacting orbits continued in one parameter: the problem
//! the one driver ([`crate::analysis::continuation`]) follows.
//!
//! The orbit is a fixed point of the impact map P (see [`super::orbit`]):
//! u = (x1, x1', x2') just before the first of its k impacts. The driver
//! follows F(u, lambda) = P(u, lambda) - u = 0, with DF = [DP - I |
//! dP/dlambda]: DP from the saltation-corrected monodromy, dP/dlambda by a
//! forward difference; each point is recorded with its multipliers, its
//! blows, its least near miss and its least y (what the special points
//! are read off).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::orbit::{map_jacobian, on_section, watched_return, ImpactOrbit};
use crate::analysis::continuation::multipliers::multipliers_of;
use crate::analysis::continuation::switch::Doubling;
use crate::analysis::continuation::{
    branch_steps, follow, lambda_scale, start_value, Branch, BranchPoint, BranchProblem, Legs,
    Problem,
};
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam, State};
use crate::sim::effects::ImpactLaw;

/// Samples per fastest period when watching for grazing and sticking.
const WATCH_PER_PERIOD: f64 = 400.0;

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
        let law = m.impact.ok_or_else(|| AnalysisError::Setting {
            name: "impact-gap",
            why: "impacting orbits need impacts on".into(),
        })?;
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
    fn record(&self, z: &DVector<f64>) -> Result<BranchPoint, AnalysisError> {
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
        let multipliers = multipliers_of(&dp);
        let reduced = m.params.m1 * m.params.m2 / (m.params.m1 + m.params.m2);
        let velocities: Vec<f64> = r.seen.velocities.iter().take(self.k).copied().collect();
        let power = velocities
            .iter()
            .map(|w| 0.5 * reduced * w * w)
            .sum::<f64>()
            / r.t;
        Ok(BranchPoint {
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
            segments: Vec::new(),
        })
    }
}

impl BranchProblem for ImpactCycleProblem {
    fn point(&self, z: &DVector<f64>) -> Result<BranchPoint, AnalysisError> {
        self.record(z)
    }
    fn z_of(&self, p: &BranchPoint) -> DVector<f64> {
        DVector::from_vec(vec![p.x0[0], p.x0[1], p.x0[3], p.value])
    }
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
) -> Result<Branch, AnalysisError> {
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
    let legs = Legs::both_ways(z0, w);
    follow(
        &prob,
        param.name(),
        legs,
        (lo, hi),
        branch_steps(steps),
        opts,
    )
}

impl Doubling for ImpactCycleProblem {
    fn map_at(&self, z: &DVector<f64>) -> Result<(Vector3<f64>, Matrix3<f64>), AnalysisError> {
        let (f, dp) = self.residual(z, z[3])?;
        Ok((f, dp.unwrap_or_else(Matrix3::identity)))
    }
    fn doubled(&self) -> Self {
        ImpactCycleProblem {
            k: 2 * self.k,
            ..*self
        }
    }
    fn orbit_name(&self) -> String {
        format!("{}-impact orbit", self.k)
    }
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
