//! `stickslip study modes`.

use clap::Args;

use crate::analysis::studies::modes::ModesResult;
use crate::analysis::studies::{Modes, Study};
use crate::figures::studies::modes::{draw_map, draw_motion, draw_sweep};

use super::super::output::write_whole;
use super::super::CliError;
use serde::Serialize;

use crate::model::ParamName;
use crate::table::{note, num, opt, Shown};

use super::common::{
    collect, emit, positive, single_failure, sweep, OutputArgs, RunArgs, StudyParams,
};

#[derive(Debug, Clone, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub params: StudyParams,
    #[command(flatten)]
    pub run: RunArgs,
    /// Seconds of motion drawn in the PNG of a single point.
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    pub span: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// One CSV row of `study modes`.
#[derive(Serialize, Default)]
struct ModesRow<'a> {
    v: Shown<f64>,
    mu: Shown<f64>,
    beta: Shown<f64>,
    gamma: Shown<f64>,
    phase_lag_deg: Option<Shown<f64>>,
    amplitude_ratio: Option<Shown<f64>>,
    mode: Option<&'static str>,
    freq_hz: Option<Shown<f64>>,
    linear1_hz: Shown<f64>,
    linear1_ratio: Shown<f64>,
    linear2_hz: Shown<f64>,
    linear2_ratio: Shown<f64>,
    nearest_linear_mode: Option<usize>,
    note: Option<&'a str>,
}

impl<'a> From<&'a ModesResult> for ModesRow<'a> {
    fn from(r: &'a ModesResult) -> Self {
        let [a, b] = r.linear_modes;
        Self {
            v: num(r.v),
            mu: num(r.mu),
            beta: num(r.beta),
            gamma: num(r.gamma),
            phase_lag_deg: opt(r.phase_lag_deg),
            amplitude_ratio: opt(r.amplitude_ratio),
            mode: r.mode.map(|m| m.as_str()),
            freq_hz: opt(r.freq_hz),
            linear1_hz: num(a.freq_hz),
            linear1_ratio: num(a.shape_ratio),
            linear2_hz: num(b.freq_hz),
            linear2_ratio: num(b.shape_ratio),
            nearest_linear_mode: r.nearest_linear_mode,
            note: note(&r.note),
        }
    }
}

pub fn run(a: &ModesArgs) -> Result<(), CliError> {
    let pts = a.params.points(2)?;
    let spec = a.run.spec(10.0)?;
    positive("--span", a.span)?;
    let results = collect(
        &pts.params,
        sweep("modes", &pts.params, |p| Modes::run(p, &spec)),
        pts.is_sweep(),
        ModesResult::unanswered,
    )?;
    if let Some(png) = &a.output.png {
        write_whole(png, |path| match pts.axes.as_slice() {
            [] => Ok(draw_motion(path, &results[0], a.span)?),
            [(name, xs)] => Ok(draw_sweep(path, name.name(), xs, &results)?),
            [(ParamName::Beta, _), (ParamName::Gamma, _)] => Ok(draw_map(path, &results)?),
            _ => Err(CliError::Usage(
                "the mode map is drawn over --beta A:B:N --gamma A:B:N".into(),
            )),
        })?;
    }
    emit(&results, ModesRow::from, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.mode.is_none(), &r.note)
}
