//! `stickslip study NAME`: the Section 6 design studies, one arm each.
//!
//! Every study takes the physical-parameter flags; `--v`, `--mu`, `--beta`
//! and `--gamma` take a value or a sweep `A:B:N`. Results go out as CSV
//! (stdout or `--out`), as JSON (`--json`, serde from the result types)
//! and as a PNG (`--png`). Adding a study: one file under `study/` with an
//! `Args` struct and a `run`, and one arm in [`StudyCommand`].

mod common;
mod impact;
mod lobes;
mod modes;
mod modulation;
mod settle;
mod spectrum;

use clap::Subcommand;

use super::CliError;

#[derive(Debug, Subcommand)]
pub enum StudyCommand {
    /// Settling time from the nudged equilibrium (Figs. 10, 11): CSV
    /// v,mu,beta,gamma,settling_time,growth_rate,predicted_time,steady_amplitude,note.
    Settle(Box<settle::SettleArgs>),
    /// Response modes (Figs. 12, 13): phase lag of x2 behind x1, amplitude
    /// ratio, in-phase / anti-phase / mixed, the linear mode shapes; a
    /// (beta, gamma) mode map with --beta A:B:N --gamma A:B:N.
    Modes(Box<modes::ModesArgs>),
    /// Spectrum and period (Fig. 14): peaks of x1' strongest first, the
    /// Poincare period; --continue mu|v reports period doublings.
    Spectrum(Box<spectrum::SpectrumArgs>),
    /// Lobes of the striker's phase portrait (Figs. 15, 16).
    Lobes(Box<lobes::LobesArgs>),
    /// Amplitude modulation of the body (Fig. 17): envelope depth and frequency.
    Modulation(Box<modulation::ModulationArgs>),
    /// The gap study of the impact effect (`--gap A:B:N`): CSV
    /// gap,regime,impacts_per_period,period,impact_velocity,impacts_per_second,delivered_power,max_multiplier.
    Impact(Box<impact::ImpactStudyArgs>),
}

pub fn run(cmd: StudyCommand) -> Result<(), CliError> {
    match cmd {
        StudyCommand::Settle(a) => settle::run(&a),
        StudyCommand::Modes(a) => modes::run(&a),
        StudyCommand::Spectrum(a) => spectrum::run(&a),
        StudyCommand::Lobes(a) => lobes::run(&a),
        StudyCommand::Modulation(a) => modulation::run(&a),
        StudyCommand::Impact(a) => impact::run(&a),
    }
}
