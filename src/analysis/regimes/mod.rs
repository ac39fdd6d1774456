//! The regime of a parameter point without impacts (the areas I-IV of
//! Fig. 3): the attractor the machine reaches from its stuck start, found
//! by simulation and pinned down by shooting.

pub(super) mod areas;
pub(super) mod stick_watch;

pub use areas::{attractor_orbit_for, classify, cycle_regime};
