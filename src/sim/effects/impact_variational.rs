//! First variational equations through impacts (monodromy matrices of
//! impacting orbits).
//!
//! State: x (4) and Phi = dx(t)/dx(0) (16, row-major), as in
//! [`Variational`](super::variational::Variational), with the
//! [`Impacting`] flow. At a friction switch Phi jumps by the usual
//! saltation matrix; at an impact x+ = R x- (R linear: only the velocities
//! change) and the impact saltation matrix (Dankowicz & Piiroinen 2002,
//! di Bernardo et al. 2008 for jumps) is
//!
//! ```text
//! S = R + (f+ - R f-) n^T / (n^T f-),   n = grad g = (1, 0, -1, 0),
//! ```
//!
//! f- the field before the impact at x-, f+ the field after (in the mode
//! the Filippov logic picks for x+) at x+. A release from contact happens
//! where the contact force vanishes, so the two fields agree there and
//! S = I. Grazes (n^T f- = 0) and summed chattering sequences have no
//! regular saltation matrix: Phi becomes NaN, so that a caller sees that
//! the orbit's multipliers are undefined rather than wrong.

use crate::model::{Mat4, Mode, Params, State};
use crate::sim::{EventKind, Flow, Jump, SimError, Switch};

use super::variational::{
    head, identity, lift_identity, mat_mul, phi_of, phi_rhs, set_phi, switch_saltation,
};
use super::{ImpactLaw, Impacting};

/// [`Impacting`] plus the first variational equations.
#[derive(Debug, Clone)]
pub struct ImpactVariational {
    inner: Impacting,
}

impl ImpactVariational {
    pub fn new(p: Params, law: ImpactLaw) -> Self {
        Self {
            inner: Impacting::new(p, law),
        }
    }

    pub fn inner(&self) -> &Impacting {
        &self.inner
    }

    /// The fundamental matrix inside a full state.
    pub fn phi(y: &[f64; 20]) -> Mat4 {
        phi_of(y)
    }

    /// The mechanical field of `mode` at x (free flight or contact, as the
    /// effect is now).
    pub fn field(&self, mode: Mode, x: &State) -> State {
        let mut dx = [0.0; 4];
        self.inner.rhs(mode, x, &mut dx);
        dx
    }

    /// The Jacobian of the current field.
    pub fn jacobian(&self, mode: Mode, x: &State) -> Mat4 {
        let p = self.inner.params();
        if !self.inner.in_contact() {
            return p.jacobian(mode, x);
        }
        let mut j = [[0.0; 4]; 4];
        j[2] = [0.0, 0.0, 0.0, 1.0];
        if mode != Mode::Stick {
            let m = p.m1 + p.m2;
            let y = x[1] + p.v;
            let a = if mode == Mode::SlipPos { y } else { -y };
            let dfr = p.static_friction() * p.friction_law().magnitude_slope(a);
            let row = [-p.k1 / m, -dfr / m, 0.0, -p.c2 / m];
            j[0] = [0.0, 1.0, 0.0, 0.0];
            j[1] = row;
            j[3] = row;
        }
        j
    }

    /// The impact saltation matrix for an impact from x- (mode before) to
    /// x+ (mode after).
    pub fn impact_saltation(&self, from: Mode, xm: &State, to: Mode, xp: &State) -> Mat4 {
        let p = self.inner.params();
        let r = self.inner.law().restitution;
        let m = p.m1 + p.m2;
        let (c1, c2) = (p.m2 * (1.0 + r) / m, p.m1 * (1.0 + r) / m);
        let mut jump = identity();
        jump[1] = [0.0, 1.0 - c1, 0.0, c1];
        jump[3] = [0.0, c2, 0.0, 1.0 - c2];
        let fm = self.field(from, xm);
        let fp = self.field(to, xp);
        let n = [1.0, 0.0, -1.0, 0.0];
        let nf: f64 = (0..4).map(|k| n[k] * fm[k]).sum();
        let rf: State = std::array::from_fn(|i| (0..4).map(|k| jump[i][k] * fm[k]).sum());
        let mut s = jump;
        for (i, row) in s.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e += (fp[i] - rf[i]) * n[j] / nf;
            }
        }
        s
    }
}

impl Flow<20> for ImpactVariational {
    fn params(&self) -> &Params {
        self.inner.params()
    }

    fn set_params(&mut self, p: Params) {
        self.inner.set_params(p);
    }

    fn rhs(&self, mode: Mode, y: &[f64; 20], dy: &mut [f64; 20]) {
        let x = head(y);
        let mut dx = [0.0; 4];
        self.inner.rhs(mode, &x, &mut dx);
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
        let x = head(y);
        let fm = self.field(switch.from, &x);
        let fp = self.field(switch.to, &x);
        let s = switch_saltation(&fm, &fp, &switch.normal);
        set_phi(y, &mat_mul(&s, &phi_of(y)));
    }

    fn guard_count(&self) -> usize {
        self.inner.guard_count()
    }

    fn guard(&self, i: usize, mode: Mode, y: &[f64; 20]) -> f64 {
        self.inner.guard(i, mode, &head(y))
    }

    fn guard_slope(&self, i: usize, mode: Mode, y: &[f64; 20], dy: &[f64; 20]) -> f64 {
        self.inner.guard_slope(i, mode, &head(y), &head(dy))
    }

    fn guard_before(&self, i: usize) -> bool {
        self.inner.guard_before(i)
    }

    fn jump(&mut self, i: usize, mode: Mode, y: &mut [f64; 20]) -> Jump {
        let xm = head(y);
        let mut x = xm;
        let jump = self.inner.jump(i, mode, &mut x);
        y[..4].copy_from_slice(&x);
        let phi = phi_of(y);
        let s = match (jump.kind, jump.accumulate) {
            (EventKind::Impact, None) => {
                let rel = x[1] + self.params().v;
                let to = if rel > 0.0 {
                    Mode::SlipPos
                } else if rel < 0.0 {
                    Mode::SlipNeg
                } else {
                    mode
                };
                Some(self.impact_saltation(mode, &xm, to, &x))
            }
            (EventKind::Release, _) => Some(identity()),
            _ => None,
        };
        match s {
            Some(s) => set_phi(y, &mat_mul(&s, &phi)),
            None => set_phi(y, &[[f64::NAN; 4]; 4]),
        }
        jump
    }

    fn settle(&mut self, mode: Mode, y: &mut [f64; 20]) -> Option<EventKind> {
        let mut x = head(y);
        let kind = self.inner.settle(mode, &mut x);
        y[..4].copy_from_slice(&x);
        if kind.is_some() {
            set_phi(y, &[[f64::NAN; 4]; 4]);
        }
        kind
    }

    fn constrain(&self, y: &mut [f64; 20]) {
        let mut x = head(y);
        self.inner.constrain(&mut x);
        y[..4].copy_from_slice(&x);
    }

    fn start(&mut self, x: &State) -> Result<(), SimError> {
        self.inner.start(x)
    }
}
