//! The first variational equations as an effect (for monodromy matrices).
//!
//! State: the mechanical state x (4) followed by the fundamental matrix
//! Phi = dx(t)/dx(0) (16, row-major). In each mode Phi' = J_mode(x) Phi with
//! the mode's Jacobian; in stick the x1 and x1' rows of J are zero because
//! x1' = -v is imposed (x1 = x1(0) - v t whatever the rest does). At a mode
//! switch Phi jumps by the saltation matrix (Dankowicz & Piiroinen 2002)
//!
//! ```text
//! S = I + (f_plus - f_minus) n^T / (n^T f_minus),
//! ```
//!
//! n the gradient of the switching function, f_minus/f_plus the fields of
//! the old and new mode at the switching point. Entering stick, S = I - e2 e2^T
//! (the x1' perturbation is annihilated); leaving stick, f_plus = f_minus
//! (friction is continuous there), so S = I; crossing y = 0 the friction jumps
//! by 2 mu m1 g and S is a genuine correction.
//!
//! Only compositions that ask for it pay for it: the simulator integrates
//! 20 components instead of 4 only when this flow is chosen.

use crate::model::{Params, State};
use crate::sim::{Flow, Mode, Switch};

use super::BodyStriker;

pub use crate::model::Mat4;

/// Eq. (1) with the striker plus the first variational equations.
#[derive(Debug, Clone)]
pub struct Variational {
    inner: BodyStriker,
}

impl Variational {
    pub fn new(p: Params) -> Self {
        Self {
            inner: BodyStriker::new(p),
        }
    }

    /// The mechanical vector field of `mode` at x.
    #[inline]
    pub fn field(&self, mode: Mode, x: &State) -> State {
        let mut dx = [0.0; 4];
        self.inner.mech_rhs(mode, x, &mut dx);
        dx
    }

    /// The Jacobian of the mechanical field of `mode` at x.
    pub fn jacobian(&self, mode: Mode, x: &State) -> Mat4 {
        mode_jacobian(self.inner.params(), mode, x)
    }

    /// The fundamental matrix inside a full state.
    pub fn phi(y: &[f64; 20]) -> Mat4 {
        phi_of(y)
    }

    /// The saltation matrix of a switch at mechanical state x.
    pub fn saltation(&self, switch: &Switch, x: &State) -> Mat4 {
        let fm = self.field(switch.from, x);
        let fp = self.field(switch.to, x);
        switch_saltation(&fm, &fp, &switch.normal)
    }
}

/// The mechanical state of a variational state (its first 4 components).
pub fn head(y: &[f64; 20]) -> State {
    [y[0], y[1], y[2], y[3]]
}

/// The fundamental matrix Phi of a variational state (row-major after x).
pub fn phi_of(y: &[f64; 20]) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        row.copy_from_slice(&y[4 + 4 * i..8 + 4 * i]);
    }
    m
}

/// Writes Phi into a variational state.
pub fn set_phi(y: &mut [f64; 20], phi: &Mat4) {
    for (i, row) in phi.iter().enumerate() {
        y[4 + 4 * i..8 + 4 * i].copy_from_slice(row);
    }
}

/// The variational state of x with Phi = I.
pub fn lift_identity(x: &State) -> [f64; 20] {
    let mut y = [0.0; 20];
    y[..4].copy_from_slice(x);
    for i in 0..4 {
        y[4 + 5 * i] = 1.0;
    }
    y
}

/// Phi' = J Phi into the Phi part of `dy`.
pub fn phi_rhs(j: &Mat4, y: &[f64; 20], dy: &mut [f64; 20]) {
    for i in 0..4 {
        for c in 0..4 {
            let mut s = 0.0;
            for k in 0..4 {
                s += j[i][k] * y[4 + 4 * k + c];
            }
            dy[4 + 4 * i + c] = s;
        }
    }
}

