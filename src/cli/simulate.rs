//! `stickslip simulate`: one run to CSV files and a JSON summary.

use clap::Args;
use serde::Serialize;

use crate::model::{ModelError, Params, State, StiffCause};
use crate::sim::effects::{Effects, ImpactTally};
use crate::sim::{
    default_initial_state, Event, Method, Observer, Sample, SceneSimulator, SimConfig, Stats,
    Tolerance,
};
use crate::table::{num, CsvWriter, Shown};

use super::output::{distinct_outputs, say, FileOut};
use super::params::flag_message;
use super::{CliError, ImpactArgs, ParamArgs};

#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// Initial state x1,dx1,x2,dx2 (default: x1 = x2 = 0, striker at rest,
    /// body stuck to the belt).
    #[arg(long, value_parser = parse_state, allow_hyphen_values = true)]
    pub x0: Option<State>,
    /// End time (s).
    #[arg(long, default_value_t = 10.0)]
    pub t_end: f64,
    /// Output step of the samples (s), by dense output.
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// Relative tolerance (atol = rtol * 1e-3 unless --atol).
    #[arg(long, default_value_t = 1e-9)]
    pub rtol: f64,
    /// Absolute tolerance.
    #[arg(long)]
    pub atol: Option<f64>,
    /// Runge-Kutta pair: dp5 (DOPRI5) or dp8 (DOP853).
    #[arg(long, default_value = "dp8")]
    pub method: Method,
    /// Simulate the body alone (the striker effect off).
    #[arg(long, conflicts_with = "impact_gap")]
    pub no_striker: bool,
    #[command(flatten)]
    pub impact: ImpactArgs,
    /// Samples CSV: t,x1,dx1,x2,dx2,mode.
    #[arg(long, value_parser = super::output::output_file)]
    pub out: Option<std::path::PathBuf>,
    /// Events CSV: t,kind,x1,dx1,x2,dx2,dx1_before,dx2_before (the last two
    /// only for impacts: the velocities just before; the row's state is the
    /// one just after).
    #[arg(long, value_parser = super::output::output_file)]
    pub events: Option<std::path::PathBuf>,
    /// Print a JSON summary (statistics, final state, events count).
    #[arg(long)]
    pub json: bool,
}

