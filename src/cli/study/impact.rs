//! `stickslip study impact --gap A:B:N`: what the impacts do as the gap
//! varies (impact velocity, impacts per period, delivered power against
//! delta), the design question of the drill.

use clap::Args;
use serde::Serialize;

use crate::analysis::{gap_sweep, AnalysisOptions, GapPoint, GapSweep};
use crate::table::{csv_text, num, opt, Shown};

use crate::cli::output::print;
use crate::cli::{parse_range, CliError, ParamArgs, Range};

#[derive(Debug, Clone, Args)]
pub struct ImpactStudyArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    /// The gaps delta (m): A:B:N, N points from A to B.
    #[arg(long, value_parser = parse_range, allow_hyphen_values = true)]
    pub gap: Range,
    /// Coefficient of restitution r in [0, 1].
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub restitution: f64,
    /// Print JSON instead of CSV.
    #[arg(long)]
    pub json: bool,
}

/// Runs the sweep and prints CSV (or JSON) on stdout.
pub fn run(args: &ImpactStudyArgs) -> Result<(), CliError> {
    let p = args.params.params()?;
    if args.gap.count > 400 {
        return Err(CliError::Usage(format!(
            "--gap asks for {} points; at most 400",
            args.gap.count
        )));
    }
    let gaps: Vec<f64> = args.gap.values().collect();
    if let Some(bad) = gaps.iter().find(|g| **g < 0.0) {
        return Err(CliError::Usage(format!(
            "--gap: a gap must be >= 0, got {bad}"
        )));
    }
    if !(args.restitution.is_finite() && (0.0..=1.0).contains(&args.restitution)) {
        return Err(CliError::Usage(format!(
            "--restitution must lie in [0, 1], got {}",
            args.restitution
        )));
    }
    let sweep = gap_sweep(&p, args.restitution, &gaps, &AnalysisOptions::default())
        .map_err(|e| CliError::Failed(e.to_string()))?;
    if args.json {
        let text =
            serde_json::to_string_pretty(&sweep).map_err(|e| CliError::Failed(e.to_string()))?;
        print(&(text + "\n"))
    } else {
        print(&csv(&sweep))
    }
}

/// One CSV row of `study impact`.
#[derive(Serialize, Default)]
struct GapRow {
    gap: Shown<f64>,
    regime: String,
    impacts_per_period: Option<usize>,
    period: Option<Shown<f64>>,
    impact_velocity: Shown<f64>,
    impacts_per_second: Shown<f64>,
    delivered_power: Shown<f64>,
    max_multiplier: Option<Shown<f64>>,
}

impl From<&GapPoint> for GapRow {
    fn from(p: &GapPoint) -> Self {
        Self {
            gap: num(p.gap),
            // Commas would split the field for readers that do not unquote.
            regime: p.regime.replace(',', ";"),
            impacts_per_period: p.impacts_per_period,
            period: opt(p.period),
            impact_velocity: num(p.impact_velocity),
            impacts_per_second: num(p.impacts_per_second),
            delivered_power: num(p.delivered_power),
            max_multiplier: opt(p.multipliers.first().map(|m| m.norm())),
        }
    }
}

/// The sweep as CSV; the grazing gap goes to stderr, so that stdout is a
/// plain CSV table any reader takes.
fn csv(sweep: &GapSweep) -> String {
    match sweep.grazing_gap {
        Some(g) => eprintln!("grazing gap of the non-impacting cycle: {g:.6e} m"),
        None => eprintln!("no non-impacting cycle (no grazing gap)"),
    }
    csv_text(sweep.points.iter().map(GapRow::from), true)
}
