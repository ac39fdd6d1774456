use serde::{Deserialize, Serialize};

use crate::model::State;

use super::{Method, SimError, Tolerance};

/// A Poincare section {s(x) = normal . x + offset = 0}, crossed in `direction`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Section {
    pub normal: State,
    pub offset: f64,
    /// +1: s goes from <= 0 to > 0; -1: from >= 0 to < 0.
    pub direction: i8,
}

impl Section {
    /// x1' = 0 with x1'' > 0: crossed once per cycle by every orbit of this
    /// system (pure slip cycles around the equilibrium and stick-slip cycles,
    /// whose slip phase takes x1' from -v through 0 and back).
    pub fn body_velocity_rising() -> Self {
        Self {
            normal: [0.0, 1.0, 0.0, 0.0],
            offset: 0.0,
            direction: 1,
        }
    }

    #[inline]
    pub fn value(&self, x: &State) -> f64 {
        let s = self.normal[0] * x[0]
            + self.normal[1] * x[1]
            + self.normal[2] * x[2]
            + self.normal[3] * x[3]
            + self.offset;
        s * f64::from(self.direction)
    }
}

/// How to simulate: accuracy, pair, outputs, guards.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    pub tol: Tolerance,
    pub method: Method,
    /// Output step of the samples (None: no samples, no dense-output cost).
    pub output_dt: Option<f64>,
    /// Optional Poincare section whose crossings are reported as events.
    pub section: Option<Section>,
    /// This many mode switches inside `zeno_span` seconds is chattering.
    pub zeno_count: usize,
    pub zeno_span: f64,
    /// Steps (accepted and rejected) one simulator may take in all (None:
    /// no bound): an analysis bounds its work with it, so that a run the
    /// rate estimate did not foresee stops with
    /// [`SimError::StepBudget`] instead of crawling.
    pub max_steps: Option<u64>,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            tol: Tolerance::default(),
            method: Method::Dp8,
            output_dt: None,
            section: None,
            zeno_count: 64,
            zeno_span: 1e-6,
            max_steps: None,
        }
    }
}

impl SimConfig {
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |name, why: &str| {
            Err(SimError::Setting {
                name,
                why: why.to_string(),
            })
        };
        let Tolerance { rtol, atol } = self.tol;
        if !rtol.is_finite() || !(1e-15..=0.1).contains(&rtol) {
            return bad("rtol", "must lie in [1e-15, 0.1]");
        }
        if !atol.is_finite() || atol <= 0.0 {
            return bad("atol", "must be a positive number");
        }
        if let Some(dt) = self.output_dt {
            if !dt.is_finite() || dt <= 0.0 {
                return bad("dt", "the output step must be a positive number");
            }
        }
        if let Some(s) = self.section {
            if s.normal.iter().chain([&s.offset]).any(|v| !v.is_finite())
                || s.normal.iter().all(|v| *v == 0.0)
                || !(s.direction == 1 || s.direction == -1)
            {
                return bad(
                    "section",
                    "needs a finite non-zero normal and direction +1 or -1",
                );
            }
        }
        if self.max_steps == Some(0) {
            return bad("max_steps", "must be at least 1");
        }
        if self.zeno_count < 2 || self.zeno_span.is_nan() || self.zeno_span <= 0.0 {
            return bad("zeno", "needs a count >= 2 and a positive span");
        }
        Ok(())
    }
}
