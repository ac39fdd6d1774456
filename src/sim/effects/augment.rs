//! What every layer that appends components to the mechanical state (the
//! energy audit, the variational equations) shares: the mechanical head of
//! its state, and the methods it passes through to the layers below.

use crate::model::State;

/// The mechanical state `[x1, x1', x2, x2']` at the head of a longer state.
#[inline]
pub fn head<const N: usize>(y: &[f64; N]) -> State {
    [y[0], y[1], y[2], y[3]]
}

/// Runs `f` on the mechanical head of y and writes it back.
#[inline]
pub fn on_head<const N: usize, R>(y: &mut [f64; N], f: impl FnOnce(&mut State) -> R) -> R {
    let mut x = head(y);
    let r = f(&mut x);
    y[..4].copy_from_slice(&x);
    r
}

/// The [`Flow`](crate::sim::Flow) methods an appending layer with field
/// `inner: impl Flow<4>` passes through unchanged (inside its `impl
/// Flow<N>`).
macro_rules! pass_through_to_inner {
    ($n:literal) => {
        fn params(&self) -> &crate::model::Params {
            self.inner.params()
        }

        fn set_params(&mut self, p: crate::model::Params) {
            self.inner.set_params(p);
        }

        #[inline]
        fn mechanical(&self, y: &[f64; $n]) -> crate::model::State {
            super::augment::head(y)
        }

        #[inline]
        fn spring_force(&self, x: &crate::model::State) -> f64 {
            self.inner.spring_force(x)
        }

        fn spring_gradient(&self) -> crate::model::State {
            self.inner.spring_gradient()
        }

        #[inline]
        fn friction(&self, mode: crate::sim::Mode, x: &crate::model::State) -> f64 {
            self.inner.friction(mode, x)
        }

        #[inline]
        fn guard_count(&self) -> usize {
            self.inner.guard_count()
        }

        #[inline]
        fn guard(&self, i: usize, mode: crate::sim::Mode, y: &[f64; $n]) -> f64 {
            self.inner.guard(i, mode, &super::augment::head(y))
        }

        #[inline]
        fn guard_slope(
            &self,
            i: usize,
            mode: crate::sim::Mode,
            y: &[f64; $n],
            dy: &[f64; $n],
        ) -> f64 {
            self.inner
                .guard_slope(i, mode, &super::augment::head(y), &super::augment::head(dy))
        }

        fn guard_before(&self, i: usize) -> bool {
            self.inner.guard_before(i)
        }

        #[inline]
        fn constrain(&self, y: &mut [f64; $n]) {
            super::augment::on_head(y, |x| self.inner.constrain(x));
        }

        fn start(&mut self, x: &crate::model::State) -> Result<(), crate::sim::SimError> {
            self.inner.start(x)
        }
    };
}

pub(crate) use pass_through_to_inner;
