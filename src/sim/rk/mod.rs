//! Embedded explicit Runge-Kutta pairs with dense output.
//!
//! For y' = f(t, y) a step of size h from (t, y0) forms stages
//! k_i = f(t + c_i h, y0 + h sum_j a_ij k_j) and the solution
//! y1 = y0 + h sum_i b_i k_i. A second, embedded combination estimates the
//! local error err_i; a step is accepted when
//! `||err / (atol + rtol max(|y0|, |y1|))||_rms <= 1`, and the next step size
//! follows `h_new = h * safety * err^(-1/(q+1))` (q the estimator's order).
//!
//! Both pairs are the Dormand-Prince ones: DP5 = DOPRI5 (order 5 with an
//! order-4 estimator, 6 new stages per step thanks to FSAL, Shampine's
//! 4th-order continuous extension, free) and DP8 = DOP853 (order 8, 5th and
//! 3rd order estimators, 12 stages, 7th-order continuous extension for 3
//! extra stages, computed only for steps that need it).
//!
//! We write the pairs ourselves (instead of using a crate) because the event
//! location needs three things at once that the crates do not expose
//! together: a stepping loop the caller drives one step at a time, lazy
//! dense output of each accepted step, and fixed-size arrays so that a step
//! allocates nothing. `benches/work_precision.rs` shows the per-step cost
//! against ode_solvers' Dop853 on the same smooth segment.

// Stage combinations index several arrays at once; index loops say it plainest.
#![allow(clippy::needless_range_loop)]

mod dp5;
mod dp8;
mod integrator;

pub use dp5::Dp5;
pub use dp8::Dp8;
pub use integrator::{Integrator, StepFailure, StepOutcome};

use serde::{Deserialize, Serialize};

/// A right-hand side y' = f(t, y) of fixed dimension N.
pub trait Rhs<const N: usize> {
    fn eval(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

impl<const N: usize, F: FnMut(f64, &[f64; N], &mut [f64; N])> Rhs<N> for F {
    #[inline]
    fn eval(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self(t, y, dy)
    }
}

/// Which embedded pair integrates the smooth segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Dormand-Prince 5(4), DOPRI5.
    Dp5,
    /// Dormand-Prince 8(5,3), DOP853.
    #[default]
    Dp8,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Dp5 => "dp5",
            Method::Dp8 => "dp8",
        }
    }
}

impl std::str::FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "dp5" => Ok(Method::Dp5),
            "dp8" => Ok(Method::Dp8),
            other => Err(format!("unknown method `{other}` (expected dp5 or dp8)")),
        }
    }
}

/// Error tolerances of the step-size control.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    pub rtol: f64,
    pub atol: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self::new(1e-9)
    }
}

impl Tolerance {
    /// rtol with atol = rtol * 1e-3 (the state is millimetres to metres).
    pub fn new(rtol: f64) -> Self {
        Self {
            rtol,
            atol: rtol * 1e-3,
        }
    }
}

/// What a pair must offer the integrator: one trial step, the end-point
/// derivative, and dense output of the last accepted step.
pub trait Pair<const N: usize>: Default + Clone {
    /// Exponent 1/(q+1) of the step-size controller.
    const ERROR_EXPONENT: f64;
    /// Integral-term exponent of the PI controller (0 = plain I control).
    const PI_BETA: f64;

    /// Tries a step of size h from (t, y0), f0 = f(t, y0). Writes y1, returns
    /// the scaled error norm and the number of f evaluations it made.
    #[allow(clippy::too_many_arguments)]
    fn attempt<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t: f64,
        y0: &[f64; N],
        f0: &[f64; N],
        h: f64,
        tol: &Tolerance,
        y1: &mut [f64; N],
    ) -> (f64, u64);

    /// After acceptance: f1 = f(t + h, y1); returns the evaluations it made.
    fn end_derivative<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t1: f64,
        y1: &[f64; N],
        f1: &mut [f64; N],
    ) -> u64;

    /// Builds the continuous extension of the accepted step; returns the
    /// evaluations it made.
    #[allow(clippy::too_many_arguments)]
    fn prepare_dense<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t: f64,
        y0: &[f64; N],
        f0: &[f64; N],
        y1: &[f64; N],
        f1: &[f64; N],
        h: f64,
    ) -> u64;

    /// The interpolant at theta in [0, 1] of the prepared step.
    fn dense(&self, theta: f64, out: &mut [f64; N]);
}

/// RMS norm of err scaled by atol + rtol max(|a|, |b|).
#[inline]
pub(crate) fn scaled_rms<const N: usize>(
    err: &[f64; N],
    a: &[f64; N],
    b: &[f64; N],
    tol: &Tolerance,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let sk = tol.atol + tol.rtol * a[i].abs().max(b[i].abs());
        let e = err[i] / sk;
        sum += e * e;
    }
    (sum / N as f64).sqrt()
}
