//! Runtime choice of the composition a scene asks for.

use crate::model::{Params, State};

use super::effects::{BodyAlone, BodyStriker, Effects, EnergyAudit};
use super::{Mode, Observer, SimConfig, SimError, Simulator, Stats};

/// A simulator of whichever composition the effects select.
#[derive(Clone)]
pub enum SceneSimulator {
    Body(Box<Simulator<BodyAlone, 2>>),
    Full(Box<Simulator<BodyStriker, 4>>),
    Audit(Box<Simulator<EnergyAudit, 6>>),
}

macro_rules! each {
    ($s:expr, $i:ident => $e:expr) => {
        match $s {
            SceneSimulator::Body($i) => $e,
            SceneSimulator::Full($i) => $e,
            SceneSimulator::Audit($i) => $e,
        }
    };
}

impl SceneSimulator {
    pub fn new(p: Params, effects: Effects, x0: State, cfg: SimConfig) -> Result<Self, SimError> {
        Ok(match (effects.striker, effects.energy_audit) {
            (false, _) => Self::Body(Box::new(Simulator::new(BodyAlone::new(p), x0, cfg)?)),
            (true, false) => Self::Full(Box::new(Simulator::new(BodyStriker::new(p), x0, cfg)?)),
            (true, true) => Self::Audit(Box::new(Simulator::new(EnergyAudit::new(p), x0, cfg)?)),
        })
    }

    /// The effects this composition has.
    pub fn effects(&self) -> Effects {
        match self {
            Self::Body(_) => Effects {
                striker: false,
                energy_audit: false,
            },
            Self::Full(_) => Effects {
                striker: true,
                energy_audit: false,
            },
            Self::Audit(_) => Effects {
                striker: true,
                energy_audit: true,
            },
        }
    }

    /// Dimension of the integrated state.
    pub fn dim(&self) -> usize {
        match self {
            Self::Body(_) => 2,
            Self::Full(_) => 4,
            Self::Audit(_) => 6,
        }
    }

    pub fn t(&self) -> f64 {
        each!(self, s => s.t())
    }
    pub fn state(&self) -> State {
        each!(self, s => s.state())
    }
    pub fn mode(&self) -> Mode {
        each!(self, s => s.mode())
    }
    pub fn params(&self) -> &Params {
        each!(self, s => s.params())
    }
    pub fn config(&self) -> &SimConfig {
        each!(self, s => s.config())
    }
    pub fn stats(&self) -> Stats {
        each!(self, s => s.stats())
    }
    /// Work of friction and of the dashpot, when the energy audit is on.
    pub fn work(&self) -> Option<(f64, f64)> {
        match self {
            Self::Audit(s) => {
                let y = s.full_state();
                Some((y[4], y[5]))
            }
            _ => None,
        }
    }
    pub fn set_params(&mut self, p: Params) -> Result<(), SimError> {
        each!(self, s => s.set_params(p))
    }
    pub fn set_config(&mut self, cfg: SimConfig) -> Result<(), SimError> {
        each!(self, s => s.set_config(cfg))
    }
    pub fn reset(&mut self, t: f64, x: State) -> Result<(), SimError> {
        each!(self, s => s.reset(t, x))
    }
    pub fn advance(&mut self, duration: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        each!(self, s => s.advance(duration, obs))
    }
    pub fn advance_to(&mut self, t_end: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        each!(self, s => s.advance_to(t_end, obs))
    }
    pub fn friction(&self, mode: Mode, x: &State) -> f64 {
        each!(self, s => s.friction(mode, x))
    }
}
