//! What every study arm shares: parameter axes, output flags, sweeps.

use std::path::{Path, PathBuf};

use clap::Args;
use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::studies::steady::transient_for;
use crate::analysis::studies::RunSpec;
use crate::analysis::{AnalysisError, JobContext};
use crate::model::{ParamName, Params};
use crate::table::csv_text;

use super::super::output::{print, write_file};
use super::super::progress::Meter;
use super::super::{parse_range, BodyArgs, CliError, ImpactArgs, Range};

/// A flag value: one number or a sweep `A:B:N`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Axis {
    Value(f64),
    Sweep(Range),
}

impl Axis {
    pub fn values(&self) -> Vec<f64> {
        match self {
            Axis::Value(v) => vec![*v],
            Axis::Sweep(r) => r.values().collect(),
        }
    }
}

/// Parses `X` or `A:B:N` (clap value parser).
pub fn parse_axis(s: &str) -> Result<Axis, String> {
    if s.contains(':') {
        return parse_range(s).map(Axis::Sweep);
    }
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .map(Axis::Value)
        .ok_or_else(|| format!("`{s}` is not a finite number or a sweep A:B:N"))
}

/// The physical-parameter flags of the studies.
#[derive(Debug, Clone, Default, Args)]
pub struct StudyParams {
    /// Belt speed v (m/s), or a sweep A:B:N.
    #[arg(long, value_parser = parse_axis, allow_hyphen_values = true)]
    pub v: Option<Axis>,
    /// Friction coefficient mu, or a sweep A:B:N.
    #[arg(long, value_parser = parse_axis, allow_hyphen_values = true)]
    pub mu: Option<Axis>,
    /// Mass ratio beta = m2/m1 (sets m2), or a sweep A:B:N.
    #[arg(long, conflicts_with = "m2", value_parser = parse_axis, allow_hyphen_values = true)]
    pub beta: Option<Axis>,
    /// Frequency ratio gamma = omega2/omega1 (sets k2), or a sweep A:B:N.
    #[arg(long, conflicts_with = "k2", value_parser = parse_axis, allow_hyphen_values = true)]
    pub gamma: Option<Axis>,
    #[command(flatten)]
    pub body: BodyArgs,
}

/// The parameter points of a study, in sweep order.
#[derive(Debug, Clone)]
pub struct Points {
    /// The swept flags and their values (at most `max_axes` of them).
    pub axes: Vec<(ParamName, Vec<f64>)>,
    /// Row-major over `axes` (the last axis fastest).
    pub params: Vec<Params>,
}

impl Points {
    pub fn is_sweep(&self) -> bool {
        !self.axes.is_empty()
    }
}

impl StudyParams {
    /// Every parameter point, validated; at most `max_axes` sweeps.
    pub fn points(&self, max_axes: usize) -> Result<Points, CliError> {
        let named = [
            (ParamName::V, self.v),
            (ParamName::Mu, self.mu),
            (ParamName::Beta, self.beta),
            (ParamName::Gamma, self.gamma),
        ];
        let axes: Vec<(ParamName, Vec<f64>)> = named
            .iter()
            .filter_map(|(n, a)| match a {
                Some(a @ Axis::Sweep(_)) => Some((*n, a.values())),
                _ => None,
            })
            .collect();
        if axes.len() > max_axes {
            return Err(CliError::Usage(format!(
                "this study sweeps at most {max_axes} of --v, --mu, --beta, --gamma at a time, got {}",
                axes.len()
            )));
        }
        let total: usize = axes.iter().map(|(_, v)| v.len()).product();
        if total > 100_000 {
            return Err(CliError::Usage(format!(
                "{total} parameter points is more than 100000"
            )));
        }
        let mut params = Vec::with_capacity(total);
        for i in 0..total {
            // Decode the row-major index into one value per axis.
            let mut rest = i;
            let mut pick = [None; 4];
            for (name, vals) in axes.iter().rev() {
                let k = rest % vals.len();
                rest /= vals.len();
                let slot = named.iter().position(|(n, _)| n == name).unwrap_or(0);
                pick[slot] = Some(vals[k]);
            }
            let value = |slot: usize| {
                pick[slot].or(match named[slot].1 {
                    Some(Axis::Value(v)) => Some(v),
                    _ => None,
                })
            };
            params.push(
                self.body
                    .params_with(value(0), value(1), value(2), value(3))?,
            );
        }
        Ok(Points { axes, params })
    }
}

