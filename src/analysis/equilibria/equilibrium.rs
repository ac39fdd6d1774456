//! The slipping equilibrium of Eq. (1) and its linear stability.

use nalgebra::Matrix4;
use serde::Serialize;

use crate::model::{Params, State};
use crate::sim::effects::variational::{mode_jacobian, Mat4};
use crate::sim::Mode;

use crate::analysis::AnalysisError;

/// The equilibrium x1' = x2' = 0, x2 = x1, k1 x1 = -Fr(v): the body slips
/// at y = v while the springs hold the friction force.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Equilibrium {
    pub x: State,
    pub jacobian: Mat4,
    /// Eigenvalues [re, im], largest real part first.
    pub eigenvalues: Vec<[f64; 2]>,
    /// All real parts negative.
    pub stable: bool,
}

/// The equilibrium for belt speed v > 0 (for v = 0 the body rests stuck).
pub fn equilibrium(p: &Params) -> Result<Equilibrium, AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return Err(AnalysisError::NotFound(
            "no slipping equilibrium for a belt at rest (v = 0)".into(),
        ));
    }
    let fr = p.static_friction() * p.friction_law().magnitude(p.v);
    let x1 = -fr / p.k1;
    let x = [x1, 0.0, x1, 0.0];
    let jacobian = mode_jacobian(p, Mode::SlipPos, &x);
    let eigenvalues = eigenvalues4(&jacobian);
    let stable = eigenvalues.iter().all(|e| e[0] < 0.0);
    Ok(Equilibrium {
        x,
        jacobian,
        eigenvalues,
        stable,
    })
}

/// Eigenvalues of a 4x4 real matrix as [re, im], largest real part first.
/// (NaN entries, e.g. from a grazing saltation, give NaN eigenvalues:
/// nalgebra's Schur iteration would not terminate on them.)
pub(crate) fn eigenvalues4(m: &Mat4) -> Vec<[f64; 2]> {
    if m.iter().flatten().any(|v| !v.is_finite()) {
        return vec![[f64::NAN; 2]; 4];
    }
    let a = Matrix4::from_fn(|i, j| m[i][j]);
    let mut ev: Vec<[f64; 2]> = a
        .complex_eigenvalues()
        .iter()
        .map(|c| [c.re, c.im])
        .collect();
    ev.sort_by(|a, b| b[0].total_cmp(&a[0]).then(b[1].total_cmp(&a[1])));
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
