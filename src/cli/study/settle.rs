//! `stickslip study settle`.

use clap::Args;

use crate::analysis::studies::settle::{SettleOptions, SettleResult};
use crate::analysis::studies::{Settle, Study};
use crate::figures::studies::settle::{draw_sweeps, draw_traces};

use super::super::output::write_whole;
use super::super::{CliError, ImpactArgs};
use serde::Serialize;

use crate::table::{note, num, opt, Shown};

use super::common::{collect, emit, sweep, OutputArgs, StudyParams};

#[derive(Debug, Clone, Args)]
pub struct SettleArgs {
    #[command(flatten)]
    pub params: StudyParams,
    /// Initial displacement of the body from the equilibrium (m).
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub perturbation: f64,
    /// Settled at this fraction of the steady amplitude.
    #[arg(long, default_value_t = 0.95, allow_hyphen_values = true)]
    pub fraction: f64,
    /// Time limit (s) [default: 3 times the linear estimate
    /// ln(2 v / A_0) / Re(lambda), within 120 to 3600 s].
    #[arg(long, allow_hyphen_values = true)]
    pub t_max: Option<f64>,
    /// Steady: the envelope holds within --steady-tol for this long (s).
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub hold: f64,
    /// Relative band of the steady envelope.
    #[arg(long, default_value_t = 0.02, allow_hyphen_values = true)]
    pub steady_tol: f64,
    /// The PNG shows x1' against time for every point (Fig. 10) instead of
    /// the settling time against the swept parameter (Fig. 11).
    #[arg(long)]
    pub trace: bool,
    #[command(flatten)]
    pub impact: ImpactArgs,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// One CSV row of `study settle`.
#[derive(Serialize, Default)]
struct SettleRow<'a> {
    v: Shown<f64>,
    mu: Shown<f64>,
    beta: Shown<f64>,
    gamma: Shown<f64>,
    settling_time: Option<Shown<f64>>,
    growth_rate: Option<Shown<f64>>,
    predicted_time: Option<Shown<f64>>,
    steady_amplitude: Option<Shown<f64>>,
    note: Option<&'a str>,
}

impl<'a> From<&'a SettleResult> for SettleRow<'a> {
    fn from(r: &'a SettleResult) -> Self {
        Self {
            v: num(r.v),
            mu: num(r.mu),
            beta: num(r.beta),
            gamma: num(r.gamma),
            settling_time: opt(r.settling_time),
            growth_rate: opt(r.growth_rate),
            predicted_time: opt(r.predicted_time),
            steady_amplitude: opt(r.steady_amplitude),
            note: note(&r.note),
        }
    }
}

pub fn run(a: &SettleArgs) -> Result<(), CliError> {
    let pts = a.params.points(1)?;
    let opts = SettleOptions {
        perturbation: a.perturbation,
        fraction: a.fraction,
        t_max: a.t_max,
        hold: a.hold,
        steady_tol: a.steady_tol,
        impact: a.impact.law()?,
        ..SettleOptions::default()
    };
    opts.validate()?;
    let results = collect(
        &pts.params,
        sweep("settle", &pts.params, |p| Settle::run(p, &opts)),
        pts.is_sweep(),
        SettleResult::unanswered,
    )?;
    if let Some(png) = &a.output.png {
        write_whole(png, |path| match pts.axes.first() {
            Some((name, xs)) if !a.trace => Ok(draw_sweeps(path, &[(name.name(), xs, &results)])?),
            _ => Ok(draw_traces(path, &results)?),
        })?;
    }
    emit(&results, SettleRow::from, pts.is_sweep(), &a.output)?;
    match results.as_slice() {
        [r] if r.settling_time.is_none() && r.growth_rate.is_some_and(|g| g > 0.0) => {
            Err(CliError::Usage(r.note.clone()))
        }
        _ => Ok(()),
    }
}
