//! Bifurcation analysis of the paper's Sections 5 and 6, one folder per job,
//! each using only the ones listed before it: `equilibria` (equilibrium,
//! Hopf curve), `orbits` (shooting with saltation-corrected monodromy
//! matrices, the smooth slip cycle, continuation), `regimes` (the areas
//! I-IV from the stuck start), `curves` (H, GS, SS, GI of Fig. 3),
//! `impact` (impacting orbits and regimes, the gap study), `maps` (the
//! regime of a point, regime maps), [`studies`] (Section 6) and [`figures`]
//! (every PNG and the palette entry of each kind). `scripts/check-layers.sh`
//! keeps them free of cycles.
//!
//! No GUI dependency; the app calls [`classify`], [`fig3_curves`],
//! [`regime_map`] and [`hopf_mu`] live. Other modules use the re-exports
//! below, the folders' own paths only for `figures` and `studies`.

mod attractors;
mod continuation;
mod curves;
mod design;
mod equilibria;
mod error;
pub mod figures;
mod impact;
mod impact_curves;
mod job;
mod maps;
mod options;
mod orbits;
mod regimes;
pub mod studies;
mod types;

pub use attractors::{
    basins, coord_index, group_outcomes, outcome_line, parse_outcome, recurrence, run_starts,
    run_states, same_attractor, settle, validate_basins, AttractorClass, BasinAttractor,
    BasinReport, BasinSpec, SettleBudget, Settled, StartBox, StartOutcome, COORDS, MATCH_TOL,
    MAX_PERIOD, RECUR_TOL,
};
pub use attractors::{
    diagram, diagram_each, lyapunov_spectrum, period_of, validate_diagram, ColumnClass,
    DiagramColumn, DiagramSpec, Direction, Exponent, LyapunovSettings, LyapunovSpectrum,
    RunningEstimate, SectionCoord, SectionKind, SectionPoint,
};
pub use continuation::{
    Branch, BranchEnd, BranchPoint, Measure as BranchMeasure, SpecialKind, SpecialPoint, CURVE_TOL,
    MAX_BRANCH_STEPS,
};
pub use curves::{fig3_curves, gi_curve, gs_curve, gs_mu, ss_curve};
pub use design::{
    best_cell, class_text, design_curve_starts, design_marks, design_plane, BestCell, ClassKey,
    DesignMarks, DesignPixel,
};
pub use design::{
    design_csv, design_header, design_machine, design_rows, gap_sweep, grazing_gap, margins,
    maximize, merit_at, optimize_power, validate_design, DesignAxis, DesignCell, Evaluated,
    GapPoint, GapSweep, Limit, Margin, Maximum, Merit, MeritClass, MeritStart, PowerOptimum,
    SearchOptions, DESIGN_COLUMNS, WARM_TRANSIENT,
};
pub use equilibria::{
    equilibrium, hopf_mu, hopf_point, Criticality, Equilibrium, HopfCurve, HopfPoint,
};
pub use error::{step_budget_text, AnalysisError, STIFF_BUDGET_RATE};
pub use impact::{
    branch_start, classify_impacting, continue_impact_orbit, find_impact_orbit, impact_class,
    impact_regime, BranchStart, ImpactOrbit, ImpactRegime, MAX_WINDOWS,
};
pub use impact::{switch_at_doublings, SwitchedBranch};
pub use impact_curves::{
    curve_set, impact_curve_details, impact_curves, plane_impact_curves, CurvePlane, CurveWindow,
    ImpactCurve, PlaneStart,
};
pub use job::JobContext;
pub use maps::{
    cell_basin_spec, classify, coexisting_cells, fig3_labels_on, grid_value, grid_values, map_csv,
    map_header, map_lambda1, map_lyapunov_settings, refined_map, refined_map_levels, regime_map,
    regime_map_rows, MapCell, MapClass, MapExtent, MapLevel, MapResult, MapStrategy, FIG3_LABELS,
    MAX_MAP_CELLS,
};
pub use options::AnalysisOptions;
pub use orbits::{continue_slip_cycle, find_orbit, slip_cycle, PeriodicOrbit, SlipCycle};
pub use regimes::{attractor_orbit_for, cycle_regime};
pub use types::{Classification, Curve, CurveKind, Regime};
