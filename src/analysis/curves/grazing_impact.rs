//! The grazing-impact (GI) condition in (v, mu): the non-impacting cycle's
//! largest x2 - x1 equals the gap delta, so impacts begin there.
//!
//! The augmented shooting system is the one of the SS curve with another
//! defining condition: z = (x1, x2, x2', v, mu) on the section x1' = 0
//! rising of the Filippov cycle (no impacts), and
//!
//! ```text
//! F(z) = (P(x) - x, (max_t (x2 - x1) - delta) / delta),
//! ```
//!
//! the maximum taken over one period at the section x2' - x1' = 0 falling
//! (located to the integration tolerance; an error dt in its time changes
//! the maximum only by O(dt^2)). The orbit block of DF is the saltation-
//! corrected monodromy; the last row and the parameter columns are finite
//! differences.

use std::cell::Cell;

use nalgebra::{DMatrix, DVector};

use crate::model::{Params, State};
use crate::sim::effects::BodyStriker;
use crate::sim::{EventKind, EventLog, Section, SimConfig, Simulator, Tolerance};

use crate::analysis::continuation::{section_jacobian, Problem};
use crate::analysis::orbits::shooting::{map_jacobian, return_map, Return};
use crate::analysis::AnalysisError;

/// The largest x2 - x1 on the non-impacting trajectory from x over `span`
/// seconds: the maxima are the section x2' - x1' = 0 falling.
pub(crate) fn max_gap(q: &Params, x: State, span: f64, rtol: f64) -> Result<f64, AnalysisError> {
    let cfg = SimConfig {
        tol: Tolerance::new(rtol),
        section: Some(Section {
            normal: [0.0, -1.0, 0.0, 1.0],
            offset: 0.0,
            direction: -1,
        }),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(BodyStriker::new(*q), x, cfg)?;
    let mut log = EventLog::default();
    sim.advance_to(span, &mut log)?;
    log.events
        .iter()
        .filter(|e| e.kind == EventKind::Section)
        .map(|e| e.x[2] - e.x[0])
        .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))))
        .ok_or_else(|| AnalysisError::NotFound("no maximum of x2 - x1 on the cycle".into()))
}

/// Whether a shooting result x0 is the equilibrium itself (shooting can
/// land on it where the attractor is the equilibrium): no cycle there.
pub(crate) fn on_equilibrium(x0: &State, eq: &crate::analysis::Equilibrium) -> bool {
    (x0[0] - eq.x[0]).abs() < 1e-6 * eq.x[0].abs().max(1e-6)
}

/// GI: z = (x1, x2, x2', v, mu); F = (P(x) - x, max (x2 - x1) / delta - 1).
pub(crate) struct GiProblem {
    pub p: Params,
    pub gap: f64,
    pub rtol: f64,
    pub t_guess: Cell<f64>,
}

fn section_state(z: &DVector<f64>) -> State {
    [z[0], 0.0, z[1], z[2]]
}

impl GiProblem {
    fn params(&self, z: &DVector<f64>) -> Result<Params, AnalysisError> {
        let q = Params {
            v: z[3],
            mu: z[4],
            ..self.p
        };
        q.validate()?;
        if q.v <= 0.0 {
            return Err(AnalysisError::NotFound("v must stay positive".into()));
        }
        Ok(q)
    }

    /// The condition's value at z, integrated over `span`.
    fn condition(&self, z: &DVector<f64>, span: f64) -> Result<f64, AnalysisError> {
        let q = self.params(z)?;
        Ok(max_gap(&q, section_state(z), span, self.rtol)? / self.gap - 1.0)
    }

    fn f(&self, z: &DVector<f64>) -> Result<(DVector<f64>, Return, Params), AnalysisError> {
        let q = self.params(z)?;
        let x = section_state(z);
        let r = return_map(&q, x, self.rtol, self.t_guess.get())?;
        let g = self.condition(z, r.t)?;
        let f = DVector::from_vec(vec![r.x[0] - x[0], r.x[2] - x[2], r.x[3] - x[3], g]);
        Ok((f, r, q))
    }
}

impl Problem for GiProblem {
    fn dim(&self) -> usize {
        5
    }
    fn eval(&self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), AnalysisError> {
        let (f, r, q) = self.f(z)?;
        let t = r.t;
        self.t_guess.set(t);
        let dp = map_jacobian(&q, &r);
        // The orbit columns move only the condition, over the same span.
        let j = section_jacobian(&dp, &f, z, |c, zh| {
            if c < 3 {
                let mut fh = f.clone();
                fh[3] = self.condition(zh, t)?;
                Ok(fh)
            } else {
                Ok(self.f(zh)?.0)
            }
        })?;
        Ok((f, j))
    }
}
