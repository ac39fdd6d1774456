//! `stickslip design --x PARAM A:B:N --y PARAM A:B:N`: the drill's figure
//! of merit (delivered power, blow energy, impacts per second, the class
//! of the attractor) over two parameters of the impacting machine, warm
//! started along each row; CSV, `--json`, a `--png` heat map, and tiles of
//! rows that `design merge` joins byte for byte.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use serde::Serialize;

use crate::analysis::{
    self, best_cell, design_csv, design_curve_starts, design_machine, design_marks, design_plane,
    AnalysisError, AnalysisOptions, BestCell, Curve, DesignAxis, DesignCell, DesignPixel,
    JobContext, PlaneStart,
};
use crate::figures::draw_design;
use crate::model::{Machine, MachineParam};
use crate::sim::effects::ImpactLaw;

use super::map::parse_tile;
use super::map::tile::{tile_rows, Tiled};
use super::output::{check_outputs, output_file, print, write_file, write_whole};
use super::params::check_point;
use super::progress::Meter;
use super::{parse_range, CliError, ImpactArgs, ParamArgs};

mod tiles;

#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct DesignArgs {
    #[command(subcommand)]
    pub merge: Option<DesignSub>,
    /// The x axis: a parameter (v, mu, beta, gamma, c2, vcr, gap,
    /// restitution) and its grid A:B:N; each row runs along x, warm started.
    #[arg(long, num_args = 2, value_names = ["PARAM", "A:B:N"], allow_hyphen_values = true, required = true)]
    pub x: Vec<String>,
    /// The y axis: another parameter and its grid A:B:M (the rows).
    #[arg(long, num_args = 2, value_names = ["PARAM", "A:B:M"], allow_hyphen_values = true, required = true)]
    pub y: Vec<String>,
    /// The CSV (or with --json the JSON) file [default: stdout].
    #[arg(long, value_parser = output_file)]
    pub out: Option<PathBuf>,
    /// JSON instead of CSV: every cell's attractors in full, and the best.
    #[arg(long, conflicts_with = "tile")]
    pub json: bool,
    /// The heat map of the power with the class boundaries and the
    /// impacting orbits' curves in the plane.
    #[arg(long, value_parser = output_file)]
    pub png: Option<PathBuf>,
    /// Compute only slice I of N of the y rows; `design merge` joins the
    /// N tile files into the map one run writes.
    #[arg(long, value_parser = parse_tile, requires = "out", conflicts_with = "png")]
    pub tile: Option<(usize, usize)>,
    /// Simulated from the stuck start before the attractor is watched (s).
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
    pub transient: f64,
    #[command(flatten)]
    pub params: ParamArgs,
    #[command(flatten)]
    pub impact: ImpactArgs,
}

#[derive(Debug, Subcommand)]
pub enum DesignSub {
    /// Joins the tiles of `design --tile I/N` into the map one run writes.
    ///
    /// The tiles, in any order, are joined in row order; the merge refuses
    /// tiles of different maps, a missing or repeated tile, and lines that
    /// are not the grid's or not sane. More: docs/cluster.md.
    Merge {
        /// The tiles' files, in any order.
        #[arg(required = true)]
        tiles: Vec<PathBuf>,
        #[arg(long, value_parser = output_file)]
        out: PathBuf,
        /// The merged map's heat map.
        #[arg(long, value_parser = output_file)]
        png: Option<PathBuf>,
    },
}

/// `--x PARAM A:B:N` as an axis, or a refusal naming the flag.
fn axis(flag: &str, words: &[String]) -> Result<DesignAxis, CliError> {
    let usage = |why: String| CliError::Usage(format!("{flag}: {why}"));
    let [name, grid] = words else {
        return Err(usage("expected PARAM A:B:N".into()));
    };
    let param = MachineParam::parse(name).map_err(usage)?;
    let r = parse_range(grid).map_err(usage)?;
    if r.start >= r.end {
        return Err(usage(format!(
            "{name} {grid}: needs A < B (lo < hi), got {}:{}",
            r.start, r.end
        )));
    }
    Ok(DesignAxis {
        param,
        start: r.start,
        end: r.end,
        count: r.count,
    })
}

