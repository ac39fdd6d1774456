//! Which orbit a branch starts from: the one the machine settles to from
//! its stuck start (impacting with an impact law, else the cycle without
//! impacts), refused, saying what the attractor is, when it is no stable
//! orbit. One decision for `orbit --continue` and the app's branch view.

use super::areas::{attractor_orbit_for, cycle_regime};
use crate::analysis::continuation::Branch;
use crate::analysis::impact::attractor::{impact_regime, ImpactRegime};
use crate::analysis::impact::branch::continue_impact_orbit;
use crate::analysis::impact::orbit::ImpactOrbit;
use crate::analysis::orbits::{continue_slip_cycle, PeriodicOrbit};
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam};

/// The orbit a branch starts from.
#[derive(Debug, Clone)]
pub enum BranchStart {
    Impacting(Box<ImpactOrbit>),
    /// The stable cycle without impacts.
    Cycle(Box<PeriodicOrbit>),
}

/// The orbit `machine` settles to, to start a branch from (`opts` with
/// the machine's impact law, if any).
pub fn branch_start(
    machine: &Machine,
    opts: &AnalysisOptions,
) -> Result<BranchStart, AnalysisError> {
    if let Some(law) = machine.impact {
        return match impact_regime(&machine.params, &law, opts)? {
            ImpactRegime::Periodic { orbit, .. } => Ok(BranchStart::Impacting(orbit)),
            other => Err(AnalysisError::NotFound(format!(
                "the machine settles to no stable impacting orbit here ({}), so there is \
                 none to continue",
                other.label()
            ))),
        };
    }
    match attractor_orbit_for(&machine.params, opts) {
        Ok(o) if o.stable => Ok(BranchStart::Cycle(Box::new(o))),
        Ok(o) => Err(AnalysisError::NotFound(format!(
            "the cycle found here is unstable (largest multiplier modulus {:.4}), so there is \
             no stable cycle to continue",
            o.map_multipliers.first().map_or(f64::NAN, |m| m.norm())
        ))),
        Err(AnalysisError::NotFound(why)) => Err(AnalysisError::NotFound(format!(
            "no stable cycle to continue here: {why}"
        ))),
        Err(e) => Err(e),
    }
}

impl BranchStart {
    /// The orbit in words ("1 impacts per period, period 0.52 s").
    pub fn describe(&self) -> String {
        match self {
            BranchStart::Impacting(o) => {
                format!("{} impacts per period, period {:.6} s", o.impacts, o.period)
            }
            BranchStart::Cycle(o) => {
                let (_, kind) = cycle_regime(o);
                format!("a {kind} without impacts, period {:.6} s", o.period)
            }
        }
    }

    /// The branch from this orbit in `param` over `range`, at most `steps`
    /// points each way.
    pub fn follow(
        &self,
        machine: &Machine,
        param: MachineParam,
        range: (f64, f64),
        steps: usize,
        opts: &AnalysisOptions,
    ) -> Result<Branch, AnalysisError> {
        match self {
            BranchStart::Impacting(o) => {
                continue_impact_orbit(machine, o, param, range, steps, opts)
            }
            BranchStart::Cycle(o) => continue_slip_cycle(machine, o, param, range, steps, opts),
        }
    }
}
