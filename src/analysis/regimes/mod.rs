//! The regime of a parameter point without impacts (the areas I-IV of
//! Fig. 3): the attractor the machine reaches from its stuck start, found
//! by simulation and pinned down by shooting, or warm-started from a
//! neighbour's cycle.

pub(super) mod areas;
pub(super) mod stick_watch;
pub(super) mod warm;

pub use areas::{attractor_orbit_for, cycle_regime};
