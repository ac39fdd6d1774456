//! Eq. (1)'s smooth vector fields, one per [`Mode`], with the constants the
//! hot loop needs resolved once (the friction law, mu m1 g, 1/m1, 1/m2: the
//! right-hand side runs millions of times, so it multiplies instead of
//! dividing). Every simulator layer and every analysis evaluates the
//! mechanics through this one type.

use nalgebra::Matrix4;

use super::{spring_force, Friction, Mode, Params, State};

/// The fields of Eq. (1) for one parameter set.
#[derive(Debug, Clone)]
pub struct Field {
    p: Params,
    law: Friction,
    /// mu m1 g.
    normal: f64,
    inv_m1: f64,
    inv_m2: f64,
}

impl Field {
    pub fn new(p: Params) -> Self {
        Self {
            law: p.friction_law(),
            normal: p.static_friction(),
            inv_m1: 1.0 / p.m1,
            inv_m2: 1.0 / p.m2,
            p,
        }
    }

    pub fn params(&self) -> &Params {
        &self.p
    }

    pub fn law(&self) -> &Friction {
        &self.law
    }

    /// The friction force Fr of a slip mode's smooth branch at x (0 in
    /// stick, where the force is the constraint's).
    #[inline]
    pub fn slip(&self, mode: Mode, x: &State) -> f64 {
        self.law.slip_force(self.normal, mode, x[1] + self.p.v)
    }

    /// dFr/dy of a slip mode's branch at x.
    #[inline]
    pub fn slip_slope(&self, mode: Mode, x: &State) -> f64 {
        self.law.slip_slope(self.normal, mode, x[1] + self.p.v)
    }

    /// The friction force on the body in `mode`, with `spring` the force the
    /// friction balances in stick.
    #[inline]
    pub fn friction(&self, mode: Mode, x: &State, spring: f64) -> f64 {
        match mode {
            Mode::Stick => -spring,
            _ => self.slip(mode, x),
        }
    }

    /// The body's rows (x1', x1'') in `mode` at (x1, x1') under the springs'
    /// force `spring` on it: stuck, x1' = -v is held; slipping,
    /// m1 x1'' = -spring - Fr.
    #[inline]
    fn body(&self, mode: Mode, x1dot: f64, spring: f64) -> [f64; 2] {
        match mode {
            Mode::Stick => [-self.p.v, 0.0],
            _ => {
                let fr = self.law.slip_force(self.normal, mode, x1dot + self.p.v);
                [x1dot, (-spring - fr) * self.inv_m1]
            }
        }
    }

    /// Eq. (1) with the striker: the field of `mode` at x.
    #[inline]
    pub fn body_striker(&self, mode: Mode, x: &State, dx: &mut State) {
        let p = &self.p;
        [dx[0], dx[1]] = self.body(mode, x[1], spring_force(p, x));
        dx[2] = x[3];
        dx[3] = (-p.c2 * x[3] + p.k2 * (x[0] - x[2])) * self.inv_m2;
    }

    /// The body alone on k1 (striker off): m1 x1'' = -k1 x1 - Fr.
    #[inline]
    pub fn body_alone(&self, mode: Mode, x: &[f64; 2], dx: &mut [f64; 2]) {
        *dx = self.body(mode, x[1], self.p.k1 * x[0]);
    }

    /// The Jacobian of [`Field::body_striker`] in `mode` at x.
    #[inline]
    pub fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64> {
        let slope = (mode != Mode::Stick).then(|| self.slip_slope(mode, x));
        self.p.jacobian_at_slope(slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian of each mode matches central differences of its field.
    #[test]
    fn jacobian_matches_finite_differences() {
        let f = Field::new(Params::paper(1.0, 0.3));
        let x = [-0.004, 0.3, 0.001, -0.05];
        let field = |mode, x: &State| {
            let mut dx = [0.0; 4];
            f.body_striker(mode, x, &mut dx);
            dx
        };
        for mode in [Mode::SlipPos, Mode::SlipNeg, Mode::Stick] {
            let j = f.jacobian(mode, &x);
            for c in 0..4 {
                let h = 1e-6;
                let (mut a, mut b) = (x, x);
                a[c] += h;
                b[c] -= h;
                let (fa, fb) = (field(mode, &a), field(mode, &b));
                for r in 0..4 {
                    let fd = (fa[r] - fb[r]) / (2.0 * h);
                    assert!(
                        (fd - j[(r, c)]).abs() < 1e-5 * (1.0 + fd.abs()),
                        "{mode} {r} {c}"
                    );
                }
            }
        }
    }
}
