//! `design --tile I/N` and `design merge`: the design map's tile line
//! (all that decides its cells), the checks of a tile's lines, and the
//! merge on the map's generic tiles ([`Tiled`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::analysis::DesignPixel;
use crate::analysis::{design_header, grid_value, DesignAxis, MeritClass};
use crate::model::{Machine, MachineParam, Params};
use crate::sim::effects::ImpactLaw;

use super::super::map::merge::merge_tiles;
use super::super::map::tile::Tiled;
use super::super::output::{check_outputs, write_file};
use super::CliError;

/// One axis as the tile line records it: the parameter's name and the
/// grid (start, end, count).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisInfo {
    pub param: String,
    pub grid: (f64, f64, usize),
}

impl From<&DesignAxis> for AxisInfo {
    fn from(a: &DesignAxis) -> Self {
        Self {
            param: a.param.name().into(),
            grid: (a.start, a.end, a.count),
        }
    }
}

impl AxisInfo {
    /// The axis again (None for a name no parameter has).
    pub fn axis(&self) -> Option<DesignAxis> {
        let param = MachineParam::parse(&self.param).ok()?;
        let (start, end, count) = self.grid;
        Some(DesignAxis {
            param,
            start,
            end,
            count,
        })
    }

    fn value(&self, i: usize) -> f64 {
        grid_value(self.grid.0, self.grid.1, self.grid.2, i)
    }
}

/// Everything that decides a design map's cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignInfo {
    pub x: AxisInfo,
    pub y: AxisInfo,
    pub params: Params,
    pub impact: ImpactLaw,
    /// `--transient` (s).
    pub transient: f64,
}

/// Columns of a design line.
fn columns(info: &DesignInfo) -> usize {
    info.header().split(',').count()
}

impl Tiled for DesignInfo {
    const COMMAND: &'static str = "design";

    fn shape(&self) -> (usize, usize) {
        (self.y.grid.2, self.x.grid.2)
    }

    fn header(&self) -> String {
        match (self.x.axis(), self.y.axis()) {
            (Some(x), Some(y)) => design_header(&x, &y),
            _ => String::new(),
        }
    }

    fn check_line(&self, index: usize, line: &str) -> Result<(), String> {
        let nx = self.x.grid.2;
        check_line(
            line,
            (self.x.value(index % nx), self.y.value(index / nx)),
            columns(self),
        )
    }

    fn difference(&self, other: &Self) -> String {
        let axis = |a: &AxisInfo| format!("{} {}:{}:{}", a.param, a.grid.0, a.grid.1, a.grid.2);
        if self.x != other.x {
            format!("--x {} vs {}", axis(&self.x), axis(&other.x))
        } else if self.y != other.y {
            format!("--y {} vs {}", axis(&self.y), axis(&other.y))
        } else if self.transient != other.transient {
            "--transient".into()
        } else if self.impact != other.impact {
            "the impact flags (--impact-gap, --restitution)".into()
        } else {
            "the parameter flags (--v, --mu, --beta, --gamma, ...)".into()
        }
    }
}

/// Checks one design line: the grid point it should hold, a known class,
/// finite non-negative figures, true/false flags (see `design_csv`).
fn check_line(line: &str, (x, y): (f64, f64), cols: usize) -> Result<(), String> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() != cols {
        return Err(format!("`{line}` has {} columns, not {cols}", f.len()));
    }
    let num = |s: &str| s.parse::<f64>().ok();
    if num(f[0]) != Some(x) || num(f[1]) != Some(y) {
        return Err(format!(
            "holds the cell ({}, {}) where the grid has ({x}, {y}): \
             a cell duplicated, missing or from another map",
            f[0], f[1]
        ));
    }
    let failed = f[2] == "failed";
    if !failed && MeritClass::parse(f[2]).is_none() {
        return Err(format!("unknown class `{}`", f[2]));
    }
    if !f[3].is_empty() && f[3].parse::<usize>().is_err() {
        return Err(format!("impacts_per_period `{}` is not a count", f[3]));
    }
    let names = [
        "period",
        "impacts_per_second",
        "impact_velocity",
        "blow_energy",
        "delivered_power",
    ];
    for (name, s) in names.iter().zip(&f[4..9]) {
        let ok = (s.is_empty() && (failed || *name == "period"))
            || num(s).is_some_and(|v| v.is_finite() && v >= 0.0);
        if !ok {
            return Err(format!("{name} `{s}` is not a finite number >= 0"));
        }
    }
    let flag =
        |s: &str, empty_ok: bool| matches!(s, "true" | "false") || (empty_ok && s.is_empty());
    if !flag(f[9], failed) || !flag(f[10], false) {
        return Err(format!(
            "stable `{}` / coexisting `{}` not true or false",
            f[9], f[10]
        ));
    }
    if !f[11].is_empty() && MeritClass::parse(f[11]).is_none() {
        return Err(format!("unknown other_class `{}`", f[11]));
    }
    if !f[12].is_empty() && !num(f[12]).is_some_and(|v| v.is_finite() && v >= 0.0) {
        return Err(format!(
            "other_delivered_power `{}` is not a finite number >= 0",
            f[12]
        ));
    }
    Ok(())
}

/// What a checked design line shows on the PNG.
pub fn pixel_of(line: &str) -> Option<DesignPixel> {
    let f: Vec<&str> = line.split(',').collect();
    let num = |s: &str| s.parse::<f64>().ok();
    let key = MeritClass::parse(f.get(2)?).map(|c| (c, f.get(3).and_then(|s| s.parse().ok())));
    Some(DesignPixel {
        x: num(f.first()?)?,
        y: num(f.get(1)?)?,
        key,
        power: f.get(8).and_then(|s| num(s)).unwrap_or(0.0),
        coexisting: *f.get(10)? == "true",
    })
}

/// `design merge TILES --out F [--png P]`.
pub fn merge(paths: &[PathBuf], out: &Path, png: Option<&Path>) -> Result<(), CliError> {
    check_outputs(&[("--out", Some(out)), ("--png", png)], &[])?;
    let (info, tiles, csv) = merge_tiles::<DesignInfo>(paths)?;
    write_file(out, &csv)?;
    if let (Some(path), Some(x), Some(y)) = (png, info.x.axis(), info.y.axis()) {
        let pixels: Vec<DesignPixel> = tiles
            .iter()
            .flat_map(|t| t.lines.iter().filter_map(|l| pixel_of(l)))
            .collect();
        let machine = Machine::new(info.params, Some(info.impact));
        // The merged CSV holds no orbit states: the curves are seeded from
        // the window's own lines only.
        let curves = super::plane_curves(&machine, (&x, &y), &[], info.transient);
        super::draw_png(path, (&x, &y), &info.impact, &pixels, &curves)?;
    }
    eprintln!(
        "design merge: {} tiles, {} rows of {} cells",
        tiles.len(),
        info.y.grid.2,
        info.x.grid.2
    );
    Ok(())
}
