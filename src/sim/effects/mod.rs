//! The effects a scene can switch on, each a [`Flow`](super::Flow)
//! composition so that an effect that is off is not in the code that runs.
//!
//! | composition | state | what it adds |
//! |---|---|---|
//! | [`BodyAlone`] | `[x1, x1']` | striker off: m1 x1'' = -k1 x1 - Fr |
//! | [`BodyStriker`] | `[x1, x1', x2, x2']` | Eq. (1) in full |
//! | [`EnergyAudit`] | Eq. (1) + `[W_f, W_d]` | work done by friction and by the dashpot |
//!
//! Variational equations (for monodromy matrices) and impacts plug in at the
//! same seam: a new `Flow` whose `rhs` extends an inner one and whose
//! `on_switch` applies the saltation matrix or the impact law.

mod body;
mod energy;
pub mod variational;

pub use body::{slip_force, BodyAlone, BodyStriker};
pub use energy::EnergyAudit;

use serde::{Deserialize, Serialize};

/// The effects a scene calls for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Effects {
    /// The striker subsystem (m2, k2, c2). Off: the body alone on k1.
    pub striker: bool,
    /// Integrate the work of friction and damping alongside the state.
    pub energy_audit: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            striker: true,
            energy_audit: false,
        }
    }
}
