//! One spectrum run read at two window lengths (half the run and all of
//! it), the evidence every aperiodic name needs
//! ([`aperiodic_verdict`](crate::analysis::aperiodic_verdict)).

use super::lyapunov::LyapunovSpectrum;
use crate::analysis::evidence::{TwoWindows, WindowEstimate};

/// The estimate of `s` when `frac` of its run was counted, with the spread
/// of the running estimate over that window's last quarter.
fn estimate_at(s: &LyapunovSpectrum, frac: f64) -> WindowEstimate {
    let end = s.time * frac;
    let upto: Vec<_> = s.running.iter().filter(|r| r.t <= end + 1e-9).collect();
    let last = upto.last().map_or(s.exponents, |r| r.exponents);
    let tail = &upto[upto.len() - upto.len() / 4..];
    let spread = std::array::from_fn(|i| {
        let vals = tail
            .iter()
            .map(|r| r.exponents[i].value())
            .filter(|v| v.is_finite());
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        if hi >= lo {
            hi - lo
        } else {
            0.0
        }
    });
    WindowEstimate {
        time: upto.last().map_or(s.time, |r| r.t),
        exponents: last.map(|e| Some(e.value()).filter(|v| v.is_finite())),
        spread,
    }
}

/// The two windows of one spectrum run.
pub fn two_windows(s: &LyapunovSpectrum) -> TwoWindows {
    TwoWindows {
        short: estimate_at(s, 0.5),
        long: estimate_at(s, 1.0),
    }
}
