//! Runtime choice of the composition a scene asks for.

use crate::model::{Params, State};

use super::effects::{BodyAlone, BodyStriker, Effects, EnergyAudit, ImpactTally, Impacting};
use super::{Mode, Observer, SimConfig, SimError, Simulator, Stats};

/// A simulator of whichever composition the effects select.
#[derive(Clone)]
pub enum SceneSimulator {
    Body(Box<Simulator<BodyAlone, 2>>),
    Full(Box<Simulator<BodyStriker, 4>>),
    Audit(Box<Simulator<EnergyAudit, 6>>),
    Impact(Box<Simulator<Impacting, 4>>),
    ImpactAudit(Box<Simulator<EnergyAudit<Impacting>, 6>>),
}

macro_rules! each {
    ($s:expr, $i:ident => $e:expr) => {
        match $s {
            SceneSimulator::Body($i) => $e,
            SceneSimulator::Full($i) => $e,
            SceneSimulator::Audit($i) => $e,
            SceneSimulator::Impact($i) => $e,
            SceneSimulator::ImpactAudit($i) => $e,
        }
    };
}

impl SceneSimulator {
    pub fn new(p: Params, effects: Effects, x0: State, cfg: SimConfig) -> Result<Self, SimError> {
        effects.validate()?;
        Ok(
            match (effects.striker, effects.energy_audit, effects.impact) {
                (false, _, _) => Self::Body(Box::new(Simulator::new(BodyAlone::new(p), x0, cfg)?)),
                (true, false, None) => {
                    Self::Full(Box::new(Simulator::new(BodyStriker::new(p), x0, cfg)?))
                }
                (true, true, None) => {
                    Self::Audit(Box::new(Simulator::new(EnergyAudit::new(p), x0, cfg)?))
                }
                (true, false, Some(law)) => {
                    Self::Impact(Box::new(Simulator::new(Impacting::new(p, law), x0, cfg)?))
                }
                (true, true, Some(law)) => Self::ImpactAudit(Box::new(Simulator::new(
                    EnergyAudit::wrap(Impacting::new(p, law)),
                    x0,
                    cfg,
                )?)),
            },
        )
    }

    /// The effects this composition has.
    pub fn effects(&self) -> Effects {
        let (striker, energy_audit) = match self {
            Self::Body(_) => (false, false),
            Self::Full(_) | Self::Impact(_) => (true, false),
            Self::Audit(_) | Self::ImpactAudit(_) => (true, true),
        };
        Effects {
            striker,
            energy_audit,
            impact: self.impacting().map(Impacting::law),
        }
    }

    /// The impact effect, when it is on.
    fn impacting(&self) -> Option<&Impacting> {
        match self {
            Self::Impact(s) => Some(s.flow()),
            Self::ImpactAudit(s) => Some(s.flow().inner()),
            _ => None,
        }
    }

    /// What the impacts did so far, when the effect is on.
    pub fn impact_tally(&self) -> Option<ImpactTally> {
        self.impacting().map(Impacting::tally)
    }

    /// Whether striker and body are held in contact now.
    pub fn in_contact(&self) -> bool {
        self.impacting().is_some_and(Impacting::in_contact)
    }

    /// Dimension of the integrated state.
    pub fn dim(&self) -> usize {
        match self {
            Self::Body(_) => 2,
            Self::Full(_) | Self::Impact(_) => 4,
            Self::Audit(_) | Self::ImpactAudit(_) => 6,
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
    /// Evaluations of the effects' event functions (0 without impacts).
    pub fn effect_guard_evals(&self) -> u64 {
        each!(self, s => s.effect_guard_evals())
    }
    /// Work of friction and of the dashpot, when the energy audit is on.
    pub fn work(&self) -> Option<(f64, f64)> {
        let y = match self {
            Self::Audit(s) => s.full_state(),
            Self::ImpactAudit(s) => s.full_state(),
            _ => return None,
        };
        Some((y[4], y[5]))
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
