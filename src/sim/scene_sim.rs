//! The simulator a scene asks for, built by stacking the layers its
//! effects name.
//!
//! Each stack is a concrete `Simulator<F, N>` (so the stepping loop is
//! monomorphised and an absent layer is not in the code that runs), held
//! behind one object-safe trait so the choice is made at run time. A new
//! layer is one more step in [`build`]; nothing here grows per combination.

use crate::model::{Params, State};

use super::effects::{
    BodyAlone, BodyStriker, EffectReport, Effects, EnergyAudit, ImpactTally, Impacting,
};
use super::{Flow, Mode, Observer, SimConfig, SimError, Simulator, Stats};

/// What a running stack answers, whatever its layers.
trait Stack: Send {
    fn t(&self) -> f64;
    fn state(&self) -> State;
    fn mode(&self) -> Mode;
    fn params(&self) -> &Params;
    fn config(&self) -> &SimConfig;
    fn stats(&self) -> Stats;
    fn effect_guard_evals(&self) -> u64;
    fn dim(&self) -> usize;
    fn report(&self) -> EffectReport;
    fn set_params(&mut self, p: Params) -> Result<(), SimError>;
    fn set_config(&mut self, cfg: SimConfig) -> Result<(), SimError>;
    fn reset(&mut self, t: f64, x: State) -> Result<(), SimError>;
    fn advance(&mut self, duration: f64, obs: &mut dyn Observer) -> Result<(), SimError>;
    fn advance_to(&mut self, t_end: f64, obs: &mut dyn Observer) -> Result<(), SimError>;
    fn friction(&self, mode: Mode, x: &State) -> f64;
    fn boxed_clone(&self) -> Box<dyn Stack>;
}

impl<F: Flow<N> + 'static, const N: usize> Stack for Simulator<F, N> {
    fn t(&self) -> f64 {
        Simulator::t(self)
    }
    fn state(&self) -> State {
        Simulator::state(self)
    }
    fn mode(&self) -> Mode {
        Simulator::mode(self)
    }
    fn params(&self) -> &Params {
        Simulator::params(self)
    }
    fn config(&self) -> &SimConfig {
        Simulator::config(self)
    }
    fn stats(&self) -> Stats {
        Simulator::stats(self)
    }
    fn effect_guard_evals(&self) -> u64 {
        Simulator::effect_guard_evals(self)
    }
    fn dim(&self) -> usize {
        N
    }
    fn report(&self) -> EffectReport {
        let mut r = EffectReport::default();
        self.flow().report(self.full_state(), &mut r);
        r
    }
    fn set_params(&mut self, p: Params) -> Result<(), SimError> {
        Simulator::set_params(self, p)
    }
    fn set_config(&mut self, cfg: SimConfig) -> Result<(), SimError> {
        Simulator::set_config(self, cfg)
    }
    fn reset(&mut self, t: f64, x: State) -> Result<(), SimError> {
        Simulator::reset(self, t, x)
    }
    fn advance(&mut self, duration: f64, mut obs: &mut dyn Observer) -> Result<(), SimError> {
        Simulator::advance(self, duration, &mut obs)
    }
    fn advance_to(&mut self, t_end: f64, mut obs: &mut dyn Observer) -> Result<(), SimError> {
        Simulator::advance_to(self, t_end, &mut obs)
    }
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        Simulator::friction(self, mode, x)
    }
    fn boxed_clone(&self) -> Box<dyn Stack> {
        Box::new(self.clone())
    }
}

/// The stack of layers the effects ask for, from the body up.
fn build(
    p: Params,
    effects: Effects,
    x0: State,
    cfg: SimConfig,
) -> Result<Box<dyn Stack>, SimError> {
    if !effects.striker {
        return boxed(BodyAlone::new(p), x0, cfg);
    }
    match effects.impact {
        Some(law) => audited(Impacting::new(p, law), effects, x0, cfg),
        None => audited(BodyStriker::new(p), effects, x0, cfg),
    }
}

/// The energy audit on top of a mechanical stack, when asked for.
fn audited<F: Flow<4> + 'static>(
    inner: F,
    effects: Effects,
    x0: State,
    cfg: SimConfig,
) -> Result<Box<dyn Stack>, SimError> {
    if effects.energy_audit {
        boxed(EnergyAudit::wrap(inner), x0, cfg)
    } else {
        boxed(inner, x0, cfg)
    }
}

fn boxed<F: Flow<N> + 'static, const N: usize>(
    flow: F,
    x0: State,
    cfg: SimConfig,
) -> Result<Box<dyn Stack>, SimError> {
    Ok(Box::new(Simulator::new(flow, x0, cfg)?))
}

/// A simulator of whichever stack of layers the effects select.
pub struct SceneSimulator {
    effects: Effects,
    sim: Box<dyn Stack>,
}

impl Clone for SceneSimulator {
    fn clone(&self) -> Self {
        Self {
            effects: self.effects,
            sim: self.sim.boxed_clone(),
        }
    }
}

impl SceneSimulator {
    pub fn new(p: Params, effects: Effects, x0: State, cfg: SimConfig) -> Result<Self, SimError> {
        effects.validate()?;
        Ok(Self {
            effects,
            sim: build(p, effects, x0, cfg)?,
        })
    }

    /// The effects this stack has.
    pub fn effects(&self) -> Effects {
        self.effects
    }

    /// What the layers report about themselves now.
    pub fn report(&self) -> EffectReport {
        self.sim.report()
    }

    /// What the impacts did so far, when the effect is on.
    pub fn impact_tally(&self) -> Option<ImpactTally> {
        self.report().impact.map(|r| r.tally)
    }

    /// Whether striker and body are held in contact now.
    pub fn in_contact(&self) -> bool {
        self.report().impact.is_some_and(|r| r.in_contact)
    }

    /// Work of friction and of the dashpot, when the energy audit is on.
    pub fn work(&self) -> Option<(f64, f64)> {
        self.report().work
    }

    /// Dimension of the integrated state.
    pub fn dim(&self) -> usize {
        self.sim.dim()
    }

    pub fn t(&self) -> f64 {
        self.sim.t()
    }
    pub fn state(&self) -> State {
        self.sim.state()
    }
    pub fn mode(&self) -> Mode {
        self.sim.mode()
    }
    pub fn params(&self) -> &Params {
        self.sim.params()
    }
    pub fn config(&self) -> &SimConfig {
        self.sim.config()
    }
    pub fn stats(&self) -> Stats {
        self.sim.stats()
    }
    /// Evaluations of the effects' event functions (0 without impacts).
    pub fn effect_guard_evals(&self) -> u64 {
        self.sim.effect_guard_evals()
    }
    pub fn set_params(&mut self, p: Params) -> Result<(), SimError> {
        self.sim.set_params(p)
    }
    pub fn set_config(&mut self, cfg: SimConfig) -> Result<(), SimError> {
        self.sim.set_config(cfg)
    }
    pub fn reset(&mut self, t: f64, x: State) -> Result<(), SimError> {
        self.sim.reset(t, x)
    }
    pub fn advance(&mut self, duration: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        self.sim.advance(duration, obs)
    }
    pub fn advance_to(&mut self, t_end: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        self.sim.advance_to(t_end, obs)
    }
    pub fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.sim.friction(mode, x)
    }
}
