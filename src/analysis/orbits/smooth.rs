//! Cycles of the smooth slip+ field, extended past y = 0.
//!
//! A pure-slip cycle of the Filippov system is a cycle of this field that
//! stays in y > 0. Continuing it through the grazing point (min y = 0) needs
//! the field on both sides, so the grazing-sliding curve is computed here:
//! min y is a smooth function of (v, mu) for this field, while the Filippov
//! cycle changes its segment sequence there.

use nalgebra::{Matrix3, Vector3};
use num_complex::Complex64;

use crate::model::{Params, State};
use crate::sim::effects::variational::{phi_of, Variational};
use crate::sim::rk::{Dp8, Integrator, StepFailure};
use crate::sim::{Flow, Mode, Tolerance};

use super::shooting::{damped_newton_update, fast_period};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// A cycle of the extended slip+ field.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipCycle {
    /// Point on the section x1' = 0 (rising).
    pub x0: State,
    pub period: f64,
    /// Minimum of y = x1' + v over the cycle (negative: not a Filippov cycle).
    pub min_y: f64,
    /// Eigenvalues of the return map's Jacobian.
    pub map_multipliers: Vec<Complex64>,
}

pub(crate) struct SmoothReturn {
    pub x: State,
    pub t: f64,
    pub jac: Matrix3<f64>,
    pub min_x1dot: f64,
    /// d(min x1')/d(x1, x2, x2') at the start: row x1' of Phi at the minimum
    /// (x1'' = 0 there, so the minimum's time shift does not enter).
    pub min_grad: [f64; 3],
}

pub(crate) fn smooth_return(
    p: &Params,
    x: State,
    rtol: f64,
    t_guess: f64,
) -> Result<SmoothReturn, AnalysisError> {
    let flow = Variational::new(*p);
    let mut rhs = |_t: f64, y: &[f64; 20], dy: &mut [f64; 20]| flow.rhs(Mode::SlipPos, y, dy);
    let mut int: Integrator<20, Dp8<20>> =
        Integrator::new(Tolerance::new(rtol), fast_period(p) / 10.0);
    int.reset(&mut rhs, 0.0, flow.lift(&x));
    let skip = 0.1 * fast_period(p);
    let t_max = 20.0 * t_guess.max(fast_period(p)) + 10.0;
    let mut min_x1dot = f64::INFINITY;
    let mut min_grad = [0.0; 3];
    let mut out = [0.0; 20];
    loop {
        int.step(&mut rhs, t_max).map_err(|e| match e {
            StepFailure::StepTooSmall { t, h } => crate::sim::SimError::StepTooSmall { t, h },
            StepFailure::NotFinite { t } => crate::sim::SimError::NotFinite { t },
        })?;
        let (t0, t1) = (int.t_prev(), int.t());
        let (a0, a1) = (int.f_prev()[1], int.f()[1]);
        min_x1dot = min_x1dot.min(int.y()[1]);
        if a0 < 0.0 && a1 >= 0.0 {
            // x1' has its minimum inside this step: golden-section search.
            let (mut lo, mut hi) = (t0, t1);
            let g = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..60 {
                let m1 = hi - g * (hi - lo);
                let m2 = lo + g * (hi - lo);
                int.dense(&mut rhs, m1, &mut out);
                let f1 = out[1];
                int.dense(&mut rhs, m2, &mut out);
                if f1 < out[1] {
                    hi = m2;
                } else {
                    lo = m1;
                }
                if hi - lo < 1e-13 * (1.0 + t1) {
                    break;
                }
            }
            int.dense(&mut rhs, 0.5 * (lo + hi), &mut out);
            if out[1] < min_x1dot {
                min_x1dot = out[1];
                let phi = phi_of(&out);
                min_grad = [phi[(1, 0)], phi[(1, 2)], phi[(1, 3)]];
            }
        }
        let (s0, s1) = (int.y_prev()[1], int.y()[1]);
        if t1 > skip && s0 < 0.0 && s1 >= 0.0 {
            // The section: bisection on the dense output.
            let below = |t: f64| {
                int.dense(&mut rhs, t, &mut out);
                out[1] < 0.0
            };
            let (_, hi) = crate::sim::roots::bisect(below, t0, t1, 200, 4.0 * f64::EPSILON);
            int.dense(&mut rhs, hi, &mut out);
            let xs = flow.mechanical(&out);
            let phi = phi_of(&out);
            let f = flow.field(Mode::SlipPos, &xs);
            const IDX: [usize; 3] = [0, 2, 3];
            let jac = Matrix3::from_fn(|i, j| {
                let (r, c) = (IDX[i], IDX[j]);
                phi[(r, c)] - f[r] * phi[(1, c)] / f[1]
            });
            return Ok(SmoothReturn {
                x: xs,
                t: hi,
                jac,
                min_x1dot,
                min_grad,
            });
        }
        if t1 >= t_max {
            return Err(AnalysisError::NotFound(
                "the slip cycle does not return to the section".into(),
            ));
        }
    }
}

/// Finds the cycle of the extended slip+ field near `start` by Newton on the return map.
pub fn slip_cycle(
    p: &Params,
    start: State,
    t_guess: f64,
    opts: &AnalysisOptions,
) -> Result<SlipCycle, AnalysisError> {
    p.validate()?;
    let mut x = [start[0], 0.0, start[2], start[3]];
    let mut t_guess = t_guess;
    for _ in 0..opts.newton_max {
        let r = smooth_return(p, x, opts.rtol, t_guess)?;
        t_guess = r.t;
        let res = Vector3::new(r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3]);
        let scale = 1e-3 + x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        if r.jac.iter().any(|v| !v.is_finite()) {
            break;
        }
        let delta = (r.jac - Matrix3::identity())
            .lu()
            .solve(&(-res))
            .ok_or_else(|| AnalysisError::NoConvergence {
                what: "slip-cycle shooting",
                why: "singular Newton matrix".into(),
            })?;
        if res.amax() < opts.newton_tol * scale.max(1.0) || delta.amax() < 1e-12 * scale {
            let mut mm: Vec<Complex64> = r.jac.complex_eigenvalues().iter().copied().collect();
            super::shooting::sort_by_modulus(&mut mm);
            return Ok(SlipCycle {
                x0: x,
                period: r.t,
                min_y: r.min_x1dot + p.v,
                map_multipliers: mm,
            });
        }
        damped_newton_update(&mut x, &delta, scale);
        if x.iter().any(|v| !v.is_finite()) {
            break;
        }
    }
    Err(AnalysisError::NoConvergence {
        what: "slip-cycle shooting",
        why: "no fixed point of the return map".into(),
    })
}
