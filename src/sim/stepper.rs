//! Runtime choice of the pair without making every caller generic over it.

use super::rk::{Dp5, Dp8, Integrator, Rhs, StepOutcome};
use super::{Method, Tolerance};

pub use super::rk::StepFailure;

/// An integrator of either pair.
#[derive(Clone)]
pub enum Stepper<const N: usize> {
    Dp5(Box<Integrator<N, Dp5<N>>>),
    Dp8(Box<Integrator<N, Dp8<N>>>),
}

macro_rules! each {
    ($s:expr, $i:ident => $e:expr) => {
        match $s {
            Stepper::Dp5($i) => $e,
            Stepper::Dp8($i) => $e,
        }
    };
}

impl<const N: usize> Stepper<N> {
    pub fn new(method: Method, tol: Tolerance, h_max: f64) -> Self {
        match method {
            Method::Dp5 => Stepper::Dp5(Box::new(Integrator::new(tol, h_max))),
            Method::Dp8 => Stepper::Dp8(Box::new(Integrator::new(tol, h_max))),
        }
    }
    #[inline]
    pub fn t(&self) -> f64 {
        each!(self, i => i.t())
    }
    #[inline]
    pub fn y(&self) -> &[f64; N] {
        each!(self, i => i.y())
    }
    #[inline]
    pub fn f(&self) -> &[f64; N] {
        each!(self, i => i.f())
    }
    #[inline]
    pub fn t_prev(&self) -> f64 {
        each!(self, i => i.t_prev())
    }
    #[inline]
    pub fn y_prev(&self) -> &[f64; N] {
        each!(self, i => i.y_prev())
    }
    #[inline]
    pub fn f_prev(&self) -> &[f64; N] {
        each!(self, i => i.f_prev())
    }
    pub fn set_h_max(&mut self, h_max: f64) {
        each!(self, i => i.h_max = h_max)
    }
    pub fn reset<R: Rhs<N>>(&mut self, rhs: &mut R, t: f64, y: [f64; N]) {
        each!(self, i => i.reset(rhs, t, y))
    }
    pub fn forget_step_size(&mut self) {
        each!(self, i => i.forget_step_size())
    }
    #[inline]
    pub fn step<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t_limit: f64,
    ) -> Result<StepOutcome, StepFailure> {
        each!(self, i => i.step(rhs, t_limit))
    }
    #[inline]
    pub fn dense<R: Rhs<N>>(&mut self, rhs: &mut R, t: f64, out: &mut [f64; N]) {
        each!(self, i => i.dense(rhs, t, out))
    }
    pub fn counters(&self) -> StepCounters {
        each!(self, i => StepCounters {
            accepted: i.accepted,
            rejected: i.rejected,
            evals: i.evals,
            dense_preparations: i.dense_preparations,
        })
    }
}

/// The work one integrator did; a simulator adds up those of the
/// integrators it replaced (a change of pair or tolerance starts a new one).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StepCounters {
    pub accepted: u64,
    pub rejected: u64,
    pub evals: u64,
    pub dense_preparations: u64,
}

impl std::ops::Add for StepCounters {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            accepted: self.accepted + o.accepted,
            rejected: self.rejected + o.rejected,
            evals: self.evals + o.evals,
            dense_preparations: self.dense_preparations + o.dense_preparations,
        }
    }
}
