//! The continuation problems of the cycles without impacts (the engine is
//! [`crate::analysis::continuation`]): z holds the orbit's section point
//! (x1, x2, x2') and one or two parameters.
//!
//! * [`CycleProblem`]: limit cycles in one parameter, orbit block of DF
//!   from the saltation-corrected monodromy; followed by the one-parameter
//!   driver (its branch points recorded in `cycle_branch`);
//! * GS (two parameters): slip cycles of the extended slip+ field with the
//!   defining condition min y = 0 added;
//! * SS (two parameters): stick-slip cycles with F_s = mu m1 g added at the
//!   first arrival on y = 0.

use nalgebra::{DMatrix, DVector};

use crate::model::{ParamName, Params, State};

use super::shooting::{map_jacobian, return_map};
use super::smooth::smooth_return;
use crate::analysis::continuation::{section_jacobian, Problem};
use crate::analysis::AnalysisError;

/// `p` with `param` set to `lambda`, validated (v, beta and gamma must
/// stay positive).
fn params_in(param: ParamName, p: &Params, lambda: f64) -> Result<Params, AnalysisError> {
    if matches!(param, ParamName::Beta | ParamName::Gamma) && !(lambda.is_finite() && lambda > 0.0)
    {
        return Err(AnalysisError::NotFound(format!(
            "{} must stay positive",
            param.name()
        )));
    }
    let q = param.with(p, lambda);
    params_at(&q, q.v, q.mu)
}

fn params_at(p: &Params, v: f64, mu: f64) -> Result<Params, AnalysisError> {
    let q = Params { v, mu, ..*p };
    q.validate()?;
    if v <= 0.0 {
        return Err(AnalysisError::NotFound("v must stay positive".into()));
    }
    Ok(q)
}

fn section_state(z: &DVector<f64>) -> State {
    [z[0], 0.0, z[1], z[2]]
}

/// Limit cycles of the Filippov system in one parameter: z = (x1, x2, x2', lambda).
pub struct CycleProblem {
    pub p: Params,
    pub param: ParamName,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
    /// The parameter value and the error of the last failed return map
    /// (why the corrector gave up, where the branch ends early).
    pub last_failure: std::cell::RefCell<Option<(f64, String)>>,
}

impl CycleProblem {
    fn params(&self, lambda: f64) -> Result<Params, AnalysisError> {
        params_in(self.param, &self.p, lambda)
    }
    fn residual(
        &self,
        z: &DVector<f64>,
        lambda: f64,
    ) -> Result<(State, super::shooting::Return, Params), AnalysisError> {
        let r = self.params(lambda).and_then(|q| {
            let r = return_map(&q, section_state(z), self.rtol, self.t_guess.get())?;
            Ok((section_state(z), r, q))
        });
        if let Err(e) = &r {
            self.last_failure.replace(Some((lambda, e.to_string())));
        }
        r
    }
}

/// The scales of z = (x1, x2, x2', lambda) for the cycle through `x` on
/// the section, lambda's given.
pub(crate) fn cycle_scales(x: &State, lambda: f64) -> DVector<f64> {
    let scale_x = x[0].abs().max(x[2].abs()).max(1e-4);
    DVector::from_vec(vec![scale_x, scale_x, x[3].abs().max(1e-3), lambda])
}

impl CycleProblem {
    /// The cycles of `p` in `param`, the first return expected near `period`.
    pub(crate) fn new(p: &Params, param: ParamName, rtol: f64, period: f64) -> Self {
        CycleProblem {
            p: *p,
            param,
            rtol,
            t_guess: std::cell::Cell::new(period),
            last_failure: Default::default(),
        }
    }
    /// The parameters at lambda, validated.
    pub(crate) fn params_at(&self, lambda: f64) -> Result<Params, AnalysisError> {
        self.params(lambda)
    }
    /// The cycle's parameters and its return map at z (a branch's record).
    pub(crate) fn returned(
        &self,
        z: &DVector<f64>,
    ) -> Result<(Params, super::shooting::Return), AnalysisError> {
        let (_, r, q) = self.residual(z, z[3])?;
        Ok((q, r))
    }
}

