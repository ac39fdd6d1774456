use thiserror::Error;

use crate::analysis::figures::FigureError;
use crate::analysis::AnalysisError;
use crate::model::ModelError;
use crate::sim::SimError;

/// Why a command failed; [`CliError::exit_code`] maps it to the process status.
#[derive(Debug, Error)]
pub enum CliError {
    /// Bad flags or values (exit code 2).
    #[error("{0}")]
    Usage(String),
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("{0}")]
    Sim(#[from] SimError),
    #[error("{context}: {source}")]
    Io {
        context: String,
        source: std::io::Error,
    },
    /// Anything else that stopped a run (exit code 1).
    #[error("{0}")]
    Failed(String),
    /// The reader of stdout went away (`| head`): the command stops
    /// quietly, exit code 0.
    #[error("stdout was closed")]
    StdoutClosed,
}

impl CliError {
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage(_) | CliError::Model(_) => 2,
            CliError::Sim(SimError::Model(_) | SimError::Setting { .. }) => 2,
            CliError::StdoutClosed => 0,
            _ => 1,
        }
    }

    pub fn io(context: impl Into<String>, source: std::io::Error) -> Self {
        CliError::Io {
            context: context.into(),
            source,
        }
    }
}

impl From<AnalysisError> for CliError {
    /// Bad settings are the user's (exit code 2); a failed run is not.
    fn from(e: AnalysisError) -> Self {
        match e {
            AnalysisError::Model(m) => CliError::Model(m),
            AnalysisError::Setting { .. } => CliError::Usage(e.to_string()),
            AnalysisError::Sim(s) => CliError::Sim(s),
            other => CliError::Failed(other.to_string()),
        }
    }
}

impl From<FigureError> for CliError {
    /// A figure that could not be drawn or saved is a failed run (exit code 1).
    fn from(e: FigureError) -> Self {
        CliError::Failed(e.to_string())
    }
}
