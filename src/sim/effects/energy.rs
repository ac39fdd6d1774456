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
use crate::sim::{EventKind, Flow, Jump, Mode, Switch};

use super::augment::{head, on_head, pass_through_to_inner};
use super::EffectReport;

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

impl<F: Flow<4>> Flow<6> for EnergyAudit<F> {
    pass_through_to_inner!(6);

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

    fn lift(&self, x: &State) -> [f64; 6] {
        [x[0], x[1], x[2], x[3], 0.0, 0.0]
    }

    fn on_switch(&self, switch: &Switch, y: &mut [f64; 6]) {
        on_head(y, |x| self.inner.on_switch(switch, x));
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

    fn report(&self, y: &[f64; 6], r: &mut EffectReport) {
        self.inner.report(&head(y), r);
        r.work = Some((y[4], y[5]));
    }
}
