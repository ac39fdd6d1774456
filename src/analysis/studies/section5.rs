//! The traces behind the Section 5 figures (Figs. 4-9, drawn by
//! `figures::studies::section5`): the attractors at the points I-IV and
//! the transient from the start at point I.

use crate::model::Params;

use super::super::AnalysisError;
use super::steady::{record_from_start, RunSpec, Trace};

/// A point's steady trace, with its label ("I" ... "IV").
pub struct PointTrace<'a> {
    pub label: &'a str,
    pub p: Params,
    pub trace: Trace,
}

/// The attractor at `p`: 200 s of transient (near the Hopf curve the ring-down
/// to the equilibrium at point I is slow), then `window` s recorded.
pub fn steady_trace<'a>(
    label: &'a str,
    p: &Params,
    window: f64,
) -> Result<PointTrace<'a>, AnalysisError> {
    let spec = RunSpec {
        transient: 200.0,
        window,
        dt: 5e-4,
        ..RunSpec::default()
    };
    Ok(PointTrace {
        label,
        p: *p,
        trace: record_from_start(p, &spec)?,
    })
}

/// The first `duration` s from the start (stuck to the belt), no transient
/// skipped: Fig. 4's trace.
pub fn start_trace(p: &Params, duration: f64) -> Result<Trace, AnalysisError> {
    let spec = RunSpec {
        transient: 0.0,
        window: duration,
        dt: 5e-4,
        ..RunSpec::default()
    };
    record_from_start(p, &spec)
}
