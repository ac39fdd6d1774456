//! The analysis subcommands (equilibrium, hopf, orbit, classify, curves, map).

use clap::Subcommand;

use super::CliError;

#[derive(Debug, Subcommand)]
pub enum AnalysisCommand {}

pub fn run(cmd: AnalysisCommand) -> Result<(), CliError> {
    match cmd {}
}
