//! The first variational equations, written once for any stack of
//! mechanical layers (for monodromy matrices and Lyapunov exponents).
//!
//! State: the mechanical state x (4) followed by the fundamental matrix
//! Phi = dx(t)/dx(0) (16, row-major). In each mode Phi' = J(x) Phi with the
//! Jacobian of the inner layers' field ([`Linearised::jacobian`]); in stick
//! the x1 and x1' rows of J are zero because x1' = -v is imposed. At a
//! friction switch Phi jumps by the saltation matrix (Dankowicz & Piiroinen
//! 2002)
//!
//! ```text
//! S = I + (f_plus - f_minus) n^T / (n^T f_minus),
//! ```
//!
//! n the gradient of the switching function, f_minus/f_plus the fields of
//! the old and new mode at the switching point. Entering stick, S = I - e2 e2^T
//! (the x1' perturbation is annihilated); leaving stick, f_plus = f_minus
//! (friction is continuous there), so S = I; crossing y = 0 the friction jumps
//! by 2 mu m1 g and S is a genuine correction. At an effect's jump (an
//! impact) the layer that jumps supplies its own saltation matrix
//! ([`Linearised::jump_saltation`]); where it has none (a graze, a summed
//! Zeno sequence) Phi becomes NaN, so a caller sees that the multipliers
//! are undefined rather than wrong.
//!
//! Only compositions that ask for it pay for it: the simulator integrates
//! 20 components instead of 4 only when this flow is chosen.

use nalgebra::Matrix4;

use crate::model::{Params, State};
use crate::sim::{EventKind, Flow, Jump, Mode, Switch};

pub use super::augment::head;
use super::augment::{on_head, pass_through_to_inner};
use super::{BodyStriker, EffectReport};

/// A mechanical layer stack whose linearisation is known: what
/// [`Variational`] needs from the layers it wraps.
pub trait Linearised: Flow<4> {
    /// The Jacobian of `rhs(mode, .)` at x (the layers' discrete state as
    /// it is now).
    fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64>;

    /// The saltation matrix of the jump `jump` that took `before` (in
    /// `mode`) to `after`, asked after the jump (the layers' discrete state
    /// is the new one). None: no regular saltation matrix exists.
    fn jump_saltation(
        &self,
        _jump: &Jump,
        _mode: Mode,
        _before: &State,
        _after: &State,
    ) -> Option<Matrix4<f64>> {
        None
    }
}

/// The inner layers plus the first variational equations.
#[derive(Debug, Clone)]
pub struct Variational<F = BodyStriker> {
    inner: F,
}

impl Variational<BodyStriker> {
    /// Eq. (1) with the striker and its variational equations.
    pub fn new(p: Params) -> Self {
        Self::wrap(BodyStriker::new(p))
    }
}

impl<F: Linearised> Variational<F> {
    /// The variational equations of `inner`.
    pub fn wrap(inner: F) -> Self {
        Self { inner }
    }

    pub fn inner(&self) -> &F {
        &self.inner
    }

    /// The mechanical vector field of `mode` at x.
    #[inline]
    pub fn field(&self, mode: Mode, x: &State) -> State {
        let mut dx = [0.0; 4];
        self.inner.rhs(mode, x, &mut dx);
        dx
    }

    /// The Jacobian of the mechanical field of `mode` at x.
    pub fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64> {
        self.inner.jacobian(mode, x)
    }

    /// The saltation matrix of a friction switch at mechanical state x.
    pub fn saltation(&self, switch: &Switch, x: &State) -> Matrix4<f64> {
        let fm = self.field(switch.from, x);
        let fp = self.field(switch.to, x);
        switch_saltation(&fm, &fp, &switch.normal)
    }
}

/// The fundamental matrix Phi of a variational state (row-major after x).
pub fn phi_of(y: &[f64; 20]) -> Matrix4<f64> {
    Matrix4::from_row_slice(&y[4..20])
}

/// Writes Phi into a variational state.
pub fn set_phi(y: &mut [f64; 20], phi: &Matrix4<f64>) {
    for i in 0..4 {
        for c in 0..4 {
            y[4 + 4 * i + c] = phi[(i, c)];
        }
    }
}

