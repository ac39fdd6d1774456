//! The seam between the event-driven driver and the physics it integrates.
//!
//! A [`Flow`] is one composition of effects (the body, optionally the
//! striker, optionally bookkeeping, impacts or variational equations) as a
//! smooth vector field per [`Mode`]. Its state starts with `[x1, x1', ...]`;
//! the driver reads the mechanical part through [`Flow::mechanical`] to
//! evaluate the friction switching functions, which are affine in the
//! mechanical state.
//!
//! Besides the Filippov friction logic, which the driver owns, an effect may
//! declare event functions of its own, the way an ODE problem declares its
//! roots: [`Flow::guard_count`] of them, each >= 0 while the motion may go
//! on. When one turns negative in a step the driver locates the zero on the
//! dense output and hands the state to the effect's jump map
//! ([`Flow::jump`]); afterwards the Filippov logic decides the mode anew and
//! the effect may change its discrete state ([`Flow::settle`]). The defaults
//! declare nothing, so a composition without such an effect runs none of
//! this code.

use crate::model::{Params, State};

use super::effects::EffectReport;
use super::{EventKind, Mode, SimError};

/// What happened at a switching point, for effects that transform their
/// part of the state there (saltation matrices, impacts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    pub from: Mode,
    pub to: Mode,
    /// Gradient of the switching function in the mechanical state.
    pub normal: State,
}

/// What an effect's jump map did, for the driver to report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jump {
    /// The event to report at the guard's zero (state: the one after the jump).
    pub event: EventKind,
    /// A second event after a stretch the layer summed in closed form (a
    /// Zeno sequence: the state is already the one the sequence converges
    /// to): the driver carries the state `after` seconds along the (new)
    /// field and reports `event` there.
    pub then: Option<Deferred>,
}

/// An event that a jump defers by a short summed stretch of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deferred {
    /// Seconds from the jump.
    pub after: f64,
    pub event: EventKind,
}

impl Jump {
    /// A jump reporting `event` and nothing after it.
    pub fn now(event: impl Into<EventKind>) -> Self {
        Self {
            event: event.into(),
            then: None,
        }
    }
}

/// A composition of effects integrated by the Filippov driver.
pub trait Flow<const N: usize>: Clone + Send {
    fn params(&self) -> &Params;

    /// Replaces the parameters (already validated by the caller); the
    /// effects keep their discrete state.
    fn set_params(&mut self, p: Params);

    /// The vector field of `mode` at y (smoothly extended past y = 0).
    fn rhs(&self, mode: Mode, y: &[f64; N], dy: &mut [f64; N]);

    /// The mechanical state `[x1, x1', x2, x2']` inside y (zeros for
    /// absent subsystems). Linear, so it also maps derivatives.
    fn mechanical(&self, y: &[f64; N]) -> State;

    /// The full state for a mechanical initial condition.
    fn lift(&self, x: &State) -> [f64; N];

    /// The force the friction must balance for the body to stick, F_s (N),
    /// from the mechanical state.
    fn spring_force(&self, x: &State) -> f64;

    /// Gradient of F_s in the mechanical state.
    fn spring_gradient(&self) -> State;

    /// The friction force on the body in `mode` (the balancing force in
    /// stick; by default Eq. (2)'s branch in slip).
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        let p = self.params();
        match mode {
            Mode::Stick => -self.spring_force(x),
            _ => p.slip_friction(&p.friction_law(), mode, x[1] + p.v),
        }
    }

    /// Called at each mode change with the state at the switching point;
    /// `y` has already had x1' = -v imposed on entering stick.
    fn on_switch(&self, _switch: &Switch, _y: &mut [f64; N]) {}

    /// How many event functions the effects declare now (their discrete
    /// state decides which).
    #[inline]
    fn guard_count(&self) -> usize {
        0
    }

    /// Event function `i`: >= 0 while the motion may go on.
    #[inline]
    fn guard(&self, _i: usize, _mode: Mode, _y: &[f64; N]) -> f64 {
        0.0
    }

    /// Rate of change of guard `i` at y along the derivative dy.
    #[inline]
    fn guard_slope(&self, _i: usize, _mode: Mode, _y: &[f64; N], _dy: &[f64; N]) -> f64 {
        0.0
    }

    /// Whether the jump of guard `i` applies at the last point before its
    /// zero (a gap that must not be entered) rather than the first after it
    /// (a force whose new sign the next regime needs).
    #[inline]
    fn guard_before(&self, _i: usize) -> bool {
        false
    }

    /// The jump map of guard `i` at its zero: transforms y and the effect's
    /// discrete state.
    fn jump(&mut self, _i: usize, _mode: Mode, _y: &mut [f64; N]) -> Jump {
        Jump::now(EventKind::Section)
    }

    /// After the Filippov logic picked `mode` for y, lets the effect change
    /// its discrete state (enter or leave a contact); returns the event to
    /// report, and the driver decides the mode again.
    #[inline]
    fn settle(&mut self, _mode: Mode, _y: &mut [f64; N]) -> Option<EventKind> {
        None
    }

    /// Imposes the effects' constraints on y (after x1' = -v was imposed).
    #[inline]
    fn constrain(&self, _y: &mut [f64; N]) {}

    /// A run starts at the mechanical state x: refuses inadmissible states
    /// and resets the effects' discrete state.
    #[inline]
    fn start(&mut self, _x: &State) -> Result<(), SimError> {
        Ok(())
    }

    /// Writes what the layers observed about themselves (their tallies,
    /// their extra state) into `r`; y is the full state now.
    #[inline]
    fn report(&self, _y: &[f64; N], _r: &mut EffectReport) {}
}
