//! `stickslip basins`: coexisting attractors and their basins at one point.

use std::path::{Path, PathBuf};

use clap::Args;
use serde::Serialize;

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, AttractorClass, BasinReport, BasinSpec, JobContext,
    SectionKind, SettleBudget, StartBox, StartOutcome, COORDS,
};
use crate::figures::palette;
use crate::figures::panels::draw_cells;
use crate::model::{Machine, State};
use crate::table::{csv_text, num, Shown};

use super::map::parse_tile;
use super::output::{print, write_file, write_whole};
use super::progress::Meter;
use super::{CliError, ImpactArgs, ParamArgs};

/// Runs K seeded starts from a box around the equilibrium to their
/// attractors and groups them by recurrence on the section: each attractor
/// with its class, period, impacts, w- values, largest exponent and basin
/// fraction (a summary on stderr); CSV of the starts
/// start,x1,dx1,x2,dx2,attractor,class,decided_at.
#[derive(Debug, Args)]
pub struct BasinsArgs {
    /// Starts in the sample (K >= 1).
    #[arg(long, default_value_t = 64)]
    pub starts: usize,
    /// Half-widths of the box around the equilibrium: x1,dx1,x2,dx2 (m, m/s).
    /// With impacts, starts with the striker past the gap are redrawn.
    #[arg(long = "box", value_parser = super::simulate::parse_state, default_value = "0.03,1,0.03,1", allow_hyphen_values = true)]
    pub half: State,
    /// Seed of the sample (the same seed, the same starts).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The section recurrence is looked for on: impact (default with
    /// impacts), poincare (x1' = 0 rising) or stick; a start that stops
    /// impacting falls back to poincare.
    #[arg(long, value_enum)]
    pub section: Option<SectionKind>,
    /// Seconds before a start's first recurrence check.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub transient: f64,
    /// Seconds a start may run in all; one that has not repeated by then is
    /// counted as transient.
    #[arg(long, default_value_t = 600.0, allow_hyphen_values = true)]
    pub budget: f64,
    /// Section points a start may record before it counts as transient.
    #[arg(long, default_value_t = 20_000)]
    pub max_points: usize,
    /// Seconds each attractor's exponents are counted over.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub lyapunov_time: f64,
    /// Write the starts' CSV here instead of stdout (with --tile: the tile file).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The attractors as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Draw a basin slice: a grid of starts over two coordinates of the box
    /// (the others at the equilibrium), coloured per attractor.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// The slice's coordinates A,B (two of x1, dx1, x2, dx2).
    #[arg(long, default_value = "x1,dx1")]
    pub slice: String,
    /// The slice's starts per side.
    #[arg(long, default_value_t = 24)]
    pub grid: usize,
    /// Only the I-th of N slices of the starts, written with --out as a
    /// tile file for --merge (array jobs).
    #[arg(long, value_parser = parse_tile, requires = "out", conflicts_with_all = ["png", "merge"])]
    pub tile: Option<(usize, usize)>,
    /// Join tile files (from --tile, the same flags) into the whole run's
    /// output, byte for byte.
    #[arg(long, num_args = 1.., value_name = "TILE")]
    pub merge: Option<Vec<PathBuf>>,
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub impact: ImpactArgs,
}

/// The slice's two coordinate indices.
fn parse_slice(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || {
        CliError::Usage(format!(
            "--slice: expected two different coordinates of {} as A,B, got `{s}`",
            COORDS.join(", ")
        ))
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    match (
        analysis::coord_index(a.trim()),
        analysis::coord_index(b.trim()),
    ) {
        (Some(a), Some(b)) if a != b => Ok((a, b)),
        _ => Err(bad()),
    }
}

/// One CSV row.
#[derive(Serialize, Default)]
struct Row {
    start: usize,
    x1: Shown<f64>,
    dx1: Shown<f64>,
    x2: Shown<f64>,
    dx2: Shown<f64>,
    attractor: usize,
    class: &'static str,
    decided_at: Shown<f64>,
}

/// The JSON summary.
#[derive(Serialize)]
struct Json<'a> {
    starts: usize,
    seed: u64,
    #[serde(flatten)]
    report: &'a BasinReport,
    match_tol: f64,
    recur_tol: f64,
}

