//! Amplitude modulation (Fig. 17): the envelope of the body's position x1
//! from its analytic signal (Hilbert transform by FFT), averaged over one
//! period of the carrier (the strongest spectral line of x1) so that the
//! ripple a non-sinusoidal but unmodulated wave has at its own harmonics
//! does not count; the modulation depth (E_max - E_min) / (E_max + E_min)
//! of that envelope and its frequency (the strongest line of the
//! envelope's spectrum). A tenth of the window at each end is left out,
//! where the FFT's periodic wrap-around bends the envelope.
//!
//! Two readings are refused or flagged rather than reported:
//!
//! * a window of fewer than [`MIN_CARRIER_PERIODS`] carrier periods
//!   (refused, naming `window`; before the run where even the fastest
//!   mode's period does not fit, see [`ModulationOptions::validate_at`]);
//! * an envelope whose strongest line is not below the carrier. A
//!   modulation is slower than the wave it modulates (its sidebands sit at
//!   f_c +- f_m), so a ripple at or above the carrier is the carrier's own
//!   harmonics or the window's edges, not a modulation: no modulation
//!   frequency, the ripple's frequency in `ripple_hz`, and a note.

use serde::Serialize;

use crate::model::Params;

use super::super::AnalysisError;
use super::signal::{envelope, spectrum, Peak};
use super::steady::{record_from_start, RunSpec, Trace};

/// Carrier periods the recorded window must hold. A tenth of the window
/// is left out at each end, where the FFT's wrap-around bends the
/// envelope; that bend reaches about one carrier period in (the envelope
/// is averaged over one period), so each tenth must hold one: ten periods.
/// The kept middle then holds eight, so a modulation at a quarter of the
/// carrier still shows two cycles. (At v 0.5, mu 0.5, beta 0.3, gamma 6
/// windows of 1 and 1.5 s, 3.5 and 5 periods of its 3.47 Hz carrier, read
/// depths of 5 % and 2.5 % where 20 s read 0.03 %.)
pub const MIN_CARRIER_PERIODS: f64 = 10.0;

/// Settings of the modulation study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModulationOptions {
    pub run: RunSpec,
    /// Below this depth the motion counts as unmodulated.
    pub min_depth: f64,
}

impl ModulationOptions {
    /// Refuses, before the run, a window that cannot hold
    /// [`MIN_CARRIER_PERIODS`] periods of any carrier at `p`: the body's
    /// motion is an oscillation of the coupled modes, lengthened by stick
    /// phases, so its carrier is no faster than the fastest mode
    /// ([`Params::fast_period`], itself a lower bound of that period).
    pub fn validate_at(&self, p: &Params) -> Result<(), AnalysisError> {
        self.run.validate()?;
        let least = MIN_CARRIER_PERIODS * p.fast_period();
        if self.run.window < least {
            return Err(AnalysisError::Setting {
                name: "window",
                why: format!(
                    "{} s cannot hold {MIN_CARRIER_PERIODS} periods of any carrier here (the \
                     fastest mode's period is {:.4} s, so at least {least:.3} s): the carrier, \
                     the depth and the modulation need them",
                    self.run.window,
                    p.fast_period()
                ),
            });
        }
        Ok(())
    }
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
    /// The envelope's strongest line where it is not below the carrier:
    /// a ripple, not a modulation (see the module docs).
    pub ripple_hz: Option<f64>,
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
    let line = if depth >= min_depth {
        spectrum(&e, dt).peaks(1, 0.0).first().map(|p| p.freq_hz)
    } else {
        None
    };
    // A line not below the carrier is no modulation (see the module docs).
    let below = |f: &f64| carrier.is_some_and(|c| *f < c);
    Modulation {
        carrier_hz: carrier,
        depth,
        mod_freq_hz: line.filter(below),
        ripple_hz: line.filter(|f| !below(f)),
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
    /// The envelope's strongest line where it is not below the carrier
    /// (Hz): a ripple, not a modulation.
    pub ripple_hz: Option<f64>,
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
            ripple_hz: None,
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
    o.validate_at(p)?;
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
    if let Some(f) = m.carrier_hz {
        let periods = f * o.run.window;
        if periods < MIN_CARRIER_PERIODS {
            return Err(AnalysisError::Setting {
                name: "window",
                why: format!(
                    "{} s holds {periods:.2} periods of the {f:.3} Hz carrier it measured; \
                     resolving the carrier, its depth and modulation needs \
                     {MIN_CARRIER_PERIODS} (each tenth left out at the ends must hold one): \
                     at least {:.2} s",
                    o.run.window,
                    MIN_CARRIER_PERIODS / f
                ),
            });
        }
    }
    let t0 = trace.t.first().copied().unwrap_or(0.0);
    r.depth = Some(m.depth);
    r.mod_freq_hz = m.mod_freq_hz;
    r.carrier_hz = m.carrier_hz;
    r.ripple_hz = m.ripple_hz;
    r.mean_envelope = Some(m.mean_envelope);
    match (m.mod_freq_hz, m.ripple_hz, m.carrier_hz) {
        (None, Some(f), Some(c)) => {
            r.note = format!(
                "the envelope's strongest line ({f:.3} Hz) is not below the carrier \
                 ({c:.3} Hz): a ripple, not a modulation"
            );
        }
        (None, _, _) => r.note = format!("depth below {}: no modulation", o.min_depth),
        _ => {}
    }
    r.envelope = m.envelope.iter().map(|q| (q.0 + t0, q.1)).collect();
    r.trace = trace;
    Ok(r)
}
