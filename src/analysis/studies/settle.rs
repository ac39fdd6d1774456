//! Settling time (Figs. 10, 11): from the slipping equilibrium, nudged,
//! how long until the body's velocity x1' oscillates at its steady
//! amplitude, beside the linear prediction ln(A_steady / A_0) / Re(lambda).
//!
//! Definitions. The envelope is read once per cycle: the half
//! peak-to-peak of x1' between successive rising zero crossings of x1'.
//! The motion is steady once the envelope has stayed within `steady_tol`
//! (relative) of its mean for `hold` seconds; that mean is the steady
//! amplitude. The settling time is the time from which on the envelope
//! stays within `fraction` .. `2 - fraction` of the steady amplitude (for
//! a growing oscillation: when it first reaches `fraction` of it).

use nalgebra::{Complex, Matrix4, Vector4};
use serde::Serialize;

use crate::model::Params;
use crate::sim::effects::Effects;
use crate::sim::{Observer, Sample, SceneSimulator, SimConfig, Tolerance};

use super::super::{equilibrium, AnalysisError};

/// Settings of the settling study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SettleOptions {
    /// Initial displacement of the body from the equilibrium (m).
    pub perturbation: f64,
    /// Fraction of the steady amplitude that counts as settled.
    pub fraction: f64,
    /// Time limit of the simulation (s).
    pub t_max: f64,
    /// How long the envelope must hold still to count as steady (s).
    pub hold: f64,
    /// Relative band the envelope must hold within.
    pub steady_tol: f64,
    pub rtol: f64,
    /// Sample step of x1' (s).
    pub dt: f64,
}

impl Default for SettleOptions {
    fn default() -> Self {
        Self {
            perturbation: 1e-4,
            fraction: 0.95,
            t_max: 120.0,
            hold: 3.0,
            steady_tol: 0.02,
            rtol: 1e-8,
            dt: 1e-3,
        }
    }
}

impl SettleOptions {
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let bad = |name, why: &str| {
            Err(AnalysisError::Setting {
                name,
                why: why.into(),
            })
        };
        if !(self.perturbation.is_finite() && self.perturbation != 0.0) {
            return bad("perturbation", "must be a finite non-zero displacement (m)");
        }
        if !(self.fraction > 0.0 && self.fraction < 1.0) {
            return bad("fraction", "must lie in (0, 1)");
        }
        if !(self.t_max.is_finite() && self.t_max > 0.0 && self.t_max <= 1e4) {
            return bad("t-max", "must lie in (0, 1e4] s");
        }
        if !(self.hold.is_finite() && self.hold > 0.0 && self.hold < self.t_max) {
            return bad("hold", "must be positive and shorter than the time limit");
        }
        if !(self.steady_tol > 0.0 && self.steady_tol < 1.0) {
            return bad("steady-tol", "must lie in (0, 1)");
        }
        if !(self.dt.is_finite() && self.dt > 0.0 && self.t_max / self.dt <= 2e7) {
            return bad("dt", "must be positive with t_max / dt <= 2e7");
        }
        Ok(())
    }
}

/// One cycle of the envelope: time of its peak and its half peak-to-peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Cycle {
    pub t: f64,
    pub amplitude: f64,
}

/// The per-cycle envelope of a signal (see the module docs).
pub fn cycle_envelope(t: &[f64], x: &[f64]) -> Vec<Cycle> {
    let n = t.len().min(x.len());
    let mut out = Vec::new();
    let mut start = None;
    for i in 1..n {
        if x[i - 1] <= 0.0 && x[i] > 0.0 {
            if let Some(s) = start {
                let seg = &x[s..i];
                let (kmax, hi) =
                    seg.iter()
                        .enumerate()
                        .fold(
                            (0, f64::NEG_INFINITY),
                            |a, (k, &v)| if v > a.1 { (k, v) } else { a },
                        );
                let lo = seg.iter().cloned().fold(f64::INFINITY, f64::min);
                out.push(Cycle {
                    t: t[s + kmax],
                    amplitude: 0.5 * (hi - lo),
                });
            }
            start = Some(i);
        }
    }
    out
}

/// What [`measure`] reads off an envelope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settled {
    pub settling_time: f64,
    pub steady_amplitude: f64,
}

/// Settling time and steady amplitude of a per-cycle envelope, or None when
/// the envelope never holds still for `hold` seconds. Settled means inside
/// the band [fraction, 2 - fraction] times the steady amplitude from then
/// on, so an approach from above (a perturbation larger than the cycle)
/// counts too.
pub fn measure(cycles: &[Cycle], fraction: f64, hold: f64, steady_tol: f64) -> Option<Settled> {
    let last = cycles.last()?;
    let tail: Vec<&Cycle> = cycles.iter().filter(|c| c.t >= last.t - hold).collect();
    if tail.len() < 3 || last.t - tail[0].t < 0.9 * hold {
        return None;
    }
    let mean = tail.iter().map(|c| c.amplitude).sum::<f64>() / tail.len() as f64;
    if mean <= 0.0
        || tail
            .iter()
            .any(|c| (c.amplitude - mean).abs() > steady_tol * mean)
    {
        return None;
    }
    let inside = |c: &Cycle| (c.amplitude - mean).abs() <= (1.0 - fraction) * mean;
    let k = cycles.iter().rposition(|c| !inside(c)).map_or(0, |k| k + 1);
    Some(Settled {
        settling_time: cycles.get(k)?.t,
        steady_amplitude: mean,
    })
}

