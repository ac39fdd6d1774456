//! The right-hand side of Eq. (1) and the energy of the oscillator.

use super::Params;

/// Dimension of the full mechanical state.
pub const DIM: usize = 4;

/// The mechanical state `[x1, x1', x2, x2']` (m, m/s).
pub type State = [f64; DIM];

/// A 4x4 matrix on the mechanical state, row-major (Jacobians, monodromies).
pub type Mat4 = [[f64; DIM]; DIM];

/// The springs' force on the body, F_s = k1 x1 + k2 (x1 - x2): the force
/// the friction must balance for the body to stick.
#[inline]
pub fn spring_force(p: &Params, x: &State) -> f64 {
    p.k1 * x[0] + p.k2 * (x[0] - x[2])
}

/// Kinetic plus potential energy (J).
pub fn energy(p: &Params, x: &State) -> f64 {
    let stretch = x[0] - x[2];
    0.5 * (p.m1 * x[1] * x[1] + p.m2 * x[3] * x[3] + p.k1 * x[0] * x[0] + p.k2 * stretch * stretch)
}