/// Parses x1,dx1,x2,dx2 (a state, or the basin box's half-widths).
pub(super) fn parse_state(s: &str) -> Result<State, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{t}` is not a number"))
        })
        .collect::<Result<_, _>>()?;
    let [a, b, c, d] = v.as_slice() else {
        return Err(format!(
            "expected 4 comma-separated numbers x1,dx1,x2,dx2, got {}",
            v.len()
        ));
    };
    let x = [*a, *b, *c, *d];
    if x.iter().any(|v| !v.is_finite()) {
        return Err("every component must be finite".into());
    }
    Ok(x)
}

/// One line of the samples CSV.
#[derive(Serialize, Default)]
struct SampleRow {
    t: Shown<f64>,
    x1: Shown<f64>,
    dx1: Shown<f64>,
    x2: Shown<f64>,
    dx2: Shown<f64>,
    mode: &'static str,
}

impl From<&Sample> for SampleRow {
    fn from(s: &Sample) -> Self {
        let [x1, dx1, x2, dx2] = s.x.map(num);
        Self {
            t: num(s.t),
            x1,
            dx1,
            x2,
            dx2,
            mode: s.mode.name(),
        }
    }
}

/// One line of the events CSV (velocities before only for impacts).
#[derive(Serialize, Default)]
struct EventRow {
    t: Shown<f64>,
    kind: &'static str,
    x1: Shown<f64>,
    dx1: Shown<f64>,
    x2: Shown<f64>,
    dx2: Shown<f64>,
    dx1_before: Option<Shown<f64>>,
    dx2_before: Option<Shown<f64>>,
}

impl From<&Event> for EventRow {
    fn from(e: &Event) -> Self {
        let [x1, dx1, x2, dx2] = e.x.map(num);
        Self {
            t: num(e.t),
            kind: e.kind.name(),
            x1,
            dx1,
            x2,
            dx2,
            dx1_before: e.kind.impact().map(|b| num(b[0])),
            dx2_before: e.kind.impact().map(|b| num(b[1])),
        }
    }
}

type CsvFile<R> = CsvWriter<R, FileOut>;

/// Streams samples and events to CSV writers as they come.
struct CsvSink {
    samples: Option<CsvFile<SampleRow>>,
    events: Option<CsvFile<EventRow>>,
    event_count: usize,
    error: Option<csv::Error>,
}

impl Observer for CsvSink {
    fn sample(&mut self, s: &Sample) {
        if let Some(w) = self.samples.as_mut() {
            if let Err(e) = w.write(&SampleRow::from(s)) {
                self.error.get_or_insert(e);
            }
        }
    }
    fn event(&mut self, e: &Event) {
        self.event_count += 1;
        if let Some(w) = self.events.as_mut() {
            if let Err(err) = w.write(&EventRow::from(e)) {
                self.error.get_or_insert(err);
            }
        }
    }
}

impl CsvSink {
    /// Finishes both tables: their files (not yet in place), or the first
    /// write error of the run.
    fn finish(self) -> Result<(Vec<FileOut>, usize), CliError> {
        let mut error = self.error;
        let mut files = Vec::new();
        let tables = [
            self.samples.map(CsvWriter::finish),
            self.events.map(CsvWriter::finish),
        ];
        for t in tables.into_iter().flatten() {
            match t {
                Ok(f) => files.push(f),
                Err(e) => error = error.or(Some(e)),
            }
        }
        match error {
            Some(e) => Err(CliError::io("cannot write output", io_error(e))),
            None => Ok((files, self.event_count)),
        }
    }
}

/// The I/O error under a CSV error (the rows themselves always serialise).
fn io_error(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}

#[derive(Serialize)]
struct Summary {
    t_end: f64,
    method: &'static str,
    rtol: f64,
    atol: f64,
    effects: Effects,
    final_state: State,
    final_mode: &'static str,
    events: usize,
    stats: Stats,
    /// Present when impacts are on.
    impacts: Option<ImpactSummary>,
    wall_seconds: f64,
}

/// The impacts of a run, per simulated second where a rate is asked.
#[derive(Serialize)]
struct ImpactSummary {
    count: u64,
    per_second: f64,
    /// Closing velocities |w-| = x2' - x1' before impact (m/s).
    mean_velocity: f64,
    max_velocity: f64,
    /// Kinetic energy lost in the impacts (W).
    dissipated_power: f64,
    /// Energy of the blows, 1/2 mu w-^2, per second (W): the drill's figure of merit.
    delivered_power: f64,
    grazes: u64,
    chatter_sums: u64,
    contacts: u64,
    releases: u64,
}

impl ImpactSummary {
    fn new(t: &ImpactTally, duration: f64) -> Self {
        let per = |x: f64| if duration > 0.0 { x / duration } else { 0.0 };
        Self {
            count: t.impacts,
            per_second: per(t.impacts as f64),
            mean_velocity: if t.impacts > 0 {
                t.sum_w / t.impacts as f64
            } else {
                0.0
            },
            max_velocity: t.max_w,
            dissipated_power: per(t.dissipated),
            delivered_power: per(t.delivered),
            grazes: t.grazes,
            chatter_sums: t.chatter_sums,
            contacts: t.contacts,
            releases: t.releases,
        }
    }
}

fn create<R: Serialize + Default>(path: &std::path::Path) -> Result<CsvFile<R>, CliError> {
    Ok(CsvWriter::new(FileOut::create(path)?, true))
}

/// Refuses an initial state out of range before any work, naming the
/// `--x0` component (or `--v`, for the default start x1' = -v).
fn check_state(p: &Params, x0: &State, given: bool) -> Result<(), CliError> {
    let Err(mut e) = p.validate_state(x0) else {
        return Ok(());
    };
    if let ModelError::TooStiff { cause, .. } = &mut e {
        if !given {
            *cause = StiffCause::Param("v");
        }
    }
    Err(CliError::Usage(flag_message(&e, p, false)))
}

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let p = args.params.params()?;
    if !args.t_end.is_finite() || args.t_end < 0.0 {
        return Err(CliError::Usage(format!(
            "--t-end must be a finite number >= 0, got {}",
            args.t_end
        )));
    }
    if !args.dt.is_finite() || args.dt <= 0.0 {
        return Err(CliError::Usage(format!(
            "--dt must be a positive number, got {}",
            args.dt
        )));
    }
    if args.t_end / args.dt > 5e8 {
        return Err(CliError::Usage(
            "--t-end / --dt asks for more than 5e8 samples".into(),
        ));
    }
    let mut tol = Tolerance::new(args.rtol);
    if let Some(atol) = args.atol {
        tol.atol = atol;
    }
    let cfg = SimConfig {
        tol,
        method: args.method,
        output_dt: args.out.as_ref().map(|_| args.dt),
        ..SimConfig::default()
    };
    let impact = args.impact.law()?;
    let effects = Effects {
        striker: !args.no_striker,
        impact,
        ..Effects::default()
    };
    let x0 = args.x0.unwrap_or_else(|| default_initial_state(p.v));
    check_state(&p, &x0, args.x0.is_some())?;
    let mut sim = SceneSimulator::new(p, effects, x0, cfg)?;
    distinct_outputs(&[
        ("--out", args.out.as_deref()),
        ("--events", args.events.as_deref()),
    ])?;
    let mut sink = CsvSink {
        samples: args.out.as_deref().map(create).transpose()?,
        events: args.events.as_deref().map(create).transpose()?,
        event_count: 0,
        error: None,
    };
    let start = std::time::Instant::now();
    let result = sim.advance_to(args.t_end, &mut sink);
    let wall = start.elapsed().as_secs_f64();
    let (files, events) = sink.finish()?;
    result?;
    for f in files {
        f.commit()?;
    }
    let summary = Summary {
        t_end: sim.t(),
        method: args.method.name(),
        rtol: tol.rtol,
        atol: tol.atol,
        effects,
        final_state: sim.state(),
        final_mode: sim.mode().name(),
        events,
        stats: sim.stats(),
        impacts: sim.impact_tally().map(|t| ImpactSummary::new(&t, sim.t())),
        wall_seconds: wall,
    };
    if args.json {
        let text =
            serde_json::to_string_pretty(&summary).map_err(|e| CliError::Failed(e.to_string()))?;
        say!("{text}");
    } else {
        let s = &summary.stats;
        say!(
            "t = {:.6} s, mode {}, state [{:.6e}, {:.6e}, {:.6e}, {:.6e}]",
            summary.t_end,
            summary.final_mode,
            summary.final_state[0],
            summary.final_state[1],
            summary.final_state[2],
            summary.final_state[3]
        );
        say!(
            "{} events; {} steps accepted, {} rejected, {} RHS evaluations; {:.3} s wall ({:.0}x real time)",
            summary.events,
            s.accepted_steps,
            s.rejected_steps,
            s.rhs_evals,
            wall,
            summary.t_end / wall.max(1e-12)
        );
        if let Some(i) = &summary.impacts {
            say!(
                "{} impacts ({:.3}/s), |w-| mean {:.4} max {:.4} m/s; delivered {:.4} W, dissipated {:.4} W",
                i.count, i.per_second, i.mean_velocity, i.max_velocity, i.delivered_power, i.dissipated_power
            );
        }
    }
    Ok(())
}