/// The study's answer at one parameter point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SettleResult {
    pub v: f64,
    pub mu: f64,
    pub beta: f64,
    pub gamma: f64,
    /// Launch to settled (s); None when stable or not settled in time.
    pub settling_time: Option<f64>,
    /// Re(lambda) of the equilibrium's leading eigenvalue (1/s).
    pub growth_rate: Option<f64>,
    /// ln(A_steady / A_0) / Re(lambda) (s).
    pub predicted_time: Option<f64>,
    /// Steady half peak-to-peak of x1' (m/s).
    pub steady_amplitude: Option<f64>,
    /// Linear amplitude of x1' in the leading mode at launch (m/s).
    pub initial_amplitude: Option<f64>,
    /// Why a number is missing ("" when all are there).
    pub note: String,
    /// x1' against time from launch (sampled), for Fig. 10.
    #[serde(skip)]
    pub trace: Vec<[f64; 2]>,
}

/// Amplitude of x1' that the leading mode of `j` carries from the initial
/// offset `dx`: c v[1] with v the right and w the left eigenvector,
/// c = w.dx / w.v, doubled for a complex pair (the conjugate mode adds
/// the same). Returns (lambda, amplitude).
pub fn leading_mode_amplitude(j: &Matrix4<f64>, dx: &Vector4<f64>) -> Option<(Complex<f64>, f64)> {
    let lambda = j
        .complex_eigenvalues()
        .iter()
        .cloned()
        .max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))?;
    let jc = j.map(|v| Complex::new(v, 0.0));
    let null = |m: Matrix4<Complex<f64>>| -> Option<Vector4<Complex<f64>>> {
        let svd = m.svd(false, true);
        let vt = svd.v_t?;
        let (k, _) = svd
            .singular_values
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))?;
        Some(vt.row(k).adjoint())
    };
    let shift = Matrix4::from_diagonal_element(lambda);
    let v = null(jc - shift)?;
    let w = null(jc.transpose() - shift)?;
    let dxc = dx.map(|v| Complex::new(v, 0.0));
    let den = w.dot(&v);
    if den.norm() < 1e-300 {
        return None;
    }
    let c = w.dot(&dxc) / den;
    let pair = if lambda.im.abs() > 1e-12 { 2.0 } else { 1.0 };
    Some((lambda, pair * (c * v[1]).norm()))
}

/// x1' samples, kept as the run goes.
struct Recorder {
    t: Vec<f64>,
    dx1: Vec<f64>,
}

impl Observer for Recorder {
    fn sample(&mut self, s: &Sample) {
        self.t.push(s.t);
        self.dx1.push(s.x[1]);
    }
}

/// The settling study at `p` (see the module docs).
pub fn settle(p: &Params, o: &SettleOptions) -> Result<SettleResult, AnalysisError> {
    p.validate()?;
    o.validate()?;
    let eq = equilibrium(p)?;
    let growth = eq.eigenvalues.first().map(|e| e.re);
    let mut r = SettleResult {
        v: p.v,
        mu: p.mu,
        beta: p.beta(),
        gamma: p.gamma(),
        settling_time: None,
        growth_rate: growth,
        predicted_time: None,
        steady_amplitude: None,
        initial_amplitude: None,
        note: String::new(),
        trace: vec![],
    };
    if eq.stable {
        r.note = "equilibrium stable: no self-excitation".into();
        return Ok(r);
    }
    let j = eq.jacobian;
    let dx = Vector4::new(o.perturbation, 0.0, 0.0, 0.0);
    r.initial_amplitude = leading_mode_amplitude(&j, &dx).map(|(_, a)| a);
    let mut x0 = eq.x;
    x0[0] += o.perturbation;
    let cfg = SimConfig {
        tol: Tolerance::new(o.rtol),
        output_dt: Some(o.dt),
        ..SimConfig::default()
    };
    let mut sim = SceneSimulator::new(*p, Effects::default(), x0, cfg)?;
    let mut rec = Recorder {
        t: vec![],
        dx1: vec![],
    };
    // Chunks of a few holds: stop as soon as the envelope has held still.
    let chunk = (2.0 * o.hold).max(2.0);
    let mut settled = None;
    while sim.t() < o.t_max {
        sim.advance_to((sim.t() + chunk).min(o.t_max), &mut rec)?;
        let cycles = cycle_envelope(&rec.t, &rec.dx1);
        if let Some(s) = measure(&cycles, o.fraction, o.hold, o.steady_tol) {
            settled = Some(s);
            break;
        }
    }
    let stride = (rec.t.len() / 20_000).max(1);
    r.trace = rec
        .t
        .iter()
        .zip(&rec.dx1)
        .step_by(stride)
        .map(|(t, v)| [*t, *v])
        .collect();
    match settled {
        Some(s) => {
            r.settling_time = Some(s.settling_time);
            r.steady_amplitude = Some(s.steady_amplitude);
            if let (Some(g), Some(a0)) = (growth, r.initial_amplitude) {
                if g > 0.0 && a0 > 0.0 && s.steady_amplitude > a0 {
                    r.predicted_time = Some((s.steady_amplitude / a0).ln() / g);
                }
            }
        }
        None => {
            r.note = format!(
                "no steady amplitude within {} s (envelope not within {}% for {} s)",
                o.t_max,
                o.steady_tol * 100.0,
                o.hold
            );
        }
    }
    Ok(r)
}
