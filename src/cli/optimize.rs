//! `stickslip optimize --vary gap[,gamma,...] --within A:B[,C:D,...]`: the
//! largest delivered power on a stable attractor over a box, and how close
//! the optimum sits to a fold, a grazing or a stick onset.

use clap::Args;

use crate::analysis::{
    optimize_power, AnalysisError, AnalysisOptions, Limit, Margin, PowerOptimum, SearchOptions,
};
use crate::model::{Machine, MachineParam};
use crate::sim::effects::ImpactLaw;

use super::orbit_branch::parse_interval;
use super::output::{print, say};
use super::{CliError, ImpactArgs, ParamArgs};

/// Finds the largest delivered power on a stable attractor (a stable
/// impacting orbit or chatter-contact cycle) over a box of parameters: a
/// scan, then a compass search that converges on kinks where the motion
/// changes type; then continues the optimum's orbit in each varied
/// parameter and reports the nearest fold, grazing or stick onset each way.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The parameters to vary, comma-separated: v, mu, beta, gamma, c2,
    /// vcr, gap, restitution.
    #[arg(long, value_delimiter = ',', value_parser = MachineParam::parse, required = true)]
    pub vary: Vec<MachineParam>,
    /// Their bounds, in the same order: A:B[,C:D,...] with A < B.
    #[arg(long, value_delimiter = ',', value_parser = parse_interval, required = true, allow_hyphen_values = true)]
    pub within: Vec<(f64, f64)>,
    /// Values per parameter in the first scan of the box.
    #[arg(long, default_value_t = 9)]
    pub scan: usize,
    /// Stop when each step is below this fraction of its parameter's range.
    #[arg(long, default_value_t = 1e-4, allow_hyphen_values = true)]
    pub tol: f64,
    /// Stop after this many evaluations (each one run to the attractor).
    #[arg(long, default_value_t = 2000)]
    pub max_evaluations: usize,
    /// Seeded starts around the equilibrium run at the optimum, to find a
    /// coexisting attractor (0: skip).
    #[arg(long, default_value_t = 16)]
    pub starts: usize,
    /// Print JSON instead of the summary.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub params: ParamArgs,
    /// Impacts (needed: the power is that of the blows). With `--vary gap`
    /// and no --impact-gap, the search starts at the gap's lower bound.
    #[command(flatten)]
    pub impact: ImpactArgs,
}

/// Each varied parameter with its bounds.
type SearchBox = Vec<(MachineParam, f64, f64)>;

/// The machine and the box, checked before any work.
fn setup(args: &OptimizeArgs) -> Result<(Machine, SearchBox), CliError> {
    let usage = |m: String| Err(CliError::Usage(m));
    if args.vary.len() != args.within.len() {
        return usage(format!(
            "--within: {} bounds for the {} parameters of --vary",
            args.within.len(),
            args.vary.len()
        ));
    }
    for (i, p) in args.vary.iter().enumerate() {
        if args.vary[..i].contains(p) {
            return usage(format!("--vary: `{}` is named twice", p.name()));
        }
    }
    let vary: SearchBox = args
        .vary
        .iter()
        .zip(&args.within)
        .map(|(&p, &(lo, hi))| (p, lo, hi))
        .collect();
    let params = args.params.params()?;
    let law = match args.impact.law()? {
        Some(law) => law,
        None => match vary.iter().find(|(p, _, _)| *p == MachineParam::Gap) {
            Some(&(_, lo, _)) => ImpactLaw {
                gap: lo,
                restitution: args.impact.restitution,
            },
            None => {
                return usage(
                    "--impact-gap: the delivered power is that of the blows: give \
                     --impact-gap (or --vary gap)"
                        .into(),
                )
            }
        },
    };
    let machine = Machine::new(params, Some(law));
    // Every corner of the box must be a valid machine.
    for corner in 0..1usize << vary.len() {
        let at = vary
            .iter()
            .enumerate()
            .try_fold(machine, |m, (i, &(p, lo, hi))| {
                let x = if corner >> i & 1 == 0 { lo } else { hi };
                p.with(&m, x)
                    .map_err(|e| CliError::Usage(format!("--within: {} = {x}: {e}", p.name())))
            })?;
        super::params::check_point(&at.params)
            .map_err(|e| CliError::Usage(format!("--within: a corner of the box: {e}")))?;
    }
    Ok((machine, vary))
}

pub fn run(args: &OptimizeArgs) -> Result<(), CliError> {
    let (machine, vary) = setup(args)?;
    let search = SearchOptions {
        scan: args.scan,
        rel_tol: args.tol,
        max_evaluations: args.max_evaluations,
    };
    let opts = AnalysisOptions {
        impact: machine.impact,
        ..AnalysisOptions::default()
    };
    if args.starts > 10_000 {
        return Err(CliError::Usage(format!(
            "--starts: at most 10000, got {}",
            args.starts
        )));
    }
    let found =
        optimize_power(&machine, &vary, &search, args.starts, &opts).map_err(|e| match e {
            AnalysisError::NotFound(_) => CliError::from(e)
                .context("--within: no stable attractor that delivers blows in the box"),
            other => other.into(),
        })?;
    if args.json {
        let text =
            serde_json::to_string_pretty(&found).map_err(|e| CliError::Failed(e.to_string()))?;
        return print(&format!("{text}\n"));
    }
    summary(&found)
}

fn summary(o: &PowerOptimum) -> Result<(), CliError> {
    let at: Vec<String> = o
        .vary
        .iter()
        .zip(&o.at)
        .zip(&o.last_step)
        .map(|((p, x), h)| format!("{p} = {x} (within {h:.1e})"))
        .collect();
    say!("optimum: {}", at.join(", "));
    let m = &o.merit;
    say!(
        "  {:.6} W on {}: {:.4} impacts/s, {:.6} J per blow",
        m.delivered_power,
        m.label,
        m.impacts_per_second,
        m.blow_energy
    );
    say!(
        "  {} evaluations ({} of the scan feasible){}",
        o.evaluations,
        o.feasible_in_scan,
        if o.converged {
            ""
        } else {
            "; NOT converged: the evaluation budget ran out"
        }
    );
    if let Some(note) = &o.margin_note {
        say!("margins: {note}");
    }
    for g in &o.margins {
        say!("margins in {}: {}", g.param, margin_text(g));
    }
    if let Some(b) = &o.basins {
        let n: usize = b.attractors.iter().map(|a| a.starts).sum();
        say!(
            "attractors from {n} starts around the equilibrium: {}",
            b.attractors.len()
        );
        for a in &b.attractors {
            say!(
                "  {} {}{}: {:.0} % of the starts",
                a.class.name(),
                a.period.map_or(String::new(), |t| format!("{t:.6} s")),
                a.impacts_per_period.map_or(String::new(), |k| format!(
                    ", {k} impact{} per period",
                    if k == 1 { "" } else { "s" }
                )),
                100.0 * a.fraction
            );
        }
    }
    Ok(())
}

fn margin_text(g: &Margin) -> String {
    let side = |l: &Limit, d: f64| match l {
        Limit::Bound { value } => format!("{d:.3e} to the bound {value}"),
        other => format!("{d:.3e} to the {} at {}", other.label(), other.value()),
    };
    format!(
        "below {}; above {}",
        side(&g.below, g.below_margin),
        side(&g.above, g.above_margin)
    )
}
