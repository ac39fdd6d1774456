//! Branch switching at the period doublings of an impacting branch: the
//! orbit of 2k impacts born where a multiplier of the k-impact orbit
//! passes -1, started and continued by the one driver
//! ([`crate::analysis::continuation`]'s `switch`).

use serde::Serialize;

use super::branch::ImpactCycleProblem;
use crate::analysis::continuation::switch::doubled_branch;
use crate::analysis::continuation::{branch_steps, Branch, BranchProblem, SpecialKind};
use crate::analysis::{AnalysisError, AnalysisOptions};
use crate::model::{Machine, MachineParam};

/// A branch continued from a period doubling of another.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SwitchedBranch {
    /// What it is and where it comes from.
    pub label: String,
    /// The parameter at the period doubling it starts from.
    pub from: f64,
    pub branch: Branch,
}

/// The doubled branch at every period doubling of `main` (a branch of
/// `k`-impact orbits of `machine`), each over [lo, hi] with at most
/// `steps` points, and a note for each doubling no branch could be
/// started from.
pub fn switch_at_doublings(
    machine: &Machine,
    main: &Branch,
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
        .filter(|s| s.kind == SpecialKind::PeriodDoubling);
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
        let between = (&prob.z_of(a), &prob.z_of(b));
        let control = branch_steps(steps);
        match doubled_branch(&prob, main.param, between, &w, range, control, opts) {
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
