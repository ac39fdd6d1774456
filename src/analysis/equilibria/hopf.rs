//! The Hopf curve mu_H(v) of the slipping equilibrium.
//!
//! Structure: the equilibrium's Jacobian depends on (v, mu) only through the
//! friction slope term d = -mu g phi'(v) (the negative damping the falling
//! friction characteristic feeds into the body). A complex pair crosses the
//! imaginary axis at one critical d* fixed by (k1, k2, m1, m2, c2) alone, so
//!
//! ```text
//! mu_H(v) = d* / (-g phi'(v)),   for the cubic law: mu_H(v) (1 - v^2/vcr^2) = d* vcr / g,
//! ```
//!
//! with the same Hopf frequency all along the curve; no Hopf point exists
//! where phi'(v) >= 0 (v >= vcr). We find d* by bisection on the largest
//! real part and report the criticality from the first Lyapunov
//! coefficient of the smooth slip+ field.

use nalgebra::{Complex, Matrix4, Vector4};
use serde::Serialize;

use crate::model::Params;

use super::equilibrium::{eigenvalues4, equilibrium};

/// Super- or subcritical (sign of the first Lyapunov coefficient).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Criticality {
    Supercritical,
    Subcritical,
    Degenerate,
}

impl Criticality {
    pub fn as_str(self) -> &'static str {
        match self {
            Criticality::Supercritical => "supercritical",
            Criticality::Subcritical => "subcritical",
            Criticality::Degenerate => "degenerate",
        }
    }
}

/// A point of the Hopf curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HopfPoint {
    pub v: f64,
    pub mu: f64,
    /// Angular frequency of the critical pair (rad/s).
    pub omega: f64,
    /// First Lyapunov coefficient (negative: supercritical).
    pub lyapunov: f64,
    pub criticality: Criticality,
}

/// The Jacobian with the friction slope term d = -dFr/dy / m1 given.
fn jacobian_d(p: &Params, d: f64) -> Matrix4<f64> {
    let mut j = p.jacobian_at_slope(Some(0.0));
    j[(1, 1)] = d;
    j
}

fn max_re(p: &Params, d: f64) -> f64 {
    eigenvalues4(&jacobian_d(p, d))[0].re
}

/// The critical negative damping d* (1/s) where the equilibrium loses
/// stability, or None if it never does for d in [0, 1e6].
pub(crate) fn critical_damping(p: &Params) -> Option<f64> {
    if max_re(p, 0.0) >= 0.0 {
        return Some(0.0);
    }
    let mut hi = 1e-3;
    while max_re(p, hi) < 0.0 {
        hi *= 2.0;
        if hi > 1e6 {
            return None;
        }
    }
    let stable = |d: f64| max_re(p, d) < 0.0;
    let (lo, hi) = crate::sim::roots::bisect(stable, 0.0, hi, 200, 4.0 * f64::EPSILON);
    Some(0.5 * (lo + hi))
}

/// What the Hopf curve shares along v: the critical damping d* and the
/// critical pair's frequency depend on (k1, k2, m1, m2, c2) alone, so a
/// sweep of many belt speeds computes them once (a million points then
/// take seconds, not the bisection's minutes).
#[derive(Debug, Clone, Copy)]
pub struct HopfCurve {
    p: Params,
    /// d* and the frequency there (None: the equilibrium never loses
    /// stability for d in [0, 1e6]).
    critical: Option<(f64, f64)>,
}

impl HopfCurve {
    pub fn new(p: &Params) -> Self {
        let critical = critical_damping(p).map(|d| {
            let omega = eigenvalues4(&jacobian_d(p, d))
                .iter()
                .map(|e| e.im.abs())
                .fold(0.0, f64::max);
            (d, omega)
        });
        Self { p: *p, critical }
    }

    /// mu on the curve at belt speed v (None if there is none, e.g. v >= vcr).
    pub fn mu(&self, v: f64) -> Option<f64> {
        let q = Params { v, ..self.p };
        q.validate().ok()?;
        if v <= 0.0 {
            return None;
        }
        let slope = q.friction_law().magnitude_slope(v);
        if slope.is_nan() || slope >= 0.0 {
            return None;
        }
        let (d, _) = self.critical?;
        let mu = d / (-q.g * slope);
        mu.is_finite().then_some(mu)
    }