/// The starts of tile `i` of `n`: contiguous, the remainder spread over
/// the first tiles.
fn tile_range(k: usize, (i, n): (usize, usize)) -> std::ops::Range<usize> {
    let (q, r) = (k / n, k % n);
    let start = (i - 1) * q + (i - 1).min(r);
    start..start + q + usize::from(i <= r)
}

/// The starts' progress, shown for runs of 20 starts or more.
const METER: Meter = Meter::new("basins", "starts").at_least(20);

pub fn run(args: &BasinsArgs) -> Result<(), CliError> {
    let machine = Machine::new(args.params.params()?, args.impact.law()?);
    let spec = BasinSpec {
        starts: args.starts,
        seed: args.seed,
        half: args.half,
        section: args.section.unwrap_or(if machine.impact.is_some() {
            SectionKind::Impact
        } else {
            SectionKind::Poincare
        }),
        budget: SettleBudget {
            transient: args.transient,
            time: args.budget,
            points: args.max_points,
        },
        lyapunov_time: args.lyapunov_time,
    };
    let start_box = analysis::validate_basins(&machine, &spec).map_err(CliError::from)?;
    if !(args.lyapunov_time.is_finite() && (1.0..=1e5).contains(&args.lyapunov_time)) {
        return Err(CliError::Usage(format!(
            "--lyapunov-time must lie in [1, 1e5] s, got {}",
            args.lyapunov_time
        )));
    }
    let slice = match &args.png {
        Some(_) => {
            if !(2..=512).contains(&args.grid) {
                return Err(CliError::Usage(format!(
                    "--grid must lie in 2..=512, got {}",
                    args.grid
                )));
            }
            Some(parse_slice(&args.slice)?)
        }
        None => None,
    };
    let fingerprint = format!("# settings {machine:?} {spec:?}");
    let opts = AnalysisOptions {
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    let outcomes = if let Some(paths) = &args.merge {
        read_tiles(paths, &fingerprint, spec.starts)?
    } else {
        let range = args
            .tile
            .map_or(0..spec.starts, |t| tile_range(spec.starts, t));
        if range.is_empty() {
            return Err(CliError::Usage(format!(
                "--tile: more tiles than the {} starts",
                spec.starts
            )));
        }
        METER
            .run(&opts.cancel, || {
                analysis::run_starts(&machine, &spec, &start_box, range, &opts)
            })
            .unwrap_or(Err(AnalysisError::Cancelled))
            .map_err(CliError::from)?
    };
    if let (Some((i, n)), Some(out)) = (args.tile, &args.out) {
        let mut text = format!("# stickslip basins tile {i}/{n}\n{fingerprint}\n");
        for o in &outcomes {
            text += &analysis::outcome_line(o);
            text += "\n";
        }
        return write_file(out, &text);
    }
    let mut all = outcomes;
    let grid_states = slice.map(|s| start_box.slice(&machine, s, args.grid));
    if let Some(states) = &grid_states {
        eprintln!("basins: the slice, {} starts", states.len());
        let found = METER
            .run(&opts.cancel, || {
                analysis::run_states(&machine, &spec, states, spec.starts, &opts)
            })
            .unwrap_or(Err(AnalysisError::Cancelled))
            .map_err(CliError::from)?;
        all.extend(found.into_iter().flatten());
    }
    let report = analysis::group_outcomes(&machine, &spec, start_box, &all, spec.starts, &opts)
        .map_err(CliError::from)?;
    eprint!("{}", summary(&spec, &report));
    let csv = csv_text(rows(&all[..spec.starts], &report), true);
    match &args.out {
        Some(path) => write_file(path, &csv)?,
        None if !args.json => print(&csv)?,
        None => {}
    }
    if let (Some(path), Some(states), Some(s)) = (&args.png, &grid_states, slice) {
        draw_slice(
            path,
            &machine,
            &report,
            states,
            &all[spec.starts..],
            s,
            spec.starts,
        )?;
    }
    if args.json {
        let j = Json {
            starts: spec.starts,
            seed: spec.seed,
            report: &report,
            match_tol: analysis::MATCH_TOL,
            recur_tol: crate::analysis::RECUR_TOL,
        };
        let text = serde_json::to_string_pretty(&j).map_err(|e| CliError::Failed(e.to_string()))?;
        print(&format!("{text}\n"))?;
    }
    Ok(())
}

fn rows<'a>(
    outcomes: &'a [StartOutcome],
    report: &'a BasinReport,
) -> impl Iterator<Item = Row> + 'a {
    outcomes.iter().zip(&report.assignment).map(|(o, &id)| Row {
        start: o.index,
        x1: num(o.x0[0]),
        dx1: num(o.x0[1]),
        x2: num(o.x0[2]),
        dx2: num(o.x0[3]),
        attractor: id,
        class: report
            .attractors
            .iter()
            .find(|a| a.id == id)
            .map_or("", |a| a.class.name()),
        decided_at: num(o.t),
    })
}

