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
    /// Settling time from the nudged equilibrium (Figs. 10, 11).
    ///
    /// From the slipping equilibrium nudged by --perturbation, the time
    /// from which the once-per-cycle envelope of x1' stays within
    /// --fraction of the steady amplitude, beside Re(lambda) of the
    /// equilibrium and the linear prediction. CSV
    /// v,mu,beta,gamma,settling_time,growth_rate,predicted_time,steady_amplitude,note.
    Settle(Box<settle::SettleArgs>),
    /// Response modes (Figs. 12, 13): x2's lag behind x1, in phase or anti-phase.
    ///
    /// At steady state the lag of x2 behind x1 at the fundamental, the
    /// amplitude ratio, in-phase / anti-phase / mixed, and the two mode
    /// shapes of the undamped linear system; a (beta, gamma) mode map with
    /// --beta A:B:N --gamma A:B:N --png.
    Modes(Box<modes::ModesArgs>),
    /// Spectrum and period of x1' (Fig. 14); period doublings with --continue.
    ///
    /// The Hann-windowed amplitude spectrum of x1', peaks strongest first,
    /// and the period on the Poincare section x1' = 0 rising (in seconds,
    /// in section returns and as period-k). --continue mu|v|gamma
    /// continues the attracting cycle and reports where a Floquet
    /// multiplier passes through -1.
    Spectrum(Box<spectrum::SpectrumArgs>),
    /// Lobes of the striker's phase portrait (Figs. 15, 16).
    ///
    /// Over one period of (x2, x2'): the turns of the striker's own
    /// oscillation, or where it makes one turn the prominent maxima of its
    /// envelope (--threshold), small loops, and whether the portrait is
    /// symmetric (--symmetry-tol).
    Lobes(Box<lobes::LobesArgs>),
    /// Amplitude modulation of the body (Fig. 17): envelope depth and frequency.
    ///
    /// The envelope of x1 from its analytic signal, averaged over one
    /// carrier period, its depth (E_max - E_min) / (E_max + E_min) and its
    /// frequency.
    Modulation(Box<modulation::ModulationArgs>),
    /// The impact gap swept at one point: regime, impacts and delivered power.
    ///
    /// For each gap of --gap A:B:N (impacts on, --restitution r): the
    /// regime after a 20 s transient, pinned down by shooting on the impact
    /// section, impacts per period, mean impact velocity, impacts per
    /// second, delivered power and the largest multiplier; the grazing gap
    /// of the cycle without impacts in a comment line. CSV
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
