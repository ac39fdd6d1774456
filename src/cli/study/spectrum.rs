//! `stickslip study spectrum`.

use clap::{Args, ValueEnum};

use crate::analysis::figures::studies::spectrum::{draw, draw_scan};
use crate::analysis::studies::spectrum::{
    doubling_scan, spectrum, BranchSummary, SpectrumOptions, SpectrumResult,
};
use crate::analysis::{AnalysisOptions, ContinuationParam};

use super::super::CliError;
use super::common::{
    collect, emit, positive, single_failure, single_point_png, sweep, text, CsvRow, OutputArgs,
    RunArgs, StudyParams,
};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ContinueIn {
    Mu,
    V,
    Gamma,
}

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
    pub continue_in: Option<ContinueIn>,
    /// Continuation steps.
    #[arg(long, default_value_t = 60, allow_hyphen_values = true)]
    pub steps: usize,
    /// Continue towards decreasing values of the parameter.
    #[arg(long)]
    pub down: bool,
    /// Seconds of motion drawn in the PNG.
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true)]
    pub span: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

impl CsvRow for SpectrumResult {
    fn header() -> &'static str {
        "v,mu,beta,gamma,resolution_hz,peak1_hz,peak1_amplitude,peak2_hz,peak2_amplitude,period,period_s,section_returns,distinct_section_points,note"
    }
    fn row(&self) -> String {
        let pk = |k: usize| {
            self.peaks.get(k).map_or(",".to_string(), |p| {
                format!("{},{}", p.freq_hz, p.amplitude)
            })
        };
        format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            self.v,
            self.mu,
            self.beta,
            self.gamma,
            self.resolution_hz,
            pk(0),
            pk(1),
            self.period,
            self.period_s.map_or(String::new(), |t| t.to_string()),
            self.section_returns
                .map_or(String::new(), |k| k.to_string()),
            self.distinct_section_points,
            text(&self.note)
        )
    }
}

impl CsvRow for BranchSummary {
    fn header() -> &'static str {
        "lambda,period,most_negative_multiplier,largest_modulus,segments,crossed"
    }
    fn row(&self) -> String {
        format!(
            "{},{},{},{},{},{}",
            self.lambda,
            self.period,
            self.most_negative_multiplier
                .map_or(String::new(), |m| m.to_string()),
            self.largest_modulus,
            self.segments.join(" "),
            self.crossed.unwrap_or("")
        )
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
    if let Some(c) = a.continue_in {
        if pts.is_sweep() {
            return Err(CliError::Usage(
                "--continue takes a single parameter point".into(),
            ));
        }
        let param = match c {
            ContinueIn::Mu => ContinuationParam::Mu,
            ContinueIn::V => ContinuationParam::V,
            ContinueIn::Gamma => ContinuationParam::Gamma,
        };
        let dir = if a.down { -1.0 } else { 1.0 };
        eprintln!(
            "spectrum: continuing the cycle in {c:?} ({} steps)",
            a.steps
        );
        let p = &pts.params[0];
        let scan = doubling_scan(p, param, dir, a.steps, &AnalysisOptions::default())?;
        if let Some(path) = &a.output.png {
            draw_scan(path, p, &scan)?;
        }
        // CSV of the branch to --out (or stdout); --json prints the scan.
        if a.output.json {
            if a.output.out.is_some() {
                let file_only = OutputArgs {
                    json: false,
                    ..a.output.clone()
                };
                emit(&scan.branch, true, &file_only)?;
            }
            let text =
                serde_json::to_string_pretty(&scan).map_err(|e| CliError::Failed(e.to_string()))?;
            println!("{text}");
        } else {
            emit(&scan.branch, true, &a.output)?;
        }
        for [x, y] in &scan.period_doublings {
            eprintln!("spectrum: a multiplier passes through -1 between {x} and {y}");
        }
        return Ok(());
    }
    let png = single_point_png(&a.output, pts.is_sweep())?;
    let o = SpectrumOptions {
        run: a.run.spec(SpectrumOptions::default().run.window)?,
        max_peaks: a.peaks,
        ..SpectrumOptions::default()
    };
    let results = collect(sweep("spectrum", &pts.params, |p| spectrum(p, &o)))?;
    if let Some(path) = png {
        draw(path, &results[0], a.span)?;
    }
    emit(&results, pts.is_sweep(), &a.output)?;
    let r = &results[0];
    single_failure(
        pts.is_sweep(),
        r.peaks.is_empty() || !r.note.is_empty(),
        &r.note,
    )
}
