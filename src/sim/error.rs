use thiserror::Error;

use crate::model::ModelError;

/// Why a simulation could not go on.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("invalid setting `{name}`: {why}")]
    Setting { name: &'static str, why: String },
    #[error(
        "step size underflow at t = {t} (h = {h:e}): the problem is too stiff for the tolerance"
    )]
    StepTooSmall { t: f64, h: f64 },
    #[error("the state became non-finite at t = {t}")]
    NotFinite { t: f64 },
    /// The run's step budget ([`SimConfig::max_steps`](super::SimConfig)) ran out.
    #[error(
        "the run stopped at t = {t:.6} s after its budget of {steps} steps: the motion is too fast \
         (stiff) to follow in reasonable time"
    )]
    StepBudget { t: f64, steps: u64 },
    #[error(
        "chattering (Zeno) sequence: {count} mode switches within {span:e} s ending at t = {t}; \
         the run stops here"
    )]
    Zeno { t: f64, count: usize, span: f64 },
}
