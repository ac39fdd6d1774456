//! The effects a scene can switch on, each a [`Flow`](super::Flow)
//! composition so that an effect that is off is not in the code that runs.
//!
//! | composition | state | what it adds |
//! |---|---|---|
//! | [`BodyAlone`] | `[x1, x1']` | striker off: m1 x1'' = -k1 x1 - Fr |
//! | [`BodyStriker`] | `[x1, x1', x2, x2']` | Eq. (1) in full |
//! | [`EnergyAudit`] | Eq. (1) + `[W_f, W_d]` | work done by friction and by the dashpot |
//! | [`Impacting`] | `[x1, x1', x2, x2']` | the striker hits the body across a gap |
//! | [`EnergyAudit<Impacting>`] | impacts + `[W_f, W_d]` | both |
//!
//! An effect plugs in as a `Flow` that wraps an inner one: its `rhs`
//! extends the inner field, its `on_switch` transforms its part of the
//! state at friction switches (the saltation matrix of
//! [`variational`]), and its own event functions and jump maps
//! (`guard`, `jump`, `settle`) bring new events (the impact law).

mod body;
mod energy;
mod impact;
mod impact_variational;
pub mod variational;

pub use body::{slip_force, BodyAlone, BodyStriker};
pub use energy::EnergyAudit;
pub use impact::{ImpactLaw, ImpactTally, Impacting, CHATTER};
pub use impact_variational::ImpactVariational;

use serde::{Deserialize, Serialize};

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
