//! Periodic orbits without impacts: shooting on the Filippov flow (with
//! saltation-corrected monodromy matrices), shooting on the smooth slip+
//! field (the slip cycle), and their continuation problems (cycles in one
//! parameter, GS and SS in two) with the branch record of a cycle.

pub(super) mod cycle_branch;
pub(super) mod problems;
pub(super) mod shooting;
pub(super) mod smooth;

pub(crate) use cycle_branch::continue_cycle;
pub use cycle_branch::continue_slip_cycle;
pub use shooting::{find_orbit, PeriodicOrbit};
pub use smooth::{slip_cycle, SlipCycle};
