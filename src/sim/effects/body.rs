//! The mechanical base layers: Eq. (1) with and without the striker. The
//! physics is [`model::Field`](crate::model::Field)'s; these are its
//! [`Flow`] faces.

use nalgebra::Matrix4;

use crate::model::{Field, Params, State};
use crate::sim::{Flow, Mode};

use super::variational::Linearised;

/// Friction force Fr in a slip mode at relative velocity y (the mode's
/// smooth branch, extended past y = 0; see [`Params::slip_friction`]).
pub fn slip_force(p: &Params, mode: Mode, y: f64) -> f64 {
    p.slip_friction(&p.friction_law(), mode, y)
}

/// Eq. (1) with the striker: state `[x1, x1', x2, x2']`.
#[derive(Debug, Clone)]
pub struct BodyStriker {
    field: Field,
}

impl BodyStriker {
    pub fn new(p: Params) -> Self {
        Self {
            field: Field::new(p),
        }
    }

    /// The model's fields these parameters give.
    #[inline]
    pub fn field(&self) -> &Field {
        &self.field
    }
}

impl Flow<4> for BodyStriker {
    fn params(&self) -> &Params {
        self.field.params()
    }

    fn set_params(&mut self, p: Params) {
        *self = Self::new(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 4], dy: &mut [f64; 4]) {
        self.field.body_striker(mode, y, dy);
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
        crate::model::spring_force(self.params(), x)
    }

    fn spring_gradient(&self) -> State {
        let p = self.params();
        [p.k1 + p.k2, 0.0, -p.k2, 0.0]
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.field.friction(mode, x, self.spring_force(x))
    }
}

impl Linearised for BodyStriker {
    fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64> {
        self.field.jacobian(mode, x)
    }
}

/// The body alone on its main spring (striker off): state `[x1, x1']`.
#[derive(Debug, Clone)]
pub struct BodyAlone {
    field: Field,
}

impl BodyAlone {
    pub fn new(p: Params) -> Self {
        Self {
            field: Field::new(p),
        }
    }
}

impl Flow<2> for BodyAlone {
    fn params(&self) -> &Params {
        self.field.params()
    }

    fn set_params(&mut self, p: Params) {
        *self = Self::new(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, y: &[f64; 2], dy: &mut [f64; 2]) {
        self.field.body_alone(mode, y, dy);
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
        self.params().k1 * x[0]
    }

    fn spring_gradient(&self) -> State {
        [self.params().k1, 0.0, 0.0, 0.0]
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.field.friction(mode, x, self.spring_force(x))
    }
}
