//! The Lyapunov spectrum of the nonsmooth flow, with or without impacts.
//!
//! # How it works
//!
//! The variational equations ([`Variational`]) carry the fundamental
//! matrix Phi along the motion, with the saltation matrix at every friction
//! switch (stick entry, stick exit, crossing y = 0) and, through the impact
//! layer, at every impact (its time correction included). Every
//! `renormalise` seconds Phi is factored Phi Q = Q' R (Benettin et al. 1980,
//! Shimada & Nagashima 1979): the logarithms of |R_ii| accumulate, Q' is
//! written back as the new tangent frame, and the exponents are the sums
//! divided by the measured time. The first `transient` seconds are run the
//! same way (so the frame has turned onto the dominant directions) but not
//! counted.
//!
//! Entering stick, the saltation matrix annihilates the x1' perturbation
//! and the stick field holds it at zero: the tangent map loses rank, so one
//! exponent is -inf. It is reported as [`Exponent::MinusInfinity`], not as a
//! large negative number. A motion already stuck when the count starts (or
//! stuck throughout, as at v = 0) enters stick through no saltation matrix,
//! and the stick field's Jacobian merely holds an x1' offset still (its x1'
//! row and column are zero), which would read as an exponent of 0. So at
//! every QR step taken in stick the frame's x1' components are projected
//! out (P = I - e2 e2^T, what the entry's saltation matrix does: a stuck
//! body nudged off the belt's speed is stuck again at once), and a start in
//! stick puts x1' last in the frame, where QR finds the collapsed direction.
//!
//! A count shorter than [`MIN_WINDOW_PERIODS`] periods of the fastest mode
//! is refused: see [`LyapunovSettings::validate_at`]. A summed chattering sequence or a contact entered
//! off a guard's zero has no regular saltation matrix; a run that passes
//! one is refused with the reason.

use nalgebra::Matrix4;
use serde::{Serialize, Serializer};

use crate::model::{Mode, Params};
use crate::sim::effects::variational::{phi_of, set_phi};
use crate::sim::effects::{BodyStriker, Impacting, Linearised, Variational};
use crate::sim::{default_initial_state, Event, Observer, SimConfig, Simulator, Tolerance};

use super::super::{AnalysisError, AnalysisOptions};

/// Steps (of the state and its 4 tangent vectors) one spectrum may take:
/// the paper's point takes about 300 per simulated second, so this is
/// hours of its motion, and a few seconds of work.
pub const SPECTRUM_STEPS: u64 = 1_000_000;

/// Periods of the fastest mode ([`Params::fast_period`]) a counted window
/// must hold. Within one period a tangent vector turns through the mode's
/// phase plane and its norm swings by the plane's aspect ratio kappa, so a
/// count of T seconds carries an error of up to ln(kappa) / T that only
/// whole periods average down (a count of 0.01 s reads that swing, +177 /s
/// at the paper's point, as an exponent). Ten periods put that error at a
/// tenth of ln(kappa) per period, and leave the last quarter of the count,
/// over which the spread is taken, 2.5 periods: enough for the spread to
/// show the swing rather than one phase of it.
pub const MIN_WINDOW_PERIODS: f64 = 10.0;

/// QR steps the counted window must hold, so that its last quarter (the
/// spread's) holds at least two estimates: one estimate has no spread.
pub const MIN_QR_STEPS: f64 = 8.0;

/// One Lyapunov exponent (1/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exponent {
    Finite(f64),
    /// A direction the flow collapses in finite time (a stick phase).
    MinusInfinity,
}

impl Exponent {
    /// The value, -inf for a collapsed direction.
    pub fn value(self) -> f64 {
        match self {
            Exponent::Finite(v) => v,
            Exponent::MinusInfinity => f64::NEG_INFINITY,
        }
    }
}

/// JSON has no -inf: a collapsed direction is written as the string "-inf".
impl Serialize for Exponent {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Exponent::Finite(v) => s.serialize_f64(*v),
            Exponent::MinusInfinity => s.serialize_str("-inf"),
        }
    }
}

