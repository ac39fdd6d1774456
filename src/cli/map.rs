//! `stickslip map`: brute-force, warm-started or adaptive regime maps, in
//! tiles of mu rows, and `map merge` of the tiles' CSV files.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use clap::{Args, Subcommand};

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, MapCell, MapExtent, MapStrategy, Progress, Regime,
};

use super::output::{write_file, write_whole};
use super::{parse_range, CliError, ImpactArgs, Range, ShapeArgs};

pub use crate::analysis::map_header;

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
    #[arg(long, required = true)]
    pub out: Option<PathBuf>,
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Compute only slice I of N (I in 1..=N, slices of mu rows; only
    /// slice 1 writes the CSV header, so the files concatenate).
    #[arg(long, value_parser = parse_tile)]
    pub tile: Option<(usize, usize)>,
    /// Refine only where the regime changes (quadtree from a coarse grid,
    /// warm-started); the CSV adds the column `computed`.
    #[arg(long)]
    pub adaptive: bool,
    /// Classify every cell, but start each from a computed neighbour's
    /// cycle (shooting) instead of a transient from rest.
    #[arg(long, conflicts_with = "adaptive")]
    pub warm: bool,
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
    /// Joins tile CSV files (`map --tile I/N`) into one map, in mu order.
    Merge {
        /// The tiles' CSV files, in any order.
        #[arg(required = true)]
        tiles: Vec<PathBuf>,
        #[arg(long)]
        out: PathBuf,
        #[arg(long)]
        png: Option<PathBuf>,
        #[command(flatten)]
        shape: ShapeArgs,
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

fn cli_err(e: AnalysisError) -> CliError {
    match e {
        AnalysisError::Model(m) => CliError::Model(m),
        AnalysisError::Setting { .. } => CliError::Usage(e.to_string()),
        AnalysisError::Sim(s) => CliError::Sim(s),
        other => CliError::Failed(other.to_string()),
    }
}

/// The points I-IV of Fig. 3 (see the analysis report) for labels.
pub const LABELS: [(f64, f64, &str); 4] = [
    (2.45, 0.2, "I"),
    (2.12, 0.37, "II"),
    (0.3, 0.5, "III"),
    (1.2, 0.5, "IV"),
];

fn draw_png(
    path: &Path,
    p: &crate::model::Params,
    cells: &[MapCell],
    opts: &AnalysisOptions,
) -> Result<(), CliError> {
    let curves = analysis::fig3_curves(p, opts).unwrap_or_default();
    let labels = labels_on(cells);
    let title = analysis::figures::diagram_title(opts.impact.as_ref());
    write_whole(path, |path| {
        analysis::figures::draw_diagram(path, &title, p, &curves, cells, &labels)
            .map_err(CliError::from)
    })
}

/// The labels of [`LABELS`] whose nearest cell holds that area: other
/// parameters (beta, gamma, the impacts) move or remove the areas, and a
/// label must not name an area that is not there.
fn labels_on(cells: &[MapCell]) -> Vec<(f64, f64, &'static str)> {
    let span = |f: fn(&MapCell) -> f64| {
        let (lo, hi) = cells
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        (hi - lo).max(1e-12)
    };
    let (sv, sm) = (span(|c| c.v), span(|c| c.mu));
    LABELS
        .into_iter()
        .filter(|&(v, mu, text)| {
            let d = |c: &&MapCell| ((c.v - v) / sv).powi(2) + ((c.mu - mu) / sm).powi(2);
            let nearest = cells.iter().min_by(|a, b| d(a).total_cmp(&d(b)));
            nearest.is_some_and(|c| Regime::parse(text) == Some(c.regime))
        })
        .collect()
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

pub fn run(args: MapArgs) -> Result<(), CliError> {
    if let Some(MapSub::Merge {
        tiles,
        out,
        png,
        shape,
    }) = args.merge
    {
        let p = shape.params()?;
        return merge(&tiles, &out, png.as_deref(), &p);
    }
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
        ..AnalysisOptions::default()
    };
    let (i, n) = args.tile.unwrap_or((1, 1));
    let rows = mu.count;
    let (r0, r1) = ((i - 1) * rows / n, i * rows / n);
    check_map_size(v.count, r1.saturating_sub(r0))?;
    if r0 >= r1 {
        return Err(CliError::Usage(format!(
            "tile {i}/{n} of {rows} mu rows is empty"
        )));
    }
    let grid = MapExtent {
        v: (v.start, v.end, v.count),
        mu: (mu.start, mu.end, mu.count),
    };
    let strategy = MapStrategy {
        adaptive: args.adaptive,
        warm: args.adaptive || args.warm,
    };
    let progress = Progress::default();
    let result = std::thread::scope(|s| {
        let job = s.spawn(|| {
            if args.adaptive || args.warm {
                analysis::refined_map(&p, &grid, r0..r1, &opts, strategy, &progress)
                    .map(|m| (m.cells, Some(m.computed)))
            } else {
                analysis::regime_map_rows(&p, &grid, r0..r1, &opts, &progress).map(|c| (c, None))
            }
        });
        while !job.is_finished() {
            std::thread::sleep(std::time::Duration::from_millis(200));
            let (d, t) = (
                progress.done.load(Ordering::Relaxed),
                progress.total.load(Ordering::Relaxed),
            );
            eprint!("\rmap: {d}/{t} cells");
        }
        eprintln!();
        job.join().unwrap_or(Err(AnalysisError::Cancelled))
    });
    let (cells, computed) = result.map_err(cli_err)?;
    let computed = computed.filter(|_| args.adaptive);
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
            analysis::coexisting_cells(&p, cells, k, &opts).map_err(cli_err)?
        }
        None => cells,
    };
    let mut csv = analysis::map_csv(&cells, computed.as_deref(), i == 1);
    if args.lyapunov {
        eprintln!("map: the largest exponent of {} cells", cells.len());
        let lambda = analysis::map_lambda1(&p, &cells, &opts).map_err(cli_err)?;
        csv = with_lambda1(&csv, &lambda, i == 1);
    }
    write_file(&out, &csv)?;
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

/// One tile's lines: header (if any) and data lines, as written.
struct Tile {
    header: Option<String>,
    lines: Vec<String>,
}

fn usage(msg: String) -> CliError {
    CliError::Usage(msg)
}

fn read_tile(path: &Path) -> Result<Tile, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::io(format!("cannot read {}", path.display()), e))?;
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let header = match lines.first() {
        Some(h) if h.starts_with("v,mu,") => Some(lines.remove(0)),
        _ => None,
    };
    if lines.is_empty() {
        return Err(usage(format!("{} holds no map rows", path.display())));
    }
    Ok(Tile { header, lines })
}

