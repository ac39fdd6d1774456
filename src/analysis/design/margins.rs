//! How far an operating point is from where its orbit changes: the nearest
//! fold, period doubling, Neimark-Sacker point, grazing or stick onset on
//! each side, in each parameter, read off the orbit's branch.
//!
//! The branch is the impacting orbit continued in that one parameter over
//! the search box ([`continue_impact_orbit`]); its special points and the
//! reasons its legs ended are the limits. A limit beyond the box is not
//! looked for: the margin is then "at least to the bound".

use serde::Serialize;

use crate::analysis::{
    continue_impact_orbit, AnalysisError, AnalysisOptions, BranchEnd, ImpactOrbit, SpecialKind,
};
use crate::model::{Machine, MachineParam};

/// Points per leg of each branch: enough for the ranges a design box
/// spans (the continuation's steps grow where the branch is straight).
const BRANCH_STEPS: usize = 200;

/// What limits the operating point on one side.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Limit {
    /// A special point of the branch.
    Special { special: SpecialKind, value: f64 },
    /// The orbit's branch ended there without a special point (the
    /// corrector failed: the orbit vanishes or changes type).
    Vanished { value: f64, why: String },
    /// The branch spent its steps here: the margin is at least this.
    Unexplored { value: f64 },
    /// Nothing within the box: the branch reaches its bound.
    Bound { value: f64 },
}

impl Limit {
    pub fn value(&self) -> f64 {
        match self {
            Limit::Special { value, .. }
            | Limit::Vanished { value, .. }
            | Limit::Unexplored { value }
            | Limit::Bound { value } => *value,
        }
    }

    /// "fold", "grazing", ..., "orbit ends", "bound".
    pub fn label(&self) -> &'static str {
        match self {
            Limit::Special { special, .. } => special.label(),
            Limit::Vanished { .. } => "orbit ends",
            Limit::Unexplored { .. } => "steps spent",
            Limit::Bound { .. } => "bound",
        }
    }
}

/// The margins in one parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Margin {
    pub param: &'static str,
    pub at: f64,
    /// The nearest limit below `at`, and `at` minus its value.
    pub below: Limit,
    pub below_margin: f64,
    /// The nearest limit above `at`, and its value minus `at`.
    pub above: Limit,
    pub above_margin: f64,
}

/// The margins of `orbit` (an orbit of `machine`) in each `(param, lo, hi)`.
pub fn margins(
    machine: &Machine,
    orbit: &ImpactOrbit,
    vary: &[(MachineParam, f64, f64)],
    opts: &AnalysisOptions,
) -> Result<Vec<Margin>, AnalysisError> {
    vary.iter()
        .map(|&(param, lo, hi)| margin(machine, orbit, param, (lo, hi), opts))
        .collect()
}

fn margin(
    machine: &Machine,
    orbit: &ImpactOrbit,
    param: MachineParam,
    (lo, hi): (f64, f64),
    opts: &AnalysisOptions,
) -> Result<Margin, AnalysisError> {
    let at = param.get(machine).ok_or_else(|| AnalysisError::Setting {
        name: "vary",
        why: format!("`{}` needs impacts on", param.name()),
    })?;
    let branch = continue_impact_orbit(machine, orbit, param, (lo, hi), BRANCH_STEPS, opts)?;
    let mut limits: Vec<Limit> = branch
        .specials
        .iter()
        .map(|s| Limit::Special {
            special: s.kind,
            value: s.value,
        })
        .collect();
    for end in &branch.ends {
        match end {
            BranchEnd::Vanished { value, why } => limits.push(Limit::Vanished {
                value: *value,
                why: why.clone(),
            }),
            BranchEnd::Grazed { value } => limits.push(Limit::Special {
                special: SpecialKind::Grazing,
                value: *value,
            }),
            BranchEnd::Budget { value } => limits.push(Limit::Unexplored { value: *value }),
            BranchEnd::LeftRange { .. } => {}
        }
    }
    let nearest = |below: bool| {
        limits
            .iter()
            .filter(|l| {
                if below {
                    l.value() <= at
                } else {
                    l.value() > at
                }
            })
            .min_by(|a, b| (a.value() - at).abs().total_cmp(&(b.value() - at).abs()))
            .cloned()
            .unwrap_or(Limit::Bound {
                value: if below { lo } else { hi },
            })
    };
    let (below, above) = (nearest(true), nearest(false));
    Ok(Margin {
        param: param.name(),
        at,
        below_margin: at - below.value(),
        above_margin: above.value() - at,
        below,
        above,
    })
}
