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
    after_help = "`stickslip COMMAND --help` gives a command's detail; docs/ has a page per job.",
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
    /// Simulate the machine and write samples, events and a summary.
    ///
    /// An event-driven run of the Filippov model: slip+, slip- and stick
    /// are separate smooth fields, each switch located on the dense output
    /// and decided by the Filippov conditions, so stick phases are exact.
    ///
    /// --out writes the samples t,x1,dx1,x2,dx2,mode every --dt (by dense
    /// output: it never forces small steps); --events writes each stick,
    /// unstick, crossing, impact, graze, contact and release; --json
    /// prints a summary (steps, RHS evaluations, switches, the final state,
    /// and with impacts their count, rate, velocities and delivered power).
    ///
    /// The default start is at rest with the body stuck to the belt
    /// (--x0 0,-v,0,0). Impacts are on with --impact-gap (--restitution r).
    /// More: docs/simulate.md.
    Simulate(Box<SimulateArgs>),
    #[command(flatten)]
    Analysis(Box<AnalysisCommand>),
    /// The paper's Section 6 studies and the impact-gap study.
    ///
    /// settle, modes, spectrum, lobes and modulation run one study of the
    /// paper's Section 6 at any parameters (Figs. 10 to 17); impact sweeps
    /// the gap with impacts on. --v, --mu, --beta and --gamma take one
    /// value or a sweep A:B:N (run in parallel). Output: CSV on stdout or
    /// --out, --json, --png. More: docs/studies.md.
    #[command(subcommand)]
    Study(StudyCommand),
    /// A bifurcation (orbit) diagram: the motion on a section along one parameter.
    ///
    /// For each value of --param (v, mu, beta, gamma, c2, vcr, gap or
    /// restitution) over --range A:B:N, the first --points section points
    /// after the --transient: each impact with its closing velocity
    /// (--section impact), each upward crossing of x1' = 0 (poincare) or
    /// each stick onset (stick).
    ///
    /// --follow starts each value from the previous one's final state
    /// (attractor following), --both-ways sweeps up then down. --json
    /// gives each value's period on the section; --png draws the points
    /// over a band coloured by that period. Tiles (--tile I/N)
    /// concatenate into the whole run. More: docs/orbits.md.
    Diagram(Box<DiagramArgs>),
    /// The drill's delivered power over two parameters; `design merge` joins tiles.
    ///
    /// A map over any two of v, mu, beta, gamma, c2, vcr, gap and
    /// restitution (--x PARAM A:B:N --y PARAM A:B:M), impacts on. Per cell:
    /// the class of the attractor reached from the stuck start, its period,
    /// impacts per second, mean closing velocity w-, blow energy
    /// (1/2 mu w-^2 a blow) and delivered power, and whether it is stable.
    ///
    /// Each row runs along x warm-started from the cell before; a cell
    /// where that start reaches another attractor than the stuck start is
    /// coexisting (the other's class and power in their own columns).
    ///
    /// CSV to stdout or --out; --json every cell's attractors, the best
    /// stable power and the curves; --png a heat map of the power with the
    /// class boundaries, names, coexisting cells dotted and the impacting
    /// orbits' fold, PD, NS and GI+ curves. --tile I/N computes a slice of
    /// the y rows; `design merge` joins the tiles into the bytes one run
    /// writes. More: docs/design.md.
    Design(Box<DesignArgs>),
    /// Coexisting attractors and their basins from K seeded starts.
    ///
    /// --starts K seeded starts from a stated box around the equilibrium
    /// (--box, --seed) run to their attractors in parallel and are grouped
    /// by recurrence on the section (cycles matched up to phase). Each
    /// attractor with its class, period, impacts per period, w- values,
    /// largest Lyapunov exponent and basin fraction (on stderr, or --json);
    /// a start that does not repeat within --budget s counts as transient.
    ///
    /// The CSV lists the starts; --png draws a basin slice over two
    /// coordinates (--slice, --grid). --tile I/N and --merge split the
    /// starts over a cluster. More: docs/attractors.md.
    Basins(Box<BasinsArgs>),
    /// The Lyapunov spectrum of the attractor at one point.
    ///
    /// All 4 exponents of the nonsmooth flow, with or without impacts: the
    /// variational equations with the saltation matrix at every friction
    /// switch and impact, re-orthonormalised by QR every 0.05 s (Benettin).
    /// A stick phase's collapsed direction is -inf ("-inf" in JSON). --json
    /// adds the running estimates and each exponent's spread over the last
    /// quarter of the run; --time must be at least --transient.
    /// More: docs/attractors.md.
    Lyapunov(Box<LyapunovArgs>),
    /// The largest delivered power on a stable attractor over a box of parameters.
    ///
    /// --vary names the parameters (gap, gamma, ...) and --within their
    /// bounds A:B,C:D,... Only a stable impacting orbit or a chatter-contact
    /// cycle is an operating point (chaotic, quasi-periodic and transient
    /// motion is not).
    ///
    /// A scan of --scan values per parameter, then a compass search (with
    /// diagonal moves up to three parameters) that converges on a maximum
    /// at a kink, where the motion changes type, to within --tol of each
    /// range. The optimum's orbit is then continued in each varied
    /// parameter: the nearest fold, period doubling, Neimark-Sacker point,
    /// grazing or stick onset each way is its margin; --starts K seeded
    /// starts say whether another attractor coexists there.
    ///
    /// A box with lo >= hi, a corner outside the valid parameters, a
    /// parameter named twice, a bound count that does not match or
    /// nothing to vary exits 2 before any work. More: docs/design.md.
    Optimize(Box<OptimizeArgs>),
    /// Every figure of the paper's results, fig3.png to fig17.png, into a folder.
    ///
    /// Fig. 3 (the two-parameter diagram), Figs. 4-9 (the Section 5
    /// attractors at the points I-IV) and Figs. 10-17 (the Section 6
    /// studies), written into --out DIR. More: docs/studies.md.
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
