//! `stickslip study lobes`.

use clap::Args;

use crate::analysis::figures::studies::lobes::{draw, draw_sweep};
use crate::analysis::studies::lobes::{lobes, LobeOptions, LobesResult};

use super::super::CliError;
use super::common::{
    collect, emit, field, positive, single_failure, sweep, text, CsvRow, OutputArgs, RunArgs,
    StudyParams,
};

#[derive(Debug, Clone, Args)]
pub struct LobesArgs {
    #[command(flatten)]
    pub params: StudyParams,
    #[command(flatten)]
    pub run: RunArgs,
    /// Smallest lobe as a fraction of the largest turn's x2' extent (the
    /// smaller turns are the small loops near the abscissa).
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    pub threshold: f64,
    /// Largest mirror distance (in portrait extents) still symmetric.
    #[arg(long, default_value_t = 0.02, allow_hyphen_values = true)]
    pub symmetry_tol: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

impl CsvRow for LobesResult {
    fn header() -> &'static str {
        "gamma,lobes,symmetric,floor_gamma,asymmetry,small_loops,period,v,mu,beta,threshold,note"
    }
    fn row(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            self.gamma,
            self.lobes.map_or(String::new(), |l| l.to_string()),
            self.symmetric.map_or(String::new(), |s| s.to_string()),
            self.floor_gamma,
            field(self.asymmetry),
            self.small_loops.map_or(String::new(), |l| l.to_string()),
            self.period,
            self.v,
            self.mu,
            self.beta,
            self.threshold,
            text(&self.note)
        )
    }
}

pub fn run(a: &LobesArgs) -> Result<(), CliError> {
    let pts = a.params.points(1)?;
    positive("--symmetry-tol", a.symmetry_tol)?;
    let o = LobeOptions {
        run: a.run.spec(10.0)?,
        threshold: a.threshold,
        symmetry_tol: a.symmetry_tol,
    };
    let results = collect(sweep("lobes", &pts.params, |p| lobes(p, &o)))?;
    if let Some(path) = &a.output.png {
        match pts.axes.first() {
            Some((name, xs)) => draw_sweep(path, name, xs, &results)?,
            None => draw(path, &results[0])?,
        }
    }
    emit(&results, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.lobes.is_none(), &r.note)
}
