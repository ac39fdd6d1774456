//! The effects a scene can switch on, each a layer: a [`Flow`](super::Flow)
//! that wraps an inner one, so that an effect that is off is not in the
//! code that runs.
//!
//! | layer | state | what it adds |
//! |---|---|---|
//! | [`BodyAlone`] | `[x1, x1']` | striker off: m1 x1'' = -k1 x1 - Fr |
//! | [`BodyStriker`] | `[x1, x1', x2, x2']` | Eq. (1) in full (the base of every other layer) |
//! | [`Impacting`] | `[x1, x1', x2, x2']` | the striker hits the body across a gap |
//! | [`EnergyAudit`] | inner + `[W_f, W_d]` | work done by friction and by the dashpot |
//! | [`Variational`] | inner + Phi (16) | the first variational equations (monodromy, Lyapunov) |
//!
//! # How to add an effect
//!
//! A new effect is one file or folder here plus one line where a scene
//! names it:
//!
//! 1. Write the layer: a struct holding its inner flow and implementing
//!    [`Flow`](super::Flow). Its `rhs` extends or replaces the inner field;
//!    `on_switch` transforms its part of the state at friction switches;
//!    its own event functions and jump maps (`guard_count`, `guard`,
//!    `guard_slope`, `jump`, `settle`, `constrain`, `start`) bring its
//!    events; `report` writes what it observed into [`EffectReport`].
//! 2. If its jumps change the mechanical state, implement
//!    [`Linearised`](variational::Linearised) (its Jacobian and the
//!    saltation matrices of its jumps): [`Variational`] and the Lyapunov
//!    and shooting code then work through it unchanged.
//! 3. Its events are its own enum (as [`ImpactEvent`]), carried by the
//!    driver as [`EventKind::Effect`](super::EventKind::Effect) through a
//!    variant of [`EffectEvent`].
//! 4. Name it in [`Effects`] (the scene file's `[effects]` table) and stack
//!    it in [`SceneSimulator`](super::SceneSimulator)'s builder
//!    (`sim/scene_sim.rs`).
//!
//! The physics each layer evaluates (forces, the friction branches, the
//! Jacobian) is the model's ([`crate::model::Field`]), written once.

mod augment;
mod body;
mod energy;
mod impact;
pub mod variational;

pub use body::{slip_force, BodyAlone, BodyStriker};
pub use energy::EnergyAudit;
pub use impact::{ImpactEvent, ImpactLaw, ImpactReport, ImpactTally, Impacting, CHATTER};
pub use variational::{Linearised, Variational};

use serde::{Deserialize, Serialize};

/// The events the effect layers declare, one variant per layer with events
/// of its own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum EffectEvent {
    Impact(ImpactEvent),
}

impl EffectEvent {
    pub fn name(self) -> &'static str {
        match self {
            EffectEvent::Impact(e) => e.name(),
        }
    }
}

/// What the layers of a running stack report about themselves: each layer
/// fills its own field (see [`Flow::report`](super::Flow::report)).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EffectReport {
    /// The impact layer's law, tally and contact.
    pub impact: Option<ImpactReport>,
    /// The energy audit: the work of friction and of the dashpot (J).
    pub work: Option<(f64, f64)>,
}

/// The effects a scene calls for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Effects {
    /// The striker subsystem (m2, k2, c2). Off: the body alone on k1.
    pub striker: bool,
    /// Integrate the work of friction and damping alongside the state.
    pub energy_audit: bool,
    /// Impacts of the striker on the body across a gap (needs the striker).
    pub impact: Option<ImpactLaw>,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            striker: true,
            energy_audit: false,
            impact: None,
        }
    }
}

impl Effects {
    /// Checks the combination and the impact law.
    pub fn validate(&self) -> Result<(), crate::sim::SimError> {
        if let Some(law) = self.impact {
            if !self.striker {
                return Err(crate::sim::SimError::Setting {
                    name: "impact",
                    why: "impacts need the striker (effects.striker = true)".into(),
                });
            }
            law.validate()?;
        }
        Ok(())
    }
}
