//! Branches of the cycles without impacts: the Filippov cycle of
//! `study spectrum --continue` ([`CycleProblem`], section x1' = 0 rising)
//! followed by the same driver as the impacting orbits, so both report
//! the same records, special points and ends. The onset of sticking is the
//! grazing-sliding point where the cycle's least y reaches 0; the power is
//! 0 (no blows).

use nalgebra::DVector;

use super::branch::{
    follow, lambda_scale, start_value, CycleMap, ImpactBranch, ImpactBranchPoint, Legs,
};
use crate::analysis::orbits::continuation::{cycle_scales, cycle_section, CycleProblem};
use crate::analysis::orbits::shooting::{at_equilibrium, map_jacobian, sort_by_modulus};
use crate::analysis::{AnalysisError, AnalysisOptions, PeriodicOrbit};
use crate::model::{Machine, MachineParam};

impl CycleMap for CycleProblem {
    fn point(&self, z: &DVector<f64>) -> Result<ImpactBranchPoint, AnalysisError> {
        if at_equilibrium(&self.params_at(z[3])?, &cycle_section(z)) {
            return Err(AnalysisError::NotFound(
                "the cycle shrank onto the equilibrium (a Hopf point): no cycle beyond".into(),
            ));
        }
        let (q, r) = self.returned(z)?;
        self.t_guess.set(r.t);
        let dp = map_jacobian(&q, &r);
        if dp.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::NotFound(
                "the return map's Jacobian is not finite".into(),
            ));
        }
        let mut multipliers: Vec<_> = dp.complex_eigenvalues().iter().copied().collect();
        sort_by_modulus(&mut multipliers);
        Ok(ImpactBranchPoint {
            value: z[3],
            x0: cycle_section(z),
            period: r.t,
            impacts: 0,
            impact_velocities: Vec::new(),
            stable: multipliers.iter().all(|m| m.norm() < 1.0),
            multipliers,
            delivered_power: 0.0,
            near_miss: f64::INFINITY,
            min_y: r.min_y.max(0.0),
        })
    }
    fn z_of(&self, p: &ImpactBranchPoint) -> DVector<f64> {
        DVector::from_vec(vec![p.x0[0], p.x0[2], p.x0[3], p.value])
    }
}

/// Continues the cycle `start` of the machine without impacts in `param`
/// (a physical parameter) over [lo, hi] both ways from the machine's
/// value, with at most `steps` points per leg.
pub fn continue_slip_cycle(
    machine: &Machine,
    start: &PeriodicOrbit,
    param: MachineParam,
    range: (f64, f64),
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<ImpactBranch, AnalysisError> {
    let MachineParam::Physical(name) = param else {
        return Err(AnalysisError::Setting {
            name: "continue",
            why: format!(
                "`{}` is the impact law's: the cycle without impacts does not depend on it",
                param.name()
            ),
        });
    };
    let lambda0 = start_value(machine, param, range)?;
    let prob = CycleProblem::new(&machine.params, name, opts.rtol, start.period);
    let x = start.x0;
    let z0 = DVector::from_vec(vec![x[0], x[2], x[3], lambda0]);
    let w = cycle_scales(&x, lambda_scale(range));
    follow(&prob, param, Legs::both_ways(z0, w), range, steps, opts)
}
