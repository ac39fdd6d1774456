//! `stickslip study impact --gap A:B:N`: what the impacts do as the gap
//! varies (impact velocity, impacts per period, delivered power against
//! delta), the design question of the drill.

use clap::Args;

use crate::analysis::{gap_sweep, AnalysisOptions, GapSweep};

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
        println!("{text}");
    } else {
        print!("{}", csv(&sweep));
    }
    Ok(())
}

/// The sweep as CSV, the grazing gap in a leading comment line.
fn csv(sweep: &GapSweep) -> String {
    let mut s = match sweep.grazing_gap {
        Some(g) => format!("# grazing gap of the non-impacting cycle: {g:.6e} m\n"),
        None => "# no non-impacting cycle (no grazing gap)\n".into(),
    };
    s += "gap,regime,impacts_per_period,period,impact_velocity,impacts_per_second,delivered_power,max_multiplier\n";
    for p in &sweep.points {
        let opt = |v: Option<String>| v.unwrap_or_default();
        let max_mult = p.multipliers.first().map(|m| m.norm());
        s += &format!(
            "{},{},{},{},{},{},{},{}\n",
            p.gap,
            p.regime.replace(',', ";"),
            opt(p.impacts_per_period.map(|k| k.to_string())),
            opt(p.period.map(|t| t.to_string())),
            p.impact_velocity,
            p.impacts_per_second,
            p.delivered_power,
            opt(max_mult.map(|m| m.to_string()))
        );
    }
    s
}
