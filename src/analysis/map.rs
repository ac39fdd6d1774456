//! Brute-force regime maps over a (v, mu) grid, in parallel.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::model::Params;

use super::{classify, AnalysisError, AnalysisOptions, Regime};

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

/// Classifies every grid point (row-major: index = i_mu * n_v + i_v).
/// A point whose analysis fails (bad parameters there, a failed
/// simulation) becomes `Regime::Other` with NaN figures.
pub fn regime_map(
    p: &Params,
    grid: &MapGrid,
    opts: &AnalysisOptions,
    progress: &Progress,
) -> Result<Vec<MapCell>, AnalysisError> {
    grid.validate()?;
    p.validate()?;
    let (nv, nm) = (grid.v.2, grid.mu.2);
    progress.total.store(nv * nm, Ordering::Relaxed);
    progress.done.store(0, Ordering::Relaxed);
    let cells: Vec<Option<MapCell>> = (0..nv * nm)
        .into_par_iter()
        .map(|k| {
            if progress.cancel.load(Ordering::Relaxed) {
                return None;
            }
            let (v, mu) = (grid.v_at(k % nv), grid.mu_at(k / nv));
            let q = Params { v, mu, ..*p };
            let cell = match classify(&q, opts) {
                Ok(c) => MapCell {
                    v,
                    mu,
                    regime: c.regime,
                    period: c.period,
                    min_y: c.min_y,
                    stick_fraction: c.stick_fraction,
                },
                Err(_) => MapCell {
                    v,
                    mu,
                    regime: Regime::Other,
                    period: None,
                    min_y: f64::NAN,
                    stick_fraction: f64::NAN,
                },
            };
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
