//! What a parameter point's long run is, one folder for every answer: the
//! entry point (`point`: [`classify`], cold or warm-started), the areas
//! I-IV of Fig. 3 without impacts (`areas`, `warm`: the
//! attractor reached from the stuck start, found by simulation and pinned
//! down by shooting, or warm-started from a neighbour's cycle), the
//! impacting regimes (`impacting`, `impacting_warm`), and the orbit a
//! branch starts from (`branch_start`, the same decision for the CLI and
//! the app).

pub(super) mod areas;
mod branch_start;
pub(super) mod impacting;
pub(super) mod impacting_warm;
pub(super) mod point;
pub(super) mod warm;

pub use areas::{attractor_orbit_for, cycle_regime};
pub use branch_start::{branch_start, BranchStart};
pub use impacting::{classify_impacting, impact_class};
pub use point::classify;
