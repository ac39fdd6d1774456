//! `stickslip study spectrum`.

use clap::Args;

use crate::analysis::studies::spectrum::{
    doubling_scan, BranchSummary, ScanStop, SpectrumOptions, SpectrumResult,
};
use crate::analysis::studies::{Spectrum, Study};
use crate::analysis::{AnalysisError, AnalysisOptions, SpecialKind};
use crate::figures::studies::spectrum::{draw, draw_scan};
use crate::model::{ParamName, Segments};

use super::super::output::{print, write_whole};
use super::super::CliError;
use serde::Serialize;

use crate::table::{note, num, opt, Shown};

use super::common::{
    collect, emit, positive, single_failure, single_point_png, sweep, OutputArgs, Points, RunArgs,
    StudyParams,
};

#[derive(Debug, Clone, Args)]
pub struct SpectrumArgs {
    #[command(flatten)]
    pub params: StudyParams,
    #[command(flatten)]
    pub run: RunArgs,
    /// Peaks reported, strongest first.
    #[arg(long, default_value_t = 8, allow_hyphen_values = true)]
    pub peaks: usize,
    /// Continue the attracting period-1 cycle in this parameter and report
    /// where a Floquet multiplier passes through -1 (period doubling): CSV
    /// lambda,period,most_negative_multiplier,largest_modulus,segments,crossed
    /// (or the whole scan with --json); --png draws the multiplier.
    #[arg(long = "continue", value_enum)]
    pub continue_in: Option<ParamName>,
    /// Continuation steps (with --continue) [default: 60].
    #[arg(long, allow_hyphen_values = true)]
    pub steps: Option<usize>,
    /// Continue towards decreasing values of the parameter (with --continue).
    #[arg(long)]
    pub down: bool,
    /// Seconds of motion drawn in the PNG.
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub span: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// One CSV row of `study spectrum`: the two strongest peaks.
#[derive(Serialize, Default)]
struct SpectrumRow<'a> {
    v: Shown<f64>,
    mu: Shown<f64>,
    beta: Shown<f64>,
    gamma: Shown<f64>,
    resolution_hz: Shown<f64>,
    peak1_hz: Option<Shown<f64>>,
    peak1_amplitude: Option<Shown<f64>>,
    peak2_hz: Option<Shown<f64>>,
    peak2_amplitude: Option<Shown<f64>>,
    period: &'a str,
    period_s: Option<Shown<f64>>,
    section_returns: Option<usize>,
    impacts_per_period: Option<usize>,
    distinct_section_points: usize,
    note: Option<&'a str>,
}

impl<'a> From<&'a SpectrumResult> for SpectrumRow<'a> {
    fn from(r: &'a SpectrumResult) -> Self {
        let hz = |k: usize| r.peaks.get(k).map(|p| num(p.freq_hz));
        let amplitude = |k: usize| r.peaks.get(k).map(|p| num(p.amplitude));
        Self {
            v: num(r.v),
            mu: num(r.mu),
            beta: num(r.beta),
            gamma: num(r.gamma),
            resolution_hz: num(r.resolution_hz),
            peak1_hz: hz(0),
            peak1_amplitude: amplitude(0),
            peak2_hz: hz(1),
            peak2_amplitude: amplitude(1),
            period: &r.period,
            period_s: opt(r.period_s),
            section_returns: r.section_returns,
            impacts_per_period: r.impacts_per_period,
            distinct_section_points: r.distinct_section_points,
            note: note(&r.note),
        }
    }
}

/// One CSV row of `study spectrum --continue`: a point of the branch.
#[derive(Serialize, Default)]
struct BranchRow<'a> {
    lambda: Shown<f64>,
    period: Shown<f64>,
    most_negative_multiplier: Option<Shown<f64>>,
    largest_modulus: Shown<f64>,
    segments: Shown<Segments<'a>>,
    crossed: Option<&'static str>,
}

impl<'a> From<&'a BranchSummary> for BranchRow<'a> {
    fn from(b: &'a BranchSummary) -> Self {
        Self {
            lambda: num(b.lambda),
            period: num(b.period),
            most_negative_multiplier: opt(b.most_negative_multiplier),
            largest_modulus: num(b.largest_modulus),
            segments: Shown(Segments(&b.segments)),
            crossed: b.crossed,
        }
    }
}

pub fn run(a: &SpectrumArgs) -> Result<(), CliError> {
    let pts = a.params.points(1)?;
    if !(1..=64).contains(&a.peaks) {
        return Err(CliError::Usage(format!(
            "--peaks must lie in 1..=64, got {}",
            a.peaks
        )));
    }
    positive("--span", a.span)?;
    match a.continue_in {
        Some(c) => continuation(a, &pts, c),
        None => spectra(a, &pts),
    }
}