/// The (v, mu) of a data line, as text and as numbers.
fn key(line: &str, path: &Path, cols: usize) -> Result<(f64, f64), CliError> {
    let f: Vec<&str> = line.split(',').collect();
    let num = |s: &str| s.parse::<f64>().ok().filter(|x| x.is_finite());
    match (f.len() == cols, num(f[0]), f.get(1).and_then(|s| num(s))) {
        (true, Some(v), Some(mu)) => Ok((v, mu)),
        _ => Err(usage(format!(
            "{}: `{line}` is not a map row of {cols} columns",
            path.display()
        ))),
    }
}

fn cell_of(line: &str) -> Option<MapCell> {
    let f: Vec<&str> = line.split(',').collect();
    let num = |s: &str| s.parse::<f64>().ok();
    let regime = Regime::parse(f.get(2)?).unwrap_or(Regime::Other);
    Some(MapCell {
        v: num(f[0])?,
        mu: num(f[1])?,
        regime,
        detail: String::new(),
        period: f.get(3).and_then(|s| num(s)),
        min_y: num(f.get(4)?)?,
        stick_fraction: num(f.get(5)?)?,
    })
}

/// Sorts the tiles by mu, checks that they hold the same v columns, do not
/// overlap and leave no row out, and writes their lines unchanged.
fn merge(
    paths: &[PathBuf],
    out: &Path,
    png: Option<&Path>,
    p: &crate::model::Params,
) -> Result<(), CliError> {
    let mut tiles = Vec::new();
    for path in paths {
        tiles.push((path.clone(), read_tile(path)?));
    }
    let header = tiles
        .iter()
        .find_map(|(_, t)| t.header.clone())
        .unwrap_or_else(map_header);
    if let Some((path, _)) = tiles
        .iter()
        .find(|(_, t)| t.header.as_ref().is_some_and(|h| *h != header))
    {
        return Err(usage(format!(
            "{} has other columns than the first tile",
            path.display()
        )));
    }
    let cols = header.split(',').count();
    // Rows of each tile: (mu, lines of that row).
    let mut rows: Vec<(f64, Vec<(f64, String)>)> = Vec::new();
    // A grid may run either way in mu: keep the direction within the tiles.
    let mut descending = false;
    for (path, t) in &tiles {
        let start = rows.len();
        for line in &t.lines {
            let (v, mu) = key(line, path, cols)?;
            match rows[start..].last_mut() {
                Some((m, r)) if m.to_bits() == mu.to_bits() => r.push((v, line.clone())),
                _ => rows.push((mu, vec![(v, line.clone())])),
            }
        }
        if rows.len() > start + 1 {
            descending = rows[start + 1].0 < rows[start].0;
        }
    }
    let dir = descending;
    rows.sort_by(|a, b| {
        if dir {
            b.0.total_cmp(&a.0)
        } else {
            a.0.total_cmp(&b.0)
        }
    });
    let vs: Vec<u64> = rows[0].1.iter().map(|(v, _)| v.to_bits()).collect();
    for w in rows.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(usage(format!(
                "the row mu = {} is in two tiles (or twice in one)",
                w[0].0
            )));
        }
    }
    for (mu, r) in &rows {
        if r.iter().map(|(v, _)| v.to_bits()).ne(vs.iter().copied()) {
            return Err(usage(format!(
                "the row mu = {mu} has other v values than the row mu = {}",
                rows[0].0
            )));
        }
    }
    if rows.len() >= 3 {
        let step = (rows[rows.len() - 1].0 - rows[0].0) / (rows.len() - 1) as f64;
        if let Some(w) = rows
            .windows(2)
            .find(|w| ((w[1].0 - w[0].0) - step).abs() > 1e-6 * step.abs())
        {
            return Err(usage(format!(
                "rows are missing between mu = {} and mu = {} (a tile left out?)",
                w[0].0, w[1].0
            )));
        }
    }
    let mut csv = header + "\n";
    for (_, r) in &rows {
        for (_, line) in r {
            csv += line;
            csv += "\n";
        }
    }
    write_file(out, &csv)?;
    if let Some(path) = png {
        let cells: Vec<MapCell> = rows
            .iter()
            .flat_map(|(_, r)| r.iter().filter_map(|(_, l)| cell_of(l)))
            .collect();
        draw_png(path, p, &cells, &AnalysisOptions::default())?;
    }
    eprintln!(
        "map merge: {} tiles, {} rows of {} cells",
        tiles.len(),
        rows.len(),
        vs.len()
    );
    Ok(())
}