/// The machine at one grid point, checked as every command checks a
/// point; a refusal names the axes' flags and values.
fn checked_cell(
    m: &Machine,
    (x, y): (&DesignAxis, &DesignAxis),
    (xv, yv): (f64, f64),
    flags: &str,
) -> Result<Machine, CliError> {
    let at = |why: String| {
        CliError::Usage(format!(
            "{flags} ({} = {xv}, {} = {yv}): {why}",
            x.param.name(),
            y.param.name()
        ))
    };
    let cell = design_machine(m, (x, y), (xv, yv)).map_err(|e| at(e.to_string()))?;
    check_point(&cell.params).map_err(|e| at(e.to_string()))?;
    // A ratio is set through a square (k2 from gamma^2, ...): a value the
    // machine does not read back (a negative gamma) is not a machine.
    for (a, want) in [(x, xv), (y, yv)] {
        let got = a.param.get(&cell).unwrap_or(f64::NAN);
        let reads_back = (got - want).abs() <= 1e-9 * want.abs();
        if !reads_back {
            return Err(at(format!(
                "{} = {want} is not a machine (it reads back {got}): it must be positive",
                a.param.name()
            )));
        }
    }
    Ok(cell)
}

/// Refuses a grid any of whose points (in the rows computed) leaves the
/// validated parameter space, before any work: the x values at the first
/// y, the y values at the first x (naming one flag), then every cell.
fn check_grid(
    m: &Machine,
    (x, y): (&DesignAxis, &DesignAxis),
    rows: std::ops::Range<usize>,
) -> Result<(), CliError> {
    for xv in x.values() {
        checked_cell(m, (x, y), (xv, y.start), "--x")?;
    }
    for yv in y.values() {
        checked_cell(m, (x, y), (x.start, yv), "--y")?;
    }
    for j in rows {
        for xv in x.values() {
            checked_cell(m, (x, y), (xv, y.value(j)), "--x / --y")?;
        }
    }
    Ok(())
}

/// The impact law: the flags', or with gap an axis and no --impact-gap,
/// the axis' first gap (the cells set their own).
fn law_for(args: &DesignArgs, (x, y): (&DesignAxis, &DesignAxis)) -> Result<ImpactLaw, CliError> {
    if let Some(law) = args.impact.law()? {
        return Ok(law);
    }
    match [x, y].into_iter().find(|a| a.param == MachineParam::Gap) {
        Some(a) => Ok(ImpactLaw {
            gap: a.start,
            restitution: args.impact.restitution,
        }),
        None => Err(CliError::Usage(
            "--impact-gap: the design map is the impacts' power: give --impact-gap D \
             (or make gap an axis)"
                .into(),
        )),
    }
}

/// The JSON of a design map.
#[derive(Serialize)]
struct DesignJson<'a> {
    x: &'a DesignAxis,
    y: &'a DesignAxis,
    machine: &'a Machine,
    transient: f64,
    /// The largest delivered power on a stable attractor.
    best: Option<BestCell<'a>>,
    /// The impacting orbits' curves in the plane (points in (x, y)).
    curves: &'a [Curve],
    cells: &'a [DesignCell],
}

/// The impacting orbits' fold, PD, NS and GI+ curves in the map's plane,
/// seeded also from the map's stable periodic cells (none, with a note,
/// where no branch through it has such a point or the continuation
/// fails).
fn plane_curves(
    machine: &Machine,
    (x, y): (&DesignAxis, &DesignAxis),
    starts: &[PlaneStart],
    transient: f64,
) -> Vec<Curve> {
    let opts = AnalysisOptions {
        transient,
        impact: machine.impact,
        ..AnalysisOptions::default()
    };
    let plane = design_plane(x, y);
    eprintln!("design: tracing the impacting orbits' curves in the plane");
    match analysis::plane_impact_curves(machine, plane, starts, &opts) {
        Ok(cs) => {
            let names: Vec<&str> = cs.iter().map(|c| c.kind.as_str()).collect();
            eprintln!(
                "design: curves: {}",
                if names.is_empty() {
                    "none".into()
                } else {
                    names.join(", ")
                }
            );
            cs.into_iter()
                .map(|c| Curve {
                    kind: c.kind,
                    points: c.points,
                })
                .collect()
        }
        Err(e) => {
            eprintln!("design: no curves drawn: {e}");
            Vec::new()
        }
    }
}

