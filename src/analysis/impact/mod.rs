//! The machine with the impact effect on: impacting orbits by shooting on
//! the impact section, their branches (the problem the continuation
//! driver follows) and period-doubling switches, the attractor reached
//! with impacts and its regime (the gap study is the design part's).

pub(super) mod attractor;
pub(super) mod branch;
mod branch_start;
mod branch_switch;
pub(super) mod classify;
pub(super) mod orbit;
pub(super) mod warm;

pub use attractor::{impact_regime, ImpactRegime, MAX_WINDOWS};
pub use branch::continue_impact_orbit;
pub use branch_start::{branch_start, BranchStart};
pub use branch_switch::{switch_at_doublings, SwitchedBranch};
pub use classify::{classify_impacting, impact_class};
pub use orbit::{find_impact_orbit, ImpactOrbit};
