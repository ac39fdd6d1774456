//! The seam between the event-driven driver and the physics it integrates.
//!
//! A [`Flow`] is one composition of effects (the body, optionally the
//! striker, optionally bookkeeping or variational equations) as a smooth
//! vector field per [`Mode`]. Its state starts with `[x1, x1', ...]`; the
//! driver reads the mechanical part through [`Flow::mechanical`] to evaluate
//! the switching functions, which are affine in the mechanical state.

use crate::model::{Params, State};

use super::Mode;

/// What happened at a switching point, for effects that transform their
/// part of the state there (saltation matrices, impacts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    pub from: Mode,
    pub to: Mode,
    /// Gradient of the switching function in the mechanical state.
    pub normal: State,
}

/// A composition of effects integrated by the Filippov driver.
pub trait Flow<const N: usize>: Clone + Send {
    /// Short name of the composition, for reports.
    const NAME: &'static str;

    fn params(&self) -> &Params;

    /// Replaces the parameters (already validated by the caller).
    fn set_params(&mut self, p: Params);

    /// The vector field of `mode` at y (smoothly extended past y = 0).
    fn rhs(&self, mode: Mode, y: &[f64; N], dy: &mut [f64; N]);

    /// The mechanical state `[x1, x1', x2, x2']` inside y (zeros for
    /// absent subsystems). Linear, so it also maps derivatives.
    fn mechanical(&self, y: &[f64; N]) -> State;

    /// The full state for a mechanical initial condition.
    fn lift(&self, x: &State) -> [f64; N];

    /// Whether the striker subsystem is part of this composition.
    fn has_striker(&self) -> bool;

    /// The springs' force on the body, F_s (N), from the mechanical state.
    fn spring_force(&self, x: &State) -> f64;

    /// Gradient of F_s in the mechanical state.
    fn spring_gradient(&self) -> State;

    /// Called at each mode change with the state at the switching point;
    /// `y` has already had x1' = -v imposed on entering stick.
    fn on_switch(&self, _switch: &Switch, _y: &mut [f64; N]) {}
}
