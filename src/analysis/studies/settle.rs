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
//! a growing oscillation: when it first reaches `fraction` of it). A
//! motion whose cycles differ from one another (impacts add crossings of
//! x1' = 0 within a period; a period-doubled cycle alternates) is read by
//! its k-cycle envelope, the largest amplitude of the last k cycles, with
//! the smallest k up to [`MAX_GROUP`] that holds still.
//!
//! Time limit. Unless given, it is [`LIMIT_FACTOR`] times the linear
//! estimate ln(2 v / A_0) / Re(lambda) (a stick-slip cycle's x1' swings
//! by about v either way, so 2 v bounds the steady amplitude from above),
//! within [[`LIMIT_FLOOR`], [`LIMIT_CAP`]] s: at v 2.0, mu 0.3 the
//! motion settles at 288 s, past the 120 s that used to be the limit.

use nalgebra::{Complex, Matrix4, Vector4};
use serde::Serialize;

use crate::model::{ImpactLaw, Params};
use crate::sim::{Observer, Sample, SceneSimulator, SimConfig, Tolerance};

use super::steady::effects_of;

use super::super::{equilibrium, AnalysisError};

/// Settings of the settling study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SettleOptions {
    /// Initial displacement of the body from the equilibrium (m).
    pub perturbation: f64,
    /// Fraction of the steady amplitude that counts as settled.
    pub fraction: f64,
    /// Time limit of the simulation (s); None: from the linear estimate
    /// (see the module docs).
    pub t_max: Option<f64>,
    /// How long the envelope must hold still to count as steady (s).
    pub hold: f64,
    /// Relative band the envelope must hold within.
    pub steady_tol: f64,
    pub rtol: f64,
    /// Sample step of x1' (s).
    pub dt: f64,
    /// The impacts of the striker on the body (None: no impacts).
    pub impact: Option<ImpactLaw>,
}

/// The derived time limit is this many times the linear estimate.
pub const LIMIT_FACTOR: f64 = 3.0;
/// The least derived time limit (s): what the limit was before it was derived.
pub const LIMIT_FLOOR: f64 = 120.0;
/// The largest derived time limit (s): next to the Hopf curve Re(lambda)
/// goes to 0 and the estimate grows without bound; an hour of motion
/// costs about a second to simulate.
pub const LIMIT_CAP: f64 = 3600.0;
/// Steps the settling run may take: the paper's machine takes a few
/// hundred per simulated second, so the longest limit fits many times; a
/// set near the rate limit (10^5 /s) stops after a few seconds of work
/// with the cause named instead of running for an hour.
pub const SETTLE_STEPS: u64 = 3_000_000;
/// The most cycles a k-cycle envelope spans.
pub const MAX_GROUP: usize = 8;

/// The derived time limit for a leading eigenvalue with real part
/// `growth` (1/s) that the nudge gives an x1' amplitude `a0` (m/s), at
/// belt speed `v` (see the module docs).
pub fn derived_limit(growth: f64, a0: f64, v: f64) -> f64 {
    let estimate = (2.0 * v / a0).ln() / growth;
    if estimate.is_finite() && estimate > 0.0 {
        (LIMIT_FACTOR * estimate).clamp(LIMIT_FLOOR, LIMIT_CAP)
    } else {
        LIMIT_FLOOR
    }
}

