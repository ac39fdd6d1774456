//! Sampled runs of the full model (body and striker) for the studies.

use serde::Serialize;

use crate::model::{ImpactLaw, Params, State};
use crate::sim::effects::{EffectEvent, Effects, ImpactEvent};
use crate::sim::{
    default_initial_state, Event, EventKind, Observer, Sample, SceneSimulator, Section, SimConfig,
    Tolerance,
};

use super::super::AnalysisError;

/// How long and how finely the studies simulate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunSpec {
    /// Simulated and discarded before recording (s).
    pub transient: f64,
    /// Recorded time (s).
    pub window: f64,
    /// Sample step (s).
    pub dt: f64,
    /// Relative tolerance of the integration.
    pub rtol: f64,
    /// The impacts of the striker on the body (None: no impacts), as the
    /// scene's effects have them.
    pub impact: Option<ImpactLaw>,
}

/// The transient of the studies without impacts (s): the paper's cases
/// settle within a few seconds away from the Hopf curve.
pub const TRANSIENT: f64 = 20.0;

/// The least transient with impacts (s). Impacting motions settle more
/// slowly: at the impact-regime scene (v 1, mu 0.3, gap 30 mm) the largest
/// multiplier is 0.92 per 0.63 s period, an e-fold every 8 s, so 20 s
/// leave a tenth of the start's offset, where 100 s leave 3e-6 of it.
pub const IMPACT_TRANSIENT: f64 = 100.0;

impl Default for RunSpec {
    /// [`TRANSIENT`], then 10 s recorded at 1 kHz: a spectral resolution
    /// of 0.1 Hz against fundamentals of 4 to 8 Hz; no impacts.
    fn default() -> Self {
        Self {
            transient: TRANSIENT,
            window: 10.0,
            dt: 1e-3,
            rtol: 1e-8,
            impact: None,
        }
    }
}

/// The effects the studies simulate with: the striker, and the impacts
/// if any (the energy audit adds nothing a study reads).
pub fn effects_of(impact: Option<ImpactLaw>) -> Effects {
    Effects {
        impact,
        ..Effects::default()
    }
}

/// The default transient for these impacts ([`TRANSIENT`], or
/// [`IMPACT_TRANSIENT`] with impacts).
pub fn transient_for(impact: Option<&ImpactLaw>) -> f64 {
    if impact.is_some() {
        IMPACT_TRANSIENT
    } else {
        TRANSIENT
    }
}

impl RunSpec {
    /// The same run with these impacts; with impacts the transient is at
    /// least [`IMPACT_TRANSIENT`].
    pub fn with_impact(self, impact: Option<ImpactLaw>) -> Self {
        Self {
            transient: self.transient.max(transient_for(impact.as_ref())),
            impact,
            ..self
        }
    }

    pub fn validate(&self) -> Result<(), AnalysisError> {
        let bad = |name, why: &str| {
            Err(AnalysisError::Setting {
                name,
                why: why.into(),
            })
        };
        if !(self.transient.is_finite() && self.transient >= 0.0 && self.transient <= 1e4) {
            return bad("transient", "must lie in [0, 1e4] s");
        }
        if !(self.window.is_finite() && self.window > 0.0 && self.window <= 1e4) {
            return bad("window", "must lie in (0, 1e4] s");
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", "must be a positive number");
        }
        if self.window / self.dt > 2e7 {
            return bad("dt", "window / dt asks for more than 2e7 samples");
        }
        if self.window / self.dt < 64.0 {
            return bad("dt", "window / dt gives fewer than 64 samples");
        }
        if let Some(law) = &self.impact {
            law.validate()?;
        }
        Ok(())
    }
}

/// A recorded stretch of the motion.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    pub dt: f64,
    pub t: Vec<f64>,
    pub x: Vec<State>,
    /// Crossings of x1' = 0 rising (one per cycle of the body).
    pub sections: Vec<(f64, State)>,
    /// Times of the stick events recorded (one per stick-slip cycle).
    pub stick_times: Vec<f64>,
    /// Times of the impacts recorded (none without the impact effect).
    pub impact_times: Vec<f64>,
}

impl Trace {
    /// One state component as a signal (0: x1, 1: x1', 2: x2, 3: x2').
    pub fn component(&self, i: usize) -> Vec<f64> {
        self.x.iter().map(|x| x[i]).collect()
    }
}

impl Observer for Trace {
    fn sample(&mut self, s: &Sample) {
        self.t.push(s.t);
        self.x.push(s.x);
    }
    fn event(&mut self, e: &Event) {
        match e.kind {
            EventKind::Section => self.sections.push((e.t, e.x)),
            EventKind::Stick => self.stick_times.push(e.t),
            EventKind::Effect(EffectEvent::Impact(ImpactEvent::Impact { .. })) => {
                self.impact_times.push(e.t)
            }
            _ => {}
        }
    }
}

/// Simulates from `x0` with the effects of `spec` (the same simulator
/// stack the app and `simulate` run), discards `spec.transient` seconds
/// and records `spec.window` seconds of samples and events.
pub fn record(p: &Params, x0: State, spec: &RunSpec) -> Result<Trace, AnalysisError> {
    spec.validate()?;
    let quiet = SimConfig {
        tol: Tolerance::new(spec.rtol),
        ..SimConfig::default()
    };
    let mut sim = SceneSimulator::new(*p, effects_of(spec.impact), x0, quiet)?;
    sim.advance_to(spec.transient, &mut ())?;
    sim.set_config(SimConfig {
        output_dt: Some(spec.dt),
        section: Some(Section::body_velocity_rising()),
        ..quiet
    })?;
    let mut trace = Trace {
        dt: spec.dt,
        ..Trace::default()
    };
    sim.advance_to(spec.transient + spec.window, &mut trace)?;
    Ok(trace)
}

/// [`record`] from the machine's start: stuck to the belt at rest position.
pub fn record_from_start(p: &Params, spec: &RunSpec) -> Result<Trace, AnalysisError> {
    p.validate()?;
    record(p, default_initial_state(p.v), spec)
}
