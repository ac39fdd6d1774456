//! `stickslip study settle`.

use clap::Args;

use crate::analysis::figures::studies::settle::{draw_sweeps, draw_traces};
use crate::analysis::studies::settle::{settle, SettleOptions, SettleResult};

use super::super::CliError;
use super::common::{emit, field, sweep, text, CsvRow, OutputArgs, StudyParams};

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
    /// Time limit (s).
    #[arg(long, default_value_t = 120.0, allow_hyphen_values = true)]
    pub t_max: f64,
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
    pub output: OutputArgs,
}

impl CsvRow for SettleResult {
    fn header() -> &'static str {
        "v,mu,beta,gamma,settling_time,growth_rate,predicted_time,steady_amplitude,note"
    }
    fn row(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{},{}",
            self.v,
            self.mu,
            self.beta,
            self.gamma,
            field(self.settling_time),
            field(self.growth_rate),
            field(self.predicted_time),
            field(self.steady_amplitude),
            text(&self.note)
        )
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
        ..SettleOptions::default()
    };
    opts.validate()?;
    let results = sweep("settle", &pts.params, |p| settle(p, &opts))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(path) = &a.output.png {
        match pts.axes.first() {
            Some((name, xs)) if !a.trace => draw_sweeps(path, &[(name, xs, &results)])?,
            _ => draw_traces(path, &results)?,
        }
    }
    emit(&results, pts.is_sweep(), &a.output)?;
    match results.as_slice() {
        [r] if r.settling_time.is_none() && r.growth_rate.is_some_and(|g| g > 0.0) => {
            Err(CliError::Usage(r.note.clone()))
        }
        _ => Ok(()),
    }
}
