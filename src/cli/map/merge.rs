//! `map merge` (and `design merge`): joins the tile files of `--tile I/N`
//! into the map one run writes, byte for byte, after checking that they
//! are the N tiles of one map, each once, each holding exactly its cells
//! with sane values ([`Tiled::check_line`]).

use std::path::{Path, PathBuf};

use crate::analysis::{self, MapCell, MapClass, Regime, MAP_EVIDENCE_COLUMNS};

use super::tile::{tile_rows, TileInfo, Tiled};
use super::CliError;
use crate::cli::output::{check_outputs, write_file};

/// One tile file, checked.
pub(crate) struct Tile<T> {
    path: PathBuf,
    tile: (usize, usize),
    info: T,
    /// Its data lines, as written.
    pub lines: Vec<String>,
}

/// A refusal naming the file (exit code 2).
fn bad(path: &Path, why: impl std::fmt::Display) -> CliError {
    CliError::Usage(format!("{}: {why}", path.display()))
}

fn read_tile<T: Tiled>(path: &Path) -> Result<Tile<T>, CliError> {
    // A tile that cannot be read is the caller's mistake (exit code 2).
    let text =
        std::fs::read_to_string(path).map_err(|e| bad(path, format!("cannot read it: {e}")))?;
    let mut lines = text.lines();
    let (tile, info) = lines.next().and_then(T::parse_tile_line).ok_or_else(|| {
        let command = T::COMMAND;
        bad(
            path,
            format!(
                "not a tile of `stickslip {command} --tile I/N` (its first line should be \
                 `# stickslip {command} --tile I/N {{...}}`)"
            ),
        )
    })?;
    let header = info.header();
    if lines.next() != Some(header.as_str()) {
        return Err(bad(path, format!("line 2 should be the header `{header}`")));
    }
    let (total_rows, per_row) = info.shape();
    let rows = tile_rows(tile, total_rows);
    let lines: Vec<String> = lines.map(str::to_string).collect();
    let want = per_row * rows.len();
    if lines.len() != want {
        return Err(bad(
            path,
            format!(
                "tile {}/{} of a {per_row} x {total_rows} map should hold {want} cells, it holds {}",
                tile.0,
                tile.1,
                lines.len()
            ),
        ));
    }
    for (k, line) in lines.iter().enumerate() {
        info.check_line(rows.start * per_row + k, line)
            .map_err(|why| bad(path, format!("line {}: {why}", k + 3)))?;
    }
    Ok(Tile {
        path: path.to_path_buf(),
        tile,
        info,
        lines,
    })
}

/// Checks one data line: the grid point it should hold, a known regime,
/// a positive period or none, finite figures (NaN only in a failed cell),
/// and figures a run can write ([`analysis::check_cell`]; `v_max` the
/// map's largest belt speed, which bounds a filled cell's min y).
pub(super) fn check_row(
    line: &str,
    (v, mu): (f64, f64),
    cols: usize,
    (adaptive, lyapunov): (bool, bool),
    v_max: f64,
) -> Result<(), String> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() != cols {
        return Err(format!("`{line}` has {} columns, not {cols}", f.len()));
    }
    let num = |s: &str| s.parse::<f64>().ok();
    if num(f[0]) != Some(v) || num(f[1]) != Some(mu) {
        return Err(format!(
            "holds the cell (v, mu) = ({}, {}) where the grid has ({v}, {mu}): \
             a cell duplicated, missing or from another map",
            f[0], f[1]
        ));
    }
    let Some(regime) = Regime::parse(f[2]) else {
        return Err(format!("unknown regime `{}`", f[2]));
    };
    if !f[3].is_empty() && !num(f[3]).is_some_and(|p| p.is_finite() && p > 0.0) {
        return Err(format!("the period `{}` is not a positive number", f[3]));
    }
    let failed = f[6] == MapClass::Failed.label();
    for (name, s) in [("min_y", f[4]), ("stick_fraction", f[5])] {
        match num(s) {
            Some(x) if x.is_finite() => {}
            Some(x) if x.is_nan() && failed => {}
            _ => return Err(format!("{name} `{s}` is not a finite number")),
        }
    }
    // The evidence: empty or a finite number, `consistent` a boolean.
    let evidence = &f[7..7 + MAP_EVIDENCE_COLUMNS];
    for s in &evidence[..MAP_EVIDENCE_COLUMNS - 1] {
        if !(s.is_empty() || num(s).is_some_and(f64::is_finite)) {
            return Err(format!("the evidence `{s}` is not a finite number"));
        }
    }
    if !matches!(evidence[MAP_EVIDENCE_COLUMNS - 1], "" | "true" | "false") {
        return Err(format!(
            "consistent `{}` is not true or false",
            evidence[MAP_EVIDENCE_COLUMNS - 1]
        ));
    }
    let c = 7 + MAP_EVIDENCE_COLUMNS;
    if adaptive && !matches!(f[c], "true" | "false") {
        return Err(format!("computed `{}` is not true or false", f[c]));
    }
    let cell = MapCell {
        v,
        mu,
        regime,
        detail: f[6].to_string(),
        period: num(f[3]),
        min_y: num(f[4]).unwrap_or(f64::NAN),
        stick_fraction: num(f[5]).unwrap_or(f64::NAN),
        evidence: None,
    };
    // A cell an adaptive map filled carries its corner's figures.
    let filled = adaptive && f[c] == "false";
    analysis::check_cell(&cell, if filled { v_max } else { v })
        .map_err(|fault| format!("`{line}`: {fault}"))?;
    // lambda1: empty (no exponent there), a number, or -inf (a direction
    // collapsed by sticking).
    if lyapunov {
        let l = f[cols - 1];
        if !(l.is_empty() || num(l).is_some_and(|x| !x.is_nan() && x != f64::INFINITY)) {
            return Err(format!("lambda1 `{l}` is not a number"));
        }
    }
    Ok(())
}

