//! `stickslip study lobes`.

use clap::Args;

use crate::analysis::studies::lobes::{LobeOptions, LobesResult};
use crate::analysis::studies::{Lobes, Study};
use crate::figures::studies::lobes::{draw, draw_sweep};

use super::super::output::write_whole;
use super::super::CliError;
use serde::Serialize;

use crate::table::{note, num, opt, Shown};

use super::common::{
    collect, emit, positive, single_failure, sweep, OutputArgs, RunArgs, StudyParams,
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

/// One CSV row of `study lobes`.
#[derive(Serialize, Default)]
struct LobesRow<'a> {
    gamma: Shown<f64>,
    lobes: Option<usize>,
    symmetric: Option<bool>,
    floor_gamma: u64,
    asymmetry: Option<Shown<f64>>,
    small_loops: Option<usize>,
    period: &'a str,
    v: Shown<f64>,
    mu: Shown<f64>,
    beta: Shown<f64>,
    threshold: Shown<f64>,
    note: Option<&'a str>,
}

impl<'a> From<&'a LobesResult> for LobesRow<'a> {
    fn from(r: &'a LobesResult) -> Self {
        Self {
            gamma: num(r.gamma),
            lobes: r.lobes,
            symmetric: r.symmetric,
            floor_gamma: r.floor_gamma,
            asymmetry: opt(r.asymmetry),
            small_loops: r.small_loops,
            period: &r.period,
            v: num(r.v),
            mu: num(r.mu),
            beta: num(r.beta),
            threshold: num(r.threshold),
            note: note(&r.note),
        }
    }
}

pub fn run(a: &LobesArgs) -> Result<(), CliError> {
    if !(a.threshold > 0.0 && a.threshold < 1.0) {
        return Err(CliError::Usage(format!(
            "--threshold is a fraction of the envelope's range (or of the largest |x2'|) and must lie in (0, 1), got {}",
            a.threshold
        )));
    }
    let pts = a.params.points(1)?;
    positive("--symmetry-tol", a.symmetry_tol)?;
    let o = LobeOptions {
        run: a.run.spec(10.0)?,
        threshold: a.threshold,
        symmetry_tol: a.symmetry_tol,
    };
    let results = collect(
        &pts.params,
        sweep("lobes", &pts.params, |p| Lobes::run(p, &o)),
        pts.is_sweep(),
        |p, why| LobesResult::unanswered(p, o.threshold, why),
    )?;
    if let Some(png) = &a.output.png {
        write_whole(png, |path| match pts.axes.first() {
            Some((name, xs)) => Ok(draw_sweep(path, name.name(), xs, &results)?),
            None => Ok(draw(path, &results[0])?),
        })?;
    }
    emit(&results, LobesRow::from, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(pts.is_sweep(), r.lobes.is_none(), &r.note)
}
