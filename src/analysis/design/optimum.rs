//! `stickslip optimize`: the largest delivered power on a stable attractor
//! over a box of machine parameters, and its margins.
//!
//! The merit at a point is [`merit_at`] from the stuck start (where two
//! attractors coexist there, the stronger stable one). A point is feasible
//! when its attractor is stable (a stable impacting orbit or a
//! chatter-contact cycle: chaotic, quasi-periodic and transient motion is
//! not an operating point) and delivers blows. [`maximize`] finds the best;
//! [`margins`] then continues the optimum's orbit in each varied parameter
//! and names the nearest fold, grazing, stick onset (or other special
//! point) on each side, and [`basins`] from seeded starts around the
//! equilibrium says whether another attractor coexists there.

use serde::Serialize;

use super::margins::{margins, Margin};
use super::merit::{merit_at, Merit};
use super::optimize::{maximize, SearchOptions};
use crate::analysis::{
    basins, cell_basin_spec, impact_regime, AnalysisError, AnalysisOptions, BasinReport,
    ImpactRegime,
};
use crate::model::{Machine, MachineParam};

/// The optimum and what it took.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PowerOptimum {
    /// The varied parameters' names, in the order of `at`.
    pub vary: Vec<&'static str>,
    pub at: Vec<f64>,
    /// The attractor there.
    pub merit: Merit,
    /// Evaluations of the merit (each a run to the attractor).
    pub evaluations: usize,
    /// Feasible points among the first scan's.
    pub feasible_in_scan: usize,
    /// The search's last step in each parameter: the optimum lies within
    /// it of `at` when `converged`.
    pub last_step: Vec<f64>,
    pub converged: bool,
    /// The nearest limits on each side in each parameter, when the
    /// optimum is a periodic impacting orbit (its branch exists).
    pub margins: Vec<Margin>,
    /// Why there are no margins, when there are none.
    pub margin_note: Option<String>,
    /// The attractors seeded starts around the equilibrium reach at the
    /// optimum (none asked: `None`): more than one means the operating
    /// point has a rival, and the basin fraction says how likely a start-up
    /// lands on it.
    pub basins: Option<BasinReport>,
}

/// `machine` with each varied parameter at its value in `at`.
fn at_point(
    machine: &Machine,
    vary: &[(MachineParam, f64, f64)],
    at: &[f64],
) -> Result<Machine, AnalysisError> {
    vary.iter()
        .zip(at)
        .try_fold(*machine, |m, (&(param, _, _), &x)| {
            param.with(&m, x).map_err(|e| AnalysisError::Setting {
                name: "within",
                why: format!("{} = {x}: {e}", param.name()),
            })
        })
}

/// The stronger stable, blow-delivering attractor at `machine`, if any.
fn best_stable(machine: &Machine, opts: &AnalysisOptions) -> Result<Option<Merit>, AnalysisError> {
    Ok(merit_at(machine, None, opts)?
        .into_iter()
        .filter(|m| m.stable && m.delivered_power > 0.0)
        .max_by(|a, b| a.delivered_power.total_cmp(&b.delivered_power)))
}

/// The largest delivered power over the box `vary` (parameter, lo, hi),
/// starting from `machine` for the parameters not varied; `starts` seeded
/// starts (0: none) look for a coexisting attractor at the optimum.
pub fn optimize_power(
    machine: &Machine,
    vary: &[(MachineParam, f64, f64)],
    search: &SearchOptions,
    starts: usize,
    opts: &AnalysisOptions,
) -> Result<PowerOptimum, AnalysisError> {
    if machine.impact.is_none() {
        return Err(AnalysisError::Setting {
            name: "impact-gap",
            why: "the delivered power needs impacts on".into(),
        });
    }
    let bounds: Vec<(f64, f64)> = vary.iter().map(|&(_, lo, hi)| (lo, hi)).collect();
    let found = maximize(&bounds, search, |at| {
        let m = at_point(machine, vary, at)?;
        Ok(best_stable(&m, opts)?.map(|merit| (merit.delivered_power, merit)))
    })?;
    let best = at_point(machine, vary, &found.best.at)?;
    let law = best.impact.ok_or_else(|| AnalysisError::Setting {
        name: "impact-gap",
        why: "the delivered power needs impacts on".into(),
    })?;
    let (margins, margin_note) = match impact_regime(&best.params, &law, opts)? {
        ImpactRegime::Periodic { orbit, .. } => (margins(&best, &orbit, vary, opts)?, None),
        other => (
            Vec::new(),
            Some(format!(
                "the optimum is {}: no orbit branch to measure margins on",
                other.label()
            )),
        ),
    };
    let basins = match starts {
        0 => None,
        k => {
            // The optimum's basins count nothing in the caller's progress.
            let quiet = AnalysisOptions {
                cancel: opts.cancel.quiet(),
                ..opts.clone()
            };
            Some(basins(&best, &cell_basin_spec(k, true), &quiet)?.0)
        }
    };
    Ok(PowerOptimum {
        vary: vary.iter().map(|(p, _, _)| p.name()).collect(),
        at: found.best.at,
        merit: found.best.detail,
        evaluations: found.evaluations,
        feasible_in_scan: found.feasible_in_scan,
        last_step: found.last_step,
        converged: found.converged,
        margins,
        margin_note,
        basins,
    })
}
