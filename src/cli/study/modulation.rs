//! `stickslip study modulation`.

use clap::Args;

use crate::analysis::studies::modulation::{ModulationOptions, ModulationResult};
use crate::analysis::studies::{Modulation, Study};
use crate::figures::studies::modulation::draw;

use super::super::output::write_whole;
use super::super::CliError;
use serde::Serialize;

use crate::table::{note, num, opt, Shown};

use super::common::{
    collect, emit, positive, single_failure, single_point_png, sweep, OutputArgs, RunArgs,
    StudyParams,
};

#[derive(Debug, Clone, Args)]
pub struct ModulationArgs {
    #[command(flatten)]
    pub params: StudyParams,
    #[command(flatten)]
    pub run: RunArgs,
    /// Below this depth the motion counts as unmodulated.
    #[arg(long, default_value_t = 0.02, allow_hyphen_values = true)]
    pub min_depth: f64,
    /// Seconds of motion drawn in the PNG, at most the recorded window
    /// [default: 6, or the window if shorter].
    #[arg(long, allow_hyphen_values = true)]
    pub span: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// One CSV row of `study modulation`.
#[derive(Serialize, Default)]
struct ModulationRow<'a> {
    v: Shown<f64>,
    mu: Shown<f64>,
    beta: Shown<f64>,
    gamma: Shown<f64>,
    depth: Option<Shown<f64>>,
    mod_freq_hz: Option<Shown<f64>>,
    carrier_hz: Option<Shown<f64>>,
    mean_envelope: Option<Shown<f64>>,
    note: Option<&'a str>,
}

impl<'a> From<&'a ModulationResult> for ModulationRow<'a> {
    fn from(r: &'a ModulationResult) -> Self {
        Self {
            v: num(r.v),
            mu: num(r.mu),
            beta: num(r.beta),
            gamma: num(r.gamma),
            depth: opt(r.depth),
            mod_freq_hz: opt(r.mod_freq_hz),
            carrier_hz: opt(r.carrier_hz),
            mean_envelope: opt(r.mean_envelope),
            note: note(&r.note),
        }
    }
}

pub fn run(a: &ModulationArgs) -> Result<(), CliError> {
    let pts = a.params.points(1)?;
    if !(a.min_depth >= 0.0 && a.min_depth < 1.0) {
        return Err(CliError::Usage(format!(
            "--min-depth must lie in [0, 1), got {}",
            a.min_depth
        )));
    }
    let png = single_point_png(&a.output, pts.is_sweep())?;
    let o = ModulationOptions {
        run: a.run.spec(ModulationOptions::default().run.window)?,
        min_depth: a.min_depth,
    };
    let span = drawn_span(a.span, o.run.window)?;
    for p in &pts.params {
        o.validate_at(p).map_err(CliError::from)?;
    }
    let results = collect(
        &pts.params,
        sweep("modulation", &pts.params, |p| Modulation::run(p, &o)),
        pts.is_sweep(),
        ModulationResult::unanswered,
    )?;
    if let Some(png) = png {
        write_whole(png, |path| Ok(draw(path, &results[0], span)?))?;
    }
    emit(&results, ModulationRow::from, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.depth.is_none(), &r.note)
}

/// The PNG's span: `--span` if given (positive, and no longer than the
/// recorded window, which is all there is to draw), else 6 s or the window
/// if shorter.
fn drawn_span(span: Option<f64>, window: f64) -> Result<f64, CliError> {
    match span {
        None => Ok(DEFAULT_SPAN.min(window)),
        Some(s) => {
            positive("--span", s)?;
            if s > window {
                return Err(CliError::Usage(format!(
                    "--span {} s is longer than the recorded window ({window} s, --window): \
                     the figure draws at most the window",
                    seconds(s)
                )));
            }
            Ok(s)
        }
    }
}

/// A duration as the user would write it (1e308, not 309 digits).
fn seconds(s: f64) -> String {
    if s.abs() >= 1e6 {
        format!("{s:e}")
    } else {
        format!("{s}")
    }
}

/// Seconds drawn without `--span`.
const DEFAULT_SPAN: f64 = 6.0;