/// The variational state of x with Phi = I.
pub fn lift_identity(x: &State) -> [f64; 20] {
    let mut y = [0.0; 20];
    y[..4].copy_from_slice(x);
    set_phi(&mut y, &Matrix4::identity());
    y
}

/// S = I + (f+ - f-) n^T / (n^T f-) of a switch with normal n, between
/// the fields f- and f+ at the switching point. At a graze (n^T f- = 0)
/// the correction is singular and I is returned: a caller sees a huge or
/// non-finite monodromy only if it really passes there.
pub fn switch_saltation(fm: &State, fp: &State, n: &State) -> Matrix4<f64> {
    jump_saltation(&Matrix4::identity(), fm, fp, n).unwrap_or_else(Matrix4::identity)
}

/// S = R + (f+ - R f-) n^T / (n^T f-): the saltation matrix of a jump
/// x+ = R x- on the event surface with normal n (di Bernardo et al. 2008),
/// f- the field before at x-, f+ the field after at x+. None at a graze
/// (n^T f- = 0).
pub fn jump_saltation(r: &Matrix4<f64>, fm: &State, fp: &State, n: &State) -> Option<Matrix4<f64>> {
    let (fm, fp, n) = (vec4(fm), vec4(fp), vec4(n));
    let nf = n.dot(&fm);
    if nf.abs() < 1e-300 {
        return None;
    }
    Some(r + (fp - r * fm) * n.transpose() / nf)
}

fn vec4(x: &State) -> nalgebra::Vector4<f64> {
    nalgebra::Vector4::from_column_slice(x)
}

/// Phi after a jump: S Phi, or NaN where S does not exist.
fn apply(y: &mut [f64; 20], s: Option<Matrix4<f64>>) {
    let phi = match s {
        Some(s) => s * phi_of(y),
        None => Matrix4::from_element(f64::NAN),
    };
    set_phi(y, &phi);
}

impl<F: Linearised> Flow<20> for Variational<F> {
    pass_through_to_inner!(20);

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 20], dy: &mut [f64; 20]) {
        let x = head(y);
        let mut dx = [0.0; 4];
        self.inner.rhs(mode, &x, &mut dx);
        dy[..4].copy_from_slice(&dx);
        let dphi = self.inner.jacobian(mode, &x) * phi_of(y);
        for i in 0..4 {
            for c in 0..4 {
                dy[4 + 4 * i + c] = dphi[(i, c)];
            }
        }
    }

    fn lift(&self, x: &State) -> [f64; 20] {
        lift_identity(x)
    }

    fn on_switch(&self, switch: &Switch, y: &mut [f64; 20]) {
        on_head(y, |x| self.inner.on_switch(switch, x));
        let s = self.saltation(switch, &head(y));
        apply(y, Some(s));
    }

    fn jump(&mut self, i: usize, mode: Mode, y: &mut [f64; 20]) -> Jump {
        let before = head(y);
        let inner = &mut self.inner;
        let jump = on_head(y, |x| inner.jump(i, mode, x));
        let s = self.inner.jump_saltation(&jump, mode, &before, &head(y));
        apply(y, s);
        jump
    }

    fn settle(&mut self, mode: Mode, y: &mut [f64; 20]) -> Option<EventKind> {
        let inner = &mut self.inner;
        let kind = on_head(y, |x| inner.settle(mode, x));
        if kind.is_some() {
            // Entering or leaving a held constraint off a guard's zero has
            // no regular saltation matrix.
            apply(y, None);
        }
        kind
    }

    fn report(&self, y: &[f64; 20], r: &mut EffectReport) {
        self.inner.report(&head(y), r);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        for i in 0..4 {
            assert_eq!(s[(i, 1)], 0.0, "row {i}");
        }
        let fm = flow.field(Mode::SlipPos, &x);
        let fp = flow.field(Mode::Stick, &x);
        let sf = s * vec4(&fm);
        for i in 0..4 {
            assert!((sf[i] - fp[i]).abs() < 1e-12 * (1.0 + fp[i].abs()));
        }
    }
}
