//! Amplitude modulation (Fig. 17): the envelope of the body's position x1
//! from its analytic signal (Hilbert transform by FFT), averaged over one
//! period of the carrier (the strongest spectral line of x1) so that the
//! ripple a non-sinusoidal but unmodulated wave has at its own harmonics
//! does not count; the modulation depth (E_max - E_min) / (E_max + E_min)
//! of that envelope and its frequency (the strongest line of the
//! envelope's spectrum). A tenth of the window at each end is left out,
//! where the FFT's periodic wrap-around bends the envelope.

use serde::Serialize;

use crate::model::Params;

use super::super::AnalysisError;
use super::signal::{envelope, spectrum, Peak};
use super::steady::{record_from_start, RunSpec, Trace};

/// Settings of the modulation study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModulationOptions {
    pub run: RunSpec,
    /// Below this depth the motion counts as unmodulated.
    pub min_depth: f64,
}

impl Default for ModulationOptions {
    fn default() -> Self {
        Self {
            run: RunSpec {
                window: 20.0,
                ..RunSpec::default()
            },
            min_depth: 0.02,
        }
    }
}

/// What [`measure`] reads off a signal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Modulation {
    pub carrier_hz: Option<f64>,
    pub depth: f64,
    pub mod_freq_hz: Option<f64>,
    pub mean_envelope: f64,
    /// (t, smoothed envelope) over the kept middle of the window.
    #[serde(skip)]
    pub envelope: Vec<(f64, f64)>,
}

/// Modulation of a signal `x` sampled every `dt` (see the module docs).
pub fn measure(x: &[f64], dt: f64, min_depth: f64) -> Modulation {
    let n = x.len();
    let carrier = spectrum(x, dt)
        .peaks(1, 0.0)
        .first()
        .map(|p: &Peak| p.freq_hz);
    let raw = envelope(x);
    let w = carrier.map_or(1, |f| {
        ((1.0 / (f * dt)).round() as usize).clamp(1, n.max(1))
    });
    // Moving average over one carrier period (prefix sums).
    let mut pre = vec![0.0; n + 1];
    for i in 0..n {
        pre[i + 1] = pre[i] + raw[i];
    }
    let (a, b) = (n / 10, n - n / 10);
    let smooth: Vec<(f64, f64)> = (a..b)
        .filter_map(|i| {
            let lo = i.checked_sub(w / 2)?;
            let hi = lo + w;
            (hi <= n).then(|| (i as f64 * dt, (pre[hi] - pre[lo]) / w as f64))
        })
        .collect();
    let e: Vec<f64> = smooth.iter().map(|q| q.1).collect();
    let hi = e.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let lo = e.iter().cloned().fold(f64::INFINITY, f64::min);
    let mean = e.iter().sum::<f64>() / e.len().max(1) as f64;
    let depth = if e.is_empty() || hi + lo <= 0.0 {
        0.0
    } else {
        (hi - lo) / (hi + lo)
    };
    let mod_freq = if depth >= min_depth {
        spectrum(&e, dt).peaks(1, 0.0).first().map(|p| p.freq_hz)
    } else {
        None
    };
    Modulation {
        carrier_hz: carrier,
        depth,
        mod_freq_hz: mod_freq,
        mean_envelope: mean,
        envelope: smooth,
    }
}

/// The study's answer at one parameter point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModulationResult {
    pub v: f64,
    pub mu: f64,
    pub beta: f64,
    pub gamma: f64,
    pub depth: Option<f64>,
    pub mod_freq_hz: Option<f64>,
    pub carrier_hz: Option<f64>,
    /// Mean envelope of x1 (m).
    pub mean_envelope: Option<f64>,
    pub note: String,
    #[serde(skip)]
    pub envelope: Vec<(f64, f64)>,
    #[serde(skip)]
    pub trace: Trace,
}

impl ModulationResult {
    /// The row of a point without an answer: only the parameters and why.
    pub fn unanswered(p: &Params, why: String) -> Self {
        Self {
            v: p.v,
            mu: p.mu,
            beta: p.beta(),
            gamma: p.gamma(),
            depth: None,
            mod_freq_hz: None,
            carrier_hz: None,
            mean_envelope: None,
            note: why,
            envelope: vec![],
            trace: Trace::default(),
        }
    }
}

/// The modulation study at `p`, from the machine's start, with the
/// impacts of `o.run` if any.
pub fn modulation(p: &Params, o: &ModulationOptions) -> Result<ModulationResult, AnalysisError> {
    let trace = record_from_start(p, &o.run)?;
    let x1 = trace.component(1);
    let mut r = ModulationResult::unanswered(p, String::new());
    if x1.iter().map(|v| v.abs()).fold(0.0, f64::max) < 1e-6 {
        r.note = "no oscillation at steady state (equilibrium)".into();
        r.trace = trace;
        return Ok(r);
    }
    let x: Vec<f64> = trace.component(0);
    let m = measure(&x, o.run.dt, o.min_depth);
    let t0 = trace.t.first().copied().unwrap_or(0.0);
    r.depth = Some(m.depth);
    r.mod_freq_hz = m.mod_freq_hz;
    r.carrier_hz = m.carrier_hz;
    r.mean_envelope = Some(m.mean_envelope);
    if m.mod_freq_hz.is_none() {
        r.note = format!("depth below {}: no modulation", o.min_depth);
    }
    r.envelope = m.envelope.iter().map(|q| (q.0 + t0, q.1)).collect();
    r.trace = trace;
    Ok(r)
}
