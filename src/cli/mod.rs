//! The command line: `stickslip [--scene S] [SUBCOMMAND]`.
//!
//! Every subcommand that takes physical parameters flattens [`ParamArgs`],
//! so `--v`, `--mu`, `--beta`, `--gamma`, `--m1`, ... mean the same
//! everywhere. Bad flags or values exit with code 2 and a message.

#[cfg(feature = "app")]
mod app;
mod basins;
mod bifurcation;
mod design;
mod diagram;
mod error;
mod figures;
mod lyapunov;
mod map;
mod optimize;
mod orbit_branch;
pub(crate) mod output;
mod params;
mod progress;
mod simulate;
mod study;

#[cfg(feature = "app")]
pub use app::AppCommand;
pub use basins::BasinsArgs;
pub use bifurcation::AnalysisCommand;
pub use design::DesignArgs;
pub use diagram::DiagramArgs;
pub use error::CliError;
pub use figures::FiguresArgs;
pub use lyapunov::LyapunovArgs;
pub use optimize::OptimizeArgs;
pub use params::{parse_range, BodyArgs, ImpactArgs, ParamArgs, Range, ShapeArgs};
pub use simulate::SimulateArgs;
pub use study::StudyCommand;

use clap::{Parser, Subcommand};

/// Explore friction-driven stick-slip oscillators (Batako, Lalor & Piiroinen 2007).
#[derive(Debug, Parser)]
// A top-level flag given with a subcommand would do nothing (the
// subcommands take their own): refused by clap, exit code 2.
#[command(
    name = "stickslip",
    version,
    about,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Without a subcommand: the scene the visualiser opens (a name from
    /// assets/scenes or a path to a .toml file).
    #[arg(long, global = false)]
    pub scene: Option<String>,
    /// Without a subcommand: close the window after this many seconds.
    #[arg(long)]
    pub exit_after: Option<f64>,
    /// Without a subcommand: open the window paused.
    #[arg(long)]
    pub paused: bool,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate the model and write samples, events and a summary.
    Simulate(Box<SimulateArgs>),
    #[command(flatten)]
    Analysis(Box<AnalysisCommand>),
    /// The design studies: Section 6 (settling time, modes, spectrum, lobes, modulation) and the impact gap.
    #[command(subcommand)]
    Study(StudyCommand),
    /// A bifurcation (orbit) diagram: the motion on a section at each value of one parameter.
    Diagram(Box<DiagramArgs>),
    /// The drill's figure of merit over two parameters: delivered power, blow energy, impacts per second, class.
    Design(Box<DesignArgs>),
    /// Coexisting attractors and their basins: K seeded starts run to their attractors.
    Basins(Box<BasinsArgs>),
    /// The Lyapunov spectrum of the attractor at one point (with or without impacts).
    Lyapunov(Box<LyapunovArgs>),
    /// The largest delivered power on a stable attractor over a box of
    /// parameters, with its margins to a fold, a grazing or a stick onset.
    Optimize(Box<OptimizeArgs>),
    /// Every figure of the paper's results, fig3.png to fig17.png, into --out DIR.
    Figures(FiguresArgs),
    #[cfg(feature = "app")]
    #[command(flatten)]
    App(AppCommand),
}

/// Runs a parsed command line; `Ok(())` or an error whose exit code says
/// whether the input (2) or the run (1) failed.
pub fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Analysis(cmd)) => bifurcation::run(*cmd),
        Some(Command::Study(cmd)) => study::run(cmd),
        Some(Command::Figures(args)) => figures::run(&args),
        Some(Command::Lyapunov(args)) => lyapunov::run(&args),
        Some(Command::Diagram(args)) => diagram::run(&args),
        Some(Command::Basins(args)) => basins::run(&args),
        Some(Command::Optimize(args)) => optimize::run(&args),
        Some(Command::Design(args)) => design::run(&args),
        #[cfg(feature = "app")]
        Some(Command::App(cmd)) => app::run(cmd),
        None => open_default(cli.scene, cli.exit_after, cli.paused),
    }
}

#[cfg(feature = "app")]
fn open_default(
    scene: Option<String>,
    exit_after: Option<f64>,
    paused: bool,
) -> Result<(), CliError> {
    app::open_window(scene, exit_after, paused)
}

#[cfg(not(feature = "app"))]
fn open_default(
    _scene: Option<String>,
    _exit_after: Option<f64>,
    _paused: bool,
) -> Result<(), CliError> {
    // Without the visualiser: simulate the default case and print a summary.
    match Cli::try_parse_from(["stickslip", "simulate", "--json"]) {
        Ok(Cli {
            command: Some(Command::Simulate(args)),
            ..
        }) => simulate::run(&args),
        _ => Err(CliError::Failed(
            "cannot build the default simulation".into(),
        )),
    }
}
