//! RODAS4: a stiff, adaptive, linearly implicit integrator for the smoothed
//! model.
//!
//! Why this method: with sgn(y) replaced by tanh(y / eps) the stick phase
//! becomes a boundary layer whose Jacobian has an eigenvalue of about
//! -mu g / eps (up to -3e5 1/s at eps = 1e-5), so explicit pairs are held to
//! steps of ~1e-5 s by stability, not accuracy. RODAS4 (Hairer & Wanner,
//! Solving ODEs II, Sec. IV.7; the coefficients of their `rodas.f`) is the
//! stiff method users of MATLAB's ode23s, SciPy's Radau/LSODA or Julia's
//! Rodas4/Rodas5 would reach for: L-stable, stiffly accurate, order 4 with an
//! embedded order-3 solution (the error estimate is the last stage) and a
//! free 3rd-order continuous extension. Being linearly implicit it needs one
//! Jacobian and one LU decomposition per step and no Newton iteration, which
//! for a 4-dimensional system is cheaper than an implicit Runge-Kutta method.

// Small dense linear algebra reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use crate::sim::rk::{StepFailure, Tolerance};

/// A right-hand side with its Jacobian, autonomous: y' = f(y).
pub trait StiffRhs<const N: usize> {
    fn eval(&self, y: &[f64; N], dy: &mut [f64; N]);
    fn jacobian(&self, y: &[f64; N]) -> [[f64; N]; N];
}

impl StiffRhs<4> for super::SmoothedRhs {
    #[inline]
    fn eval(&self, y: &[f64; 4], dy: &mut [f64; 4]) {
        super::SmoothedRhs::eval(self, y, dy);
    }
    #[inline]
    fn jacobian(&self, y: &[f64; 4]) -> [[f64; 4]; 4] {
        super::SmoothedRhs::jacobian(self, y)
    }
}

// RODAS4 coefficients (Hairer & Wanner, rodas.f, METH = 1), in the form
// W k_i = f(y0 + sum a_ij k_j) + sum (c_ij / h) k_j, W = I / (h gamma) - J.
const GAMMA: f64 = 0.25;
const A21: f64 = 1.544;
const A31: f64 = 0.946_678_528_081_582_6;
const A32: f64 = 0.255_701_169_898_328_4;
const A41: f64 = 3.314_825_187_068_521;
const A42: f64 = 2.896_124_015_972_201;
const A43: f64 = 0.998_641_913_997_781_7;
const A51: f64 = 1.221_224_509_226_641;
const A52: f64 = 6.019_134_481_288_629;
const A53: f64 = 12.537_083_329_320_87;
const A54: f64 = -0.687_886_036_105_895;
const C21: f64 = -5.6688;
const C31: f64 = -2.430_093_356_833_875;
const C32: f64 = -0.206_359_915_709_191_5;
const C41: f64 = -0.107_352_905_815_137_5;
const C42: f64 = -9.594_562_251_023_355;
const C43: f64 = -20.470_286_148_096_16;
const C51: f64 = 7.496_443_313_967_647;
const C52: f64 = -10.246_804_314_643_52;
const C53: f64 = -33.999_903_528_199_05;
const C54: f64 = 11.708_908_932_061_6;
const C61: f64 = 8.083_246_795_921_522;
const C62: f64 = -7.981_132_988_064_893;
const C63: f64 = -31.521_594_328_743_71;
const C64: f64 = 16.319_305_431_231_36;
const C65: f64 = -6.058_818_238_834_054;
// Continuous extension.
const H21: f64 = 10.126_235_083_445_86;
const H22: f64 = -7.487_995_877_610_167;
const H23: f64 = -34.800_918_615_557_47;
const H24: f64 = -7.992_771_707_568_823;
const H25: f64 = 1.025_137_723_295_662;
const H31: f64 = -0.676_280_339_280_125_3;
const H32: f64 = 6.087_714_651_680_015;
const H33: f64 = 16.430_843_208_924_78;
const H34: f64 = 24.767_225_114_183_86;
const H35: f64 = -6.594_389_125_716_872;

/// The result of one trial step.
struct Trial<const N: usize> {
    y1: [f64; N],
    err: f64,
    /// The two vectors of the continuous extension.
    dense: [[f64; N]; 2],
}

