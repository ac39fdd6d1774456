//! `stickslip diagram`: a bifurcation (orbit) diagram along one parameter.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use crate::analysis::SectionCoord;
use crate::analysis::{
    self, AnalysisError, AnalysisOptions, DiagramColumn, DiagramSpec, JobContext, SectionKind,
};
use crate::figures::{draw_orbit_diagram, OrbitDiagram};
use crate::model::{Machine, MachineParam};
use crate::table::{num, opt, Shown};

use super::map::parse_tile;
use super::output::{distinct_outputs, print, write_file, write_whole};
use super::progress::Meter;
use super::{parse_range, CliError, ImpactArgs, ParamArgs, Range};

/// The long-run motion on a section at each value of one parameter: CSV
/// columns <param>,dir,k,t,x1,dx1,x2,dx2,w_before.
#[derive(Debug, Args)]
pub struct DiagramArgs {
    /// The parameter swept: v, mu, beta, gamma, c2, vcr, gap or restitution.
    #[arg(long, value_parser = MachineParam::parse)]
    pub param: MachineParam,
    /// Its values A:B:N (N >= 1; the sweep order when following).
    #[arg(long, value_parser = parse_range, allow_hyphen_values = true)]
    pub range: Range,
    /// What is recorded: each impact, each upward crossing of x1' = 0 (the
    /// body's turning point), or each stick onset. Default: impact with
    /// impacts on, poincare without.
    #[arg(long, value_enum)]
    pub section: Option<SectionKind>,
    /// Seconds before recording, at each value.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
    pub transient: f64,
    /// Section points recorded per value.
    #[arg(long, default_value_t = 64)]
    pub points: usize,
    /// Start each value from the previous value's final state (attractor
    /// following); otherwise every value starts at rest, in parallel.
    #[arg(long)]
    pub follow: bool,
    /// Sweep up and then down (needs --follow), so hysteresis shows.
    #[arg(long)]
    pub both_ways: bool,
    /// Only the I-th of N slices of the values (array jobs): tile 1 writes
    /// the header, so the tiles' outputs concatenated in order are the
    /// whole run's byte for byte. Not with --follow.
    #[arg(long, value_parser = parse_tile)]
    pub tile: Option<(usize, usize)>,
    /// Write the CSV here instead of stdout.
    #[arg(long, value_parser = super::output::output_file)]
    pub out: Option<PathBuf>,
    /// Draw the diagram as a PNG: dots per value (blue up, red down) over
    /// a band of each value's class on the section.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// What the PNG plots upwards. Default: w (the closing velocity) on
    /// the impact section, x1 on the others.
    #[arg(long, value_enum, requires = "png")]
    pub measure: Option<SectionCoord>,
    /// A summary per value (its period on the section, points, note) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub impact: ImpactArgs,
}

/// One CSV row (the first column, the parameter's value, is named after it
/// in the header).
#[derive(Serialize, Default)]
struct Row {
    value: Shown<f64>,
    dir: &'static str,
    k: usize,
    t: Shown<f64>,
    x1: Shown<f64>,
    dx1: Shown<f64>,
    x2: Shown<f64>,
    dx2: Shown<f64>,
    w_before: Option<Shown<f64>>,
}

/// One value of the JSON summary.
#[derive(Serialize)]
struct Summary<'a> {
    value: f64,
    dir: &'static str,
    points: usize,
    /// Period on the section (None: the points do not repeat).
    period: Option<usize>,
    note: Option<&'a str>,
}

/// A model error here comes from a value of `--range`: say so.
fn flag_error(e: AnalysisError) -> CliError {
    match e {
        AnalysisError::Model(m) => CliError::from(m).context("--range"),
        other => other.into(),
    }
}

/// The values of tile `i` of `n`: contiguous slices, the remainder spread
/// over the first ones.
fn tile_values(values: Vec<f64>, (i, n): (usize, usize)) -> Vec<f64> {
    let (q, r) = (values.len() / n, values.len() % n);
    let start = (i - 1) * q + (i - 1).min(r);
    let len = q + usize::from(i <= r);
    values.into_iter().skip(start).take(len).collect()
}

