//! The machine with the impact effect on: impacting orbits by shooting on
//! the impact section, their branches (the problem the continuation
//! driver follows) and period-doubling switches, and the attractor
//! reached with impacts (its name on a map is `classify`'s, the gap
//! study the design part's).

pub(super) mod attractor;
pub(super) mod branch;
mod branch_switch;
pub(super) mod orbit;
pub(super) mod orbit_search;

pub use attractor::{impact_regime, ImpactRegime, MAX_WINDOWS};
pub use branch::continue_impact_orbit;
pub use branch_switch::{switch_at_doublings, SwitchedBranch};
pub use orbit::{find_impact_orbit, ImpactOrbit};
pub use orbit_search::MAX_ORBIT_IMPACTS;