/// Draws the heat map, the analysis' marks over `pixels` (row order, all
/// computed) and the curves (through a temporary file).
fn draw_png(
    path: &Path,
    (x, y): (&DesignAxis, &DesignAxis),
    law: &ImpactLaw,
    pixels: &[DesignPixel],
    curves: &[Curve],
) -> Result<(), CliError> {
    let cells: Vec<Option<DesignPixel>> = pixels.iter().cloned().map(Some).collect();
    let marks = design_marks(x, y, &cells);
    let title = format!(
        "Delivered power (W), r = {}: black lines class boundaries, dots coexisting",
        law.restitution
    );
    let (xl, yl) = (x.param.label(), y.param.label());
    write_whole(path, |path| {
        draw_design(path, &title, (&xl, &yl), (x, y), pixels, &marks, curves)
            .map_err(CliError::from)
    })
}

pub fn run(args: &DesignArgs) -> Result<(), CliError> {
    if let Some(DesignSub::Merge { tiles, out, png }) = &args.merge {
        return tiles::merge(tiles, out, png.as_deref());
    }
    let (x, y) = (axis("--x", &args.x)?, axis("--y", &args.y)?);
    if x.param == y.param {
        return Err(CliError::Usage(format!(
            "--y {}: the same parameter as --x; map two different ones",
            y.param.name()
        )));
    }
    if !(args.transient.is_finite() && (0.0..=1e5).contains(&args.transient)) {
        return Err(CliError::Usage(format!(
            "--transient must lie in 0..=100000 s, got {}",
            args.transient
        )));
    }
    let p = args.params.params()?;
    let law = law_for(args, (&x, &y))?;
    let machine = Machine::new(p, Some(law));
    let (i, n) = args.tile.unwrap_or((1, 1));
    if n > y.count {
        return Err(CliError::Usage(format!(
            "--tile {i}/{n}: more tiles than the {} y rows (at most {})",
            y.count, y.count
        )));
    }
    let rows = tile_rows((i, n), y.count);
    let max = analysis::MAX_MAP_CELLS;
    if x.count.checked_mul(rows.len()).is_none_or(|c| c > max) {
        return Err(CliError::Usage(format!(
            "--x / --y: {} x {} cells; one run computes at most {max}: use fewer points or \
             split the rows with --tile I/N",
            x.count,
            rows.len()
        )));
    }
    check_outputs(
        &[
            ("--out", args.out.as_deref()),
            ("--png", args.png.as_deref()),
        ],
        &[],
    )?;
    check_grid(&machine, (&x, &y), rows.clone())?;
    let opts = AnalysisOptions {
        transient: args.transient,
        impact: machine.impact,
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    opts.cancel.start(x.count * rows.len());
    let result = Meter::new("design", "cells")
        .run(&opts.cancel, || {
            analysis::design_rows(&machine, (&x, &y), rows.clone(), &opts)
        })
        .unwrap_or(Err(AnalysisError::Cancelled));
    let cells = result.map_err(CliError::from)?;
    let top = best_cell(&cells);
    if let Some(b) = &top {
        eprintln!(
            "design: best stable power {:.4} W at {} = {}, {} = {} ({})",
            b.merit.delivered_power,
            x.param.name(),
            b.x,
            y.param.name(),
            b.y,
            b.merit.label
        );
    }
    let curves = if args.json || args.png.is_some() {
        plane_curves(
            &machine,
            (&x, &y),
            &design_curve_starts(&cells),
            args.transient,
        )
    } else {
        Vec::new()
    };
    let text = if args.json {
        let doc = DesignJson {
            x: &x,
            y: &y,
            machine: &machine,
            transient: args.transient,
            best: top,
            curves: &curves,
            cells: &cells,
        };
        serde_json::to_string_pretty(&doc).map_err(|e| CliError::Failed(e.to_string()))? + "\n"
    } else {
        let mut text = String::new();
        if args.tile.is_some() {
            let info = tiles::DesignInfo {
                x: (&x).into(),
                y: (&y).into(),
                params: machine.params,
                impact: law,
                transient: args.transient,
            };
            text = info.tile_line((i, n)) + "\n";
        }
        text + &design_csv(&x, &y, &cells, true)
    };
    match &args.out {
        Some(path) => write_file(path, &text)?,
        None => print(&text)?,
    }
    if let Some(path) = &args.png {
        let pixels: Vec<DesignPixel> = cells.iter().map(DesignPixel::from).collect();
        draw_png(path, (&x, &y), &law, &pixels, &curves)?;
    }
    Ok(())
}
