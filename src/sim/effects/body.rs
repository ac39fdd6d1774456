//! The mechanical vector fields of Eq. (1), per mode.

use crate::model::{Friction, Params, State};
use crate::sim::{Flow, Mode};

/// Friction force Fr in a slip mode at relative velocity y (the mode's
/// smooth branch, extended past y = 0; see [`Params::slip_friction`]).
pub fn slip_force(p: &Params, mode: Mode, y: f64) -> f64 {
    p.slip_friction(&p.friction_law(), mode, y)
}

/// Eq. (1) with the striker: state `[x1, x1', x2, x2']`.
#[derive(Debug, Clone)]
pub struct BodyStriker {
    p: Params,
    law: Friction,
    /// mu m1 g, 1/m1, 1/m2: the right-hand side runs millions of times, so
    /// it multiplies instead of dividing.
    normal: f64,
    inv_m1: f64,
    inv_m2: f64,
}

impl BodyStriker {
    pub fn new(p: Params) -> Self {
        Self {
            law: p.friction_law(),
            normal: p.static_friction(),
            inv_m1: 1.0 / p.m1,
            inv_m2: 1.0 / p.m2,
            p,
        }
    }

    /// The friction force of a slip mode's smooth field at x.
    #[inline]
    pub(crate) fn slip(&self, mode: Mode, x: &State) -> f64 {
        self.p.slip_friction(&self.law, mode, x[1] + self.p.v)
    }

    #[inline]
    pub(crate) fn mech_rhs(&self, mode: Mode, x: &State, dx: &mut State) {
        let p = &self.p;
        let stretch = x[0] - x[2];
        let fs = crate::model::spring_force(p, x);
        match mode {
            Mode::Stick => {
                dx[0] = -p.v;
                dx[1] = 0.0;
            }
            Mode::SlipPos => {
                let fr = self.normal * self.law.magnitude(x[1] + p.v);
                dx[0] = x[1];
                dx[1] = (-fs - fr) * self.inv_m1;
            }
            Mode::SlipNeg => {
                let fr = -self.normal * self.law.magnitude(-(x[1] + p.v));
                dx[0] = x[1];
                dx[1] = (-fs - fr) * self.inv_m1;
            }
        }
        dx[2] = x[3];
        dx[3] = (-p.c2 * x[3] + p.k2 * stretch) * self.inv_m2;
    }
}

impl Flow<4> for BodyStriker {
    fn params(&self) -> &Params {
        &self.p
    }

    fn set_params(&mut self, p: Params) {
        *self = Self::new(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 4], dy: &mut [f64; 4]) {
        self.mech_rhs(mode, y, dy);
    }

    #[inline]
    fn mechanical(&self, y: &[f64; 4]) -> State {
        *y
    }

    fn lift(&self, x: &State) -> [f64; 4] {
        *x
    }

    #[inline]
    fn spring_force(&self, x: &State) -> f64 {
        crate::model::spring_force(&self.p, x)
    }

    fn spring_gradient(&self) -> State {
        [self.p.k1 + self.p.k2, 0.0, -self.p.k2, 0.0]
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        match mode {
            Mode::Stick => -crate::model::spring_force(&self.p, x),
            _ => self.slip(mode, x),
        }
    }
}

/// The body alone on its main spring (striker off): state `[x1, x1']`.
#[derive(Debug, Clone)]
pub struct BodyAlone {
    p: Params,
    law: Friction,
}

impl BodyAlone {
    pub fn new(p: Params) -> Self {
        Self {
            law: p.friction_law(),
            p,
        }
    }
}

impl Flow<2> for BodyAlone {
    fn params(&self) -> &Params {
        &self.p
    }

    fn set_params(&mut self, p: Params) {
        *self = Self::new(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 2], dy: &mut [f64; 2]) {
        let p = &self.p;
        match mode {
            Mode::Stick => {
                dy[0] = -p.v;
                dy[1] = 0.0;
            }
            _ => {
                let fr = p.slip_friction(&self.law, mode, y[1] + p.v);
                dy[0] = y[1];
                dy[1] = (-p.k1 * y[0] - fr) / p.m1;
            }
        }
    }

    #[inline]
    fn mechanical(&self, y: &[f64; 2]) -> State {
        [y[0], y[1], 0.0, 0.0]
    }

    fn lift(&self, x: &State) -> [f64; 2] {
        [x[0], x[1]]
    }

    #[inline]
    fn spring_force(&self, x: &State) -> f64 {
        self.p.k1 * x[0]
    }

    fn spring_gradient(&self) -> State {
        [self.p.k1, 0.0, 0.0, 0.0]
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        match mode {
            Mode::Stick => -self.spring_force(x),
            _ => self.p.slip_friction(&self.law, mode, x[1] + self.p.v),
        }
    }
}
