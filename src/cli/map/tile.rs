//! The first line of a tile file (`map --tile I/N`, `design --tile I/N`):
//! which slice of which map it holds, so that the merge can refuse tiles
//! of other maps and find a missing one, the first and the last included.
//! [`Tiled`] is what a tiled command records; [`TileInfo`] is `map`'s.

use std::ops::Range;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::model::Params;
use crate::sim::effects::ImpactLaw;

/// Everything that decides a map's cells, as the tile line records it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TileInfo {
    /// The whole map's belt speeds (start, end, count).
    pub v: (f64, f64, usize),
    /// The whole map's friction coefficients (start, end, count).
    pub mu: (f64, f64, usize),
    /// How the cells were classified: the map flag (`exact`, `warm`,
    /// `adaptive` or `brute`).
    pub method: String,
    pub params: Params,
    pub impact: Option<ImpactLaw>,
    /// `--starts K`: seeded starts per cell for coexisting attractors.
    #[serde(default)]
    pub starts: Option<usize>,
    /// `--lyapunov`: the column lambda1.
    #[serde(default)]
    pub lyapunov: bool,
}

/// A map that runs in tiles of rows: what its tile line records (all that
/// decides its cells) and how the merge checks a tile's lines.
pub trait Tiled: Serialize + DeserializeOwned + PartialEq + Clone {
    /// The command that writes the tiles: "map", "design".
    const COMMAND: &'static str;

    /// Rows of the whole map, and cells per row.
    fn shape(&self) -> (usize, usize);

    /// The CSV header line such a map has.
    fn header(&self) -> String;

    /// Checks the data line of cell `index` (row-major over the whole map).
    fn check_line(&self, index: usize, line: &str) -> Result<(), String>;

    /// What differs between two maps' settings, in flag words.
    fn difference(&self, other: &Self) -> String;

    /// The tile line of tile `i` of `n` (without its newline).
    fn tile_line(&self, (i, n): (usize, usize)) -> String {
        let json = serde_json::to_string(self).unwrap_or_default();
        format!("{}{i}/{n} {json}", prefix(Self::COMMAND))
    }

    /// The tile (i, n) and the map a tile line describes, or None when the
    /// line is not one.
    fn parse_tile_line(line: &str) -> Option<((usize, usize), Self)> {
        let rest = line.strip_prefix(&prefix(Self::COMMAND))?;
        let (tile, json) = rest.split_once(' ')?;
        let tile = super::parse_tile(tile).ok()?;
        let info: Self = serde_json::from_str(json).ok()?;
        Some((tile, info))
    }
}

/// How a tile line of `command` starts (a comment for CSV readers that
/// skip them).
pub fn prefix(command: &str) -> String {
    format!("# stickslip {command} --tile ")
}

/// The mu rows of tile `i` of `n` over `rows` rows (the remainder spread
/// over the tiles).
pub fn tile_rows((i, n): (usize, usize), rows: usize) -> Range<usize> {
    (i - 1) * rows / n..i * rows / n
}

impl TileInfo {
    /// The tile line of tile `i` of `n` (without its newline).
    pub fn line(&self, tile: (usize, usize)) -> String {
        self.tile_line(tile)
    }
}

impl Tiled for TileInfo {
    const COMMAND: &'static str = "map";

    fn shape(&self) -> (usize, usize) {
        (self.mu.2, self.v.2)
    }

    fn header(&self) -> String {
        let mut h = crate::analysis::map_header();
        if self.method == "adaptive" {
            h += ",computed";
        }
        if self.lyapunov {
            h += ",lambda1";
        }
        h
    }

    fn check_line(&self, index: usize, line: &str) -> Result<(), String> {
        let grid = crate::analysis::MapExtent {
            v: self.v,
            mu: self.mu,
        };
        let nv = self.v.2;
        let at = (grid.v_at(index % nv), grid.mu_at(index / nv));
        let cols = self.header().split(',').count();
        let flags = (self.method == "adaptive", self.lyapunov);
        super::merge::check_row(line, at, cols, flags, self.v.0.max(self.v.1))
    }

    fn difference(&self, other: &TileInfo) -> String {
        let axis = |(a, b, n): (f64, f64, usize)| format!("{a}:{b}:{n}");
        if self.v != other.v {
            format!("--v {} vs {}", axis(self.v), axis(other.v))
        } else if self.mu != other.mu {
            format!("--mu {} vs {}", axis(self.mu), axis(other.mu))
        } else if self.method != other.method {
            format!("--{} vs --{}", self.method, other.method)
        } else if self.starts != other.starts {
            "--starts".into()
        } else if self.lyapunov != other.lyapunov {
            "--lyapunov".into()
        } else if self.impact != other.impact {
            "the impact flags (--impact-gap, --restitution)".into()
        } else {
            "the parameter flags (--beta, --gamma, --m1, ...)".into()
        }
    }
}