    /// The Hopf point at v with its frequency and criticality.
    pub fn point(&self, v: f64) -> Option<HopfPoint> {
        let mu = self.mu(v)?;
        let (d, omega) = self.critical?;
        let q = Params { v, mu, ..self.p };
        q.validate().ok()?;
        let lyapunov = first_lyapunov(&q, &jacobian_d(&q, d), omega)?;
        let scale = q.g / q.vcr.powi(2);
        let criticality = if lyapunov < -1e-9 * scale {
            Criticality::Supercritical
        } else if lyapunov > 1e-9 * scale {
            Criticality::Subcritical
        } else {
            Criticality::Degenerate
        };
        Some(HopfPoint {
            v,
            mu,
            omega,
            lyapunov,
            criticality,
        })
    }
}

/// mu on the Hopf curve at belt speed v (None if there is none, e.g. v >= vcr).
pub fn hopf_mu(p: &Params, v: f64) -> Option<f64> {
    HopfCurve::new(&Params { v, ..*p }).mu(v)
}

/// The Hopf point at v with its frequency and criticality.
pub fn hopf_point(p: &Params, v: f64) -> Option<HopfPoint> {
    HopfCurve::new(&Params { v, ..*p }).point(v)
}

type C = Complex<f64>;

/// Kuznetsov's first Lyapunov coefficient of the slip+ field at a Hopf
/// point: the nonlinearity is the friction's Taylor remainder in u = x1',
/// B(a, b) = -mu g phi''(v) a1 b1 e2 and C(a, b, c) = -mu g phi'''(v) a1 b1 c1 e2.
fn first_lyapunov(p: &Params, j: &Matrix4<f64>, omega: f64) -> Option<f64> {
    let law = p.friction_law();
    let h = 1e-4 * p.v.max(1e-3);
    let s = |a: f64| law.magnitude_slope(a);
    let d2 = (s(p.v + h) - s(p.v - h)) / (2.0 * h);
    let d3 = (s(p.v + h) - 2.0 * s(p.v) + s(p.v - h)) / (h * h);
    let b2 = -p.mu * p.g * d2;
    let c3 = -p.mu * p.g * d3;
    let a = j.map(|e| C::new(e, 0.0));
    let i_omega = C::new(0.0, omega);
    let q = null_vector(&a, i_omega)?;
    let pt = null_vector(&a.transpose(), -i_omega)?;
    // Normalise <p, q> = conj(p) . q = 1.
    let pq = pt
        .iter()
        .zip(q.iter())
        .map(|(x, y)| x.conj() * y)
        .sum::<C>();
    let pv = pt.map(|x| x / pq.conj());
    let bb = |x: &Vector4<C>, y: &Vector4<C>| {
        Vector4::new(
            C::new(0.0, 0.0),
            x[1] * y[1] * b2,
            C::new(0.0, 0.0),
            C::new(0.0, 0.0),
        )
    };
    let dot = |x: &Vector4<C>, y: &Vector4<C>| {
        x.iter().zip(y.iter()).map(|(a, b)| a.conj() * b).sum::<C>()
    };
    let qc = q.map(|x| x.conj());
    let ccc = Vector4::new(
        C::new(0.0, 0.0),
        q[1] * q[1] * qc[1] * c3,
        C::new(0.0, 0.0),
        C::new(0.0, 0.0),
    );
    let w1 = a.lu().solve(&bb(&q, &qc))?;
    let m2 = Matrix4::from_diagonal_element(C::new(0.0, 2.0 * omega)) - a;
    let w2 = m2.lu().solve(&bb(&q, &q))?;
    let val = dot(&pv, &ccc) - dot(&pv, &bb(&q, &w1)) * 2.0 + dot(&pv, &bb(&qc, &w2));
    Some(val.re / (2.0 * omega))
}

/// A null vector of (a - lambda I) by inverse iteration.
fn null_vector(a: &Matrix4<C>, lambda: C) -> Option<Vector4<C>> {
    let shift = lambda + C::new(1e-9 * (1.0 + lambda.norm()), 0.0);
    let m = a - Matrix4::from_diagonal_element(shift);
    let lu = m.lu();
    let mut x = Vector4::new(
        C::new(1.0, 0.3),
        C::new(0.7, -0.2),
        C::new(0.4, 0.5),
        C::new(-0.3, 0.1),
    );
    for _ in 0..4 {
        x = lu.solve(&x)?;
        let n = x.norm();
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        x /= C::new(n, 0.0);
    }
    Some(x)
}

