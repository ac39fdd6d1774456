//! The largest value of a figure of merit over a box of parameters, found
//! without derivatives.
//!
//! # How it works
//!
//! The drill's delivered power is piecewise smooth: it has kinks where the
//! motion changes type (a grazing adds an impact, the body starts to
//! stick), and the best operating point often sits on one (along the gap at
//! v = 1 m/s, mu = 0.3 the power rises to the onset of sticking and then
//! falls). Gradient methods stall or oscillate at such a maximum, and
//! finite differences across it are meaningless. So the search is:
//!
//! 1. a scan of the box on a grid of `scan` values per parameter, all
//!    evaluated in parallel, which also finds the best of several peaks;
//! 2. a compass (pattern) search from the best feasible grid point: try a
//!    step up and down in each parameter (and, for up to three parameters,
//!    every diagonal combination), move to the best improvement,
//!    halve every step when none improves, and stop when each step is below
//!    `rel_tol` of its range. A compass search needs no derivative and
//!    converges to a point where no coordinate move improves, which a
//!    kinked maximum is; the last step bounds the error in each parameter.
//!    A kinked ridge at an angle the moves do not contain can still stop
//!    it short of the top: the scan's resolution is the guard there.
//!
//! Points where the merit is undefined (no stable attractor, no impacts)
//! are infeasible: the closure returns `None` there and the search never
//! moves onto them. Written here rather than taken from a crate because
//! the crates' derivative-free optimisers (Nelder-Mead in argmin) neither
//! keep to a box nor say how far the answer can be from the true maximum.

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::AnalysisError;

/// How hard to search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SearchOptions {
    /// Grid values per parameter in the first scan (at least 2).
    pub scan: usize,
    /// Stop when each step is below this fraction of its range.
    pub rel_tol: f64,
    /// Stop after this many evaluations, converged or not.
    pub max_evaluations: usize,
}

impl Default for SearchOptions {
    fn default() -> Self {
        Self {
            scan: 9,
            rel_tol: 1e-4,
            max_evaluations: 2000,
        }
    }
}

/// A point where the merit was evaluated, with what the closure returned.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluated<T> {
    pub at: Vec<f64>,
    pub value: f64,
    pub detail: T,
}

/// The best point found and what it cost.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Maximum<T> {
    pub best: Evaluated<T>,
    /// Evaluations of the merit, the scan's included.
    pub evaluations: usize,
    /// The feasible points of the first scan.
    pub feasible_in_scan: usize,
    /// Each parameter's last step: the best lies within it of `best.at`
    /// (for a maximum the search converged to).
    pub last_step: Vec<f64>,
    /// False when the evaluation budget ran out first.
    pub converged: bool,
}

/// The largest `merit` over the box `bounds` (each lo < hi).
///
/// `merit` returns the value and a detail, or `None` where the point is
/// infeasible; an error from it ends the search.
pub fn maximize<T, F>(
    bounds: &[(f64, f64)],
    opts: &SearchOptions,
    merit: F,
) -> Result<Maximum<T>, AnalysisError>
where
    T: Send,
    F: Fn(&[f64]) -> Result<Option<(f64, T)>, AnalysisError> + Sync,
{
    check(bounds, opts)?;
    let grid = scan_points(bounds, opts.scan);
    let mut evaluations = grid.len();
    let scanned = evaluate_all(&grid, &merit)?;
    let feasible_in_scan = scanned.len();
    let mut best = scanned
        .into_iter()
        .reduce(|a, b| if b.value > a.value { b } else { a })
        .ok_or_else(|| {
            AnalysisError::NotFound(format!(
                "no feasible point among the {} of the scan",
                grid.len()
            ))
        })?;
    let mut step: Vec<f64> = bounds
        .iter()
        .map(|(lo, hi)| (hi - lo) / (opts.scan - 1) as f64 / 2.0)
        .collect();
    let done = |step: &[f64]| {
        step.iter()
            .zip(bounds)
            .all(|(h, (lo, hi))| *h <= opts.rel_tol * (hi - lo))
    };
    while !done(&step) {
        let trials = compass(&best.at, &step, bounds);
        if evaluations + trials.len() > opts.max_evaluations {
            return Ok(Maximum {
                best,
                evaluations,
                feasible_in_scan,
                last_step: step,
                converged: false,
            });
        }
        evaluations += trials.len();
        let better = evaluate_all(&trials, &merit)?
            .into_iter()
            .filter(|e| e.value > best.value)
            .reduce(|a, b| if b.value > a.value { b } else { a });
        match better {
            Some(e) => best = e,
            None => step.iter_mut().for_each(|h| *h /= 2.0),
        }
    }
    Ok(Maximum {
        best,
        evaluations,
        feasible_in_scan,
        last_step: step,
        converged: true,
    })
}

