//! The alternative users usually pick: sgn(y) replaced by tanh(y / eps),
//! one smooth ODE, integrated by an explicit adaptive pair (our DP5/DP8) or
//! by the stiff RODAS4. Its period is measured from the upward crossings of
//! x1' = 0, located on each method's dense output.

use stickslip::model::{Params, State};
use stickslip::sim::rk::{Dp5, Dp8, Integrator, Pair, StepFailure};
use stickslip::sim::smoothed::{Rodas4, SmoothedRhs};
use stickslip::sim::Tolerance;

/// Which integrator runs the smoothed model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SmoothMethod {
    Dp5,
    Dp8,
    Rodas4,
}

impl SmoothMethod {
    pub fn name(self) -> &'static str {
        match self {
            SmoothMethod::Dp5 => "dp5",
            SmoothMethod::Dp8 => "dp8",
            SmoothMethod::Rodas4 => "rodas4",
        }
    }
}

/// Settling time after the start on the reference cycle, then the measured span.
pub const T_SETTLE: f64 = 5.0;
pub const T_MEASURE: f64 = 5.0;
/// Runs that need more steps than this are stopped (stiffness-bound).
const MAX_STEPS: u64 = 4_000_000;

#[derive(Debug, Clone, Copy)]
pub struct SmoothRun {
    /// Mean period over the crossings in [T_SETTLE, T_SETTLE + T_MEASURE] (s).
    pub period: f64,
    pub accepted: u64,
    pub rejected: u64,
    pub evals: u64,
    /// Jacobian evaluations (RODAS4 only).
    pub jacobians: u64,
}

/// Largest step, as in the event-driven simulator: a tenth of the fastest
/// natural period.
pub fn h_max(p: &Params) -> f64 {
    let w2 = (p.k1 + p.k2) / p.m1 + p.k2 / p.m2;
    let w = w2.sqrt() + p.c2 / p.m2;
    (std::f64::consts::TAU / w) / 10.0
}

/// Integrates from x0 (a point on the reference cycle) for
/// T_SETTLE + T_MEASURE seconds and measures the period.
pub fn run(
    method: SmoothMethod,
    p: &Params,
    eps: f64,
    rtol: f64,
    x0: State,
) -> Result<SmoothRun, String> {
    let rhs = SmoothedRhs::new(*p, eps);
    let tol = Tolerance::new(rtol);
    match method {
        SmoothMethod::Dp5 => run_explicit::<Dp5<4>>(&rhs, tol, h_max(p), x0),
        SmoothMethod::Dp8 => run_explicit::<Dp8<4>>(&rhs, tol, h_max(p), x0),
        SmoothMethod::Rodas4 => run_rodas(&rhs, tol, h_max(p), x0),
    }
}

fn fail(e: StepFailure) -> String {
    format!("{e:?}")
}

fn period_of(crossings: &[f64]) -> f64 {
    if crossings.len() < 2 {
        return f64::NAN;
    }
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

fn run_explicit<P: Pair<4>>(
    rhs: &SmoothedRhs,
    tol: Tolerance,
    h_max: f64,
    x0: State,
) -> Result<SmoothRun, String> {
    let mut f = |_t: f64, y: &[f64; 4], dy: &mut [f64; 4]| rhs.eval(y, dy);
    let mut it = Integrator::<4, P>::new(tol, h_max);
    it.reset(&mut f, 0.0, x0);
    let t_end = T_SETTLE + T_MEASURE;
    let mut crossings = Vec::new();
    while it.t() < t_end {
        it.step(&mut f, t_end).map_err(fail)?;
        if it.accepted > MAX_STEPS {
            return Err(format!("more than {MAX_STEPS} steps"));
        }
        let (a, b) = (it.y_prev()[1], it.y()[1]);
        if it.t_prev() >= T_SETTLE && a <= 0.0 && b > 0.0 {
            let (t0, t1) = (it.t_prev(), it.t());
            let t = root(
                |t| {
                    let mut y = [0.0; 4];
                    it.dense(&mut f, t, &mut y);
                    y[1]
                },
                t0,
                a,
                t1,
                b,
            );
            crossings.push(t);
        }
    }
    Ok(SmoothRun {
        period: period_of(&crossings),
        accepted: it.accepted,
        rejected: it.rejected,
        evals: it.evals,
        jacobians: 0,
    })
}

fn run_rodas(
    rhs: &SmoothedRhs,
    tol: Tolerance,
    h_max: f64,
    x0: State,
) -> Result<SmoothRun, String> {
    let mut it = Rodas4::<4>::new(tol, h_max);
    it.reset(0.0, x0);
    let t_end = T_SETTLE + T_MEASURE;
    let mut crossings = Vec::new();
    while it.t() < t_end {
        it.step(rhs, t_end).map_err(fail)?;
        if it.accepted > MAX_STEPS {
            return Err(format!("more than {MAX_STEPS} steps"));
        }
        let (a, b) = (it.y_prev()[1], it.y()[1]);
        if it.t_prev() >= T_SETTLE && a <= 0.0 && b > 0.0 {
            let (t0, t1) = (it.t_prev(), it.t());
            // First guess on the 3rd-order continuous extension, then Newton
            // on the one-step map y(t0 + h) (its slope is x1'' there), so the
            // crossing has the method's own 4th-order accuracy.
            let guess = root(
                |t| {
                    let mut y = [0.0; 4];
                    it.dense(t, &mut y);
                    y[1]
                },
                t0,
                a,
                t1,
                b,
            );
            let mut h = guess - t0;
            for _ in 0..4 {
                let Some(y) = it.trial_step(rhs, h) else {
                    break;
                };
                let mut dy = [0.0; 4];
                rhs.eval(&y, &mut dy);
                let dh = -y[1] / dy[1];
                h += dh;
                if dh.abs() <= 1e-15 * t1 {
                    break;
                }
            }
            crossings.push(t0 + h.clamp(0.0, t1 - t0));
        }
    }
    Ok(SmoothRun {
        period: period_of(&crossings),
        accepted: it.accepted,
        rejected: it.rejected,
        evals: it.evals,
        jacobians: it.jacobians,
    })
}

/// The root of g in [ta, tb], g(ta) <= 0 < g(tb): the simulator's own
/// Illinois bracketing, on -g.
fn root(mut g: impl FnMut(f64) -> f64, ta: f64, ga: f64, tb: f64, gb: f64) -> f64 {
    if ga == 0.0 {
        return ta;
    }
    let tol = 2.0 * f64::EPSILON * tb.abs().max(1.0);
    let (a, b) = stickslip::sim::roots::bracket_root(|t| -g(t), ta, -ga, tb, -gb, tol);
    0.5 * (a + b)
}
