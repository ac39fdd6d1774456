//! Stable timings on a shared, noisy machine: repeat, take the median, and
//! measure the thread's CPU time next to the wall time (a run preempted by
//! another process loses wall time but not CPU time, so on a busy machine
//! the CPU time is the better estimate of what the run costs on one core).

use std::time::Instant;

/// Wall times of repeated runs (s).
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// The median: what a run costs on this (shared) machine.
    pub median: f64,
    /// Median CPU time of this thread (s); the wall time where unavailable.
    pub cpu: f64,
}

/// CPU time consumed by the calling thread (s), Linux only.
#[cfg(target_os = "linux")]
fn thread_cpu_time() -> Option<f64> {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime from the C library std links against writes one
    // timespec (two 64-bit fields on 64-bit Linux) through a valid pointer.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    (rc == 0).then_some(ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9)
}

#[cfg(not(target_os = "linux"))]
fn thread_cpu_time() -> Option<f64> {
    None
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
    let mut cpu = Vec::with_capacity(max_reps);
    let mut out;
    loop {
        let c0 = thread_cpu_time();
        let t0 = Instant::now();
        out = f();
        let wall = t0.elapsed().as_secs_f64();
        times.push(wall);
        cpu.push(match (c0, thread_cpu_time()) {
            (Some(a), Some(b)) => b - a,
            _ => wall,
        });
        let spent = start.elapsed().as_secs_f64();
        if times.len() >= max_reps || (times.len() >= min_reps && spent >= budget_s) {
            break;
        }
    }
    (
        Timing {
            median: median(&mut times),
            cpu: median(&mut cpu),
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