fn check(bounds: &[(f64, f64)], opts: &SearchOptions) -> Result<(), AnalysisError> {
    let bad = |why: String| {
        Err(AnalysisError::Setting {
            name: "within",
            why,
        })
    };
    if bounds.is_empty() {
        return bad("nothing to vary".into());
    }
    if let Some((lo, hi)) = bounds
        .iter()
        .find(|(lo, hi)| !(lo.is_finite() && hi.is_finite() && lo < hi))
    {
        return bad(format!("bounds need lo < hi, both finite, got {lo}:{hi}"));
    }
    if opts.scan < 2 {
        return Err(AnalysisError::Setting {
            name: "scan",
            why: "at least 2 values per parameter".into(),
        });
    }
    if !(opts.rel_tol > 0.0 && opts.rel_tol < 1.0) {
        return Err(AnalysisError::Setting {
            name: "tol",
            why: format!("needs 0 < tol < 1, got {}", opts.rel_tol),
        });
    }
    let scan = (opts.scan as f64).powi(bounds.len() as i32);
    if scan > opts.max_evaluations as f64 {
        return Err(AnalysisError::Setting {
            name: "scan",
            why: format!(
                "{}^{} = {scan} scan points exceed the {} evaluations allowed",
                opts.scan,
                bounds.len(),
                opts.max_evaluations
            ),
        });
    }
    Ok(())
}

/// Every point of the `scan`-per-parameter grid over the box.
fn scan_points(bounds: &[(f64, f64)], scan: usize) -> Vec<Vec<f64>> {
    let mut points = vec![Vec::new()];
    for &(lo, hi) in bounds {
        let values = crate::analysis::grid_values(lo, hi, scan);
        points = points
            .into_iter()
            .flat_map(|p| {
                values.iter().map(move |x| {
                    let mut q = p.clone();
                    q.push(*x);
                    q
                })
            })
            .collect();
    }
    points
}

/// Up to this many parameters, the search tries every combination of
/// steps (3^d - 1 moves), so that it can climb a kinked ridge that runs
/// diagonally; above it, one parameter at a time (2d moves).
const FULL_NEIGHBOURHOOD: usize = 3;

/// The moves from `at` by `step`, kept in the box (a move that the box
/// stops entirely is left out).
fn compass(at: &[f64], step: &[f64], bounds: &[(f64, f64)]) -> Vec<Vec<f64>> {
    let d = at.len();
    let moves: Vec<Vec<i8>> = if d <= FULL_NEIGHBOURHOOD {
        (0..3usize.pow(d as u32))
            .map(|mut k| {
                (0..d)
                    .map(|_| {
                        let s = (k % 3) as i8 - 1;
                        k /= 3;
                        s
                    })
                    .collect()
            })
            .filter(|m: &Vec<i8>| m.iter().any(|s| *s != 0))
            .collect()
    } else {
        (0..d)
            .flat_map(|i| {
                [-1, 1].map(|s| {
                    let mut m = vec![0i8; d];
                    m[i] = s;
                    m
                })
            })
            .collect()
    };
    moves
        .into_iter()
        .filter_map(|m| {
            let t: Vec<f64> = (0..d)
                .map(|i| (at[i] + f64::from(m[i]) * step[i]).clamp(bounds[i].0, bounds[i].1))
                .collect();
            (t != at).then_some(t)
        })
        .collect()
}