/// A first guess of the small cycle born at the Hopf point at belt speed v
/// whose x1' amplitude is `amp` (normal form: |w|^2 = -l1^-1 dRe(lambda)/dmu dmu):
/// the section point (x1' = 0 rising), the period and mu.
pub(crate) fn hopf_cycle_guess(
    p: &Params,
    v: f64,
    amp: f64,
) -> Option<(crate::model::State, f64, f64)> {
    let h = hopf_point(p, v)?;
    let q0 = Params { v, mu: h.mu, ..*p };
    let eq = equilibrium(&q0).ok()?;
    let a = eq.jacobian.map(|e| C::new(e, 0.0));
    let q = null_vector(&a, C::new(0.0, h.omega))?;
    // Phase so that x1' = 0 and rising: multiply by -i |q1| / q1.
    let rot = C::new(0.0, -1.0) * (q[1].norm() / q[1]);
    let qr = q.map(|x| x * rot);
    let wmod = amp / (2.0 * q[1].norm());
    let dmu = 1e-6 * h.mu;
    let re = |mu: f64| {
        equilibrium(&Params { mu, ..q0 })
            .map(|e| e.eigenvalues[0].re)
            .unwrap_or(f64::NAN)
    };
    let slope = (re(h.mu + dmu) - re(h.mu - dmu)) / (2.0 * dmu);
    let mu = h.mu - h.lyapunov * wmod * wmod / slope;
    let mut x = eq.x;
    for k in 0..4 {
        x[k] += 2.0 * wmod * qr[k].re;
    }
    x[1] = 0.0;
    (mu.is_finite() && mu > 0.0).then_some((x, std::f64::consts::TAU / h.omega, mu))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hurwitz check independent of the eigen solver: at d* the quartic's
    /// Hurwitz determinant c1 c2 c3 - c1^2 - c3^2 c0 vanishes.
    #[test]
    fn critical_damping_satisfies_routh_hurwitz() {
        let p = Params::default();
        let d = critical_damping(&p).unwrap();
        let a = (p.k1 + p.k2) / p.m1;
        let b = p.k2 / p.m1;
        let e = p.k2 / p.m2;
        let c = p.c2 / p.m2;
        // det(sI - J) for J = jacobian_d(d), expanded by hand.
        let hurwitz = |d: f64| {
            let c3 = c - d;
            let c2 = a + e - c * d;
            let c1 = a * c - d * e;
            let c0 = a * e - b * e;
            c1 * c2 * c3 - c1 * c1 - c3 * c3 * c0
        };
        let scale = hurwitz(0.0).abs();
        assert!(hurwitz(d).abs() < 1e-9 * scale, "{}", hurwitz(d) / scale);
        assert!(hurwitz(0.5 * d) > 0.0 && hurwitz(1.5 * d) < 0.0);
    }

    /// The curve has the predicted structure mu_H (1 - v^2/vcr^2) = const,
    /// a constant frequency, and no Hopf point at or above vcr.
    #[test]
    fn hopf_curve_structure() {
        let p = Params::default();
        let k = hopf_mu(&p, 1.0).unwrap() * (1.0 - 1.0 / (p.vcr * p.vcr));
        let w0 = hopf_point(&p, 1.0).unwrap().omega;
        for v in [0.05, 0.5, 1.5, 2.5, 2.75] {
            let h = hopf_point(&p, v).unwrap();
            let r = v / p.vcr;
            assert!((h.mu * (1.0 - r * r) - k).abs() < 1e-10 * k, "v = {v}");
            assert!((h.omega - w0).abs() < 1e-8 * w0);
            // A complex pair on the axis at the computed mu.
            let eq = equilibrium(&Params { v, mu: h.mu, ..p }).unwrap();
            assert!(eq.eigenvalues[0].re.abs() < 1e-9 * w0);
        }
        assert!(hopf_mu(&p, p.vcr).is_none() && hopf_mu(&p, 3.0).is_none());
        assert!(hopf_mu(&p, 0.0).is_none() && hopf_mu(&p, f64::NAN).is_none());
    }

    /// The shared curve gives the same points as each point on its own.
    #[test]
    fn the_shared_curve_matches_single_points() {
        let p = Params::default();
        let curve = HopfCurve::new(&p);
        for v in [0.05, 1.0, 2.75, 3.0] {
            assert_eq!(curve.point(v), hopf_point(&p, v), "v = {v}");
        }
    }

    /// The equilibrium is stable below mu_H and unstable above it.
    #[test]
    fn stability_changes_across_the_curve() {
        let p = Params::default();
        let mu = hopf_mu(&p, 1.2).unwrap();
        assert!(equilibrium(&Params::paper(1.2, 0.99 * mu)).unwrap().stable);
        assert!(!equilibrium(&Params::paper(1.2, 1.01 * mu)).unwrap().stable);
    }
}
