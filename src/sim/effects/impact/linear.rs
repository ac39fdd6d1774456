//! The impact layer's linearisation, for [`Variational`](super::super::Variational):
//! the Jacobian of free flight and of contact, and the saltation matrices
//! of its jumps.
//!
//! At an impact x+ = R x- (R linear: only the velocities change) and the
//! impact saltation matrix (Dankowicz & Piiroinen 2002, di Bernardo et al.
//! 2008 for jumps) is
//!
//! ```text
//! S = R + (f+ - R f-) n^T / (n^T f-),   n = grad g = (1, 0, -1, 0),
//! ```
//!
//! f- the field before the impact at x-, f+ the field after (in the mode
//! the Filippov logic picks for x+) at x+. A release from contact happens
//! where the contact force vanishes, so the two fields agree there and
//! S = I. Grazes (n^T f- = 0) and summed chattering sequences have no
//! regular saltation matrix.

use nalgebra::{Matrix4, RowVector4};

use crate::model::{Mode, State};
use crate::sim::{Flow, Jump};

use super::super::variational::{jump_saltation, Linearised};
use super::{ImpactEvent, Impacting};

impl Impacting {
    /// The mechanical field of `mode` at x (free flight or contact, as the
    /// layer is now).
    pub fn field_at(&self, mode: Mode, x: &State) -> State {
        let mut dx = [0.0; 4];
        self.rhs(mode, x, &mut dx);
        dx
    }

    /// Newton's law as a linear map x+ = R x-.
    fn restitution_map(&self) -> Matrix4<f64> {
        let (m1, m2, m) = self.masses();
        let r = self.law().restitution;
        let (c1, c2) = (m2 * (1.0 + r) / m, m1 * (1.0 + r) / m);
        let mut jump = Matrix4::identity();
        jump.set_row(1, &RowVector4::new(0.0, 1.0 - c1, 0.0, c1));
        jump.set_row(3, &RowVector4::new(0.0, c2, 0.0, 1.0 - c2));
        jump
    }

    /// The impact saltation matrix for an impact from x- (mode before) to
    /// x+ (mode after).
    pub fn impact_saltation(
        &self,
        from: Mode,
        xm: &State,
        to: Mode,
        xp: &State,
    ) -> Option<Matrix4<f64>> {
        let fm = self.field_at(from, xm);
        let fp = self.field_at(to, xp);
        jump_saltation(&self.restitution_map(), &fm, &fp, &[1.0, 0.0, -1.0, 0.0])
    }
}

impl Linearised for Impacting {
    fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64> {
        if !self.in_contact() {
            return self.body().jacobian(mode, x);
        }
        // The pair as one mass m1 + m2: M x1'' = -k1 x1 - c2 x1' - Fr, and
        // x2'' = x1''.
        let p = self.params();
        let mut j = Matrix4::zeros();
        j.set_row(2, &RowVector4::new(0.0, 0.0, 0.0, 1.0));
        if mode != Mode::Stick {
            let m = p.m1 + p.m2;
            let dfr = self.body().field().slip_slope(mode, x);
            let row = RowVector4::new(-p.k1 / m, -dfr / m, 0.0, -p.c2 / m);
            j.set_row(0, &RowVector4::new(0.0, 1.0, 0.0, 0.0));
            j.set_row(1, &row);
            j.set_row(3, &row);
        }
        j
    }

    fn jump_saltation(
        &self,
        jump: &Jump,
        mode: Mode,
        before: &State,
        after: &State,
    ) -> Option<Matrix4<f64>> {
        match (jump.event.impact_event()?, jump.then) {
            (ImpactEvent::Impact { .. }, None) => {
                let rel = after[1] + self.params().v;
                let to = if rel > 0.0 {
                    Mode::SlipPos
                } else if rel < 0.0 {
                    Mode::SlipNeg
                } else {
                    mode
                };
                self.impact_saltation(mode, before, to, after)
            }
            (ImpactEvent::Release, _) => Some(Matrix4::identity()),
            _ => None,
        }
    }
}
