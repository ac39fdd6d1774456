use thiserror::Error;

use crate::model::ModelError;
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
    /// The caller asked a long computation to stop.
    #[error("cancelled")]
    Cancelled,
}
