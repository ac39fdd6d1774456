//! Periodic orbits by shooting on the Poincare section x1' = 0 (rising).
//!
//! Every orbit here crosses it once per cycle: pure-slip cycles circle the
//! equilibrium (where x1' = 0), and a stick-slip cycle's slip phase takes x1'
//! from -v up through 0 and back. On the section y = v > 0 (slip+), so the
//! unknowns are (x1, x2, x2') with x1' = 0, and Newton's method solves
//! P(x) = x with the return map's Jacobian
//!
//! ```text
//! DP = (I - f n^T / (n^T f)) Phi(T),   n = e2 (the section normal),
//! ```
//!
//! Phi(T) the saltation-corrected monodromy matrix from the variational
//! effect ([`Variational`]).
//!
//! # Multipliers of stick-slip cycles
//!
//! During stick x1' = -v is imposed and x1 = x1(t0) - v (t - t0): the
//! variations of x1 and x1' are slaved, and the saltation matrix on entering
//! stick, I - e2 e2^T, annihilates every x1' perturbation. The monodromy of
//! a cycle with a stick phase is therefore rank-deficient: besides the
//! trivial multiplier 1 (time shifts along the orbit) it has an exact zero
//! multiplier, and the return map has a zero eigenvalue (one direction of
//! perturbations is forgotten in one period). Leaving stick, friction is
//! continuous (|F_s| = mu m1 g = Fr(0+)), so that saltation matrix is I.

use nalgebra::{Matrix3, Matrix4};
use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Params, State};

use crate::sim::effects::variational::phi_of;
use crate::sim::effects::Variational;
use crate::sim::{
    Event, EventKind, Mode, Observer, Sample, Section, SimConfig, Simulator, Tolerance,
};

use crate::analysis::equilibria::equilibrium::eigenvalues4;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// A periodic orbit located by shooting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeriodicOrbit {
    /// The orbit's point on the section x1' = 0 (rising).
    pub x0: State,
    pub period: f64,
    /// Phi(T), saltation-corrected.
    #[serde(serialize_with = "crate::model::serialize_rows")]
    pub monodromy: Matrix4<f64>,
    /// Eigenvalues of the monodromy (JSON: [re, im]), largest modulus
    /// first (the trivial multiplier 1 included).
    pub multipliers: Vec<Complex64>,
    /// Eigenvalues of the 3x3 return-map Jacobian (the nontrivial ones).
    pub map_multipliers: Vec<Complex64>,
    /// All return-map multipliers inside the unit circle.
    pub stable: bool,
    /// Modes in order over one cycle from the section.
    pub segments: Vec<Mode>,
    /// Minimum of y = x1' + v over the cycle.
    pub min_y: f64,
    /// Stick time / period.
    pub stick_fraction: f64,
    /// Mechanical state where the cycle first reaches y = 0 (None for a slip cycle).
    pub touchdown: Option<State>,
    /// Newton iterations used.
    pub iterations: usize,
}

/// One application of the return map with its derivative.
pub(crate) struct Return {
    pub x: State,
    pub t: f64,
    pub phi: Matrix4<f64>,
    pub segments: Vec<Mode>,
    pub min_y: f64,
    pub stick_time: f64,
    pub touchdown: Option<State>,
}

/// Collects what the shooting needs from one return.
#[derive(Clone)]
struct Tracker {
    v: f64,
    t0: f64,
    skip_before: f64,
    section_at: Option<f64>,
    modes: Vec<(f64, Mode)>,
    min_y: f64,
    touchdown: Option<State>,
}

impl Observer for Tracker {
    fn sample(&mut self, s: &Sample) {
        if self.section_at.is_none() {
            self.min_y = self.min_y.min(s.x[1] + self.v);
        }
    }
    fn event(&mut self, e: &Event) {
        if self.section_at.is_some() {
            return;
        }
        match e.kind {
            EventKind::Section => {
                if e.t - self.t0 > self.skip_before {
                    self.section_at = Some(e.t);
                }
            }
            EventKind::Stick => {
                self.touchdown.get_or_insert(e.x);
                self.min_y = self.min_y.min(0.0);
                self.modes.push((e.t, Mode::Stick));
            }
            EventKind::Cross { to } => {
                self.touchdown.get_or_insert(e.x);
                self.modes.push((e.t, to));
            }
            EventKind::Unstick { to } => self.modes.push((e.t, to)),
            // An effect's events do not end a friction segment.
            EventKind::Effect(_) => {}
        }
    }
    /// The return ends on the section.
    fn control(&self) -> std::ops::ControlFlow<()> {
        match self.section_at {
            Some(_) => std::ops::ControlFlow::Break(()),
            None => std::ops::ControlFlow::Continue(()),
        }
    }
}

