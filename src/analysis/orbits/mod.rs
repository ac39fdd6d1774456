//! Periodic orbits without impacts: shooting on the Filippov flow (with
//! saltation-corrected monodromy matrices), shooting on the smooth slip+
//! field (the slip cycle), and pseudo-arclength continuation of both.

pub(super) mod continuation;
pub(super) mod shooting;
pub(super) mod smooth;

pub use continuation::{continue_branch, continue_cycles, BranchPoint, SpecialPoint};
pub use shooting::{find_orbit, PeriodicOrbit};
pub use smooth::{slip_cycle, SlipCycle};