/// The tiles' outcomes in start order, refused unless they come from the
/// same settings and hold every start once.
fn read_tiles(
    paths: &[PathBuf],
    fingerprint: &str,
    starts: usize,
) -> Result<Vec<StartOutcome>, CliError> {
    let mut all: Vec<StartOutcome> = Vec::new();
    for path in paths {
        let text = std::fs::read_to_string(path)
            .map_err(|e| CliError::io(format!("cannot read {}", path.display()), e))?;
        let mut lines = text.lines();
        let head = lines.next().unwrap_or_default();
        if !head.starts_with("# stickslip basins tile ") {
            return Err(CliError::Usage(format!(
                "--merge: {} is not a basins tile file",
                path.display()
            )));
        }
        if lines.next() != Some(fingerprint) {
            return Err(CliError::Usage(format!(
                "--merge: {} was computed with other flags than these (give the tiles' flags)",
                path.display()
            )));
        }
        for line in lines {
            all.push(analysis::parse_outcome(line).ok_or_else(|| {
                CliError::Usage(format!(
                    "--merge: {}: `{line}` is not a start",
                    path.display()
                ))
            })?);
        }
    }
    all.sort_by_key(|o| o.index);
    for (i, o) in all.iter().enumerate() {
        if o.index != i {
            return Err(CliError::Usage(format!(
                "--merge: start {i} is {} (a tile missing or given twice)",
                if o.index > i {
                    "missing"
                } else {
                    "there twice"
                }
            )));
        }
    }
    if all.len() != starts {
        return Err(CliError::Usage(format!(
            "--merge: the tiles hold {} of the {starts} starts (a tile missing?)",
            all.len()
        )));
    }
    Ok(all)
}