/// The section state of z = (x1, x2, x2', lambda) (x1' = 0).
pub(crate) fn cycle_section(z: &DVector<f64>) -> State {
    section_state(z)
}

impl Problem for CycleProblem {
    fn dim(&self) -> usize {
        4
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (x, r, q) = self.residual(z, z[3])?;
        self.t_guess.set(r.t);
        let f = DVector::from_vec(vec![r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3]]);
        let dp = map_jacobian(&q, &r);
        let mut j = DMatrix::zeros(3, 4);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] = dp[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
        }
        let h = 1e-6 * z[3].abs().max(1e-3);
        let (_, rh, _) = self.residual(z, z[3] + h)?;
        let fh = [rh.x[0] - x[0], rh.x[2] - x[2], rh.x[3] - x[3]];
        for a in 0..3 {
            j[(a, 3)] = (fh[a] - f[a]) / h;
        }
        Ok((f, j))
    }
}

/// GS: z = (x1, x2, x2', v, mu); F = (P(x) - x, min y / v) for the extended slip+ field.
pub(crate) struct GsProblem {
    pub p: Params,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
}

impl GsProblem {
    fn f(
        &self,
        z: &DVector<f64>,
    ) -> Result<(DVector<f64>, super::smooth::SmoothReturn), AnalysisError> {
        let q = params_at(&self.p, z[3], z[4])?;
        let x = section_state(z);
        let r = smooth_return(&q, x, self.rtol, self.t_guess.get())?;
        let f = DVector::from_vec(vec![
            r.x[0] - x[0],
            r.x[2] - x[2],
            r.x[3] - x[3],
            (r.min_x1dot + q.v) / q.v,
        ]);
        Ok((f, r))
    }
}

impl Problem for GsProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, r) = self.f(z)?;
        self.t_guess.set(r.t);
        let mut j = DMatrix::zeros(4, 5);
        for a in 0..3 {
            for b in 0..3 {
                j[(a, b)] = r.jac[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
            j[(3, a)] = r.min_grad[a] / z[3];
        }
        for c in 3..5 {
            let h = 1e-6 * z[c].abs().max(1e-3);
            let mut zh = z.clone();
            zh[c] += h;
            let (fh, _) = self.f(&zh)?;
            for a in 0..4 {
                j[(a, c)] = (fh[a] - f[a]) / h;
            }
        }
        Ok((f, j))
    }
}

/// SS: z = (x1, x2, x2', v, mu); F = (P(x) - x, F_s / (mu m1 g) - 1 at the
/// first arrival on y = 0) for the Filippov cycle.
pub(crate) struct SsProblem {
    pub p: Params,
    pub rtol: f64,
    pub t_guess: std::cell::Cell<f64>,
}

impl SsProblem {
    fn f(
        &self,
        z: &DVector<f64>,
    ) -> Result<(DVector<f64>, super::shooting::Return, Params), AnalysisError> {
        let q = params_at(&self.p, z[3], z[4])?;
        let x = section_state(z);
        let r = return_map(&q, x, self.rtol, self.t_guess.get())?;
        let td = r
            .touchdown
            .ok_or_else(|| AnalysisError::NotFound("the cycle does not reach y = 0".into()))?;
        let g = crate::model::spring_force(&q, &td) / q.static_friction() - 1.0;
        let f = DVector::from_vec(vec![r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3], g]);
        Ok((f, r, q))
    }
}

impl Problem for SsProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, r, q) = self.f(z)?;
        self.t_guess.set(r.t);
        let dp = map_jacobian(&q, &r);
        let j = section_jacobian(&dp, &f, z, |_, zh| Ok(self.f(zh)?.0))?;
        Ok((f, j))
    }
}