/// S = I + (f+ - f-) n^T / (n^T f-) of a switch with normal n, between
/// the fields f- and f+ at the switching point. At a graze (n^T f- = 0)
/// the correction is singular and I is returned: a caller sees a huge or
/// non-finite monodromy only if it really passes there.
pub fn switch_saltation(fm: &State, fp: &State, n: &State) -> Mat4 {
    let nf: f64 = (0..4).map(|k| n[k] * fm[k]).sum();
    let mut s = identity();
    if nf.abs() < 1e-300 {
        return s;
    }
    for (i, row) in s.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e += (fp[i] - fm[i]) * n[j] / nf;
        }
    }
    s
}

/// The 4x4 identity.
pub fn identity() -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    m
}

/// The Jacobian of Eq. (1)'s field in `mode` (see [`Params::jacobian`]).
pub fn mode_jacobian(p: &Params, mode: Mode, x: &State) -> Mat4 {
    p.jacobian(mode, x)
}

/// a b for 4x4 matrices.
pub fn mat_mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for k in 0..4 {
            let aik = a[i][k];
            if aik != 0.0 {
                for j in 0..4 {
                    c[i][j] += aik * b[k][j];
                }
            }
        }
    }
    c
}

impl Flow<20> for Variational {
    fn params(&self) -> &Params {
        self.inner.params()
    }

    fn set_params(&mut self, p: Params) {
        *self = Self::new(p);
    }

    fn rhs(&self, mode: Mode, y: &[f64; 20], dy: &mut [f64; 20]) {
        let x = head(y);
        let mut dx = [0.0; 4];
        self.inner.mech_rhs(mode, &x, &mut dx);
        dy[..4].copy_from_slice(&dx);
        phi_rhs(&self.jacobian(mode, &x), y, dy);
    }

    fn mechanical(&self, y: &[f64; 20]) -> State {
        head(y)
    }

    fn lift(&self, x: &State) -> [f64; 20] {
        lift_identity(x)
    }

    fn spring_force(&self, x: &State) -> f64 {
        self.inner.spring_force(x)
    }

    fn spring_gradient(&self) -> State {
        self.inner.spring_gradient()
    }

    fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.inner.friction(mode, x)
    }

    fn on_switch(&self, switch: &Switch, y: &mut [f64; 20]) {
        let s = self.saltation(switch, &head(y));
        set_phi(y, &mat_mul(&s, &phi_of(y)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian of each slip mode matches central differences of its field.
    #[test]
    fn jacobian_matches_finite_differences() {
        let p = Params::paper(1.0, 0.3);
        let flow = Variational::new(p);
        let x = [-0.004, 0.3, 0.001, -0.05];
        for mode in [Mode::SlipPos, Mode::SlipNeg, Mode::Stick] {
            let j = flow.jacobian(mode, &x);
            for c in 0..4 {
                let h = 1e-6;
                let (mut a, mut b) = (x, x);
                a[c] += h;
                b[c] -= h;
                let (fa, fb) = (flow.field(mode, &a), flow.field(mode, &b));
                for r in 0..4 {
                    let fd = (fa[r] - fb[r]) / (2.0 * h);
                    assert!(
                        (fd - j[r][c]).abs() < 1e-5 * (1.0 + fd.abs()),
                        "{mode} {r} {c}"
                    );
                }
            }
        }
    }

    /// Entering stick the saltation matrix annihilates the x1' perturbation
    /// and maps the slip field onto the stick field (time shifts stay time shifts).
    #[test]
    fn stick_saltation_projects_out_velocity() {
        let p = Params::paper(1.0, 0.3);
        let flow = Variational::new(p);
        let x = [0.001, -1.0, 0.0, 0.1];
        let sw = Switch {
            from: Mode::SlipPos,
            to: Mode::Stick,
            normal: [0.0, 1.0, 0.0, 0.0],
        };
        let s = flow.saltation(&sw, &x);
        for (i, row) in s.iter().enumerate() {
            assert_eq!(row[1], 0.0, "row {i}");
        }
        let fm = flow.field(Mode::SlipPos, &x);
        let fp = flow.field(Mode::Stick, &x);
        for i in 0..4 {
            let sf: f64 = (0..4).map(|k| s[i][k] * fm[k]).sum();
            assert!((sf - fp[i]).abs() < 1e-12 * (1.0 + fp[i].abs()));
        }
    }
}
