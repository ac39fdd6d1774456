//! The first line of a tile file (`map --tile I/N`): which slice of which
//! map it holds, so that `map merge` can refuse tiles of other maps and
//! find a missing one, the first and the last included.

use std::ops::Range;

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

/// How a tile line starts (a comment for CSV readers that skip them).
pub const PREFIX: &str = "# stickslip map --tile ";

/// The mu rows of tile `i` of `n` over `rows` rows (the remainder spread
/// over the tiles).
pub fn tile_rows((i, n): (usize, usize), rows: usize) -> Range<usize> {
    (i - 1) * rows / n..i * rows / n
}

impl TileInfo {
    /// The tile line of tile `i` of `n` (without its newline).
    pub fn line(&self, (i, n): (usize, usize)) -> String {
        let json = serde_json::to_string(self).unwrap_or_default();
        format!("{PREFIX}{i}/{n} {json}")
    }

    /// The tile (i, n) and the map a tile line describes, or None when the
    /// line is not one.
    pub fn parse(line: &str) -> Option<((usize, usize), TileInfo)> {
        let rest = line.strip_prefix(PREFIX)?;
        let (tile, json) = rest.split_once(' ')?;
        let tile = super::parse_tile(tile).ok()?;
        let info: TileInfo = serde_json::from_str(json).ok()?;
        Some((tile, info))
    }

    /// What differs between two maps' settings, in flag words.
    pub fn difference(&self, other: &TileInfo) -> String {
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
