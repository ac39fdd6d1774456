//! The peers a user who does not write an event-driven simulator reaches
//! for, on diffsol 0.19 (feature `peers`):
//!
//! * smoothed friction, tanh(y / eps) (the same [`SmoothedRhs`] the RODAS4
//!   run integrates), with diffsol's stiff BDF and ESDIRK34;
//! * the switched model with diffsol's own root finding as the event
//!   handling: integrate a slip phase until the relative velocity y changes
//!   sign, stop there, switch the right-hand side (stick, or slip the other
//!   way when the springs beat static friction), and go on; in stick, stop
//!   when |F_s| reaches mu m1 g. BDF, ESDIRK34 and the explicit TSIT45.
//!
//! Both start on the reference cycle, like the smoothed RODAS4 run, and
//! measure the mean period in the same window [T_SETTLE, T_SETTLE +
//! T_MEASURE]: the smoothed runs from the upward crossings of x1' = 0, the
//! switched runs from the unstick events (one per cycle); both located by
//! diffsol's root finder. The switched runs do not look for x1' = 0:
//! diffsol reports one root per step and restarts its search at the end of
//! the step, so a section crossing found in the same step as a stick would
//! hide the stick (measured: it did, at every tolerance, with BDF).

use std::cell::Cell;

use diffsol::{
    NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder, OdeEquations, OdeSolverMethod,
    OdeSolverStopReason,
};
use stickslip::model::{spring_force, Friction, Mode, Params, State};
use stickslip::sim::smoothed::SmoothedRhs;
use stickslip::sim::Tolerance;

use super::smooth::{T_MEASURE, T_SETTLE};

type M = NalgebraMat<f64>;
type V = NalgebraVec<f64>;
type LS = NalgebraLU<f64>;

/// Runs that need more steps than this are stopped (as for RODAS4).
const MAX_STEPS: usize = 4_000_000;

/// Which diffsol solver integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeerMethod {
    Bdf,
    Esdirk34,
    Tsit45,
}

impl PeerMethod {
    pub fn name(self) -> &'static str {
        match self {
            PeerMethod::Bdf => "bdf",
            PeerMethod::Esdirk34 => "esdirk34",
            PeerMethod::Tsit45 => "tsit45",
        }
    }
}