#[cfg(test)]
mod label_tests {
    use super::*;

    fn cell(v: f64, mu: f64, regime: Regime) -> MapCell {
        MapCell {
            v,
            mu,
            regime,
            detail: String::new(),
            period: None,
            min_y: 0.0,
            stick_fraction: 0.0,
        }
    }

    /// A label stays only over its own area: on a map that is area I
    /// everywhere but III around (0.3, 0.5), "I" (at 2.45, 0.2) and "III"
    /// remain, "II" and "IV" go; on an impacting map none remains.
    #[test]
    fn labels_name_only_areas_that_are_there() {
        let grid = |f: &dyn Fn(f64, f64) -> Regime| -> Vec<MapCell> {
            (0..30)
                .flat_map(|i| (0..20).map(move |j| (0.1 * i as f64, 0.05 * j as f64)))
                .map(|(v, mu)| cell(v, mu, f(v, mu)))
                .collect()
        };
        let some = grid(&|v, mu| {
            if v < 0.6 && mu > 0.3 {
                Regime::III
            } else {
                Regime::I
            }
        });
        let names: Vec<&str> = labels_on(&some).iter().map(|l| l.2).collect();
        assert_eq!(names, ["I", "III"]);
        let impacting = grid(&|_, _| Regime::Impact1);
        assert!(labels_on(&impacting).is_empty());
        assert!(labels_on(&[]).is_empty());
    }
}
