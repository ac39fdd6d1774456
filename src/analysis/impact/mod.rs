//! The machine with the impact effect on: impacting orbits by shooting on
//! the impact section, the attractor reached with impacts and its regime
//! (the gap study is the design part's).

pub(super) mod attractor;
pub(super) mod branch;
pub(super) mod classify;
pub(super) mod orbit;

pub use attractor::{impact_regime, ImpactRegime, MAX_WINDOWS};
pub use branch::{
    continue_impact_orbit, BranchEnd, ImpactBranch, ImpactBranchPoint, ImpactSpecialPoint,
    SpecialKind,
};
pub use classify::{classify_impacting, impact_class};
pub use orbit::{find_impact_orbit, ImpactOrbit};