/// What one peer run measures and costs.
#[derive(Debug, Clone, Copy, Default)]
pub struct PeerRun {
    /// Mean period over the window [T_SETTLE, T_SETTLE + T_MEASURE] (s):
    /// between the first and the last upward crossing of x1' = 0
    /// (smoothed) or unstick event (switched) in it.
    pub period: f64,
    /// Number of those crossings or unsticks.
    pub crossings: usize,
    pub steps: u64,
    /// Error-test failures plus Newton convergence failures.
    pub rejected: u64,
    /// Calls of the right-hand side closure.
    pub evals: u64,
    /// Full Jacobians formed: calls of the Jacobian-vector closure / 4
    /// (diffsol builds a dense Jacobian column by column).
    pub jacobians: u64,
    /// Mode switches handled (stick, unstick, crossing); 0 when smoothed.
    pub switches: u64,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Counters the closures bump.
#[derive(Default)]
struct Counts {
    rhs: Cell<u64>,
    jvp: Cell<u64>,
}

impl Counts {
    fn bump(c: &Cell<u64>) {
        c.set(c.get() + 1);
    }
}

/// Builds the solver `method` for `$problem` and runs `$body` with it bound
/// to `$s` (the solver types differ, the loop is generic).
macro_rules! with_solver {
    ($method:expr, $problem:expr, |$s:ident| $body:expr) => {
        match $method {
            PeerMethod::Bdf => {
                let $s = $problem.bdf::<LS>().map_err(err)?;
                $body
            }
            PeerMethod::Esdirk34 => {
                let $s = $problem.esdirk34::<LS>().map_err(err)?;
                $body
            }
            PeerMethod::Tsit45 => {
                let $s = $problem.tsit45().map_err(err)?;
                $body
            }
        }
    };
}

fn period_of(crossings: &[f64]) -> f64 {
    if crossings.len() < 2 {
        return f64::NAN;
    }
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

fn finish<'a, Eqn, S>(s: &S, counts: &Counts, crossings: &[f64], switches: u64) -> PeerRun
where
    Eqn: OdeEquations<T = f64, V = V> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    let st = s.get_statistics();
    PeerRun {
        period: period_of(crossings),
        crossings: crossings.len(),
        steps: st.number_of_steps as u64,
        rejected: (st.number_of_error_test_failures + st.number_of_nonlinear_solver_fails) as u64,
        evals: counts.rhs.get(),
        jacobians: counts.jvp.get() / 4,
        switches,
    }
}

/// Smoothed friction tanh(y / eps) from x0, integrated by `method`.
pub fn smoothed(
    method: PeerMethod,
    p: &Params,
    eps: f64,
    rtol: f64,
    x0: State,
) -> Result<PeerRun, String> {
    let rhs = SmoothedRhs::new(*p, eps);
    let tol = Tolerance::new(rtol);
    let counts = Counts::default();
    let mut problem = OdeBuilder::<M>::new()
        .rtol(tol.rtol)
        .atol([tol.atol; 4])
        .rhs_implicit(
            |x, _p, _t, dx| {
                Counts::bump(&counts.rhs);
                let (x, mut d) = ([x[0], x[1], x[2], x[3]], [0.0; 4]);
                rhs.eval(&x, &mut d);
                dx.copy_from_slice(&d);
            },
            |x, _p, _t, v, out| {
                Counts::bump(&counts.jvp);
                let j = rhs.jacobian(&[x[0], x[1], x[2], x[3]]);
                for (o, row) in out.iter_mut().zip(&j) {
                    *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
                }
            },
        )
        // The section: x1' = 0.
        .root(|x, _p, _t, g| g[0] = x[1], 1)
        .init(move |_p, _t, y| y.copy_from_slice(&x0), 4)
        .build()
        .map_err(err)?;
    problem.ode_options.max_number_timesteps = MAX_STEPS;
    with_solver!(method, problem, |s| march_smoothed(s, &counts))
}

fn march_smoothed<'a, Eqn, S>(mut s: S, counts: &Counts) -> Result<PeerRun, String>
where
    Eqn: OdeEquations<T = f64, V = V> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    s.set_stop_time(T_SETTLE + T_MEASURE).map_err(err)?;
    let mut crossings = Vec::new();
    loop {
        match s.step().map_err(err)? {
            OdeSolverStopReason::InternalTimestep => {}
            // The solver stands at the end of the step, past the root: the
            // sign of x1' there says which way it crossed.
            OdeSolverStopReason::RootFound(t, _) => {
                if t >= T_SETTLE && s.state().y[1] > 0.0 {
                    crossings.push(t);
                }
            }
            OdeSolverStopReason::TstopReached => break,
        }
    }
    Ok(finish(&s, counts, &crossings, 0))
}

/// The switched (Filippov) model of Eqs. (1)-(3) as a diffsol user writes
/// it: one right-hand side per mode, chosen by a flag the root handler sets.
pub struct Switched {
    p: Params,
    law: Friction,
    /// mu m1 g: the most friction the belt can give.
    pub n: f64,
}

impl Switched {
    pub fn new(p: &Params) -> Self {
        Self {
            p: *p,
            law: p.friction_law(),
            n: p.static_friction(),
        }
    }

    pub fn rhs(&self, mode: Mode, x: &State, dx: &mut State) {
        let p = &self.p;
        let stretch = x[0] - x[2];
        if mode == Mode::Stick {
            // The body moves with the belt.
            dx[0] = -p.v;
            dx[1] = 0.0;
        } else {
            let fr = p.slip_friction(&self.law, mode, x[1] + p.v);
            dx[0] = x[1];
            dx[1] = (-spring_force(p, x) - fr) / p.m1;
        }
        dx[2] = x[3];
        dx[3] = (-p.c2 * x[3] + p.k2 * stretch) / p.m2;
    }

    /// The event functions of `mode`: in slip, y (and a constant); in
    /// stick, the margins of static friction mu m1 g -/+ F_s. No component
    /// is identically zero, so diffsol's finder never reports a root that
    /// is not a crossing.
    pub fn roots(&self, mode: Mode, x: &State, g: &mut [f64]) {
        if mode == Mode::Stick {
            let fs = spring_force(&self.p, x);
            g[0] = self.n - fs;
            g[1] = self.n + fs;
        } else {
            g[0] = x[1] + self.p.v;
            g[1] = 1.0;
        }
    }