impl Default for SettleOptions {
    fn default() -> Self {
        Self {
            perturbation: 1e-4,
            fraction: 0.95,
            t_max: None,
            hold: 3.0,
            steady_tol: 0.02,
            rtol: 1e-8,
            dt: 1e-3,
            impact: None,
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
        if let Some(t) = self.t_max {
            if !(t.is_finite() && t > 0.0 && t <= 1e4) {
                return bad("t-max", "must lie in (0, 1e4] s");
            }
        }
        // The derived limit is at least LIMIT_FLOOR.
        let t_max = self.t_max.unwrap_or(LIMIT_FLOOR);
        if !(self.hold.is_finite() && self.hold > 0.0 && self.hold < t_max) {
            return bad("hold", "must be positive and shorter than the time limit");
        }
        if !(self.steady_tol > 0.0 && self.steady_tol < 1.0) {
            return bad("steady-tol", "must lie in (0, 1)");
        }
        let most = self.t_max.unwrap_or(LIMIT_CAP);
        if !(self.dt.is_finite() && self.dt > 0.0 && most / self.dt <= 2e7) {
            return bad("dt", "must be positive with t_max / dt <= 2e7");
        }
        if let Some(law) = &self.impact {
            law.validate()?;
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
    let mut e = Envelope::default();
    e.extend(t, x);
    e.cycles
}

/// [`cycle_envelope`] kept as the signal grows: each call reads only the
/// samples added since the last, so a run checked every few seconds costs
/// time linear in its length, not quadratic.
#[derive(Debug, Default, Clone)]
pub struct Envelope {
    pub cycles: Vec<Cycle>,
    /// Samples read so far.
    read: usize,
    /// The open cycle: its first sample, the time of its peak, its peak
    /// and its trough.
    open: Option<(f64, f64, f64)>,
}

impl Envelope {
    /// Reads the samples of `t`, `x` past those read before (the same
    /// signal, grown).
    pub fn extend(&mut self, t: &[f64], x: &[f64]) {
        let n = t.len().min(x.len());
        for i in self.read.max(1)..n {
            if x[i - 1] <= 0.0 && x[i] > 0.0 {
                if let Some((tp, hi, lo)) = self.open {
                    self.cycles.push(Cycle {
                        t: tp,
                        amplitude: 0.5 * (hi - lo),
                    });
                }
                self.open = Some((t[i], x[i], x[i]));
            } else if let Some((tp, hi, lo)) = &mut self.open {
                if x[i] > *hi {
                    (*tp, *hi) = (t[i], x[i]);
                }
                *lo = lo.min(x[i]);
            }
        }
        self.read = n.max(self.read);
    }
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

/// [`measure`] of the k-cycle envelope (the largest amplitude of the
/// last k cycles) for the smallest k in 1..=[`MAX_GROUP`] that holds
/// still, and that k.
pub fn measure_grouped(
    cycles: &[Cycle],
    fraction: f64,
    hold: f64,
    steady_tol: f64,
) -> Option<(Settled, usize)> {
    (1..=MAX_GROUP).find_map(|k| {
        let grouped: Vec<Cycle> = (k - 1..cycles.len())
            .map(|i| Cycle {
                t: cycles[i].t,
                amplitude: cycles[i + 1 - k..=i]
                    .iter()
                    .map(|c| c.amplitude)
                    .fold(0.0, f64::max),
            })
            .collect();
        measure(&grouped, fraction, hold, steady_tol).map(|s| (s, k))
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
    /// The time limit the run had (s): given, or derived (None: not run).
    pub t_max: Option<f64>,
    /// Cycles per envelope reading (1, or more where cycles differ).
    pub envelope_cycles: Option<usize>,
    /// Why a number is missing ("" when all are there).
    pub note: String,
    /// x1' against time from launch (sampled), for Fig. 10.
    #[serde(skip)]
    pub trace: Vec<[f64; 2]>,
}

impl SettleResult {
    /// The row of a point without an answer: only the parameters and why.
    pub fn unanswered(p: &Params, why: String) -> Self {
        Self {
            v: p.v,
            mu: p.mu,
            beta: p.beta(),
            gamma: p.gamma(),
            settling_time: None,
            growth_rate: None,
            predicted_time: None,
            steady_amplitude: None,
            initial_amplitude: None,
            t_max: None,
            envelope_cycles: None,
            note: why,
            trace: vec![],
        }
    }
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
        growth_rate: growth,
        ..SettleResult::unanswered(p, String::new())
    };
    if eq.stable {
        r.note = "equilibrium stable: no self-excitation".into();
        return Ok(r);
    }
    let j = eq.jacobian;
    let dx = Vector4::new(o.perturbation, 0.0, 0.0, 0.0);
    r.initial_amplitude = leading_mode_amplitude(&j, &dx).map(|(_, a)| a);
    let t_max = o
        .t_max
        .unwrap_or_else(|| match (growth, r.initial_amplitude) {
            (Some(g), Some(a0)) => derived_limit(g, a0, p.v),
            _ => LIMIT_FLOOR,
        });
    r.t_max = Some(t_max);
    let mut x0 = eq.x;
    x0[0] += o.perturbation;
    if let Some(law) = o.impact.filter(|l| x0[2] - x0[0] > l.gap) {
        return Err(AnalysisError::Setting {
            name: "perturbation",
            why: format!(
                "moves the body {} m onto the striker, past the gap {} m",
                o.perturbation.abs(),
                law.gap
            ),
        });
    }
    let cfg = SimConfig {
        tol: Tolerance::new(o.rtol),
        output_dt: Some(o.dt),
        max_steps: Some(SETTLE_STEPS),
        ..SimConfig::default()
    };
    let mut sim = SceneSimulator::new(*p, effects_of(o.impact), x0, cfg)?;
    let mut rec = Recorder {
        t: vec![],
        dx1: vec![],
    };
    // Chunks of a few holds: stop as soon as the envelope has held still.
    let chunk = (2.0 * o.hold).max(2.0);
    let mut settled = None;
    let mut envelope = Envelope::default();
    while sim.t() < t_max {
        sim.advance_to((sim.t() + chunk).min(t_max), &mut rec)
            .map_err(|e| AnalysisError::from(e).over_budget(p, "the settling run"))?;
        envelope.extend(&rec.t, &rec.dx1);
        let cycles = &envelope.cycles;
        if let Some(s) = measure_grouped(cycles, o.fraction, o.hold, o.steady_tol) {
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
        Some((s, k)) => {
            r.envelope_cycles = Some(k);
            r.settling_time = Some(s.settling_time);
            r.steady_amplitude = Some(s.steady_amplitude);
            if let (Some(g), Some(a0)) = (growth, r.initial_amplitude) {
                if g > 0.0 && a0 > 0.0 && s.steady_amplitude > a0 {
                    r.predicted_time = Some((s.steady_amplitude / a0).ln() / g);
                }
            }
        }
        None => {
            let limit = match o.t_max {
                Some(t) => format!("{t} s"),
                None => format!("{t_max:.0} s (the limit derived from the linear estimate)"),
            };
            r.note = format!(
                "no steady amplitude within {limit} (envelope not within {}% for {} s)",
                o.steady_tol * 100.0,
                o.hold
            );
        }
    }
    Ok(r)
}