/// The printed summary: the box, then one line per attractor.
fn summary(spec: &BasinSpec, r: &BasinReport) -> String {
    let b: &StartBox = &r.start_box;
    let mut t = format!(
        "box: (x1, dx1, x2, dx2) = ({}) +- ({}), {} starts, seed {}\n",
        join(&b.center),
        join(&b.half),
        spec.starts,
        spec.seed
    );
    for a in &r.attractors {
        t += &format!("attractor {}: {}", a.id, a.class.name());
        if let Some(p) = a.period {
            t += &format!(", period {p:.6} s");
        }
        if let Some(k) = a.impacts_per_period {
            t += &format!(", {k} impact{} per period", if k == 1 { "" } else { "s" });
        }
        if !a.w_before.is_empty() {
            t += &format!(", w- = [{}] m/s", join(&a.w_before));
        }
        match a.lambda1 {
            Some(l) if l.value().is_finite() => match a.window {
                Some(w) => {
                    t += &format!(
                        ", lambda1 = {:+.4} /s (spread {:.1e} over {w:.0} s)",
                        l.value(),
                        a.lambda1_spread.unwrap_or(0.0)
                    )
                }
                None => t += &format!(", lambda1 = {:+.4} /s (an eigenvalue)", l.value()),
            },
            Some(_) => t += ", lambda1 = -inf",
            None => {}
        }
        t += &format!(
            ", basin {:.4} ({} of {} starts)",
            a.fraction, a.starts, spec.starts
        );
        if !a.consistent {
            t += "; INCONSISTENT: the exponent does not fit the class";
        }
        if let Some(n) = &a.note {
            t += &format!("; {n}");
        }
        t += "\n";
    }
    t
}

fn join(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The basin slice PNG: one cell per grid start, its attractor's colour.
fn draw_slice(
    path: &Path,
    m: &Machine,
    r: &BasinReport,
    states: &[Option<State>],
    found: &[StartOutcome],
    (a, b): (usize, usize),
    first: usize,
) -> Result<(), CliError> {
    let colour = |id: usize| {
        let transient = r
            .attractors
            .iter()
            .any(|x| x.id == id && x.class == AttractorClass::Transient);
        palette::rgb(palette::attractor(id, transient))
    };
    let blocked = palette::rgb(crate::theme::fill::EQUILIBRIUM);
    let mut cells = Vec::with_capacity(states.len());
    let mut found_at = found.iter().zip(&r.assignment[first..]).peekable();
    let n = (states.len() as f64).sqrt().round() as usize;
    let points = r.start_box.slice_points((a, b), n);
    for (k, (x, &[u, w])) in states.iter().zip(&points).enumerate() {
        let c = match (x, found_at.peek()) {
            (Some(_), Some((o, &id))) if o.index == first + k => {
                found_at.next();
                colour(id)
            }
            _ => blocked,
        };
        cells.push((u, w, c));
    }
    let labels: Vec<String> = r.attractors.iter().map(attractor_label).collect();
    let mut legend: Vec<(&str, plotters::style::RGBColor)> = r
        .attractors
        .iter()
        .zip(&labels)
        .map(|(x, l)| (l.as_str(), colour(x.id)))
        .collect();
    if states.iter().any(Option::is_none) {
        legend.push(("striker past the gap", blocked));
    }
    let title = match m.impact {
        Some(l) => format!(
            "Basins at v = {}, mu = {} (gap {} mm, r = {})",
            m.params.v,
            m.params.mu,
            1e3 * l.gap,
            l.restitution
        ),
        None => format!("Basins at v = {}, mu = {}", m.params.v, m.params.mu),
    };
    let axes = (axis_name(a), axis_name(b));
    write_whole(path, |p| {
        draw_cells(p, &title, (&axes.0, &axes.1), &cells, &legend).map_err(CliError::from)
    })
}

fn axis_name(c: usize) -> String {
    ["x1 (m)", "x1' (m/s)", "x2 (m)", "x2' (m/s)"][c].to_string()
}

fn attractor_label(a: &analysis::BasinAttractor) -> String {
    match (a.period, a.impacts_per_period) {
        (Some(p), Some(k)) => format!(
            "{}: {} {p:.4} s, {k} impact{}",
            a.id,
            a.class.name(),
            if k == 1 { "" } else { "s" }
        ),
        _ => format!("{}: {}", a.id, a.class.name()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tiles cover the starts once, in order, whatever N.
    #[test]
    fn tiles_partition_the_starts() {
        for n in 1..=10 {
            let joined: Vec<usize> = (1..=n).flat_map(|i| tile_range(10, (i, n))).collect();
            assert_eq!(joined, (0..10).collect::<Vec<_>>(), "{n}");
        }
    }
}