    /// The mode after the event `idx` of `mode` at state x.
    pub fn next(&self, mode: Mode, idx: usize, x: &State) -> Mode {
        match (mode, idx) {
            // |F_s| reached mu m1 g: the springs pull the body off the belt.
            (Mode::Stick, 0) => Mode::SlipNeg,
            (Mode::Stick, _) => Mode::SlipPos,
            // y = 0: stick if static friction can hold the body, else slip
            // on the other side.
            (_, _) if spring_force(&self.p, x).abs() <= self.n => Mode::Stick,
            (Mode::SlipPos, _) => Mode::SlipNeg,
            (Mode::SlipNeg, _) => Mode::SlipPos,
        }
    }
}

/// The switched model from x0 (slipping forward), with diffsol's roots as
/// the event handling.
pub fn switched(method: PeerMethod, p: &Params, rtol: f64, x0: State) -> Result<PeerRun, String> {
    let model = Switched::new(p);
    let mode = Cell::new(if x0[1] + p.v > 0.0 {
        Mode::SlipPos
    } else {
        Mode::SlipNeg
    });
    let tol = Tolerance::new(rtol);
    let counts = Counts::default();
    let mut problem = OdeBuilder::<M>::new()
        .rtol(tol.rtol)
        .atol([tol.atol; 4])
        .rhs_implicit(
            |x, _p, _t, dx| {
                Counts::bump(&counts.rhs);
                let mut d = [0.0; 4];
                model.rhs(mode.get(), &[x[0], x[1], x[2], x[3]], &mut d);
                dx.copy_from_slice(&d);
            },
            |x, _p, _t, v, out| {
                Counts::bump(&counts.jvp);
                let j = p.jacobian(mode.get(), &[x[0], x[1], x[2], x[3]]);
                let v: Vec<f64> = v.into_iter().copied().collect();
                for (i, o) in out.iter_mut().enumerate() {
                    *o = (0..4).map(|k| j[(i, k)] * v[k]).sum();
                }
            },
        )
        .root(
            |x, _p, _t, g| model.roots(mode.get(), &[x[0], x[1], x[2], x[3]], g),
            2,
        )
        .init(move |_p, _t, y| y.copy_from_slice(&x0), 4)
        .build()
        .map_err(err)?;
    problem.ode_options.max_number_timesteps = MAX_STEPS;
    with_solver!(method, problem, |s| march_switched(
        s, &model, &mode, &counts
    ))
}

fn march_switched<'a, Eqn, S>(
    mut s: S,
    model: &Switched,
    mode: &Cell<Mode>,
    counts: &Counts,
) -> Result<PeerRun, String>
where
    Eqn: OdeEquations<T = f64, V = V> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    let v = model.p.v;
    let t_end = T_SETTLE + T_MEASURE;
    // No stop time: with one, TSIT45 at rtol 1e-3 failed ("stop time is
    // less than current state time") after a switch near the end. The last
    // step may pass t_end; nothing after t_end is measured.
    let mut unsticks = Vec::new();
    let mut switches = 0;
    while s.state().t < t_end {
        let reason = s.step().map_err(err)?;
        // diffsol looks for sign changes between step ends: a step that
        // spans a whole short slip phase (y leaves 0 and comes back) sees
        // none, and the run goes on in the wrong field. Say so.
        let y = s.state().y[1] + v;
        let m = mode.get();
        if reason == OdeSolverStopReason::InternalTimestep
            && ((m == Mode::SlipPos && y < 0.0) || (m == Mode::SlipNeg && y > 0.0))
        {
            return Err(format!(
                "a step stepped over a switch (t = {:.6})",
                s.state().t
            ));
        }
        if let OdeSolverStopReason::RootFound(t, idx) = reason {
            // Back to the root, switch the field, restart from there.
            s.state_mut_back(t).map_err(err)?;
            let y = s.state().y;
            let mut x = [y[0], y[1], y[2], y[3]];
            let was = mode.get();
            let next = model.next(was, idx, &x);
            // Every switch happens at y = 0: restart from exactly there.
            // Interpolated, x1' is off by up to 1e-10 m/s, and a slip phase
            // started at y = -1e-10 instead of 0 reports y's sign change at
            // once, the wrong way (measured with BDF).
            x[1] = -v;
            if was == Mode::Stick && (T_SETTLE..=t_end).contains(&t) {
                unsticks.push(t);
            }
            mode.set(next);
            let mut dx = [0.0; 4];
            model.rhs(next, &x, &mut dx);
            let st = s.state_mut();
            for i in 0..4 {
                st.y[i] = x[i];
                st.dy[i] = dx[i];
            }
            switches += 1;
        }
    }
    Ok(finish(&s, counts, &unsticks, switches))
}
