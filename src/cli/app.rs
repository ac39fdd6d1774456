//! The visualiser's subcommands (render) and the window.

use clap::Subcommand;

use super::CliError;

#[derive(Debug, Subcommand)]
pub enum AppCommand {}

pub fn run(cmd: AppCommand) -> Result<(), CliError> {
    match cmd {}
}

pub fn open_window(_scene: Option<String>, _exit_after: Option<f64>) -> Result<(), CliError> {
    Err(CliError::Failed("the visualiser is not built yet".into()))
}