/// The fastest natural period, used to scale time budgets.
pub(crate) fn fast_period(p: &Params) -> f64 {
    p.fast_period()
}

/// Applies a Newton correction of the section coordinates (x1, x2, x2'),
/// damped so that no component moves more than half the orbit's scale
/// (Newton from far away overshoots).
pub(crate) fn damped_newton_update(x: &mut State, delta: &nalgebra::Vector3<f64>, scale: f64) {
    let damp = (0.5 * scale / delta.amax()).min(1.0);
    x[0] += damp * delta[0];
    x[2] += damp * delta[1];
    x[3] += damp * delta[2];
}

/// Integrates from x (on the section) to the next rising section crossing.
pub(crate) fn return_map(
    p: &Params,
    x: State,
    rtol: f64,
    t_guess: f64,
) -> Result<Return, AnalysisError> {
    let cfg = SimConfig {
        tol: Tolerance::new(rtol),
        output_dt: Some(t_guess.max(0.5 * fast_period(p)) / 100.0),
        section: Some(Section::body_velocity_rising()),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Variational::new(*p), x, cfg)?;
    let mut obs = Tracker {
        v: p.v,
        t0: 0.0,
        skip_before: 0.1 * fast_period(p),
        section_at: None,
        modes: vec![(0.0, Mode::SlipPos)],
        min_y: x[1] + p.v,
        touchdown: None,
    };
    let t_guess = t_guess.max(0.5 * fast_period(p));
    let t_max = 20.0 * t_guess + 2.0;
    // The tracker stops the run on the section.
    sim.advance_to(t_max, &mut obs)?;
    if obs.section_at.is_none() {
        return Err(AnalysisError::NotFound(format!(
            "no return to the section x1' = 0 within {t_max:.3} s"
        )));
    }
    let t = sim.t();
    let y = *sim.full_state();
    let mut stick_time = 0.0;
    for (k, (tk, m)) in obs.modes.iter().enumerate() {
        if *m == Mode::Stick {
            let end = obs.modes.get(k + 1).map_or(t, |n| n.0);
            stick_time += end - tk;
        }
    }
    let mut segments: Vec<Mode> = Vec::new();
    for (_, m) in &obs.modes {
        if segments.last() != Some(m) {
            segments.push(*m);
        }
    }
    // The cycle closes in slip+: do not list its first segment twice.
    if segments.len() > 1 && segments.last() == segments.first() {
        segments.pop();
    }
    Ok(Return {
        x: sim.state(),
        t,
        phi: phi_of(&y),
        segments,
        min_y: obs.min_y,
        stick_time,
        touchdown: obs.touchdown,
    })
}

/// The return map's Jacobian on (x1, x2, x2'), from Phi(T) at the crossing.
pub(crate) fn map_jacobian(p: &Params, r: &Return) -> Matrix3<f64> {
    let f = Variational::new(*p).field(Mode::SlipPos, &r.x);
    // (I - f e2^T / f[1]) Phi: remove the time-of-flight component.
    let full = Matrix4::from_fn(|i, j| r.phi[(i, j)] - f[i] * r.phi[(1, j)] / f[1]);
    const IDX: [usize; 3] = [0, 2, 3];
    Matrix3::from_fn(|i, j| full[(IDX[i], IDX[j])])
}

