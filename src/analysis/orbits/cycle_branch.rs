//! Branches of the cycles without impacts: the Filippov cycle
//! ([`CycleProblem`], section x1' = 0 rising) recorded for the one driver,
//! so it reports the same records, special points and ends as the
//! impacting orbits (`orbit --continue` without impacts, `study spectrum
//! --continue`). The onset of sticking is the grazing-sliding point where
//! the cycle's least y reaches 0; the power is 0 (no blows).

use nalgebra::DVector;

use super::problems::{cycle_scales, cycle_section, CycleProblem};
use super::shooting::{at_equilibrium, find_orbit, map_jacobian, PeriodicOrbit};
use crate::analysis::continuation::multipliers::multipliers_of;
use crate::analysis::continuation::{
    branch_steps, follow, lambda_scale, start_value, Branch, BranchPoint, BranchProblem, Legs,
    Steps,
};
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam, ParamName, Params, State};

impl BranchProblem for CycleProblem {
    fn point(&self, z: &DVector<f64>) -> Result<BranchPoint, AnalysisError> {
        // A failure the corrector recovered from is not why a leg ends.
        self.last_failure.take();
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
        let multipliers = multipliers_of(&dp);
        Ok(BranchPoint {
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
            segments: r.segments.clone(),
        })
    }
    fn z_of(&self, p: &BranchPoint) -> DVector<f64> {
        DVector::from_vec(vec![p.x0[0], p.x0[2], p.x0[3], p.value])
    }
    fn why_failed(&self) -> Option<(f64, String)> {
        self.last_failure.take()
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
) -> Result<Branch, AnalysisError> {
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
    let legs = Legs::both_ways(z0, w);
    follow(&prob, param.name(), legs, range, branch_steps(steps), opts)
}

/// Continues the cycle through `start` (period near `t_guess`) of `p` in
/// `param` one way (`dir` +1 or -1) for at most `steps` points, the range
/// unbounded (`study spectrum --continue`): the first step 0.05 and the
/// largest 0.2 of the scaled arclength, lambda scaled by its start value
/// (at least 0.05).
pub(crate) fn continue_cycle(
    p: &Params,
    param: ParamName,
    (start, t_guess): (State, f64),
    dir: f64,
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<Branch, AnalysisError> {
    p.validate()?;
    let lambda0 = param.get(p);
    let orbit = find_orbit(p, start, t_guess, opts)?;
    let prob = CycleProblem::new(p, param, opts.rtol, orbit.period);
    let x = orbit.x0;
    let z0 = DVector::from_vec(vec![x[0], x[2], x[3], lambda0]);
    let w = cycle_scales(&x, lambda0.abs().max(0.05));
    let d = DVector::from_vec(vec![0.0, 0.0, 0.0, dir.signum()]);
    let legs = Legs {
        z0,
        w,
        legs: vec![(d.clone(), d)],
    };
    let control = Steps {
        ds0: 0.05,
        ds_max: 0.2,
        points: steps,
        chord: None,
    };
    let unbounded = (f64::NEG_INFINITY, f64::INFINITY);
    let branch = follow(&prob, param.name(), legs, unbounded, control, opts)?;
    if branch.points.is_empty() {
        return Err(AnalysisError::NoConvergence {
            what: "cycle continuation",
            why: "the first point did not converge".into(),
        });
    }
    Ok(branch)
}
