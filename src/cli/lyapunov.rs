//! `stickslip lyapunov`: the Lyapunov spectrum at one point, with or
//! without impacts.

use clap::Args;

use crate::analysis::{self, AnalysisOptions, LyapunovSettings};

use super::{CliError, ImpactArgs, ParamArgs};

/// The whole spectrum of 4 Lyapunov exponents of the nonsmooth flow
/// (saltation matrices at every switch and impact, QR re-orthonormalisation).
#[derive(Debug, Args)]
pub struct LyapunovArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub impact: ImpactArgs,
    /// Seconds simulated before the exponents are counted.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
    pub transient: f64,
    /// Seconds over which the exponents are counted (at least the transient).
    #[arg(long, default_value_t = 200.0, allow_hyphen_values = true)]
    pub time: f64,
    /// Stop counting after this many impacts (needs --impact-gap); --time
    /// is then the limit.
    #[arg(long, requires = "impact_gap")]
    pub impacts: Option<u64>,
    /// The JSON summary (exponents, running estimates, spread) instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &LyapunovArgs) -> Result<(), CliError> {
    let p = args.params.params()?;
    let law = args.impact.law()?;
    let settings = LyapunovSettings {
        transient: args.transient,
        time: args.time,
        impacts: args.impacts,
        ..LyapunovSettings::default()
    };
    settings.validate().map_err(CliError::from)?;
    let opts = AnalysisOptions {
        impact: law,
        ..AnalysisOptions::default()
    };
    let s = analysis::lyapunov_spectrum(&p, &settings, &opts)
        .map_err(|e| CliError::from(e.over_budget(&p, "the Lyapunov run")))?;
    let text = if args.json {
        serde_json::to_string_pretty(&s).map_err(|e| CliError::Failed(e.to_string()))?
    } else {
        let mut t = String::new();
        for (i, (e, spread)) in s.exponents.iter().zip(&s.spread).enumerate() {
            let v = e.value();
            t += &if v.is_finite() {
                format!("lambda{} = {v:+.6} /s (spread {spread:.1e})\n", i + 1)
            } else {
                format!(
                    "lambda{} = -inf (a stick phase collapses a direction)\n",
                    i + 1
                )
            };
        }
        t += &format!(
            "over {:.1} s after a {} s transient: {} impacts, {} events",
            s.time, args.transient, s.impacts, s.switches
        );
        t
    };
    super::output::print(&format!("{text}\n"))
}
