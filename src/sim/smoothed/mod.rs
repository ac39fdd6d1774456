//! The alternative most users reach for: replace sgn(y) in Eq. (2) by
//! tanh(y / eps) and integrate one smooth (but stiff for small eps) ODE.
//! Kept for the work-precision comparison; the event-driven simulator is the
//! tool's answer.

mod rosenbrock;

pub use rosenbrock::{Rodas4, StiffRhs};

use crate::model::{Friction, Params, State};

/// Right-hand side of Eq. (1) with Fr = mu m1 g phi(|y|) tanh(y / eps).
#[derive(Debug, Clone, Copy)]
pub struct SmoothedRhs {
    pub p: Params,
    pub law: Friction,
    pub eps: f64,
}

impl SmoothedRhs {
    pub fn new(p: Params, eps: f64) -> Self {
        Self {
            law: p.friction_law(),
            p,
            eps,
        }
    }

    #[inline]
    pub fn eval(&self, x: &State, dx: &mut State) {
        let p = &self.p;
        let y = x[1] + p.v;
        let fr = p.mu * p.m1 * p.g * self.law.magnitude(y.abs()) * (y / self.eps).tanh();
        let stretch = x[0] - x[2];
        dx[0] = x[1];
        dx[1] = (-p.k1 * x[0] - p.k2 * stretch - fr) / p.m1;
        dx[2] = x[3];
        dx[3] = (-p.c2 * x[3] + p.k2 * stretch) / p.m2;
    }

    /// The Jacobian d f / d x (for implicit methods).
    pub fn jacobian(&self, x: &State) -> [[f64; 4]; 4] {
        let p = &self.p;
        let y = x[1] + p.v;
        let n = p.mu * p.m1 * p.g;
        let th = (y / self.eps).tanh();
        let dfr = n
            * (self.law.magnitude_slope(y.abs()) * y.signum() * th
                + self.law.magnitude(y.abs()) * (1.0 - th * th) / self.eps);
        [
            [0.0, 1.0, 0.0, 0.0],
            [-(p.k1 + p.k2) / p.m1, -dfr / p.m1, p.k2 / p.m1, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [p.k2 / p.m2, 0.0, -p.k2 / p.m2, -p.c2 / p.m2],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian RODAS4 relies on matches central differences,
    /// inside the tanh layer (|y| ~ eps) and outside it, on both sides.
    #[test]
    fn jacobian_matches_finite_differences() {
        let p = Params::paper(1.0, 0.3);
        for eps in [1e-2, 1e-5] {
            let r = SmoothedRhs::new(p, eps);
            for y in [-0.5, -0.3 * eps, 0.0, 0.7 * eps, 0.4] {
                let x: State = [1e-3, y - p.v, -2e-3, 0.05];
                let jac = r.jacobian(&x);
                for j in 0..4 {
                    let h = if j == 1 { 1e-3 * eps } else { 1e-7 };
                    let (mut a, mut b) = (x, x);
                    a[j] += h;
                    b[j] -= h;
                    let (mut fa, mut fb) = ([0.0; 4], [0.0; 4]);
                    r.eval(&a, &mut fa);
                    r.eval(&b, &mut fb);
                    for i in 0..4 {
                        let fd = (fa[i] - fb[i]) / (2.0 * h);
                        let scale = jac[i][j].abs().max(1.0);
                        assert!(
                            (fd - jac[i][j]).abs() <= 1e-5 * scale,
                            "eps {eps} y {y} J[{i}][{j}] {} vs {fd}",
                            jac[i][j]
                        );
                    }
                }
            }
        }
    }
}