/// An adaptive RODAS4 integrator of dimension N. Allocates nothing.
#[derive(Debug, Clone)]
pub struct Rodas4<const N: usize> {
    pub tol: Tolerance,
    pub h_max: f64,
    t: f64,
    y: [f64; N],
    t_prev: f64,
    y_prev: [f64; N],
    dense: [[f64; N]; 2],
    h: f64,
    /// Running counters.
    pub accepted: u64,
    pub rejected: u64,
    pub evals: u64,
    pub jacobians: u64,
}

impl<const N: usize> Rodas4<N> {
    pub fn new(tol: Tolerance, h_max: f64) -> Self {
        Self {
            tol,
            h_max,
            t: 0.0,
            y: [0.0; N],
            t_prev: 0.0,
            y_prev: [0.0; N],
            dense: [[0.0; N]; 2],
            h: 0.0,
            accepted: 0,
            rejected: 0,
            evals: 0,
            jacobians: 0,
        }
    }

    pub fn t(&self) -> f64 {
        self.t
    }
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }
    pub fn t_prev(&self) -> f64 {
        self.t_prev
    }
    pub fn y_prev(&self) -> &[f64; N] {
        &self.y_prev
    }

    /// Restarts at (t, y), with a conservative first step when none is known.
    pub fn reset(&mut self, t: f64, y: [f64; N]) {
        self.t = t;
        self.y = y;
        self.t_prev = t;
        self.y_prev = y;
        self.dense = [[0.0; N]; 2];
        if self.h.is_nan() || self.h <= 0.0 {
            self.h = (1e-3 * self.tol.rtol.powf(0.25)).min(self.h_max);
        }
    }

    /// Takes one accepted step, not beyond `t_limit`.
    pub fn step<R: StiffRhs<N>>(&mut self, rhs: &R, t_limit: f64) -> Result<(), StepFailure> {
        let jac = rhs.jacobian(&self.y);
        self.jacobians += 1;
        let mut f0 = [0.0; N];
        rhs.eval(&self.y, &mut f0);
        self.evals += 1;
        let mut rejected = 0u32;
        loop {
            let remaining = t_limit - self.t;
            let mut h = self.h.min(self.h_max);
            let last = h >= remaining * (1.0 - 1e-12);
            if last {
                h = remaining;
            }
            if h.is_nan() || h <= f64::EPSILON * 4.0 * self.t.abs().max(1e-300) {
                return Err(StepFailure::StepTooSmall { t: self.t, h });
            }
            let trial = self.attempt(rhs, &jac, &f0, h);
            match trial {
                Some(tr) if tr.err <= 1.0 => {
                    let fac = if tr.err == 0.0 {
                        6.0
                    } else {
                        (0.9 * tr.err.powf(-0.25)).clamp(0.2, 6.0)
                    };
                    let fac = if rejected > 0 { fac.min(1.0) } else { fac };
                    self.t_prev = self.t;
                    self.y_prev = self.y;
                    self.t = if last { t_limit } else { self.t + h };
                    self.y = tr.y1;
                    self.dense = tr.dense;
                    self.accepted += 1;
                    if !last || fac < 1.0 {
                        self.h = h * fac;
                    }
                    return Ok(());
                }
                other => {
                    let fac = match other {
                        Some(tr) if tr.err.is_finite() => {
                            (0.9 * tr.err.powf(-0.25)).clamp(0.2, 1.0)
                        }
                        _ => 0.1,
                    };
                    self.h = h * fac;
                    self.rejected += 1;
                    rejected += 1;
                    if rejected > 200 {
                        return Err(StepFailure::NotFinite { t: self.t });
                    }
                }
            }
        }
    }

    /// The state a single step of size h from the current point reaches
    /// (for locating a crossing to the method's own accuracy).
    pub fn trial_step<R: StiffRhs<N>>(&mut self, rhs: &R, h: f64) -> Option<[f64; N]> {
        let jac = rhs.jacobian(&self.y_prev);
        self.jacobians += 1;
        let mut f0 = [0.0; N];
        rhs.eval(&self.y_prev, &mut f0);
        self.evals += 1;
        let y0 = self.y_prev;
        self.attempt_from(rhs, &jac, &y0, &f0, h).map(|t| t.y1)
    }

    /// The continuous extension of the last accepted step at t.
    pub fn dense(&self, t: f64, out: &mut [f64; N]) {
        let h = self.t - self.t_prev;
        if h == 0.0 {
            *out = self.y;
            return;
        }
        let th = ((t - self.t_prev) / h).clamp(0.0, 1.0);
        let th1 = 1.0 - th;
        for i in 0..N {
            out[i] = th1 * self.y_prev[i]
                + th * (self.y[i] + th1 * (self.dense[0][i] + th * self.dense[1][i]));
        }
    }

    fn attempt<R: StiffRhs<N>>(
        &mut self,
        rhs: &R,
        jac: &[[f64; N]; N],
        f0: &[f64; N],
        h: f64,
    ) -> Option<Trial<N>> {
        let y0 = self.y;
        self.attempt_from(rhs, jac, &y0, f0, h)
    }

    fn attempt_from<R: StiffRhs<N>>(
        &mut self,
        rhs: &R,
        jac: &[[f64; N]; N],
        y0: &[f64; N],
        f0: &[f64; N],
        h: f64,
    ) -> Option<Trial<N>> {
        let mut w = [[0.0; N]; N];
        for i in 0..N {
            for j in 0..N {
                w[i][j] = -jac[i][j];
            }
            w[i][i] += 1.0 / (h * GAMMA);
        }
        let lu = Lu::new(w)?;
        let ih = 1.0 / h;
        let mut k = [[0.0; N]; 6];
        let mut u = [0.0; N];
        let mut fu = [0.0; N];
        let mut rhs_vec = *f0;
        k[0] = lu.solve(&rhs_vec);

        let stage = |a: &[f64], k: &[[f64; N]; 6], u: &mut [f64; N]| {
            for i in 0..N {
                let mut s = y0[i];
                for (j, aj) in a.iter().enumerate() {
                    s += aj * k[j][i];
                }
                u[i] = s;
            }
        };
        let combine = |fu: &[f64; N], c: &[f64], k: &[[f64; N]; 6], out: &mut [f64; N]| {
            for i in 0..N {
                let mut s = fu[i];
                for (j, cj) in c.iter().enumerate() {
                    s += cj * ih * k[j][i];
                }
                out[i] = s;
            }
        };

        stage(&[A21], &k, &mut u);
        rhs.eval(&u, &mut fu);
        combine(&fu, &[C21], &k, &mut rhs_vec);
        k[1] = lu.solve(&rhs_vec);

        stage(&[A31, A32], &k, &mut u);
        rhs.eval(&u, &mut fu);
        combine(&fu, &[C31, C32], &k, &mut rhs_vec);
        k[2] = lu.solve(&rhs_vec);

        stage(&[A41, A42, A43], &k, &mut u);
        rhs.eval(&u, &mut fu);
        combine(&fu, &[C41, C42, C43], &k, &mut rhs_vec);
        k[3] = lu.solve(&rhs_vec);

        stage(&[A51, A52, A53, A54], &k, &mut u);
        rhs.eval(&u, &mut fu);
        combine(&fu, &[C51, C52, C53, C54], &k, &mut rhs_vec);
        k[4] = lu.solve(&rhs_vec);

        // Stiffly accurate: the embedded solution is u + k5, the solution
        // adds k6, and k6 is the error estimate.
        for i in 0..N {
            u[i] += k[4][i];
        }
        rhs.eval(&u, &mut fu);
        combine(&fu, &[C61, C62, C63, C64, C65], &k, &mut rhs_vec);
        k[5] = lu.solve(&rhs_vec);
        self.evals += 5;

        let mut y1 = [0.0; N];
        let mut sum = 0.0;
        for i in 0..N {
            y1[i] = u[i] + k[5][i];
            let sk = self.tol.atol + self.tol.rtol * y0[i].abs().max(y1[i].abs());
            sum += (k[5][i] / sk).powi(2);
        }
        let err = (sum / N as f64).sqrt();
        let mut dense = [[0.0; N]; 2];
        for i in 0..N {
            dense[0][i] =
                H21 * k[0][i] + H22 * k[1][i] + H23 * k[2][i] + H24 * k[3][i] + H25 * k[4][i];
            dense[1][i] =
                H31 * k[0][i] + H32 * k[1][i] + H33 * k[2][i] + H34 * k[3][i] + H35 * k[4][i];
        }
        if !err.is_finite() || y1.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Trial { y1, err, dense })
    }
}

