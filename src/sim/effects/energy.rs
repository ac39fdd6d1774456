//! Energy bookkeeping: the work of friction and of the dashpot integrated
//! with the state, so that E(t) + W_f(t) + W_d(t) = E(0) can be checked to
//! the integrator's accuracy.
//!
//! dE/dt = -Fr x1' - c2 x2'^2 along Eq. (1) (in stick Fr = -F_s, x1' = -v),
//! so W_f' = Fr x1' and W_d' = c2 x2'^2.

use crate::model::{Params, State};
use crate::sim::{Flow, Mode};

use super::BodyStriker;

/// Eq. (1) plus `[W_f, W_d]`: state `[x1, x1', x2, x2', W_f, W_d]`.
#[derive(Debug, Clone)]
pub struct EnergyAudit {
    inner: BodyStriker,
}

impl EnergyAudit {
    pub fn new(p: Params) -> Self {
        Self {
            inner: BodyStriker::new(p),
        }
    }
}

impl Flow<6> for EnergyAudit {
    const NAME: &'static str = "body+striker+energy";

    fn params(&self) -> &Params {
        self.inner.params()
    }

    fn set_params(&mut self, p: Params) {
        self.inner.set_params(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 6], dy: &mut [f64; 6]) {
        let x = [y[0], y[1], y[2], y[3]];
        let mut dx = [0.0; 4];
        self.inner.mech_rhs(mode, &x, &mut dx);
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
        [y[0], y[1], y[2], y[3]]
    }

    fn lift(&self, x: &State) -> [f64; 6] {
        [x[0], x[1], x[2], x[3], 0.0, 0.0]
    }

    fn has_striker(&self) -> bool {
        true
    }

    #[inline]
    fn spring_force(&self, x: &State) -> f64 {
        self.inner.spring_force(x)
    }

    fn spring_gradient(&self) -> State {
        self.inner.spring_gradient()
    }
}
