//! `stickslip map`: brute-force, warm-started or adaptive regime maps, in
//! tiles of mu rows, and `map merge` of the tiles' CSV files.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, JobContext, MapCell, MapExtent, MapStrategy,
};

pub(super) mod merge;
pub(super) mod tile;

use super::output::{check_outputs, write_file, write_whole};
use super::progress::Meter;
use super::{parse_range, CliError, ImpactArgs, Range, ShapeArgs};

#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct MapArgs {
    #[command(subcommand)]
    pub merge: Option<MapSub>,
    /// Belt speeds A:B:N (the finest grid).
    #[arg(long, value_parser = parse_range, required = true)]
    pub v: Option<Range>,
    /// Friction coefficients A:B:M (the finest grid).
    #[arg(long, value_parser = parse_range, required = true)]
    pub mu: Option<Range>,
    #[arg(long, required = true, value_parser = super::output::output_file)]
    pub out: Option<PathBuf>,
    #[arg(long, value_parser = super::output::output_file)]
    pub png: Option<PathBuf>,
    /// Compute only slice I of N (I in 1..=N, N at most the mu rows;
    /// slices of mu rows). A tile file starts with a line naming the tile
    /// and the map; `map merge` joins the N tiles into the map one run
    /// writes.
    #[arg(long, value_parser = parse_tile)]
    pub tile: Option<(usize, usize)>,
    /// Refine only where the regime changes (quadtree from a coarse grid,
    /// warm-started); the CSV adds the column `computed`.
    #[arg(long, group = "method")]
    pub adaptive: bool,
    /// Classify every cell, but start each from a computed neighbour's
    /// cycle (shooting) instead of a transient from rest.
    #[arg(long, group = "method")]
    pub warm: bool,
    /// Classify every cell by brute force: a transient from the stuck
    /// start, then shooting (the reference the other methods are checked
    /// against).
    #[arg(long, group = "method")]
    pub brute: bool,
    /// Run K seeded starts per cell (as `basins --starts K`): a cell where
    /// two attractors settle is `coexisting`, both in its detail.
    #[arg(long)]
    pub starts: Option<usize>,
    /// Add the column lambda1: each cell's largest Lyapunov exponent (1/s)
    /// from its own start; empty where it has none (summed chattering).
    #[arg(long)]
    pub lyapunov: bool,
    #[command(flatten)]
    pub impact: ImpactArgs,
    #[command(flatten)]
    pub shape: ShapeArgs,
}

#[derive(Debug, Subcommand)]
pub enum MapSub {
    /// Joins the tiles of `map --tile I/N` into the map one run writes.
    ///
    /// The tiles, in any order, record the map's grid, method and
    /// parameters (their first line); they are joined in mu order. The
    /// merge refuses tiles of different maps, a missing or repeated tile,
    /// and cells that are not the grid's or not sane. More: docs/cluster.md.
    Merge {
        /// The tiles' files, in any order.
        #[arg(required = true)]
        tiles: Vec<PathBuf>,
        #[arg(long, value_parser = super::output::output_file)]
        out: PathBuf,
        /// The merged map's figure (with the curves of the tiles' parameters).
        #[arg(long, value_parser = super::output::output_file)]
        png: Option<PathBuf>,
    },
}

pub(super) fn parse_tile(s: &str) -> Result<(usize, usize), String> {
    let (a, b) = s
        .split_once('/')
        .ok_or_else(|| format!("expected I/N, got `{s}`"))?;
    let i: usize = a
        .trim()
        .parse()
        .map_err(|_| format!("`{a}` is not a whole number"))?;
    let n: usize = b
        .trim()
        .parse()
        .map_err(|_| format!("`{b}` is not a whole number"))?;
    if n == 0 || i == 0 || i > n {
        return Err(format!("need 1 <= I <= N, got {i}/{n}"));
    }
    Ok((i, n))
}

pub(super) fn draw_png(
    path: &Path,
    p: &crate::model::Params,
    cells: &[MapCell],
    opts: &AnalysisOptions,
) -> Result<(), CliError> {
    let curves = analysis::curve_set(p, opts).unwrap_or_default();
    let labels = analysis::fig3_labels_on(cells);
    let title = crate::figures::regime_map_title(opts.impact.as_ref());
    write_whole(path, |path| {
        crate::figures::draw_regime_map(path, &title, p, &curves, cells, &labels)
            .map_err(CliError::from)
    })
}

/// Refuses a grid too large for one run, before anything is allocated
/// (about 200 bytes a cell with its CSV line; larger maps go in tiles).
fn check_map_size(nv: usize, rows: usize) -> Result<(), CliError> {
    const MAX: usize = analysis::MAX_MAP_CELLS;
    let cells = nv.checked_mul(rows);
    if cells.is_some_and(|c| c <= MAX) {
        return Ok(());
    }
    let shown = cells.map_or("more than 2^64".to_string(), |c| c.to_string());
    let tiles = cells.map_or(usize::MAX, |c| c.div_ceil(MAX));
    Err(CliError::Usage(format!(
        "the map has {shown} cells ({nv} x {rows}); one run computes at most {MAX}: \
         use fewer points or split it with --tile I/{tiles} (or more slices)"
    )))
}

/// How `map` classifies the cells (one flag each; [`Method::DEFAULT`]
/// without one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Method {
    Brute,
    Warm,
    Adaptive,
}