/// The feasible points of `points` with their merit, in the input's order.
fn evaluate_all<T, F>(points: &[Vec<f64>], merit: &F) -> Result<Vec<Evaluated<T>>, AnalysisError>
where
    T: Send,
    F: Fn(&[f64]) -> Result<Option<(f64, T)>, AnalysisError> + Sync,
{
    let found = points
        .par_iter()
        .map(|at| {
            Ok(merit(at)?.map(|(value, detail)| Evaluated {
                at: at.clone(),
                value,
                detail,
            }))
        })
        .collect::<Result<Vec<_>, AnalysisError>>()?;
    Ok(found.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kink(x: &[f64]) -> Result<Option<(f64, ())>, AnalysisError> {
        // Rises with slope 1 to x = 0.0545, falls with slope -2 after it.
        let d = x[0] - 0.0545;
        Ok(Some((if d < 0.0 { d } else { -2.0 * d }, ())))
    }

    #[test]
    fn a_kinked_maximum_is_found_within_the_last_step() {
        let m = maximize(&[(0.03, 0.07)], &SearchOptions::default(), kink).unwrap();
        assert!(m.converged);
        assert!((m.best.at[0] - 0.0545).abs() <= m.last_step[0] * 2.0);
        assert!(m.last_step[0] <= 1e-4 * 0.04);
    }

    #[test]
    fn the_higher_of_two_peaks_wins_and_infeasible_points_are_skipped() {
        // A narrow high peak at (0.8, 0.2) and a broad low one at (0.2, 0.7);
        // x + y > 1.5 is infeasible.
        let f = |p: &[f64]| -> Result<Option<(f64, ())>, AnalysisError> {
            if p[0] + p[1] > 1.5 {
                return Ok(None);
            }
            let a = 2.0 - 8.0 * ((p[0] - 0.8).abs() + (p[1] - 0.2).abs());
            let b = 1.0 - ((p[0] - 0.2).powi(2) + (p[1] - 0.7).powi(2));
            Ok(Some((a.max(b), ())))
        };
        let m = maximize(&[(0.0, 1.0), (0.0, 1.0)], &SearchOptions::default(), f).unwrap();
        assert!((m.best.at[0] - 0.8).abs() < 1e-3 && (m.best.at[1] - 0.2).abs() < 1e-3);
        assert!((m.best.value - 2.0).abs() < 0.1);
    }

    #[test]
    fn a_diagonal_kinked_ridge_is_climbed_to_its_top() {
        // Along the ridge x = y = s the merit is 2s - 3(s - 0.6)^2, highest
        // (1.5333) at s = 0.9333; a step along one axis alone falls off it.
        // The box's grid has no point on the ridge but the origin.
        let f = |p: &[f64]| -> Result<Option<(f64, ())>, AnalysisError> {
            let s = 0.5 * (p[0] + p[1]);
            Ok(Some((
                2.0 * s - 3.0 * (s - 0.6).powi(2) - 10.0 * (p[0] - p[1]).abs(),
                (),
            )))
        };
        let m = maximize(&[(0.0, 0.97), (0.0, 1.0)], &SearchOptions::default(), f).unwrap();
        assert!(m.best.value > 1.5333 - 1e-3, "{:?}", m.best);
        // Within 1e-3 of a top of curvature 3 is within 0.018 along the ridge.
        let near = |x: f64| (x - 0.9333).abs() < 0.02;
        assert!(near(m.best.at[0]) && near(m.best.at[1]), "{:?}", m.best);
    }

    #[test]
    fn bad_boxes_and_budgets_are_refused() {
        let o = SearchOptions::default();
        assert!(maximize(&[], &o, kink).is_err());
        assert!(maximize(&[(1.0, 1.0)], &o, kink).is_err());
        assert!(maximize(&[(0.0, f64::NAN)], &o, kink).is_err());
        let five = [(0.0, 1.0); 5];
        let e = maximize(&five, &o, |_| Ok(Some((0.0, ())))).unwrap_err();
        assert!(e.to_string().contains("exceed"), "{e}");
        let none = maximize(&[(0.0, 1.0)], &o, |_| Ok(None::<(f64, ())>));
        assert!(matches!(none, Err(AnalysisError::NotFound(_))));
    }

    #[test]
    fn the_budget_stops_the_search_and_says_so() {
        let o = SearchOptions {
            max_evaluations: 12,
            ..SearchOptions::default()
        };
        let m = maximize(&[(0.03, 0.07)], &o, kink).unwrap();
        assert!(!m.converged);
        assert!(m.evaluations <= 12);
    }
}
