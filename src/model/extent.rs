//! The (v, mu) window of a regime map: one type for the scene files
//! (`[map]`), the CLI's `--v/--mu`, the app's map panel and the analysis
//! (its checks against a run's limits are the analysis's, in
//! `analysis::maps`).

use serde::{Deserialize, Serialize};

/// The (v, mu) window of a regime map and its resolution: (start, end,
/// count) per axis, both ends included (cell centres). The one type of the
/// scene files (`[map]`), the CLI's `--v/--mu` and the app's map panel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MapExtent {
    /// (start, end, count) of the belt speed axis.
    pub v: (f64, f64, usize),
    /// (start, end, count) of the friction coefficient axis.
    pub mu: (f64, f64, usize),
}

impl Default for MapExtent {
    /// The scenes' default: the paper's range, coarse.
    fn default() -> Self {
        Self {
            v: (0.2, 2.8, 14),
            mu: (0.05, 0.95, 10),
        }
    }
}

impl MapExtent {
    fn axis((a, b, n): (f64, f64, usize), i: usize) -> f64 {
        super::grid::grid_value(a, b, n, i)
    }
    pub fn v_at(&self, i: usize) -> f64 {
        Self::axis(self.v, i)
    }
    pub fn mu_at(&self, i: usize) -> f64 {
        Self::axis(self.mu, i)
    }
    /// Spacing of the cell centres per axis (v, mu); 0 for one point.
    pub fn steps(&self) -> (f64, f64) {
        let step = |(a, b, n): (f64, f64, usize)| {
            if n <= 1 {
                0.0
            } else {
                (b - a) / (n - 1) as f64
            }
        };
        (step(self.v), step(self.mu))
    }
    /// The same box of cells (the cells' outer edges kept) with at most
    /// `max_side` cells per axis: the resolution cap of a map whose cells
    /// cost more (the impacting classification).
    pub fn coarsened(&self, max_side: usize) -> Self {
        let axis = |(a, b, n): (f64, f64, usize)| {
            if n <= max_side.max(1) {
                return (a, b, n);
            }
            let h = (b - a) / (n - 1) as f64;
            let (lo, hi) = (a - 0.5 * h, b + 0.5 * h);
            let m = max_side.max(1);
            let k = (hi - lo) / m as f64;
            (lo + 0.5 * k, hi - 0.5 * k, m)
        };
        Self {
            v: axis(self.v),
            mu: axis(self.mu),
        }
    }
    /// The extent with the same count per axis over new ends.
    pub fn with_ends(&self, v: (f64, f64), mu: (f64, f64)) -> Self {
        Self {
            v: (v.0, v.1, self.v.2),
            mu: (mu.0, mu.1, self.mu.2),
        }
    }
    /// The row-major index (i_mu * n_v + i_v) of the cell holding (v, mu),
    /// if it lies within half a step of the grid.
    pub fn cell_index(&self, v: f64, mu: f64) -> Option<usize> {
        let (dv, dm) = self.steps();
        let index = |x: f64, (a, _, n): (f64, f64, usize), d: f64| -> Option<usize> {
            let k = if n <= 1 || d == 0.0 {
                0.0
            } else {
                ((x - a) / d).round()
            };
            (k.is_finite() && k >= 0.0 && (k as usize) < n).then_some(k as usize)
        };
        Some(index(mu, self.mu, dm)? * self.v.2 + index(v, self.v, dv)?)
    }
}
