//! The Design view's background work: the design map in rows (spread
//! over the box first, so a coarse picture comes early) and the optimum
//! over its box, each on a worker of its own.

use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use crate::analysis::{
    design_rows, optimize_power, AnalysisError, DesignAxis, DesignCell, PowerOptimum, SearchOptions,
};
use crate::app::worker::Job;
use crate::model::Machine;

/// What Run fixed: the machine and the two axes.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignGrid {
    pub machine: Machine,
    pub x: DesignAxis,
    pub y: DesignAxis,
}

impl DesignGrid {
    /// The box the cells tile: half a step beyond the first and the last
    /// value on each axis.
    pub fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let edges = |a: &DesignAxis| {
            let h = 0.5 * a.step();
            (a.start - h, a.end + h)
        };
        (edges(&self.x), edges(&self.y))
    }

    /// The cell (i, j) whose area holds (x, y), if any.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let index = |a: &DesignAxis, v: f64| {
            let k = ((v - a.start) / a.step()).round();
            (k >= 0.0 && k < a.count as f64).then_some(k as usize)
        };
        Some((index(&self.x, x)?, index(&self.y, y)?))
    }

    /// Whether `now` is the machine the grid was made for but for its two
    /// axes' values (a click on a cell keeps the picture current).
    pub fn follows(&self, now: &Machine) -> bool {
        let pin = |m: &Machine| {
            [self.x, self.y].iter().try_fold(*m, |m, a| {
                let v = a.param.get(&self.machine)?;
                a.param.with(&m, v).ok()
            })
        };
        pin(now).is_some_and(|m| same(&m, &self.machine))
    }
}

/// Two machines alike to 1e-12 in each figure: a ratio set through the
/// masses and stiffnesses (gamma, beta) and read back rounds in its last
/// bits.
fn same(a: &Machine, b: &Machine) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(y.abs());
    let (p, q) = (&a.params, &b.params);
    let figures = [
        (p.m1, q.m1),
        (p.m2, q.m2),
        (p.k1, q.k1),
        (p.k2, q.k2),
        (p.c2, q.c2),
        (p.vcr, q.vcr),
        (p.g, q.g),
        (p.v, q.v),
        (p.mu, q.mu),
    ];
    let laws = match (a.impact, b.impact) {
        (Some(l), Some(k)) => close(l.gap, k.gap) && close(l.restitution, k.restitution),
        (None, None) => true,
        _ => false,
    };
    laws && p.friction == q.friction && figures.iter().all(|&(x, y)| close(x, y))
}

/// The rows of `n` in the order they are computed: every 8th, then the
/// rows halfway between, and so on, so each pass refines a picture that
/// already spans the box.
pub fn row_order(n: usize) -> Vec<usize> {
    let mut order: Vec<usize> = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut stride = 8;
    loop {
        for j in (0..n).step_by(stride) {
            if !seen[j] {
                seen[j] = true;
                order.push(j);
            }
        }
        if stride == 1 {
            return order;
        }
        stride /= 2;
    }
}

/// Each row's cells once computed (row j at index j).
pub type Rows = Arc<Mutex<Vec<Option<Vec<DesignCell>>>>>;

/// What the map worker is asked: the grid and where its rows go.
pub struct MapRequest {
    pub grid: DesignGrid,
    pub rows: Rows,
}

/// The map worker's job: the rows in [`row_order`], as many at a time as
/// there are threads, each handed over as it finishes.
pub fn run_map(req: MapRequest, job: &Job) -> Option<Result<(), String>> {
    let g = &req.grid;
    let opts = job.options();
    job.context.start(g.x.count * g.y.count);
    let order = row_order(g.y.count);
    let batch = rayon::current_num_threads().max(1);
    for rows in order.chunks(batch) {
        let done = rows.par_iter().try_for_each(|&j| {
            let cells = design_rows(&g.machine, (&g.x, &g.y), j..j + 1, &opts)?;
            if let Ok(mut all) = req.rows.lock() {
                if let Some(slot) = all.get_mut(j) {
                    *slot = Some(cells);
                }
            }
            Ok::<(), AnalysisError>(())
        });
        match done {
            Ok(()) => {}
            Err(AnalysisError::Cancelled) => return None,
            Err(e) => return Some(Err(format!("the design map failed: {e}"))),
        }
        if job.cancelled() {
            return None;
        }
    }
    Some(Ok(()))
}

/// What the optimum worker is asked: the box of the grid shown.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimumRequest {
    pub grid: DesignGrid,
}

/// The search the view runs: the design map is the coarse look already,
/// so a 7 x 7 scan, then steps down to 1e-3 of each range.
const SEARCH: SearchOptions = SearchOptions {
    scan: 7,
    rel_tol: 1e-3,
    max_evaluations: 400,
};

/// A finished search and the grid it searched.
#[derive(Debug, Clone)]
pub struct OptimumResult {
    pub grid: DesignGrid,
    pub result: Result<PowerOptimum, String>,
}

/// The optimum worker's job: [`optimize_power`] over the grid's box.
pub fn run_optimum(req: OptimumRequest, job: &Job) -> Option<OptimumResult> {
    let g = &req.grid;
    let opts = job.options();
    let vary = [
        (g.x.param, g.x.start, g.x.end),
        (g.y.param, g.y.start, g.y.end),
    ];
    let found = optimize_power(&g.machine, &vary, &SEARCH, 0, &opts);
    if job.cancelled() || matches!(found, Err(AnalysisError::Cancelled)) {
        return None;
    }
    let result = found.map_err(|e| match e {
        AnalysisError::NotFound(why) => {
            format!("no stable attractor that delivers blows in the box ({why})")
        }
        other => format!("the search failed: {other}"),
    });
    Some(OptimumResult {
        grid: req.grid,
        result,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row once, the coarse ones first.
    #[test]
    fn row_order_covers_each_row_once_coarse_first() {
        for n in [1, 2, 5, 8, 9, 24] {
            let order = row_order(n);
            let mut sorted = order.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "n = {n}");
        }
        assert_eq!(&row_order(24)[..3], &[0, 8, 16]);
        assert_eq!(&row_order(24)[3..6], &[4, 12, 20]);
    }
}
