//! What the app shows in its error bar: typed, from whichever layer failed.

use thiserror::Error;

use crate::analysis::AnalysisError;
use crate::model::ModelError;
use crate::scene::SceneError;
use crate::sim::SimError;

/// A refused input or a failure, shown until dismissed.
#[derive(Debug, Error)]
pub enum AppError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A refused setting or a failed step of the simulation thread.
    #[error("simulation: {0}")]
    Sim(#[from] SimError),
    #[error("analysis: {0}")]
    Analysis(#[from] AnalysisError),
    /// A background thread could not start or has stopped.
    #[error("{0}")]
    Thread(String),
    #[error("cannot write {path}: {why}")]
    Save { path: String, why: String },
}
