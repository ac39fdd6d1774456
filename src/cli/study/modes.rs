//! `stickslip study modes`.

use clap::Args;

use crate::analysis::figures::studies::modes::{draw_map, draw_motion, draw_sweep};
use crate::analysis::studies::modes::{modes, ModesResult};

use super::super::CliError;
use super::common::{
    collect, emit, field, positive, single_failure, sweep, text, CsvRow, OutputArgs, RunArgs,
    StudyParams,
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

impl CsvRow for ModesResult {
    fn header() -> &'static str {
        "v,mu,beta,gamma,phase_lag_deg,amplitude_ratio,mode,freq_hz,linear1_hz,linear1_ratio,linear2_hz,linear2_ratio,nearest_linear_mode,note"
    }
    fn row(&self) -> String {
        let [a, b] = self.linear_modes;
        format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            self.v,
            self.mu,
            self.beta,
            self.gamma,
            field(self.phase_lag_deg),
            field(self.amplitude_ratio),
            self.mode.map_or("", |m| m.as_str()),
            field(self.freq_hz),
            a.freq_hz,
            a.shape_ratio,
            b.freq_hz,
            b.shape_ratio,
            self.nearest_linear_mode
                .map_or(String::new(), |k| k.to_string()),
            text(&self.note)
        )
    }
}

pub fn run(a: &ModesArgs) -> Result<(), CliError> {
    let pts = a.params.points(2)?;
    let spec = a.run.spec(10.0)?;
    positive("--span", a.span)?;
    let results = collect(sweep("modes", &pts.params, |p| modes(p, &spec)))?;
    if let Some(path) = &a.output.png {
        match pts.axes.as_slice() {
            [] => draw_motion(path, &results[0], a.span)?,
            [(name, xs)] => draw_sweep(path, name, xs, &results)?,
            [(b, _), (g, _)] if *b == "beta" && *g == "gamma" => draw_map(path, &results)?,
            _ => {
                return Err(CliError::Usage(
                    "the mode map is drawn over --beta A:B:N --gamma A:B:N".into(),
                ))
            }
        }
    }
    emit(&results, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.mode.is_none(), &r.note)
}
