//! Stable wall-clock timings on a shared, noisy machine: repeat, take the median.

use std::time::Instant;

/// Wall times of repeated runs (s).
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// The median: what a run costs on this (shared) machine.
    pub median: f64,
    /// The fastest run: the closest estimate of an unloaded core (noise
    /// from other processes only ever adds time).
    pub min: f64,
}

/// Runs `f` repeatedly (at least `min_reps`, until about `budget_s` seconds
/// have passed, at most `max_reps`) and returns the timings together with
/// the last run's result.
pub fn median_time<T>(
    min_reps: usize,
    max_reps: usize,
    budget_s: f64,
    mut f: impl FnMut() -> T,
) -> (Timing, T) {
    let start = Instant::now();
    let mut times = Vec::with_capacity(max_reps);
    let mut out;
    loop {
        let t0 = Instant::now();
        out = f();
        times.push(t0.elapsed().as_secs_f64());
        let spent = start.elapsed().as_secs_f64();
        if times.len() >= max_reps || (times.len() >= min_reps && spent >= budget_s) {
            break;
        }
    }
    let min = times.iter().copied().fold(f64::INFINITY, f64::min);
    (
        Timing {
            median: median(&mut times),
            min,
        },
        out,
    )
}

pub fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        0.5 * (xs[n / 2 - 1] + xs[n / 2])
    }
}
