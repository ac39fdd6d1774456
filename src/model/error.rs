use thiserror::Error;

use super::StiffCause;

/// Why a parameter set or an initial state was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    #[error("parameter `{name}` must be a finite number, got {value}")]
    NotFinite { name: &'static str, value: f64 },
    #[error("parameter `{name}` must be > 0, got {value}")]
    NotPositive { name: &'static str, value: f64 },
    #[error("parameter `{name}` must be >= 0, got {value}")]
    Negative { name: &'static str, value: f64 },
    #[error("parameter `{name}` = {value} is out of range: {why}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        why: &'static str,
    },
    /// The fastest rate of the field (or of the motion from the initial
    /// state) is past what an explicit integrator steps in reasonable
    /// time; `cause` is what sets its dominant term.
    #[error(
        "the model is too stiff: its fastest rate is {rate:.3e} /s, over the {limit:.0e} /s an \
         explicit integrator can step in reasonable time (the paper's is 37 /s); the cause is {cause}"
    )]
    TooStiff {
        rate: f64,
        limit: f64,
        cause: StiffCause,
    },
    /// The striker's period is too many fast steps long (k2 too soft or
    /// m2 too heavy against the fastest rate).
    #[error(
        "the striker's natural frequency sqrt(k2/m2) is {ratio:.3e} times slower than the model's \
         fastest rate (at most {limit:.0e}): one striker period would take over {limit:.0e} steps; \
         the cause is {cause}"
    )]
    ScalesApart {
        ratio: f64,
        limit: f64,
        cause: StiffCause,
    },
    /// A setting of the machine (the impact law) out of its range.
    #[error("invalid setting `{name}`: {why}")]
    Setting { name: &'static str, why: String },
    #[error("initial state component `{name}` must be finite, got {value}")]
    StateNotFinite { name: &'static str, value: f64 },
    #[error(
        "initial state component `{name}` = {value:e} {unit} is out of range: |{name}| must be at \
         most {limit:.0e} {unit}"
    )]
    StateOutOfRange {
        name: &'static str,
        value: f64,
        limit: f64,
        unit: &'static str,
    },
}

impl std::fmt::Display for StiffCause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StiffCause::Param(name) => write!(f, "parameter `{name}`"),
            StiffCause::State(name) => write!(f, "initial state component `{name}`"),
        }
    }
}