/// `--continue NAME`: the branch of the attracting cycle as CSV (or the
/// scan as JSON), its period doublings and where it ended early on stderr.
fn continuation(a: &SpectrumArgs, pts: &Points, c: ParamName) -> Result<(), CliError> {
    let steps = continuation_steps(a)?;
    if pts.is_sweep() {
        return Err(CliError::Usage(
            "--continue takes a single parameter point".into(),
        ));
    }
    if a.run.impact.impact_gap.is_some() {
        return Err(CliError::Usage(
            "--continue follows the cycle of the machine without impacts; \
             it does not take --impact-gap (the impacting orbit: `stickslip orbit --impact-gap`)"
                .into(),
        ));
    }
    let dir = if a.down { -1.0 } else { 1.0 };
    let name = c.name();
    eprintln!("spectrum: continuing the cycle in {name} (--continue {name}, {steps} steps)");
    let p = &pts.params[0];
    let at = format!(
        "--continue {name} at v = {}, mu = {}, beta = {}, gamma = {}",
        p.v,
        p.mu,
        p.beta(),
        p.gamma()
    );
    // No cycle to continue (the attractor is the equilibrium) refuses the
    // point (exit code 2); a corrector that failed is a failed run.
    let scan =
        doubling_scan(p, c, dir, steps, &AnalysisOptions::default()).map_err(|e| match e {
            AnalysisError::NotFound(_) | AnalysisError::NoConvergence { .. } => {
                CliError::from(e).context(&at)
            }
            e => CliError::from(e),
        })?;
    if let Some(png) = &a.output.png {
        write_whole(png, |path| Ok(draw_scan(path, p, &scan)?))?;
    }
    // CSV of the branch to --out (or stdout); --json prints the scan.
    if a.output.json {
        if a.output.out.is_some() {
            let file_only = OutputArgs {
                json: false,
                ..a.output.clone()
            };
            emit(&scan.branch, BranchRow::from, true, &file_only)?;
        }
        let text =
            serde_json::to_string_pretty(&scan).map_err(|e| CliError::Failed(e.to_string()))?;
        print(&(text + "\n"))?;
    } else {
        emit(&scan.branch, BranchRow::from, true, &a.output)?;
    }
    let doublings = scan
        .specials
        .iter()
        .filter(|s| s.kind == SpecialKind::PeriodDoubling);
    for (s, [x, y]) in doublings.zip(&scan.period_doublings) {
        eprintln!(
            "spectrum: a multiplier passes through -1 at {name} = {} (between {name} = {x} and {name} = {y})",
            s.value
        );
    }
    if let Some(s) = &scan.stopped {
        eprintln!("spectrum: {}", stop_line(name, scan.branch.len(), steps, s));
    }
    Ok(())
}

/// The steps of `--continue`; `--steps` and `--down` without it are refused.
fn continuation_steps(a: &SpectrumArgs) -> Result<usize, CliError> {
    if a.continue_in.is_none() {
        let given: Vec<&str> = [("--steps", a.steps.is_some()), ("--down", a.down)]
            .iter()
            .filter(|f| f.1)
            .map(|f| f.0)
            .collect();
        if !given.is_empty() {
            return Err(CliError::Usage(format!(
                "{} set{} the continuation and need{} --continue mu|v|gamma",
                given.join(" and "),
                if given.len() == 1 { "s" } else { "" },
                if given.len() == 1 { "s" } else { "" },
            )));
        }
    }
    let steps = a.steps.unwrap_or(60);
    if !(1..=2000).contains(&steps) {
        return Err(CliError::Usage(format!(
            "--steps must lie in 1..=2000, got {steps}"
        )));
    }
    Ok(steps)
}

/// Where and why a continuation ended early, in one line.
pub fn stop_line(name: &str, points: usize, steps: usize, s: &ScanStop) -> String {
    let at =
        s.at.filter(|&at| at != s.last)
            .map_or(String::new(), |at| format!(" (at {name} = {at})"));
    format!(
        "the branch ended after {points} of {steps} points, at {name} = {}{at}: {}",
        s.last, s.why
    )
}

/// The spectrum study at every point (no continuation).
fn spectra(a: &SpectrumArgs, pts: &Points) -> Result<(), CliError> {
    continuation_steps(a)?;
    let png = single_point_png(&a.output, pts.is_sweep())?;
    let o = SpectrumOptions {
        run: a.run.spec(SpectrumOptions::default().run.window)?,
        max_peaks: a.peaks,
        ..SpectrumOptions::default()
    };
    let results = collect(
        &pts.params,
        sweep("spectrum", &pts.params, |p| Spectrum::run(p, &o)),
        pts.is_sweep(),
        SpectrumResult::unanswered,
    )?;
    if let Some(png) = png {
        write_whole(png, |path| Ok(draw(path, &results[0], a.span)?))?;
    }
    emit(&results, SpectrumRow::from, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(
        pts.is_sweep(),
        r.peaks.is_empty() || !r.note.is_empty(),
        &r.note,
    )
}
