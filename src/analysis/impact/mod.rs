//! The machine with the impact effect on: impacting orbits by shooting on
//! the impact section, the attractor reached with impacts and its regime,
//! and the gap study (what the impacts do as the gap varies).

pub(super) mod attractor;
pub(super) mod branch;
pub(super) mod classify;
pub(super) mod gap_sweep;
pub(super) mod orbit;
pub(super) mod warm;

pub use attractor::{impact_regime, ImpactRegime, MAX_WINDOWS};
pub use branch::{
    continue_impact_orbit, BranchEnd, ImpactBranch, ImpactBranchPoint, ImpactSpecialPoint,
    SpecialKind,
};
pub use classify::{classify_impacting, impact_class};
pub use gap_sweep::{gap_sweep, grazing_gap, GapPoint, GapSweep};
pub use orbit::{find_impact_orbit, ImpactOrbit};
