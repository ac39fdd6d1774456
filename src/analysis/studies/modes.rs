//! Response modes (Figs. 12, 13): at steady state, the phase lag of the
//! striker x2 behind the body x1 at the fundamental (cross-spectrum), the
//! amplitude ratio |X2|/|X1| there, and the mode: `in-phase` or
//! `anti-phase` when the lag is within 45 degrees of 0 or 180 degrees,
//! else `mixed`. Beside it, the two mode shapes of the undamped linear
//! system (m1, m2, k1, k2), so that the measured motion can be told apart
//! as the first (in-phase) or the second (anti-phase) linear mode.

use serde::Serialize;

use crate::model::Params;

use super::super::AnalysisError;
use super::signal::lag_and_ratio;
use super::steady::{record_from_start, RunSpec, Trace};

/// How body and striker move relative to each other.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeKind {
    InPhase,
    AntiPhase,
    Mixed,
}

impl ModeKind {
    /// The mode of a lag in degrees (see the module docs).
    pub fn of_lag(lag_deg: f64) -> Self {
        let l = lag_deg.rem_euclid(360.0);
        let from_zero = l.min(360.0 - l);
        if from_zero <= 45.0 {
            ModeKind::InPhase
        } else if from_zero >= 135.0 {
            ModeKind::AntiPhase
        } else {
            ModeKind::Mixed
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            ModeKind::InPhase => "in-phase",
            ModeKind::AntiPhase => "anti-phase",
            ModeKind::Mixed => "mixed",
        }
    }
}

/// A mode of the undamped linear system M x'' + K x = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearMode {
    pub freq_hz: f64,
    /// x2 / x1 in this mode (positive: in phase).
    pub shape_ratio: f64,
    pub kind: ModeKind,
}

/// The two linear modes, lower frequency first. With K = [[k1 + k2, -k2],
/// [-k2, k2]] and M = diag(m1, m2), omega^2 solves
/// m1 m2 w^4 - (m1 k2 + m2 (k1 + k2)) w^2 + k1 k2 = 0 and the shape is
/// x2 / x1 = k2 / (k2 - m2 w^2).
pub fn linear_modes(p: &Params) -> [LinearMode; 2] {
    let a = p.m1 * p.m2;
    let b = p.m1 * p.k2 + p.m2 * (p.k1 + p.k2);
    let c = p.k1 * p.k2;
    let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
    // The smaller root without cancellation: c / (a * larger root).
    let w2_hi = (b + disc) / (2.0 * a);
    let w2_lo = c / (a * w2_hi);
    [w2_lo, w2_hi].map(|w2| {
        let r = p.k2 / (p.k2 - p.m2 * w2);
        LinearMode {
            freq_hz: w2.sqrt() / std::f64::consts::TAU,
            shape_ratio: r,
            kind: if r > 0.0 {
                ModeKind::InPhase
            } else {
                ModeKind::AntiPhase
            },
        }
    })
}

/// The study's answer at one parameter point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesResult {
    pub v: f64,
    pub mu: f64,
    pub beta: f64,
    pub gamma: f64,
    /// Lag of x2 behind x1 at the fundamental (degrees, (-180, 180]).
    pub phase_lag_deg: Option<f64>,
    /// |X2| / |X1| at the fundamental.
    pub amplitude_ratio: Option<f64>,
    pub mode: Option<ModeKind>,
    /// The fundamental of x1 (Hz).
    pub freq_hz: Option<f64>,
    pub linear_modes: [LinearMode; 2],
    /// The linear mode nearest in frequency to the fundamental (1 or 2).
    pub nearest_linear_mode: Option<usize>,
    pub note: String,
    #[serde(skip)]
    pub trace: Trace,
}

impl ModesResult {
    /// The row of a point without an answer: the parameters, the linear
    /// modes and why.
    pub fn unanswered(p: &Params, why: String) -> Self {
        Self {
            v: p.v,
            mu: p.mu,
            beta: p.beta(),
            gamma: p.gamma(),
            phase_lag_deg: None,
            amplitude_ratio: None,
            mode: None,
            freq_hz: None,
            linear_modes: linear_modes(p),
            nearest_linear_mode: None,
            note: why,
            trace: Trace::default(),
        }
    }
}

/// The modes study at `p`, from the machine's start after `spec.transient`,
/// with the impacts of `spec` if any.
pub fn modes(p: &Params, spec: &RunSpec) -> Result<ModesResult, AnalysisError> {
    let trace = record_from_start(p, spec)?;
    let (x1, x2) = (trace.component(0), trace.component(2));
    let lin = linear_modes(p);
    let mut r = ModesResult {
        trace,
        ..ModesResult::unanswered(p, String::new())
    };
    // A body stuck to the belt throughout (y = x1' + v = 0) has no mode:
    // its x1 only follows the belt.
    let stuck = |x: &crate::model::State| (x[1] + p.v).abs() <= 1e-9 * p.v;
    if !r.trace.x.is_empty() && r.trace.x.iter().all(stuck) {
        r.note = "no oscillation: the body stays stuck to the belt (no mode)".into();
        return Ok(r);
    }
    // A motion that settled to the equilibrium has nothing to compare.
    let v_amp = r.trace.x.iter().map(|x| x[1].abs()).fold(0.0, f64::max);
    if v_amp < 1e-6 {
        r.note = "no oscillation at steady state (the motion settled to the equilibrium)".into();
        return Ok(r);
    }
    if let Some((lag, ratio, f)) = lag_and_ratio(&x1, &x2, spec.dt) {
        r.phase_lag_deg = Some(lag);
        r.amplitude_ratio = Some(ratio);
        r.mode = Some(ModeKind::of_lag(lag));
        r.freq_hz = Some(f);
        let d = |m: &LinearMode| (m.freq_hz - f).abs();
        r.nearest_linear_mode = Some(if d(&lin[0]) <= d(&lin[1]) { 1 } else { 2 });
    }
    Ok(r)
}