impl Method {
    /// The method without a flag: see docs/map.md ("Which map method") for the
    /// measurement that chose it.
    const DEFAULT: Method = Method::Brute;

    fn of(args: &MapArgs) -> Self {
        if args.adaptive {
            Method::Adaptive
        } else if args.warm {
            Method::Warm
        } else if args.brute {
            Method::Brute
        } else {
            Self::DEFAULT
        }
    }

    /// The flag's name (the tile line records it).
    fn name(self) -> &'static str {
        match self {
            Method::Brute => "brute",
            Method::Warm => "warm",
            Method::Adaptive => "adaptive",
        }
    }

    /// The quadtree's strategy, None for brute force.
    fn strategy(self) -> Option<MapStrategy> {
        match self {
            Method::Brute => None,
            Method::Warm => Some(MapStrategy {
                adaptive: false,
                warm: true,
            }),
            Method::Adaptive => Some(MapStrategy {
                adaptive: true,
                warm: true,
            }),
        }
    }
}

pub fn run(args: MapArgs) -> Result<(), CliError> {
    if let Some(MapSub::Merge { tiles, out, png }) = &args.merge {
        return merge::merge(tiles, out, png.as_deref());
    }
    let method = Method::of(&args);
    let (Some(v), Some(mu), Some(out)) = (args.v, args.mu, args.out) else {
        return Err(CliError::Usage("map needs --v, --mu and --out".into()));
    };
    let p = args.shape.params()?;
    // Stiffness depends on v alone and the displacement bound on mu alone,
    // so one row and one column check the whole grid.
    for vi in v.values() {
        args.shape.params_with(Some(vi), Some(mu.start))?;
    }
    for mi in mu.values() {
        args.shape.params_with(Some(v.start), Some(mi))?;
    }
    let impact = args.impact.law()?;
    if args.starts.is_some_and(|k| !(1..=100_000).contains(&k)) {
        return Err(CliError::Usage(
            "--starts must lie in 1..=100000 (starts per cell)".into(),
        ));
    }
    let opts = AnalysisOptions {
        impact,
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    let (i, n) = args.tile.unwrap_or((1, 1));
    let rows = mu.count;
    if n > rows {
        return Err(CliError::Usage(format!(
            "--tile {i}/{n}: more tiles than the {rows} mu rows (at most {rows})"
        )));
    }
    let tile_rows = tile::tile_rows((i, n), rows);
    check_map_size(v.count, tile_rows.len())?;
    check_outputs(
        &[("--out", Some(&out)), ("--png", args.png.as_deref())],
        &[],
    )?;
    let grid = MapExtent {
        v: (v.start, v.end, v.count),
        mu: (mu.start, mu.end, mu.count),
    };
    let result = Meter::new("map", "cells")
        .run(&opts.cancel, || match method.strategy() {
            Some(strategy) => analysis::refined_map(&p, &grid, tile_rows.clone(), &opts, strategy)
                .map(|m| (m.cells, Some((m.computed, m.source)))),
            None => {
                analysis::regime_map_rows(&p, &grid, tile_rows.clone(), &opts).map(|c| (c, None))
            }
        })
        .unwrap_or(Err(AnalysisError::Cancelled));
    let (cells, shown) = result.map_err(CliError::from)?;
    let (computed, source) = match shown.filter(|_| method == Method::Adaptive) {
        Some((c, s)) => (Some(c), Some(s)),
        None => (None, None),
    };
    if let Some(c) = &computed {
        let k = c.iter().filter(|x| **x).count();
        eprintln!(
            "map: classified {k} of {} cells ({:.1}%)",
            c.len(),
            100.0 * k as f64 / c.len().max(1) as f64
        );
    }
    let cells = match args.starts {
        Some(k) => {
            eprintln!("map: {k} starts per cell for coexisting attractors");
            analysis::coexisting_cells(&p, cells, source.as_deref(), k, &opts)
                .map_err(CliError::from)?
        }
        None => cells,
    };
    let mut text = String::new();
    if args.tile.is_some() {
        let info = tile::TileInfo {
            v: grid.v,
            mu: grid.mu,
            method: method.name().into(),
            params: p,
            impact,
            starts: args.starts,
            lyapunov: args.lyapunov,
        };
        text = info.line((i, n)) + "\n";
    }
    let mut csv = analysis::map_csv(&cells, computed.as_deref(), true);
    if args.lyapunov {
        eprintln!("map: the largest exponent of {} cells", cells.len());
        let lambda = analysis::map_lambda1(&p, &cells, &opts).map_err(CliError::from)?;
        csv = with_lambda1(&csv, &lambda, true);
    }
    text += &csv;
    write_file(&out, &text)?;
    if let Some(path) = &args.png {
        draw_png(path, &p, &cells, &opts)?;
    }
    Ok(())
}

/// The map's CSV with the column lambda1 appended (empty where None).
fn with_lambda1(csv: &str, lambda: &[Option<f64>], header: bool) -> String {
    let mut lines = csv.lines();
    let mut out = String::with_capacity(csv.len() + 24 * lambda.len());
    if header {
        out += lines.next().unwrap_or_default();
        out += ",lambda1\n";
    }
    for (line, l) in lines.zip(lambda) {
        out += line;
        out += ",";
        out += &l.map(|x| x.to_string()).unwrap_or_default();
        out += "\n";
    }
    out
}