/// Output flags of every study.
#[derive(Debug, Clone, Default, Args)]
pub struct OutputArgs {
    /// Write the CSV here (default: stdout, unless --json).
    #[arg(long, value_parser = super::super::output::output_file)]
    pub out: Option<PathBuf>,
    /// Draw the study's figure into this PNG file.
    #[arg(long, value_parser = super::super::output::output_file)]
    pub png: Option<PathBuf>,
    /// Print JSON on stdout (an object for one point, an array for a sweep).
    #[arg(long)]
    pub json: bool,
}

/// Writes the rows as CSV (to `--out`, or stdout without `--json`), one
/// `csv_row` per result, and the results as JSON (with `--json`: one
/// object for a single point, else an array).
pub fn emit<'a, R: Serialize, C: Serialize + Default>(
    rows: &'a [R],
    csv_row: impl Fn(&'a R) -> C,
    sweep: bool,
    out: &OutputArgs,
) -> Result<(), CliError> {
    let csv = csv_text(rows.iter().map(csv_row), true);
    if let Some(path) = &out.out {
        write_file(path, &csv)?;
    }
    let stdout = if out.json {
        let text = if sweep || rows.len() != 1 {
            serde_json::to_string_pretty(rows)
        } else {
            serde_json::to_string_pretty(&rows[0])
        }
        .map_err(|e| CliError::Failed(e.to_string()))?;
        text + "\n"
    } else if out.out.is_none() {
        csv
    } else {
        String::new()
    };
    print(&stdout)
}

/// Runs `f` on every point in parallel, in order, with the one progress
/// line of every command on stderr (a sweep of two or more points).
pub fn sweep<R: Send>(
    name: &'static str,
    params: &[Params],
    f: impl Fn(&Params) -> R + Sync,
) -> Vec<R> {
    let job = JobContext::new();
    job.start(params.len());
    let work = || {
        params
            .par_iter()
            .map(|p| {
                let r = f(p);
                job.advance();
                r
            })
            .collect()
    };
    match Meter::new(name, "points").at_least(2).run(&job, work) {
        Ok(out) => out,
        Err(panic) => std::panic::resume_unwind(panic),
    }
}

/// How long the studies on a steady signal simulate, and with what.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Simulated before recording, from the machine's start (s) [default:
    /// 20, or 100 with --impact-gap: impacting motions settle more slowly].
    #[arg(long, allow_hyphen_values = true)]
    pub transient: Option<f64>,
    /// Recorded time (s); the spectral resolution is 1 / window.
    #[arg(long, allow_hyphen_values = true)]
    pub window: Option<f64>,
    /// Sample step (s).
    #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
    pub dt: f64,
    #[command(flatten)]
    pub impact: ImpactArgs,
}

impl RunArgs {
    /// The run these flags ask for, `window` defaulting to `default_window`,
    /// with the impacts of `--impact-gap` / `--restitution`.
    pub fn spec(&self, default_window: f64) -> Result<RunSpec, CliError> {
        let impact = self.impact.law()?;
        let s = RunSpec {
            transient: self
                .transient
                .unwrap_or_else(|| transient_for(impact.as_ref())),
            window: self.window.unwrap_or(default_window),
            dt: self.dt,
            impact,
            ..Default::default()
        };
        s.validate()?;
        Ok(s)
    }
}

/// Collects per-point results. A single point that failed is an error; in
/// a sweep it is a row with only its parameters and the error as its
/// note (`unanswered` makes that row), so that one point does not lose
/// the rest.
pub fn collect<R>(
    params: &[Params],
    results: Vec<Result<R, AnalysisError>>,
    sweep: bool,
    unanswered: impl Fn(&Params, String) -> R,
) -> Result<Vec<R>, CliError> {
    params
        .iter()
        .zip(results)
        .map(|(p, r)| match r {
            Ok(r) => Ok(r),
            Err(e) if sweep => Ok(unanswered(p, e.to_string())),
            Err(e) => Err(CliError::from(e)),
        })
        .collect()
}

/// A single point whose study gave no number: its note as a usage error
/// (exit code 2), after the output was written.
/// Refuses a non-finite or non-positive value of the flag `name`.
pub fn positive(name: &str, value: f64) -> Result<(), CliError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(CliError::Usage(format!(
            "{name} must be positive, got {value}"
        )))
    }
}

/// The `--png` of a study whose figure shows one parameter point: refused
/// for a sweep, before anything is computed.
pub fn single_point_png(out: &OutputArgs, sweep: bool) -> Result<Option<&Path>, CliError> {
    match &out.png {
        Some(_) if sweep => Err(CliError::Usage(
            "--png draws a single parameter point".into(),
        )),
        png => Ok(png.as_deref()),
    }
}

pub fn single_failure(sweep: bool, missing: bool, note: &str) -> Result<(), CliError> {
    if !sweep && missing {
        Err(CliError::Usage(note.to_string()))
    } else {
        Ok(())
    }
}