/// How long to run, and how often to re-orthonormalise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LyapunovSettings {
    /// Seconds run before the exponents are counted.
    pub transient: f64,
    /// Seconds over which they are counted.
    pub time: f64,
    /// Stop counting after this many impacts instead (with impacts on).
    pub impacts: Option<u64>,
    /// Seconds between two QR factorisations.
    pub renormalise: f64,
    /// Relative tolerance of the integration.
    pub rtol: f64,
}

impl Default for LyapunovSettings {
    fn default() -> Self {
        Self {
            transient: 60.0,
            time: 200.0,
            impacts: None,
            renormalise: 0.05,
            rtol: 1e-9,
        }
    }
}

impl LyapunovSettings {
    /// Refuses settings that cannot give an estimate.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let bad = |name, why: &str| {
            Err(AnalysisError::Setting {
                name,
                why: why.into(),
            })
        };
        if !(self.transient.is_finite() && self.transient >= 0.0) {
            return bad("transient", "must be a finite number >= 0 (s)");
        }
        if !(self.time.is_finite() && self.time > 0.0 && self.time <= 1e6) {
            return bad("time", "must lie in (0, 1e6] s");
        }
        if self.time < self.transient {
            return bad(
                "time",
                "must be at least the transient: a shorter count is dominated by the start",
            );
        }
        if self.impacts == Some(0) {
            return bad("impacts", "must be at least 1");
        }
        if !(self.renormalise.is_finite() && self.renormalise > 0.0) {
            return bad("renormalise", "must be a positive number of seconds");
        }
        if !(self.rtol.is_finite() && self.rtol > 0.0 && self.rtol < 1e-2) {
            return bad("rtol", "must lie in (0, 1e-2)");
        }
        Ok(())
    }

    /// The shortest count that gives an exponent at `p` (s):
    /// [`MIN_WINDOW_PERIODS`] periods of its fastest mode.
    pub fn min_time(p: &Params) -> f64 {
        MIN_WINDOW_PERIODS * p.fast_period()
    }

    /// [`LyapunovSettings::validate`], and a window long enough at `p` to
    /// give an exponent and a spread (see [`MIN_WINDOW_PERIODS`],
    /// [`MIN_QR_STEPS`]).
    pub fn validate_at(&self, p: &Params) -> Result<(), AnalysisError> {
        self.validate()?;
        let least = Self::min_time(p);
        if self.time < least {
            return Err(AnalysisError::Setting {
                name: "time",
                why: format!(
                    "{} s is shorter than {MIN_WINDOW_PERIODS} periods of the fastest mode \
                     ({MIN_WINDOW_PERIODS} x {:.4} s = {least:.3} s): a shorter count reads the \
                     swing of the tangent vectors within a period as an exponent, and has no spread",
                    self.time,
                    p.fast_period()
                ),
            });
        }
        if self.time / self.renormalise < MIN_QR_STEPS {
            return Err(AnalysisError::Setting {
                name: "renormalise",
                why: format!(
                    "the count must hold at least {MIN_QR_STEPS} QR steps, so that its last \
                     quarter has a spread"
                ),
            });
        }
        Ok(())
    }

    /// Refuses a run that `impacts` stopped before the shortest count at
    /// `p` ([`LyapunovSettings::min_time`]): `counted` seconds counted.
    pub(crate) fn check_counted(&self, p: &Params, counted: f64) -> Result<(), AnalysisError> {
        let least = Self::min_time(p);
        match self.impacts {
            Some(n) if counted < least => Err(AnalysisError::Setting {
                name: "impacts",
                why: format!(
                    "{n} impacts came within {counted} s, shorter than the {least:.3} s \
                     ({MIN_WINDOW_PERIODS} periods of the fastest mode) an exponent needs: \
                     ask for more impacts"
                ),
            }),
            _ => Ok(()),
        }
    }
}

