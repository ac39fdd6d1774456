//! Energy bookkeeping: the work of friction and of the dashpot integrated
//! with the state, so that E(t) + W_f(t) + W_d(t) = E(0) can be checked to
//! the integrator's accuracy.
//!
//! dE/dt = -Fr x1' - c2 x2'^2 along Eq. (1) (in stick Fr is the balancing
//! force, x1' = -v), so W_f' = Fr x1' and W_d' = c2 x2'^2. The audit wraps
//! any mechanical composition (by default [`BodyStriker`]; with impacts,
//! [`Impacting`](super::Impacting), whose contact force does no work and
//! whose impacts' losses the effect tallies) and passes its effects'
//! guards and jumps through.

use crate::model::{Params, State};
use crate::sim::{EventKind, Flow, Jump, Mode, SimError, Switch};

use super::BodyStriker;

/// A mechanical composition plus `[W_f, W_d]`: state `[x1, x1', x2, x2', W_f, W_d]`.
#[derive(Debug, Clone)]
pub struct EnergyAudit<F = BodyStriker> {
    inner: F,
}

impl EnergyAudit<BodyStriker> {
    pub fn new(p: Params) -> Self {
        Self {
            inner: BodyStriker::new(p),
        }
    }
}

impl<F: Flow<4>> EnergyAudit<F> {
    /// Audits the work done along `inner`'s motion.
    pub fn wrap(inner: F) -> Self {
        Self { inner }
    }

    pub fn inner(&self) -> &F {
        &self.inner
    }
}

#[inline]
fn head(y: &[f64; 6]) -> State {
    [y[0], y[1], y[2], y[3]]
}

/// Runs `f` on the mechanical part of y and writes it back.
#[inline]
fn on_head<R>(y: &mut [f64; 6], f: impl FnOnce(&mut State) -> R) -> R {
    let mut x = head(y);
    let r = f(&mut x);
    y[..4].copy_from_slice(&x);
    r
}

impl<F: Flow<4>> Flow<6> for EnergyAudit<F> {
    fn params(&self) -> &Params {
        self.inner.params()
    }

    fn set_params(&mut self, p: Params) {
        self.inner.set_params(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 6], dy: &mut [f64; 6]) {
        let x = head(y);
        let mut dx = [0.0; 4];
        self.inner.rhs(mode, &x, &mut dx);
        dy[..4].copy_from_slice(&dx);
        let x1dot = if mode == Mode::Stick {
            -self.params().v
        } else {
            x[1]
        };
        dy[4] = self.inner.friction(mode, &x) * x1dot;
        dy[5] = self.params().c2 * x[3] * x[3];
    }

    #[inline]
    fn mechanical(&self, y: &[f64; 6]) -> State {
        head(y)
    }

    fn lift(&self, x: &State) -> [f64; 6] {
        [x[0], x[1], x[2], x[3], 0.0, 0.0]
    }

    #[inline]
    fn spring_force(&self, x: &State) -> f64 {
        self.inner.spring_force(x)
    }

    fn spring_gradient(&self) -> State {
        self.inner.spring_gradient()
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.inner.friction(mode, x)
    }

    fn on_switch(&self, switch: &Switch, y: &mut [f64; 6]) {
        on_head(y, |x| self.inner.on_switch(switch, x));
    }

    #[inline]
    fn guard_count(&self) -> usize {
        self.inner.guard_count()
    }

    #[inline]
    fn guard(&self, i: usize, mode: Mode, y: &[f64; 6]) -> f64 {
        self.inner.guard(i, mode, &head(y))
    }

    #[inline]
    fn guard_slope(&self, i: usize, mode: Mode, y: &[f64; 6], dy: &[f64; 6]) -> f64 {
        self.inner.guard_slope(i, mode, &head(y), &head(dy))
    }

    fn guard_before(&self, i: usize) -> bool {
        self.inner.guard_before(i)
    }

    fn jump(&mut self, i: usize, mode: Mode, y: &mut [f64; 6]) -> Jump {
        let inner = &mut self.inner;
        on_head(y, |x| inner.jump(i, mode, x))
    }

    #[inline]
    fn settle(&mut self, mode: Mode, y: &mut [f64; 6]) -> Option<EventKind> {
        let inner = &mut self.inner;
        on_head(y, |x| inner.settle(mode, x))
    }

    #[inline]
    fn constrain(&self, y: &mut [f64; 6]) {
        on_head(y, |x| self.inner.constrain(x));
    }

    fn start(&mut self, x: &State) -> Result<(), SimError> {
        self.inner.start(x)
    }
}
