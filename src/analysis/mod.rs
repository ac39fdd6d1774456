//! Bifurcation analysis of the paper's Section 5: equilibria and the Hopf
//! curve, periodic orbits by shooting (with saltation-corrected monodromy
//! matrices), continuation of the grazing-sliding (GS) and switching-sliding
//! (SS) curves, the regime classification of Fig. 3 and regime maps (brute
//! force, adaptive, warm-started).
//!
//! No GUI dependency; the app calls [`classify`], [`fig3_curves`],
//! [`regime_map`] and [`hopf_mu`] live.

mod adaptive_map;
mod attractors;
mod classify;
mod continuation;
mod curves;
mod equilibrium;
mod error;
pub mod figure;
mod grazing_impact;
mod hopf;
mod impact;
mod impact_attractor;
mod impact_classify;
mod map;
mod options;
mod shooting;
mod smooth;
mod stick_watch;
pub mod studies;
mod types;

pub use adaptive_map::{refined_map, refined_map_levels, MapLevel, MapResult, MapStrategy};
pub use attractors::{
    diagram, lyapunov_spectrum, period_of, validate_diagram, DiagramColumn, DiagramSpec, Direction,
    Exponent, LyapunovSettings, LyapunovSpectrum, RunningEstimate, SectionKind, SectionPoint,
};
pub use classify::{attractor_orbit_for, classify, cycle_regime};
pub use continuation::{continue_cycles, BranchPoint, SpecialPoint};
pub use curves::{fig3_curves, gi_curve, gs_curve, gs_mu, ss_curve, CURVE_TOL};
pub use equilibrium::{equilibrium, Equilibrium};
pub use error::AnalysisError;
pub use hopf::{hopf_mu, hopf_point, Criticality, HopfPoint};
pub use impact::{find_impact_orbit, gap_sweep, grazing_gap, GapPoint, GapSweep, ImpactOrbit};
pub use impact_attractor::{impact_regime, ImpactRegime, MAX_WINDOWS};
pub use impact_classify::{classify_impacting, impact_class};
pub use map::{
    map_csv, map_header, regime_map, regime_map_rows, MapCell, MapClass, MapExtent, Progress,
    MAX_MAP_CELLS,
};
pub use options::{AnalysisOptions, Cancel};
pub use shooting::{find_orbit, PeriodicOrbit};
pub use smooth::{slip_cycle, SlipCycle};
pub use types::{Classification, Curve, CurveKind, Regime};