/// The running estimate of the spectrum at one time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunningEstimate {
    /// Seconds counted so far.
    pub t: f64,
    pub exponents: [Exponent; 4],
}

/// The spectrum of one attractor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LyapunovSpectrum {
    /// Largest first.
    pub exponents: [Exponent; 4],
    /// The estimate after each QR step of the counted run (thinned to at
    /// most 400 entries).
    pub running: Vec<RunningEstimate>,
    /// Spread (largest minus smallest) of each running estimate over the
    /// last quarter of the run: how well it has converged (0 for -inf).
    pub spread: [f64; 4],
    /// Seconds counted.
    pub time: f64,
    /// Impacts in the counted run.
    pub impacts: u64,
    /// Friction switches and effect events in the counted run.
    pub switches: u64,
}

impl LyapunovSpectrum {
    /// The largest exponent.
    pub fn largest(&self) -> f64 {
        self.exponents[0].value()
    }
}

/// Counts impacts and notes a jump without a saltation matrix.
#[derive(Default)]
struct Watch {
    impacts: u64,
    events: u64,
}

impl Observer for Watch {
    fn event(&mut self, e: &Event) {
        self.events += 1;
        if e.kind.impact().is_some() {
            self.impacts += 1;
        }
    }
}

/// The Lyapunov spectrum at `p` from the paper's start (the body stuck to
/// the belt), with the impact law of `opts` if any.
pub fn lyapunov_spectrum(
    p: &Params,
    settings: &LyapunovSettings,
    opts: &AnalysisOptions,
) -> Result<LyapunovSpectrum, AnalysisError> {
    p.validate()?;
    settings.validate_at(p)?;
    let x0 = default_initial_state(p.v);
    let s = match opts.impact {
        Some(law) => spectrum_from(Impacting::new(*p, law), x0, settings, opts),
        None => spectrum_from(BodyStriker::new(*p), x0, settings, opts),
    }?;
    settings.check_counted(p, s.time)?;
    Ok(s)
}

/// The spectrum of the layers `inner` from the mechanical state `x0`
/// (the settings already checked).
pub(crate) fn spectrum_from<F: Linearised>(
    inner: F,
    x0: crate::model::State,
    s: &LyapunovSettings,
    opts: &AnalysisOptions,
) -> Result<LyapunovSpectrum, AnalysisError> {
    // Bounded work: a stiff set or a long --time stops with the budget's
    // error (named by the caller) instead of running for hours.
    let cfg = SimConfig {
        tol: Tolerance::new(s.rtol),
        max_steps: Some(SPECTRUM_STEPS),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Variational::wrap(inner), x0, cfg)?;
    // A start in stick: x1' last, where QR finds it collapsed (see the docs).
    // Columns e1, e3, e4, e2.
    #[rustfmt::skip]
    let stuck_frame = Matrix4::new(
        1.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 1.0,
        0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
    );
    let mut q = if sim.mode() == Mode::Stick {
        stuck_frame
    } else {
        Matrix4::<f64>::identity()
    };
    // The transient: turn the frame, count nothing.
    let steps = |span: f64| (span / s.renormalise).ceil().max(1.0) as u64;
    let warm = steps(s.transient);
    for k in 1..=warm {
        opts.cancel.check()?;
        sim.advance_to(s.transient * k as f64 / warm as f64, &mut ())?;
        q = reframe(&mut sim, &q)?.0;
    }
    let mut sums = [0.0f64; 4];
    let mut collapsed = [false; 4];
    let mut watch = Watch::default();
    let mut running = Vec::new();
    let t0 = sim.t();
    let count = steps(s.time);
    // Seconds counted so far, time * k / count rounded once (not t - t0),
    // so the JSON shows 0.05, not 0.050000000000000044.
    let mut counted = 0.0;
    for k in 1..=count {
        if s.impacts.is_some_and(|n| watch.impacts >= n) {
            break;
        }
        opts.cancel.check()?;
        counted = s.time * k as f64 / count as f64;
        sim.advance_to(t0 + counted, &mut watch)?;
        let (nq, logs) = reframe(&mut sim, &q)?;
        q = nq;
        for i in 0..4 {
            match logs[i] {
                Some(l) => sums[i] += l,
                None => collapsed[i] = true,
            }
        }
        running.push(RunningEstimate {
            t: counted,
            exponents: estimate(&sums, &collapsed, counted),
        });
    }
    if s.impacts.is_some_and(|n| watch.impacts < n) {
        return Err(AnalysisError::NotFound(format!(
            "only {} impacts in {} s: fewer than the {} asked for",
            watch.impacts,
            s.time,
            s.impacts.unwrap_or(0)
        )));
    }
    let exponents = estimate(&sums, &collapsed, counted);
    let spread = spread(&running);
    Ok(LyapunovSpectrum {
        exponents,
        running: thin(running, 400),
        spread,
        time: counted,
        impacts: watch.impacts,
        switches: watch.events,
    })
}

