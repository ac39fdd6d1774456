//! `stickslip study modulation`.

use clap::Args;

use crate::analysis::figures::studies::modulation::draw;
use crate::analysis::studies::modulation::{modulation, ModulationOptions, ModulationResult};

use super::super::CliError;
use super::common::{
    collect, emit, field, positive, single_failure, single_point_png, sweep, text, CsvRow,
    OutputArgs, RunArgs, StudyParams,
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
    /// Seconds of motion drawn in the PNG.
    #[arg(long, default_value_t = 6.0, allow_hyphen_values = true)]
    pub span: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

impl CsvRow for ModulationResult {
    fn header() -> &'static str {
        "v,mu,beta,gamma,depth,mod_freq_hz,carrier_hz,mean_envelope,note"
    }
    fn row(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{},{}",
            self.v,
            self.mu,
            self.beta,
            self.gamma,
            field(self.depth),
            field(self.mod_freq_hz),
            field(self.carrier_hz),
            field(self.mean_envelope),
            text(&self.note)
        )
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
    positive("--span", a.span)?;
    let png = single_point_png(&a.output, pts.is_sweep())?;
    let o = ModulationOptions {
        run: a.run.spec(ModulationOptions::default().run.window)?,
        min_depth: a.min_depth,
    };
    let results = collect(sweep("modulation", &pts.params, |p| modulation(p, &o)))?;
    if let Some(path) = png {
        draw(path, &results[0], a.span)?;
    }
    emit(&results, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.depth.is_none(), &r.note)
}
