//! `stickslip orbit --impact-gap D --continue PARAM --range A:B`: the
//! impacting orbit the machine settles to, continued in one parameter,
//! with its special points and why each end of the branch ended.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, BranchEnd, ImpactBranch, ImpactRegime,
};
use crate::model::{Machine, MachineParam};
use crate::table::{csv_text, num, Shown};

use super::output::{output_file, print, say, write_file};
use super::CliError;

/// What `orbit` continues, and where the branch goes.
#[derive(Debug, Args)]
pub struct ContinueArgs {
    /// Continue the attracting impacting orbit in this parameter: v, mu,
    /// beta, gamma, c2, vcr, gap or restitution (needs --impact-gap).
    #[arg(long = "continue", value_parser = MachineParam::parse, requires = "range")]
    pub param: Option<MachineParam>,
    /// The parameter's range A:B; the start's value must lie inside.
    #[arg(long, value_parser = parse_interval, requires = "param", allow_hyphen_values = true)]
    pub range: Option<(f64, f64)>,
    /// At most this many points each way.
    #[arg(long, default_value_t = 200, requires = "param")]
    pub steps: usize,
    /// The branch as CSV: value,period,impacts,stable,max_multiplier,delivered_power,near_miss,min_y,w_before.
    #[arg(long, value_parser = output_file, requires = "param")]
    pub out: Option<PathBuf>,
}

/// `A:B` with A < B, both finite.
fn parse_interval(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("expected A:B, got `{s}`"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("`{t}` is not a finite number"))
    };
    let (a, b) = (num(a)?, num(b)?);
    if a >= b {
        return Err(format!("needs A < B, got {a}:{b}"));
    }
    Ok((a, b))
}

/// One CSV row of the branch.
#[derive(Serialize, Default)]
struct Row {
    value: Shown<f64>,
    period: Shown<f64>,
    impacts: usize,
    stable: bool,
    max_multiplier: Shown<f64>,
    delivered_power: Shown<f64>,
    near_miss: Option<Shown<f64>>,
    min_y: Shown<f64>,
    /// The closing velocities of the period, `;`-separated.
    w_before: String,
}

fn rows(b: &ImpactBranch) -> Vec<Row> {
    b.points
        .iter()
        .map(|p| Row {
            value: num(p.value),
            period: num(p.period),
            impacts: p.impacts,
            stable: p.stable,
            max_multiplier: num(p.multipliers.first().map_or(0.0, |m| m.norm())),
            delivered_power: num(p.delivered_power),
            near_miss: p.near_miss.is_finite().then_some(num(p.near_miss)),
            min_y: num(p.min_y),
            w_before: p
                .impact_velocities
                .iter()
                .map(|w| w.to_string())
                .collect::<Vec<_>>()
                .join(";"),
        })
        .collect()
}

fn end_text(param: &str, e: &BranchEnd) -> String {
    match e {
        BranchEnd::LeftRange { value } => format!("left the range at {param} = {value}"),
        BranchEnd::Vanished { value, why } => format!("ended at {param} = {value}: {why}"),
        BranchEnd::Budget { value } => format!("spent its --steps at {param} = {value}"),
        BranchEnd::Grazed { value } => format!(
            "grazed at {param} = {value}: a near miss reaches the gap, a new impact is born"
        ),
    }
}

/// Finds the attracting impacting orbit of `machine` and continues it.
pub fn run(machine: &Machine, args: &ContinueArgs, json: bool) -> Result<(), CliError> {
    let (Some(param), Some(range)) = (args.param, args.range) else {
        return Err(CliError::Usage("--continue needs --range A:B".into()));
    };
    let Some(law) = machine.impact else {
        return Err(CliError::Usage(
            "--continue: orbit continues impacting orbits (give --impact-gap); \
             for the cycles without impacts use `study spectrum --continue`"
                .into(),
        ));
    };
    if args.steps < 2 {
        return Err(CliError::Usage("--steps: at least 2".into()));
    }
    let start = param.get(machine).unwrap_or(f64::NAN);
    if !(range.0..=range.1).contains(&start) {
        return Err(CliError::Usage(format!(
            "--range {}:{}: the start's {} = {start} lies outside",
            range.0,
            range.1,
            param.name()
        )));
    }
    for x in [range.0, range.1] {
        param
            .with(machine, x)
            .map_err(|e| CliError::Usage(format!("--range: {} = {x}: {e}", param.name())))?;
    }
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    let orbit = match analysis::impact_regime(&machine.params, &law, &opts) {
        Ok(ImpactRegime::Periodic { orbit }) => orbit,
        Ok(other) => {
            return Err(CliError::Usage(format!(
                "--continue: the machine settles to no stable impacting orbit here ({}), \
                 so there is none to continue",
                other.label()
            )))
        }
        Err(e) => return Err(e.into()),
    };
    let branch = analysis::continue_impact_orbit(machine, &orbit, param, range, args.steps, &opts)
        .map_err(|e| match e {
            AnalysisError::Setting { name, why } => CliError::Usage(format!("--{name}: {why}")),
            other => other.into(),
        })?;
    let name = param.name();
    for e in &branch.ends {
        eprintln!("the branch {}", end_text(name, e));
    }
    let csv = csv_text(rows(&branch), true);
    if let Some(path) = &args.out {
        write_file(path, &csv)?;
    }
    if json {
        let text =
            serde_json::to_string_pretty(&branch).map_err(|e| CliError::Failed(e.to_string()))?;
        return print(&(text + "\n"));
    }
    say!(
        "{} points from {name} = {} to {}; start: {} impacts per period, period {:.6} s",
        branch.points.len(),
        branch.points.first().map_or(f64::NAN, |p| p.value),
        branch.points.last().map_or(f64::NAN, |p| p.value),
        orbit.impacts,
        orbit.period
    );
    for s in &branch.specials {
        let m = s
            .multipliers
            .iter()
            .map(|m| format!("{:+.6}{:+.6}i", m.re, m.im))
            .collect::<Vec<_>>()
            .join(", ");
        say!(
            "{} at {name} = {} (multipliers {m})",
            s.kind.label(),
            s.value
        );
    }
    if args.out.is_none() {
        print(&csv)?;
    }
    Ok(())
}
