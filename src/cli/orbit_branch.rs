//! `stickslip orbit --continue PARAM --range A:B`: the orbit the machine
//! settles to (impacting with --impact-gap, else the cycle without
//! impacts) continued in one parameter, with its special points, why each
//! end of the branch ended, the doubled branches with --switch and a PNG.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use crate::analysis::{
    self, AnalysisOptions, Branch, BranchMeasure, SwitchedBranch, MAX_BRANCH_STEPS,
};
use crate::figures::draw_branch;
use crate::model::{Machine, MachineParam, ParamName};
use crate::table::{csv_text, num, Shown};

use super::output::{distinct_outputs, output_file, print, say, write_file, write_whole};
use super::params::check_point;
use super::CliError;

/// What `orbit` continues, and where the branch goes.
#[derive(Debug, Args)]
pub struct ContinueArgs {
    /// Continue the attracting orbit in this parameter: v, mu, beta, gamma,
    /// c2, vcr, gap or restitution (the last two need --impact-gap). With
    /// --impact-gap the impacting orbit, else the cycle without impacts.
    #[arg(long = "continue", value_parser = MachineParam::parse, requires = "range")]
    pub param: Option<MachineParam>,
    /// The parameter's range A:B; the start's value must lie inside.
    #[arg(long, value_parser = parse_interval, requires = "param", allow_hyphen_values = true)]
    pub range: Option<(f64, f64)>,
    /// At most this many points each way.
    #[arg(long, default_value_t = 200, requires = "param")]
    pub steps: usize,
    /// At each period doubling, continue the doubled branch too (2k impacts
    /// for k) and append it, labelled, to the output.
    #[arg(long, requires = "param")]
    pub switch: bool,
    /// The branch as CSV (`#` comment lines first: each branch and its ends):
    /// branch,value,period,impacts,stable,max_multiplier,multipliers,
    /// delivered_power,near_miss,min_y,special,w_before.
    #[arg(long, value_parser = output_file, requires = "param")]
    pub out: Option<PathBuf>,
    /// The branch drawn as a PNG: --measure against the parameter, stable
    /// solid, unstable dashed, special points labelled.
    #[arg(long, value_parser = output_file, requires = "param")]
    pub png: Option<PathBuf>,
    /// What the PNG plots upwards. Default: the delivered power with
    /// impacts, x1 on the section without.
    #[arg(long, value_enum, requires = "png")]
    pub measure: Option<BranchMeasure>,
}

/// `A:B` with A < B, both finite.
pub(super) fn parse_interval(s: &str) -> Result<(f64, f64), String> {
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

/// One CSV row of a branch.
#[derive(Serialize, Default)]
struct Row<'a> {
    branch: &'a str,
    value: Shown<f64>,
    period: Shown<f64>,
    impacts: usize,
    stable: bool,
    max_multiplier: Shown<f64>,
    /// The multipliers `re+imi`, `;`-separated.
    multipliers: String,
    delivered_power: Shown<f64>,
    near_miss: Option<Shown<f64>>,
    min_y: Shown<f64>,
    /// The special points located between the previous row and this one.
    special: String,
    /// The closing velocities of the period, `;`-separated.
    w_before: String,
}

fn joined<T>(xs: &[T], f: impl Fn(&T) -> String) -> String {
    xs.iter().map(f).collect::<Vec<_>>().join(";")
}

fn rows<'a>(name: &'a str, b: &Branch) -> Vec<Row<'a>> {
    b.points
        .iter()
        .enumerate()
        .map(|(i, p)| Row {
            branch: name,
            value: num(p.value),
            period: num(p.period),
            impacts: p.impacts,
            stable: p.stable,
            max_multiplier: num(p.multipliers.first().map_or(0.0, |m| m.norm())),
            multipliers: joined(&p.multipliers, |m| format!("{}{:+}i", m.re, m.im)),
            delivered_power: num(p.delivered_power),
            near_miss: p.near_miss.is_finite().then_some(num(p.near_miss)),
            min_y: num(p.min_y),
            special: b
                .specials
                .iter()
                .filter(|s| s.between.1 == i)
                .map(|s| s.kind.label())
                .collect::<Vec<_>>()
                .join(";"),
            w_before: joined(&p.impact_velocities, |w| w.to_string()),
        })
        .collect()
}

/// `orbit --continue --json`: the first branch's own fields, the doubled
/// branches and the notes.
#[derive(Serialize)]
struct BranchJson<'a> {
    /// "impacting" or "without impacts".
    orbit: &'static str,
    #[serde(flatten)]
    branch: &'a Branch,
    switched: &'a [SwitchedBranch],
    notes: &'a [String],
}

/// Refuses a range that leaves the validated parameter space at either
/// end, naming --range and the flag of the failing parameter.
fn check_range(
    machine: &Machine,
    param: MachineParam,
    (lo, hi): (f64, f64),
) -> Result<(), CliError> {
    let start = param.get(machine).unwrap_or(f64::NAN);
    let name = param.name();
    if !(lo..=hi).contains(&start) {
        return Err(CliError::Usage(format!(
            "--range {lo}:{hi}: the start's {name} = {start} lies outside"
        )));
    }
    for x in [lo, hi] {
        let end =
            |why: String| CliError::Usage(format!("--range {lo}:{hi}: at {name} = {x}: {why}"));
        let ratio = matches!(
            param,
            MachineParam::Physical(ParamName::Beta | ParamName::Gamma)
        );
        if ratio && x <= 0.0 {
            return Err(end(format!("{name} must stay positive")));
        }
        let m = param.with(machine, x).map_err(|e| end(e.to_string()))?;
        check_point(&m.params).map_err(|e| end(e.to_string()))?;
    }
    Ok(())
}

