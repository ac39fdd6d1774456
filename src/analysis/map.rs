//! Brute-force regime maps over a (v, mu) grid, in parallel: every cell
//! classified from the stuck start. [`refined_map`](super::refined_map)
//! computes the same grid adaptively and with warm starts.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::model::Params;

use super::{classify, AnalysisError, AnalysisOptions, Classification, Regime};

/// Most cells one map run holds in memory (1024 x 1024, about 200 MB with
/// the CSV); larger maps are computed as tiles of mu rows and merged.
pub const MAX_MAP_CELLS: usize = 1024 * 1024;

/// A grid: (start, end, count) per axis, both ends included.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapGrid {
    pub v: (f64, f64, usize),
    pub mu: (f64, f64, usize),
}

impl MapGrid {
    fn axis((a, b, n): (f64, f64, usize), i: usize) -> f64 {
        if n <= 1 {
            a
        } else {
            a + (b - a) * i as f64 / (n - 1) as f64
        }
    }
    pub fn v_at(&self, i: usize) -> f64 {
        Self::axis(self.v, i)
    }
    pub fn mu_at(&self, i: usize) -> f64 {
        Self::axis(self.mu, i)
    }
    /// Checks the axes and a row range `rows` (of mu indices) within them.
    pub(crate) fn validate_rows(&self, rows: &Range<usize>) -> Result<(), AnalysisError> {
        self.validate()?;
        let cells = self.v.2.saturating_mul(rows.len());
        if cells > MAX_MAP_CELLS {
            return Err(AnalysisError::Setting {
                name: "grid",
                why: format!(
                    "{cells} cells in one run is more than {MAX_MAP_CELLS}; split the map with tiles"
                ),
            });
        }
        if rows.start >= rows.end || rows.end > self.mu.2 {
            return Err(AnalysisError::Setting {
                name: "rows",
                why: format!(
                    "row range {}..{} is empty or outside the {} mu rows",
                    rows.start, rows.end, self.mu.2
                ),
            });
        }
        Ok(())
    }
    fn validate(&self) -> Result<(), AnalysisError> {
        for (name, (a, b, n)) in [("v", self.v), ("mu", self.mu)] {
            if !a.is_finite() || !b.is_finite() || n == 0 || n > 100_000 {
                return Err(AnalysisError::Setting {
                    name,
                    why: format!("axis needs finite ends and 1..=100000 points, got {a}:{b}:{n}"),
                });
            }
        }
        Ok(())
    }
}

/// One cell of a map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapCell {
    pub v: f64,
    pub mu: f64,
    pub regime: Regime,
    /// What the classifier saw ("stick-slip cycle", "period-2",
    /// "coexisting: ...", "equilibrium", or why the analysis failed).
    pub detail: String,
    pub period: Option<f64>,
    pub min_y: f64,
    pub stick_fraction: f64,
}

/// Progress of a long computation, shared with the thread that shows it;
/// setting `cancel` stops it soon after.
#[derive(Debug, Default)]
pub struct Progress {
    pub done: AtomicUsize,
    pub total: AtomicUsize,
    pub cancel: AtomicBool,
}

impl MapCell {
    /// The cell at (v, mu) from a classification, or a failed one
    /// (`Regime::Other`, NaN figures, the reason in `detail`).
    pub(crate) fn from_result(v: f64, mu: f64, c: Result<Classification, AnalysisError>) -> Self {
        match c {
            Ok(c) => MapCell {
                v,
                mu,
                regime: c.regime,
                detail: c.detail,
                period: c.period,
                min_y: c.min_y,
                stick_fraction: c.stick_fraction,
            },
            Err(e) => MapCell {
                v,
                mu,
                regime: Regime::Other,
                detail: format!("analysis failed: {e}"),
                period: None,
                min_y: f64::NAN,
                stick_fraction: f64::NAN,
            },
        }
    }

    /// Whether two cells show the same class on a map: the regime, and for
    /// `Other` also its kind (period-k, quasi-periodic, coexisting, ...).
    pub fn same_class(&self, other: &MapCell) -> bool {
        self.regime == other.regime && (self.regime != Regime::Other || self.detail == other.detail)
    }
}

/// Classifies every grid point (row-major: index = i_mu * n_v + i_v).
/// A point whose analysis fails (bad parameters there, a failed
/// simulation) becomes `Regime::Other` with NaN figures.
pub fn regime_map(
    p: &Params,
    grid: &MapGrid,
    opts: &AnalysisOptions,
    progress: &Progress,
) -> Result<Vec<MapCell>, AnalysisError> {
    regime_map_rows(p, grid, 0..grid.mu.2, opts, progress)
}

/// [`regime_map`] on the mu rows `rows` of `grid` only (a tile): the cells
/// are bit for bit those of the whole map.
pub fn regime_map_rows(
    p: &Params,
    grid: &MapGrid,
    rows: Range<usize>,
    opts: &AnalysisOptions,
    progress: &Progress,
) -> Result<Vec<MapCell>, AnalysisError> {
    grid.validate_rows(&rows)?;
    p.validate()?;
    let nv = grid.v.2;
    let n = nv * rows.len();
    progress.total.store(n, Ordering::Relaxed);
    progress.done.store(0, Ordering::Relaxed);
    let cells: Vec<Option<MapCell>> = (0..n)
        .into_par_iter()
        .map(|k| {
            if progress.cancel.load(Ordering::Relaxed) {
                return None;
            }
            let (v, mu) = (grid.v_at(k % nv), grid.mu_at(rows.start + k / nv));
            let q = Params { v, mu, ..*p };
            let cell = MapCell::from_result(v, mu, classify(&q, opts));
            progress.done.fetch_add(1, Ordering::Relaxed);
            Some(cell)
        })
        .collect();
    if progress.cancel.load(Ordering::Relaxed) {
        return Err(AnalysisError::Cancelled);
    }
    cells
        .into_iter()
        .map(|c| c.ok_or(AnalysisError::Cancelled))
        .collect()
}
