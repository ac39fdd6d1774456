//! The period of a motion from its Poincare section points.

use serde::Serialize;

/// What the section points say about the motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Periodicity {
    /// Period-k: the points repeat every k returns (k distinct points).
    Period(usize),
    /// No repetition up to the largest period tried.
    NotPeriodic,
}

impl std::fmt::Display for Periodicity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Periodicity::Period(k) => write!(f, "period-{k}"),
            Periodicity::NotPeriodic => f.write_str("not periodic"),
        }
    }
}

/// The smallest k <= `max_period` such that every point lies within `tol`
/// (max norm) of its counterpart among the last k points (the same phase
/// modulo k), or not periodic. Comparing with the last period, not with
/// the next point, keeps a slow drift (a torus, or a transient still
/// dying away) from passing as periodic. The caller scales the coordinates
/// and sets `tol` against the size of the orbit. Needs at least 2 k + 1
/// points to call a motion period-k.
pub fn periodicity<const D: usize>(
    points: &[[f64; D]],
    tol: f64,
    max_period: usize,
) -> Periodicity {
    let n = points.len();
    for k in 1..=max_period {
        if n < 2 * k + 1 {
            break;
        }
        let base = n - k;
        let repeats = (0..n).all(|i| {
            let j = base + (i as isize - base as isize).rem_euclid(k as isize) as usize;
            (0..D).all(|d| (points[i][d] - points[j][d]).abs() <= tol)
        });
        if repeats {
            return Periodicity::Period(k);
        }
    }
    Periodicity::NotPeriodic
}
