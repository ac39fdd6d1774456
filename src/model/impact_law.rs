//! The impact law of the striker-body contact (the paper's Section 2
//! machine): physics, so it lives with the other parameters; the impact
//! layer (`sim::effects::Impacting`) applies it.

use serde::{Deserialize, Serialize};

use super::ModelError;

/// The gap and the coefficient of restitution of the striker-body contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpactLaw {
    /// delta >= 0 (m): x2 - x1 at contact.
    pub gap: f64,
    /// r in [0, 1]: w+ = -r w-.
    pub restitution: f64,
}

impl ImpactLaw {
    pub fn validate(&self) -> Result<(), ModelError> {
        if !(self.gap.is_finite() && self.gap >= 0.0) {
            return Err(ModelError::Setting {
                name: "gap",
                why: format!("must be a finite number >= 0 (m), got {}", self.gap),
            });
        }
        if !(self.restitution.is_finite() && (0.0..=1.0).contains(&self.restitution)) {
            return Err(ModelError::Setting {
                name: "restitution",
                why: format!("must lie in [0, 1], got {}", self.restitution),
            });
        }
        Ok(())
    }
}
