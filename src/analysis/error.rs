use thiserror::Error;

use crate::model::{ModelError, Params, StiffCause};
use crate::sim::SimError;

/// Why an analysis could not give an answer.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("simulation failed: {0}")]
    Sim(#[from] SimError),
    /// Newton's method or a root finder did not converge.
    #[error("{what} did not converge: {why}")]
    NoConvergence { what: &'static str, why: String },
    /// The orbit or bifurcation asked for does not exist here.
    #[error("{0}")]
    NotFound(String),
    /// Bad analysis settings (grid, options).
    #[error("bad setting `{name}`: {why}")]
    Setting { name: &'static str, why: String },
    /// A broken invariant of the analysis itself (a bug, not the input's
    /// fault): the run failed.
    #[error("internal error: {0}")]
    Internal(String),
    /// The caller asked a long computation to stop.
    #[error("cancelled")]
    Cancelled,
    /// A run spent its step budget: the motion is too fast (stiff, or
    /// chattering) to follow for as long as `what` needs; `cause` sets the
    /// model's fastest rate `rate` (1/s), None where that rate is modest
    /// (the cost is then the motion's switches and impacts).
    #[error("{}", step_budget_text(what, *t, *steps, *rate, cause.map(|c| c.to_string())))]
    StepBudget {
        what: &'static str,
        t: f64,
        steps: u64,
        rate: f64,
        cause: Option<StiffCause>,
    },
}

impl AnalysisError {
    /// A spent step budget of a run at `p` as [`AnalysisError::StepBudget`]
    /// naming `what` ran and the cause of the fastest rate; anything else
    /// unchanged.
    pub fn over_budget(self, p: &Params, what: &'static str) -> Self {
        match self {
            AnalysisError::Sim(SimError::StepBudget { t, steps }) => {
                let fastest = p.fastest();
                AnalysisError::StepBudget {
                    what,
                    t,
                    steps,
                    rate: fastest.rate,
                    cause: (fastest.rate >= STIFF_BUDGET_RATE).then_some(fastest.cause),
                }
            }
            other => other,
        }
    }
}

/// From this fastest rate (1/s) on, a spent budget is blamed on the
/// stiffness (100 times the paper's rate, 1% of [`MAX_RATE`](crate::model::MAX_RATE)).
pub const STIFF_BUDGET_RATE: f64 = 1e3;

/// The words of [`AnalysisError::StepBudget`]; `cause` in the caller's
/// words (a parameter, a flag) with which way to move it.
pub fn step_budget_text(
    what: &str,
    t: f64,
    steps: u64,
    rate: f64,
    cause: Option<String>,
) -> String {
    let why = match cause {
        Some(cause) => format!(
            "the motion is too fast to follow for as long as it needs (the model's fastest \
             rate is {rate:.3e} /s, the paper's 37 /s); the cause is {cause}"
        ),
        None => format!(
            "the model's rate is modest ({rate:.3e} /s, the paper's 37 /s), so the cost is the \
             motion's own: switches, impacts or chattering at nearly every step; shorten the run"
        ),
    };
    format!("{what} stopped at t = {t:.3} s after its budget of {steps} steps: {why}")
}