/// Newton's method on P(x) = x from a state near the section (its x1' is
/// set to 0); `t_guess` is a guess of the period.
pub fn find_orbit(
    p: &Params,
    start: State,
    t_guess: f64,
    opts: &AnalysisOptions,
) -> Result<PeriodicOrbit, AnalysisError> {
    p.validate()?;
    if p.v.is_nan() || p.v <= 0.0 {
        return Err(AnalysisError::NotFound(
            "no cycles for a belt at rest".into(),
        ));
    }
    if start.iter().any(|s| !s.is_finite()) || !(t_guess > 0.0 && t_guess.is_finite()) {
        return Err(AnalysisError::Setting {
            name: "start",
            why: "the start state and period guess must be finite".into(),
        });
    }
    let mut x = [start[0], 0.0, start[2], start[3]];
    let mut t_guess = t_guess;
    for it in 0..opts.newton_max {
        opts.cancel.check()?;
        let r = return_map(p, x, opts.rtol, t_guess)?;
        t_guess = r.t;
        let res = nalgebra::Vector3::new(r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3]);
        let scale = 1e-3 + x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        let dp = map_jacobian(p, &r);
        if dp.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::NoConvergence {
                what: "shooting",
                why: "non-finite monodromy (a grazing contact on the orbit)".into(),
            });
        }
        let a = dp - Matrix3::identity();
        let delta = a
            .lu()
            .solve(&(-res))
            .ok_or_else(|| AnalysisError::NoConvergence {
                what: "shooting",
                why: "singular Newton matrix (a multiplier at 1: fold or degenerate orbit)".into(),
            })?;
        let step = delta.amax();
        if res.amax() < opts.newton_tol * scale.max(1.0) || step < 1e-12 * scale {
            refuse_equilibrium(p, &x)?;
            return Ok(orbit_from(p, x, r, dp, it + 1));
        }
        damped_newton_update(&mut x, &delta, scale);
        if x.iter().any(|v| !v.is_finite()) {
            break;
        }
    }
    Err(AnalysisError::NoConvergence {
        what: "shooting",
        why: format!(
            "no fixed point of the return map in {} iterations",
            opts.newton_max
        ),
    })
}

/// Below this amplitude (relative to v / omega1, the size of a slip cycle
/// whose speed swing is v) a fixed point of the return map is the
/// equilibrium itself: near a focus the section is crossed at the linear
/// period, so Newton converges there and must not call it a cycle.
const EQUILIBRIUM_AMPLITUDE: f64 = 1e-6;

/// True when the section point `x` is the slipping equilibrium.
pub(crate) fn at_equilibrium(p: &Params, x: &State) -> bool {
    let Ok(eq) = crate::analysis::equilibria::equilibrium::equilibrium(p) else {
        return false;
    };
    let w = p.omega1();
    let d = (x[0] - eq.x[0])
        .abs()
        .max((x[2] - eq.x[2]).abs())
        .max(x[3].abs() / w);
    d < EQUILIBRIUM_AMPLITUDE * p.v / w
}

/// Refuses a "cycle" of zero amplitude: the return map's fixed point at the equilibrium.
fn refuse_equilibrium(p: &Params, x: &State) -> Result<(), AnalysisError> {
    if !at_equilibrium(p, x) {
        return Ok(());
    }
    let stable = crate::analysis::equilibria::equilibrium::equilibrium(p).is_ok_and(|e| e.stable);
    Err(AnalysisError::NotFound(if stable {
        "no cycle: the attractor is the stable equilibrium (Newton shrank the orbit onto it)".into()
    } else {
        "no cycle: Newton shrank the orbit onto the (unstable) equilibrium".into()
    }))
}

fn orbit_from(
    _p: &Params,
    x: State,
    r: Return,
    dp: Matrix3<f64>,
    iterations: usize,
) -> PeriodicOrbit {
    let mut multipliers = eigenvalues4(&r.phi);
    sort_by_modulus(&mut multipliers);
    let mut map_multipliers: Vec<Complex64> = dp.complex_eigenvalues().iter().copied().collect();
    sort_by_modulus(&mut map_multipliers);
    let stable = map_multipliers.iter().all(|m| m.norm() < 1.0);

    PeriodicOrbit {
        x0: x,
        period: r.t,
        monodromy: r.phi,
        multipliers,
        map_multipliers,
        stable,
        segments: r.segments,
        min_y: r.min_y,
        stick_fraction: r.stick_time / r.t,
        touchdown: r.touchdown,
        iterations,
    }
}

pub(crate) fn sort_by_modulus(m: &mut [Complex64]) {
    m.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
}