pub fn run(args: &DiagramArgs) -> Result<(), CliError> {
    let machine = Machine::new(args.params.params()?, args.impact.law()?);
    if args.tile.is_some() && args.follow {
        return Err(CliError::Usage(
            "--tile: a followed sweep cannot be split (each value starts where the previous ended)"
                .into(),
        ));
    }
    let mut values: Vec<f64> = args.range.values().collect();
    if let Some(tile) = args.tile {
        values = tile_values(values, tile);
        if values.is_empty() {
            return Err(CliError::Usage(format!(
                "--tile {}/{}: more tiles than the {} values",
                tile.0, tile.1, args.range.count
            )));
        }
    }
    let section = args.section.unwrap_or(if machine.impact.is_some() {
        SectionKind::Impact
    } else {
        SectionKind::Poincare
    });
    let spec = DiagramSpec {
        param: args.param,
        values,
        section,
        transient: args.transient,
        points: args.points,
        follow: args.follow,
        both_ways: args.both_ways,
    };
    analysis::validate_diagram(&machine, &spec).map_err(flag_error)?;
    let measure = png_measure(args, section)?;
    distinct_outputs(&[
        ("--out", args.out.as_deref()),
        ("--png", args.png.as_deref()),
    ])?;
    let opts = AnalysisOptions {
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    let columns = Meter::new("diagram", "values")
        .at_least(20)
        .run(&opts.cancel, || analysis::diagram(&machine, &spec, &opts))
        .unwrap_or(Err(AnalysisError::Cancelled))
        .map_err(flag_error)?;
    if columns.iter().all(|c| c.points.is_empty()) {
        return Err(CliError::Usage(format!(
            "--section {}: no value reached the section in its time limit ({})",
            section_name(section),
            columns
                .first()
                .and_then(|c| c.note.as_deref())
                .unwrap_or("")
        )));
    }
    for c in columns.iter().filter(|c| c.note.is_some()) {
        eprintln!(
            "{} = {}: {}",
            args.param.name(),
            c.value,
            c.note.as_deref().unwrap_or_default()
        );
    }
    let header = args.tile.is_none_or(|(i, _)| i == 1);
    let csv = csv_text(args.param, &columns, header)?;
    match &args.out {
        Some(path) => write_file(path, &csv)?,
        None if !args.json => print(&csv)?,
        None => {}
    }
    if let Some(path) = &args.png {
        let title = format!(
            "Orbit diagram: {} on the {} section",
            measure.label(),
            section_name(section)
        );
        let axis = args.param.label();
        let figure = OrbitDiagram {
            title: &title,
            param: &axis,
            measure,
            columns: &columns,
        };
        write_whole(path, |path| {
            draw_orbit_diagram(path, &figure).map_err(CliError::from)
        })?;
    }
    if args.json {
        let summary: Vec<Summary> = columns
            .iter()
            .map(|c| Summary {
                value: c.value,
                dir: c.dir.name(),
                points: c.points.len(),
                period: c.period,
                note: c.note.as_deref(),
            })
            .collect();
        let text =
            serde_json::to_string_pretty(&summary).map_err(|e| CliError::Failed(e.to_string()))?;
        print(&format!("{text}\n"))?;
    }
    Ok(())
}

/// The PNG's measure: as asked (w- only where there are impacts to close
/// on), or w- on the impact section and x1 on the others.
fn png_measure(args: &DiagramArgs, section: SectionKind) -> Result<SectionCoord, CliError> {
    match (args.measure, section) {
        (Some(SectionCoord::W), other) if other != SectionKind::Impact => {
            Err(CliError::Usage(format!(
                "--measure w: the closing velocity exists only on the impact section, not on `{}`",
                section_name(other)
            )))
        }
        (Some(m), _) => Ok(m),
        (None, s) => Ok(SectionCoord::for_section(s)),
    }
}

fn section_name(s: SectionKind) -> &'static str {
    match s {
        SectionKind::Impact => "impact",
        SectionKind::Poincare => "poincare",
        SectionKind::Stick => "stick",
    }
}

fn csv_text(
    param: MachineParam,
    columns: &[DiagramColumn],
    header: bool,
) -> Result<String, CliError> {
    let rows = columns.iter().flat_map(|c| {
        c.points.iter().enumerate().map(|(k, p)| Row {
            value: num(c.value),
            dir: c.dir.name(),
            k,
            t: num(p.t),
            x1: num(p.x[0]),
            dx1: num(p.x[1]),
            x2: num(p.x[2]),
            dx2: num(p.x[3]),
            w_before: opt(p.w_before),
        })
    });
    let body = crate::table::write_csv(Vec::new(), rows, false)
        .map_err(|e| CliError::Failed(e.to_string()))?;
    let mut text = String::new();
    if header {
        text += &format!("{},dir,k,t,x1,dx1,x2,dx2,w_before\n", param.name());
    }
    text += &String::from_utf8_lossy(&body);
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tiles cover the values once, in order, whatever N.
    #[test]
    fn tiles_partition_the_values() {
        let values: Vec<f64> = (0..10).map(f64::from).collect();
        for n in 1..=10 {
            let joined: Vec<f64> = (1..=n)
                .flat_map(|i| tile_values(values.clone(), (i, n)))
                .collect();
            assert_eq!(joined, values, "{n}");
        }
    }
}
