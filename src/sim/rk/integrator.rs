//! The adaptive stepping loop around a pair: one accepted step per call, so
//! that the event-driven simulator can inspect each step before going on.

use super::{Pair, Rhs, Tolerance};

/// Outcome of [`Integrator::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// A step from `t0` to the integrator's current time was accepted.
    Accepted { t0: f64, rejected: u32 },
}

/// Why a step could not be taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepFailure {
    /// The step size fell below the resolution of t.
    StepTooSmall { t: f64, h: f64 },
    /// The state or its derivative became NaN or infinite.
    NotFinite { t: f64 },
}

/// An adaptive integrator of dimension N with pair P.
///
/// Holds the current point, the previous accepted point (for dense output)
/// and the next step-size proposal. Allocates nothing after construction.
#[derive(Clone)]
pub struct Integrator<const N: usize, P: Pair<N>> {
    pair: P,
    pub tol: Tolerance,
    /// Largest step allowed.
    pub h_max: f64,
    t: f64,
    y: [f64; N],
    f: [f64; N],
    t_prev: f64,
    y_prev: [f64; N],
    f_prev: [f64; N],
    h: f64,
    err_old: f64,
    dense_ready: bool,
    /// Running counters.
    pub accepted: u64,
    pub rejected: u64,
    pub evals: u64,
    pub dense_preparations: u64,
}

