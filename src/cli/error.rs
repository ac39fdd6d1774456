use thiserror::Error;

use crate::analysis::{step_budget_text, AnalysisError};
use crate::figures::FigureError;
use crate::model::{ModelError, StiffCause};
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
    /// The object asked for does not exist at valid input: no cycle to
    /// continue, no attractor in the box (exit code 2, as a bad value is).
    #[error("{0}")]
    NotFound(String),
    /// Anything else that stopped a run (exit code 1).
    #[error("{0}")]
    Failed(String),
    /// The reader of stdout went away (`| head`): the command stops
    /// quietly, exit code 0.
    #[error("stdout was closed")]
    StdoutClosed,
}

impl CliError {
    /// The one exit-code rule: 2 for bad input or an object that does not
    /// exist, 1 for a run that failed, 0 for a closed stdout.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage(_) | CliError::Model(_) | CliError::NotFound(_) => 2,
            CliError::Sim(SimError::Model(_) | SimError::Setting { .. }) => 2,
            CliError::StdoutClosed => 0,
            _ => 1,
        }
    }

    /// The same error with `context` before its message (the flag or the
    /// point it concerns), keeping its exit code.
    pub fn context(self, context: impl std::fmt::Display) -> Self {
        let text = format!("{context}: {self}");
        match self.exit_code() {
            0 => self,
            2 if matches!(self, CliError::NotFound(_)) => CliError::NotFound(text),
            2 => CliError::Usage(text),
            _ => CliError::Failed(text),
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
    /// The only mapping from an analysis error to the CLI's: bad settings
    /// are the user's and name their flag (exit code 2); an object that does
    /// not exist at valid input is refused (exit code 2); a run that failed
    /// is exit code 1.
    fn from(e: AnalysisError) -> Self {
        match e {
            AnalysisError::Model(m) => CliError::Model(m),
            AnalysisError::Setting { name, why } => {
                CliError::Usage(format!("--{}: {why}", name.replace('_', "-")))
            }
            AnalysisError::NotFound(why) => CliError::NotFound(why),
            AnalysisError::Sim(s) => CliError::Sim(s),
            // Valid input, too costly to follow: a failed run (exit code
            // 1) that names what to change.
            AnalysisError::StepBudget {
                what,
                t,
                steps,
                rate,
                cause,
            } => CliError::Failed(step_budget_text(
                what,
                t,
                steps,
                rate,
                cause.map(cause_flags),
            )),
            other @ (AnalysisError::NoConvergence { .. }
            | AnalysisError::Cancelled
            | AnalysisError::Internal(_)) => CliError::Failed(other.to_string()),
        }
    }
}

/// The flags that set a stiffness cause, and which way to move them.
fn cause_flags(cause: StiffCause) -> String {
    let name = match cause {
        StiffCause::Param(name) | StiffCause::State(name) => name,
    };
    let flags = match name {
        "m2" => "--m2 (or --beta)".to_string(),
        "k2" => "--k2 (or --beta, --gamma)".to_string(),
        "x1" | "dx1" | "x2" | "dx2" => format!("the initial state's {name}"),
        other => format!("--{}", other.replace('_', "-")),
    };
    let raise = matches!(
        name,
        "m1" | "m2" | "vcr" | "stribeck_ratio" | "stribeck_velocity"
    );
    format!("{flags}: {} it", if raise { "raise" } else { "lower" })
}

impl From<FigureError> for CliError {
    /// A figure that could not be drawn or saved is a failed run (exit code 1).
    fn from(e: FigureError) -> Self {
        CliError::Failed(e.to_string())
    }
}
