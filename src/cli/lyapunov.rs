//! `stickslip lyapunov`: the Lyapunov spectrum at one point, with or
//! without impacts, or lambda1 again from a section's return map.

use clap::Args;
use serde::Serialize;

use crate::analysis::{
    self, AnalysisOptions, LyapunovMethod, LyapunovSettings, LyapunovSpectrum, SectionLyapunov,
    SectionName,
};

use super::{CliError, ImpactArgs, ParamArgs};

/// The whole spectrum of 4 Lyapunov exponents of the nonsmooth flow
/// (saltation matrices at every switch and impact, QR re-orthonormalisation),
/// or with `--method section` lambda1 from two nearby trajectories on the
/// section's return map, a cross-check that linearises nothing.
#[derive(Debug, Args)]
pub struct LyapunovArgs {
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub impact: ImpactArgs,
    /// Seconds simulated before the exponents are counted.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
    pub transient: f64,
    /// Seconds over which the exponents are counted (at least the transient,
    /// and at least 10 periods of the fastest mode).
    #[arg(long, default_value_t = 200.0, allow_hyphen_values = true)]
    pub time: f64,
    /// Stop counting after this many impacts (needs --impact-gap); --time
    /// is then the limit.
    #[arg(long, requires = "impact_gap")]
    pub impacts: Option<u64>,
    /// flow: the spectrum from the variational equations; section: lambda1
    /// from the return map of the impact section (x1' = 0 rising without
    /// impacts).
    #[arg(long, value_enum, default_value_t = LyapunovMethod::Flow)]
    pub method: LyapunovMethod,
    /// The JSON summary (exponents, running estimates, spread) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The JSON of `--method section`: the estimate, named.
#[derive(Serialize)]
struct SectionJson<'a> {
    method: LyapunovMethod,
    #[serde(flatten)]
    estimate: &'a SectionLyapunov,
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
    settings.validate_at(&p).map_err(CliError::from)?;
    let opts = AnalysisOptions {
        impact: law,
        ..AnalysisOptions::default()
    };
    let text = match args.method {
        LyapunovMethod::Flow => {
            let s = analysis::lyapunov_spectrum(&p, &settings, &opts)
                .map_err(|e| CliError::from(e.over_budget(&p, "the Lyapunov run")))?;
            if args.json {
                json(&s)?
            } else {
                flow_text(&s, args.transient)
            }
        }
        LyapunovMethod::Section => {
            let s = analysis::section_lyapunov(&p, &settings, &opts)
                .map_err(|e| CliError::from(e.over_budget(&p, "the section estimate")))?;
            if args.json {
                json(&SectionJson {
                    method: LyapunovMethod::Section,
                    estimate: &s,
                })?
            } else {
                section_text(&s, args.transient)
            }
        }
    };
    super::output::print(&format!("{text}\n"))
}

fn json<T: Serialize>(value: &T) -> Result<String, CliError> {
    serde_json::to_string_pretty(value).map_err(|e| CliError::Failed(e.to_string()))
}

fn flow_text(s: &LyapunovSpectrum, transient: f64) -> String {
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
        s.time, transient, s.impacts, s.switches
    );
    t
}

fn section_text(s: &SectionLyapunov, transient: f64) -> String {
    let section = match s.section {
        SectionName::Impact => "the impact section (just after each impact)",
        SectionName::BodyVelocity => "the section x1' = 0 rising",
    };
    format!(
        "lambda1 = {:+.6} /s (spread {:.1e}) from the return map of {section}\n\
         over {:.1} s after a {} s transient: {} returns, {:+.6} per return",
        s.largest, s.spread, s.time, transient, s.returns, s.per_return
    )
}
