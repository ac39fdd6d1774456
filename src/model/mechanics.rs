//! The right-hand side of Eq. (1) and the energy of the oscillator.

use nalgebra::Matrix4;
use serde::{Serialize, Serializer};

use super::Params;

/// Dimension of the full mechanical state.
pub const DIM: usize = 4;

/// The mechanical state `[x1, x1', x2, x2']` (m, m/s).
pub type State = [f64; DIM];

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

/// Serialises a 4x4 matrix (a Jacobian, a monodromy) as its rows,
/// `[[a, b, c, d], ...]`: the layout of the CLI's JSON, which nalgebra's own
/// (flat, column-major) would change.
pub fn serialize_rows<S: Serializer>(m: &Matrix4<f64>, s: S) -> Result<S::Ok, S::Error> {
    let rows: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    rows.serialize(s)
}