impl<const N: usize, P: Pair<N>> Integrator<N, P> {
    pub fn new(tol: Tolerance, h_max: f64) -> Self {
        Self {
            pair: P::default(),
            tol,
            h_max,
            t: 0.0,
            y: [0.0; N],
            f: [0.0; N],
            t_prev: 0.0,
            y_prev: [0.0; N],
            f_prev: [0.0; N],
            h: 0.0,
            err_old: 1e-4,
            dense_ready: false,
            accepted: 0,
            rejected: 0,
            evals: 0,
            dense_preparations: 0,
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

    /// Derivative at the current point.
    pub fn f(&self) -> &[f64; N] {
        &self.f
    }

    /// Derivative at the start of the last accepted step.
    pub fn f_prev(&self) -> &[f64; N] {
        &self.f_prev
    }

    /// Restarts at (t, y): evaluates f there, keeps the step-size proposal
    /// (or makes an initial guess when there is none).
    pub fn reset<R: Rhs<N>>(&mut self, rhs: &mut R, t: f64, y: [f64; N]) {
        self.t = t;
        self.y = y;
        self.t_prev = t;
        self.y_prev = y;
        rhs.eval(t, &self.y, &mut self.f);
        self.f_prev = self.f;
        self.evals += 1;
        self.dense_ready = false;
        if self.h.is_nan() || self.h <= 0.0 {
            self.h = self.initial_step(rhs);
        }
    }

    /// Forgets the step-size history (after a parameter change).
    pub fn forget_step_size(&mut self) {
        self.h = 0.0;
        self.err_old = 1e-4;
    }

    /// Hairer's initial step guess from ||y|| / ||f|| and one Euler step.
    fn initial_step<R: Rhs<N>>(&mut self, rhs: &mut R) -> f64 {
        let tol = self.tol;
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            let sk = tol.atol + tol.rtol * self.y[i].abs();
            d0 += (self.y[i] / sk).powi(2);
            d1 += (self.f[i] / sk).powi(2);
        }
        let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.h_max);
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = self.y[i] + h0 * self.f[i];
        }
        let mut f1 = [0.0; N];
        rhs.eval(self.t + h0, &y1, &mut f1);
        self.evals += 1;
        let mut d2 = 0.0;
        for i in 0..N {
            let sk = tol.atol + tol.rtol * self.y[i].abs();
            d2 += ((f1[i] - self.f[i]) / sk).powi(2);
        }
        let d2 = (d2 / N as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(P::ERROR_EXPONENT.max(0.125))
        };
        (100.0 * h0).min(h1).min(self.h_max)
    }

    /// Takes one accepted step, not beyond `t_limit`.
    pub fn step<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t_limit: f64,
    ) -> Result<StepOutcome, StepFailure> {
        let mut rejected = 0u32;
        let mut y1 = [0.0; N];
        loop {
            let remaining = t_limit - self.t;
            let mut h = self.h.min(self.h_max);
            // Land exactly on t_limit rather than leave a sliver behind.
            let last = h >= remaining * (1.0 - 1e-12);
            if last {
                h = remaining;
            }
            if h.is_nan() || h <= f64::EPSILON * 4.0 * self.t.abs().max(1e-300) {
                return Err(StepFailure::StepTooSmall { t: self.t, h });
            }
            let (err, evals) = self
                .pair
                .attempt(rhs, self.t, &self.y, &self.f, h, &self.tol, &mut y1);
            self.evals += evals;
            if !err.is_finite() {
                if y1.iter().any(|v| !v.is_finite()) && h < 1e-300 {
                    return Err(StepFailure::NotFinite { t: self.t });
                }
                // Treat as a huge error: shrink hard and retry.
                self.rejected += 1;
                rejected += 1;
                self.h = h * 0.1;
                if rejected > 200 {
                    return Err(StepFailure::NotFinite { t: self.t });
                }
                continue;
            }
            if err <= 1.0 {
                let fac = if err == 0.0 {
                    10.0
                } else {
                    0.9 * err.powf(-P::ERROR_EXPONENT) * self.err_old.powf(P::PI_BETA)
                };
                let fac = fac.clamp(0.2, 10.0);
                let fac = if rejected > 0 { fac.min(1.0) } else { fac };
                self.err_old = err.max(1e-4);
                self.t_prev = self.t;
                self.y_prev = self.y;
                self.f_prev = self.f;
                let t1 = if last { t_limit } else { self.t + h };
                let mut f1 = [0.0; N];
                self.evals += self.pair.end_derivative(rhs, t1, &y1, &mut f1);
                self.t = t1;
                self.y = y1;
                self.f = f1;
                self.dense_ready = false;
                self.accepted += 1;
                // Keep the proposal of a full step when the step was cut to land.
                if !last || fac < 1.0 {
                    self.h = h * fac;
                }
                return Ok(StepOutcome::Accepted {
                    t0: self.t_prev,
                    rejected,
                });
            }
            let fac = (0.9 * err.powf(-P::ERROR_EXPONENT)).clamp(0.2, 1.0);
            self.h = h * fac;
            self.rejected += 1;
            rejected += 1;
        }
    }

    /// Dense output of the last accepted step at time t in [t_prev, t].
    pub fn dense<R: Rhs<N>>(&mut self, rhs: &mut R, t: f64, out: &mut [f64; N]) {
        let h = self.t - self.t_prev;
        if h == 0.0 {
            *out = self.y;
            return;
        }
        if !self.dense_ready {
            self.evals += self.pair.prepare_dense(
                rhs,
                self.t_prev,
                &self.y_prev,
                &self.f_prev,
                &self.y,
                &self.f,
                h,
            );
            self.dense_preparations += 1;
            self.dense_ready = true;
        }
        let theta = ((t - self.t_prev) / h).clamp(0.0, 1.0);
        if theta == 1.0 {
            *out = self.y;
        } else if theta == 0.0 {
            *out = self.y_prev;
        } else {
            self.pair.dense(theta, out);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Dp5, Dp8};
    use super::*;

    fn oscillator(_: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }

    fn run<P: Pair<2>>(rtol: f64) -> (f64, u64) {
        let mut rhs = oscillator;
        let mut it = Integrator::<2, P>::new(Tolerance::new(rtol), 1.0);
        it.reset(&mut rhs, 0.0, [1.0, 0.0]);
        while it.t() < 10.0 {
            it.step(&mut rhs, 10.0).unwrap();
        }
        ((it.y()[0] - 10f64.cos()).abs(), it.accepted)
    }

    /// Both pairs meet a harmonic oscillator's closed form, better as rtol tightens.
    #[test]
    fn harmonic_oscillator_converges() {
        for (e1, e2) in [
            (run::<Dp5<2>>(1e-6), run::<Dp5<2>>(1e-9)),
            (run::<Dp8<2>>(1e-6), run::<Dp8<2>>(1e-11)),
        ] {
            assert!(e1.0 < 1e-4 && e2.0 < 1e-7, "{e1:?} {e2:?}");
            assert!(e2.0 < e1.0);
        }
    }

    /// Dense output agrees with the closed form inside steps, to the pair's accuracy.
    #[test]
    fn dense_output_matches_closed_form() {
        fn check<P: Pair<2>>(tol: f64, bound: f64) {
            let mut rhs = oscillator;
            let mut it = Integrator::<2, P>::new(Tolerance::new(tol), 0.5);
            it.reset(&mut rhs, 0.0, [1.0, 0.0]);
            let mut worst: f64 = 0.0;
            while it.t() < 5.0 {
                it.step(&mut rhs, 5.0).unwrap();
                for j in 1..8 {
                    let t = it.t_prev() + (it.t() - it.t_prev()) * j as f64 / 8.0;
                    let mut y = [0.0; 2];
                    it.dense(&mut rhs, t, &mut y);
                    worst = worst
                        .max((y[0] - t.cos()).abs())
                        .max((y[1] + t.sin()).abs());
                }
            }
            assert!(worst < bound, "dense error {worst}");
        }
        check::<Dp5<2>>(1e-10, 1e-7);
        check::<Dp8<2>>(1e-12, 1e-10);
    }
}
