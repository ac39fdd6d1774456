//! The slipping equilibrium of Eq. (1) and its linear stability.

use nalgebra::Matrix4;
use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Params, State};
use crate::sim::Mode;

use crate::analysis::AnalysisError;

/// The equilibrium x1' = x2' = 0, x2 = x1, k1 x1 = -Fr(v): the body slips
/// at y = v while the springs hold the friction force.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Equilibrium {
    pub x: State,
    #[serde(serialize_with = "crate::model::serialize_rows")]
    pub jacobian: Matrix4<f64>,
    /// Eigenvalues (JSON: [re, im]), largest real part first.
    pub eigenvalues: Vec<Complex64>,
    /// All real parts negative.
    pub stable: bool,
}

/// The equilibrium for belt speed v > 0 (for v = 0 the body rests stuck).
pub fn equilibrium(p: &Params) -> Result<Equilibrium, AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return Err(AnalysisError::NotFound(
            "no slipping equilibrium for a belt at rest (v = 0): the body stays stuck to it, at rest"
                .into(),
        ));
    }
    let fr = p.static_friction() * p.friction_law().magnitude(p.v);
    let x1 = -fr / p.k1;
    let x = [x1, 0.0, x1, 0.0];
    let jacobian = p.jacobian(Mode::SlipPos, &x);
    let eigenvalues = eigenvalues4(&jacobian);
    let stable = eigenvalues.iter().all(|e| e.re < 0.0);
    Ok(Equilibrium {
        x,
        jacobian,
        eigenvalues,
        stable,
    })
}

/// The eigenvalues (largest real part first) of the rest where striker
/// and body are held in contact and move as one mass m1 + m2, slipping at
/// y = v: summing the two equations of motion, the k2 forces cancel, and
/// (m1 + m2) x1'' = -k1 x1 - c2 x1' - Fr(x1' + v), linearised at x1' = 0.
/// This, not the free equilibrium's, is the stability of a contact-held rest.
pub fn contact_held_eigenvalues(p: &Params) -> Result<Vec<Complex64>, AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return Err(AnalysisError::NotFound(
            "a belt at rest (v = 0) holds the body stuck: no slipping rest".into(),
        ));
    }
    let m = p.m1 + p.m2;
    let slope = p.slip_friction_slope(&p.friction_law(), Mode::SlipPos, p.v);
    let (a, b) = (-(slope + p.c2) / m, -p.k1 / m);
    // lambda^2 - a lambda - b = 0.
    let disc = Complex64::new(a * a + 4.0 * b, 0.0).sqrt();
    let mut ev = vec![0.5 * (a + disc), 0.5 * (a - disc)];
    ev.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
    Ok(ev)
}

/// The largest real part of [`contact_held_eigenvalues`] (None where
/// there is no slipping rest).
pub fn contact_held_max_real(p: &Params) -> Option<f64> {
    contact_held_eigenvalues(p)
        .ok()
        .and_then(|e| e.iter().map(|l| l.re).reduce(f64::max))
}

/// Eigenvalues of a 4x4 real matrix, largest real part first.
/// (NaN entries, e.g. from a grazing saltation, give NaN eigenvalues:
/// nalgebra's Schur iteration would not terminate on them.)
pub(crate) fn eigenvalues4(m: &Matrix4<f64>) -> Vec<Complex64> {
    if m.iter().any(|v| !v.is_finite()) {
        return vec![Complex64::new(f64::NAN, f64::NAN); 4];
    }
    let mut ev: Vec<Complex64> = m.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    ev
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The equilibrium is a zero of the slip+ field (Eq. (1) balances there).
    #[test]
    fn equilibrium_is_a_fixed_point() {
        let p = Params::paper(1.5, 0.3);
        let eq = equilibrium(&p).unwrap();
        let f = crate::sim::effects::variational::Variational::new(p).field(Mode::SlipPos, &eq.x);
        for v in f {
            assert!(v.abs() < 1e-12, "{f:?}");
        }
    }

    /// A belt at rest has no slipping equilibrium: an error, not a panic.
    #[test]
    fn no_equilibrium_at_rest() {
        assert!(equilibrium(&Params::paper(0.0, 0.3)).is_err());
        assert!(equilibrium(&Params::paper(f64::NAN, 0.3)).is_err());
    }
}