/// The branch of the orbit the machine settles to (the analysis's
/// [`analysis::branch_start`], as the app's branch view) and that orbit in
/// words; a start with no stable orbit is refused, saying what the
/// attractor is.
fn first_branch(
    machine: &Machine,
    args: &ContinueArgs,
    param: MachineParam,
    range: (f64, f64),
    opts: &AnalysisOptions,
) -> Result<(Branch, String), CliError> {
    let start = analysis::branch_start(machine, opts)
        .map_err(|e| CliError::from(e).context("--continue"))?;
    let b = start.follow(machine, param, range, args.steps, opts)?;
    Ok((b, start.describe()))
}

/// The comment lines of the CSV: each branch, its ends and the notes.
fn comments(all: &[(&str, &Branch, String)], notes: &[String]) -> String {
    let mut out = String::new();
    for (name, b, what) in all {
        out += &format!("# branch {name}: {what}\n");
        for e in &b.ends {
            out += &format!("# branch {name} {}\n", e.describe(b.param, None));
        }
    }
    for n in notes {
        out += &format!("# note: {n}\n");
    }
    out
}

/// Finds the attracting orbit of `machine` and continues it.
pub fn run(machine: &Machine, args: &ContinueArgs, json: bool) -> Result<(), CliError> {
    let (Some(param), Some(range)) = (args.param, args.range) else {
        return Err(CliError::Usage("--continue needs --range A:B".into()));
    };
    if !(2..=MAX_BRANCH_STEPS).contains(&args.steps) {
        return Err(CliError::Usage(format!(
            "--steps {}: between 2 and {MAX_BRANCH_STEPS}",
            args.steps
        )));
    }
    if machine.impact.is_none() && !matches!(param, MachineParam::Physical(_)) {
        return Err(CliError::Usage(format!(
            "--continue {}: the impact law's parameter needs --impact-gap",
            param.name()
        )));
    }
    if let (None, Some(m)) = (machine.impact, args.measure.filter(|m| m.needs_impacts())) {
        return Err(CliError::Usage(format!(
            "--measure {}: the cycle without impacts delivers no blows (give --impact-gap)",
            if m == BranchMeasure::W { "w" } else { "power" }
        )));
    }
    check_range(machine, param, range)?;
    distinct_outputs(&[
        ("--out", args.out.as_deref()),
        ("--png", args.png.as_deref()),
    ])?;
    let opts = AnalysisOptions {
        impact: machine.impact,
        ..AnalysisOptions::default()
    };
    let (branch, what) = first_branch(machine, args, param, range, &opts)?;
    let (switched, mut notes) = if args.switch {
        analysis::switch_at_doublings(machine, &branch, param, range, args.steps, &opts)?
    } else {
        (Vec::new(), Vec::new())
    };
    if args.switch && switched.is_empty() && notes.is_empty() {
        notes.push("--switch: no period doubling on the branch, so no doubled branch".into());
    }
    let name = param.name();
    let mut all = vec![("main", &branch, what)];
    let labels: Vec<String> = (1..=switched.len())
        .map(|i| format!("doubled{i}"))
        .collect();
    for (l, s) in labels.iter().zip(&switched) {
        all.push((l.as_str(), &s.branch, s.label.clone()));
    }
    for (l, b, _) in &all {
        for e in &b.ends {
            eprintln!("the branch {l} {}", e.describe(name, None));
        }
    }
    for n in &notes {
        eprintln!("note: {n}");
    }
    let mut csv = comments(&all, &notes);
    csv += &csv_text(all.iter().flat_map(|(l, b, _)| rows(l, b)), true);
    if let Some(path) = &args.out {
        write_file(path, &csv)?;
    }
    if let Some(path) = &args.png {
        let measure = args.measure.unwrap_or(if machine.impact.is_some() {
            BranchMeasure::Power
        } else {
            BranchMeasure::X1
        });
        let drawn: Vec<(&str, &Branch)> = all.iter().map(|(l, b, _)| (*l, *b)).collect();
        let title = format!("orbit branch in {name}");
        write_whole(path, |p| {
            Ok(draw_branch(p, &title, &param.label(), &drawn, measure)?)
        })?;
    }
    if json {
        let out = BranchJson {
            orbit: if machine.impact.is_some() {
                "impacting"
            } else {
                "without impacts"
            },
            branch: &branch,
            switched: &switched,
            notes: &notes,
        };
        let text =
            serde_json::to_string_pretty(&out).map_err(|e| CliError::Failed(e.to_string()))?;
        return print(&(text + "\n"));
    }
    for (l, b, what) in &all {
        say!(
            "branch {l}: {} points from {name} = {} to {}; {what}",
            b.points.len(),
            b.points.first().map_or(f64::NAN, |p| p.value),
            b.points.last().map_or(f64::NAN, |p| p.value),
        );
        for s in &b.specials {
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
    }
    if args.out.is_none() {
        print(&csv)?;
    }
    Ok(())
}