/// One Benettin step: the tangent frame Phi Q re-orthonormalised by QR,
/// written back into the simulator; returns the new frame and ln|R_ii|
/// (None for a collapsed direction). In stick the frame's x1' components
/// are projected out first (see the module docs).
fn reframe<F: Linearised>(
    sim: &mut Simulator<Variational<F>, 20>,
    q: &Matrix4<f64>,
) -> Result<(Matrix4<f64>, [Option<f64>; 4]), AnalysisError> {
    let mut phi = phi_of(sim.full_state());
    if sim.mode() == Mode::Stick {
        phi.row_mut(1).fill(0.0);
    }
    let m = phi * q;
    if m.iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::NotFound(format!(
            "no Lyapunov exponents: the motion passes a jump without a saltation matrix \
             (a summed chattering sequence or a contact entered) near t = {:.4} s",
            sim.t()
        )));
    }
    let qr = m.qr();
    let (mut nq, r) = (qr.q(), qr.r());
    let scale = m.norm().max(f64::MIN_POSITIVE);
    let mut logs = [None; 4];
    for i in 0..4 {
        let d = r[(i, i)];
        // A direction the stick phase annihilated: R_ii is rounding-level.
        if d.abs() > 1e-12 * scale {
            logs[i] = Some(d.abs().ln());
        }
        if d < 0.0 {
            let col = -nq.column(i);
            nq.set_column(i, &col);
        }
    }
    sim.rewrite_state(|y| set_phi(y, &Matrix4::identity()));
    Ok((nq, logs))
}

/// The exponents from the sums, largest first (-inf last).
fn estimate(sums: &[f64; 4], collapsed: &[bool; 4], t: f64) -> [Exponent; 4] {
    let mut e: Vec<Exponent> = (0..4)
        .map(|i| {
            if collapsed[i] {
                Exponent::MinusInfinity
            } else {
                Exponent::Finite(sums[i] / t.max(f64::MIN_POSITIVE))
            }
        })
        .collect();
    e.sort_by(|a, b| b.value().total_cmp(&a.value()));
    [e[0], e[1], e[2], e[3]]
}

/// Largest minus smallest of each exponent's estimate over the last
/// quarter of the run.
fn spread(running: &[RunningEstimate]) -> [f64; 4] {
    let tail = &running[running.len() - running.len() / 4..];
    std::array::from_fn(|i| {
        let vals: Vec<f64> = tail
            .iter()
            .map(|r| r.exponents[i].value())
            .filter(|v| v.is_finite())
            .collect();
        if vals.is_empty() {
            return 0.0;
        }
        let (lo, hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        hi - lo
    })
}

/// Every k-th entry, so at most `max` remain (the last one kept).
fn thin(v: Vec<RunningEstimate>, max: usize) -> Vec<RunningEstimate> {
    let step = v.len().div_ceil(max.max(1)).max(1);
    let last = v.len().saturating_sub(1);
    v.into_iter()
        .enumerate()
        .filter(|(i, _)| i % step == 0 || *i == last)
        .map(|(_, e)| e)
        .collect()
}