/// The cell a checked data line shows (for the PNG): the CSV's `detail`
/// is the class label, so it is turned back into a detail of that class.
fn cell_of(line: &str) -> Option<MapCell> {
    let f: Vec<&str> = line.split(',').collect();
    let num = |s: &str| s.parse::<f64>().ok();
    let regime = Regime::parse(f.get(2)?)?;
    let kind = *f.get(6)?;
    let detail = MapClass::all()
        .into_iter()
        .find(|c| regime == Regime::Other && c.label() == kind)
        .map(|c| match c {
            MapClass::Failed => "analysis failed".to_string(),
            MapClass::SlipCrossing => "slip cycle crossing y = 0".to_string(),
            _ => kind.to_string(),
        })
        .unwrap_or_default();
    Some(MapCell {
        v: num(f[0])?,
        mu: num(f[1])?,
        regime,
        detail,
        period: f.get(3).and_then(|s| num(s)),
        min_y: num(f.get(4)?)?,
        stick_fraction: num(f.get(5)?)?,
        evidence: None,
    })
}

/// Checks that the tiles are tiles 1..=N of one map, each once, and puts
/// them in order.
fn in_order<T: Tiled>(tiles: Vec<Tile<T>>) -> Result<Vec<Tile<T>>, CliError> {
    let first = &tiles[0];
    let n = first.tile.1;
    for t in &tiles[1..] {
        if t.tile.1 != n {
            return Err(bad(
                &t.path,
                format!(
                    "tile {}/{} of a map in {} tiles, but {} is a tile of {n}",
                    t.tile.0,
                    t.tile.1,
                    t.tile.1,
                    first.path.display()
                ),
            ));
        }
        if t.info != first.info {
            return Err(bad(
                &t.path,
                format!(
                    "a tile of another map than {} ({})",
                    first.path.display(),
                    t.info.difference(&first.info)
                ),
            ));
        }
    }
    let mut slots: Vec<Option<Tile<T>>> = (0..n).map(|_| None).collect();
    for t in tiles {
        let i = t.tile.0 - 1;
        if let Some(other) = &slots[i] {
            return Err(bad(
                &t.path,
                format!("tile {}/{n}, as is {}", i + 1, other.path.display()),
            ));
        }
        slots[i] = Some(t);
    }
    let missing: Vec<String> = slots
        .iter()
        .enumerate()
        .filter(|(_, s)| s.is_none())
        .map(|(i, _)| format!("{}/{n}", i + 1))
        .collect();
    if !missing.is_empty() {
        let (tiles, are) = match missing.len() {
            1 => ("tile", "is"),
            _ => ("tiles", "are"),
        };
        return Err(CliError::Usage(format!(
            "{tiles} {} of the map {are} missing (a map in {n} tiles needs all of them)",
            missing.join(", ")
        )));
    }
    Ok(slots.into_iter().flatten().collect())
}

/// Reads and checks tile files of one map of `T`'s command, in order;
/// the map's settings, the tiles, and the merged CSV (header and every
/// line, byte for byte as one run writes them).
pub(crate) fn merge_tiles<T: Tiled>(
    paths: &[PathBuf],
) -> Result<(T, Vec<Tile<T>>, String), CliError> {
    let tiles = paths
        .iter()
        .map(|p| read_tile::<T>(p))
        .collect::<Result<Vec<_>, _>>()?;
    if tiles.is_empty() {
        return Err(CliError::Usage(format!(
            "{} merge needs the tile files",
            T::COMMAND
        )));
    }
    let tiles = in_order(tiles)?;
    let info = tiles[0].info.clone();
    let mut csv = info.header() + "\n";
    for line in tiles.iter().flat_map(|t| &t.lines) {
        csv += line;
        csv += "\n";
    }
    Ok((info, tiles, csv))
}

/// `map merge TILES --out F [--png P]`.
pub fn merge(paths: &[PathBuf], out: &Path, png: Option<&Path>) -> Result<(), CliError> {
    check_outputs(&[("--out", Some(out)), ("--png", png)], &[])?;
    let (info, tiles, csv) = merge_tiles::<TileInfo>(paths)?;
    write_file(out, &csv)?;
    if let Some(path) = png {
        let cells: Vec<MapCell> = tiles
            .iter()
            .flat_map(|t| t.lines.iter().filter_map(|l| cell_of(l)))
            .collect();
        let opts = analysis::AnalysisOptions {
            impact: info.impact,
            ..analysis::AnalysisOptions::default()
        };
        super::draw_png(path, &info.params, &cells, &opts)?;
    }
    eprintln!(
        "map merge: {} tiles, {} rows of {} cells",
        tiles.len(),
        info.mu.2,
        info.v.2
    );
    Ok(())
}