/// LU decomposition with partial pivoting of a small dense matrix.
struct Lu<const N: usize> {
    lu: [[f64; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// None when the matrix is singular to working precision.
    fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for col in 0..N {
            let piv = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
            let pivot = a[piv][col].abs();
            if pivot.is_nan() || pivot == 0.0 {
                return None;
            }
            a.swap(col, piv);
            perm.swap(col, piv);
            for row in col + 1..N {
                let l = a[row][col] / a[col][col];
                a[row][col] = l;
                for j in col + 1..N {
                    a[row][j] -= l * a[col][j];
                }
            }
        }
        Some(Self { lu: a, perm })
    }

    fn solve(&self, b: &[f64; N]) -> [f64; N] {
        let mut x = [0.0; N];
        for i in 0..N {
            let mut s = b[self.perm[i]];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in i + 1..N {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s / self.lu[i][i];
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear test problem: a harmonic oscillator coupled to a very fast
    /// decaying mode (stiffness ratio 1e6).
    struct StiffLinear;

    impl StiffRhs<3> for StiffLinear {
        fn eval(&self, y: &[f64; 3], dy: &mut [f64; 3]) {
            dy[0] = y[1];
            dy[1] = -y[0];
            dy[2] = -1e6 * (y[2] - y[0].sin());
        }
        fn jacobian(&self, y: &[f64; 3]) -> [[f64; 3]; 3] {
            [
                [0.0, 1.0, 0.0],
                [-1.0, 0.0, 0.0],
                [1e6 * y[0].cos(), 0.0, -1e6],
            ]
        }
    }

    fn run(rtol: f64) -> (f64, u64) {
        let mut it = Rodas4::<3>::new(Tolerance::new(rtol), 1.0);
        it.reset(0.0, [0.0, 1.0, 0.0]);
        while it.t() < 10.0 {
            it.step(&StiffLinear, 10.0).unwrap();
        }
        ((it.y()[0] - 10f64.sin()).abs(), it.accepted)
    }

    /// RODAS4 meets the closed form of the oscillator on a stiff problem
    /// with steps far beyond the explicit stability limit (2.8e-6 s), and
    /// its error falls roughly as rtol as the tolerance tightens.
    #[test]
    fn converges_on_a_stiff_problem() {
        let (e1, n1) = run(1e-5);
        let (e2, n2) = run(1e-9);
        assert!(n1 < 2000 && n2 < 20_000, "steps {n1} {n2}");
        assert!(e1 < 1e-3 && e2 < 1e-7 && e2 < e1 * 1e-2, "errors {e1} {e2}");
    }

    /// Fixed steps h and h/2 on the oscillator: the global error drops by
    /// ~2^4, the method's order.
    #[test]
    fn fourth_order_in_fixed_steps() {
        let err = |n: usize| {
            let mut it = Rodas4::<3>::new(Tolerance::new(1.0), 10.0);
            it.reset(0.0, [0.0, 1.0, 0.0]);
            let h = 2.0 / n as f64;
            for _ in 0..n {
                it.h = h;
                let y0 = it.y;
                let y1 = {
                    it.y_prev = y0;
                    it.trial_step(&StiffLinear, h).unwrap()
                };
                it.t += h;
                it.y = y1;
                it.y_prev = y1;
            }
            (it.y()[0] - 2f64.sin()).abs()
        };
        let ratio = err(40) / err(80);
        assert!((12.0..22.0).contains(&ratio), "ratio {ratio}");
    }

    /// The continuous extension matches the closed form inside the steps.
    #[test]
    fn dense_output_is_accurate() {
        let mut it = Rodas4::<3>::new(Tolerance::new(1e-10), 0.1);
        it.reset(0.0, [0.0, 1.0, 0.0]);
        let mut worst: f64 = 0.0;
        while it.t() < 3.0 {
            it.step(&StiffLinear, 3.0).unwrap();
            let mut y = [0.0; 3];
            let t = 0.5 * (it.t_prev() + it.t());
            it.dense(t, &mut y);
            worst = worst.max((y[0] - t.sin()).abs());
        }
        assert!(worst < 1e-8, "dense error {worst}");
    }
}
