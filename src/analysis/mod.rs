//! Bifurcation analysis of the paper's Sections 5 and 6 and the impacting
//! machine, one folder per job, each using only the ones listed before it
//! (`scripts/check-layers.sh` keeps them free of cycles):
//!
//! * `error`, `job` (the [`JobContext`] every long computation runs in:
//!   its stop request and progress), `options`, `types`, `stick_watch`;
//! * `equilibria`: the equilibrium and the Hopf curve;
//! * `continuation`: the one engine (a `Problem`, the predictor-corrector
//!   and its step control), the one one-parameter driver with its special
//!   points bisected and PD branch switching, the one [`Branch`] type, and
//!   two-parameter curve tracing;
//! * `orbits`: shooting with saltation-corrected monodromy matrices, the
//!   smooth slip cycle, and the cycle problems the engine solves;
//! * `attractors`: a start run to its attractor, orbit diagrams with
//!   attractor following, the Lyapunov spectrum, basins;
//! * `impact`: impacting orbits by shooting, their branch problem and
//!   period-doubling switches, the attractor reached with impacts;
//! * `classify`: what a point's long run is ([`classify`]: the areas I-IV,
//!   the impacting regimes, warm starts) and the orbit a branch starts
//!   from ([`branch_start`]);
//! * `curves`: H, GS, SS and GI of Fig. 3; `impact_curves`: the impacting
//!   orbits' fold, PD, NS and grazing curves in any plane of two
//!   parameters;
//! * `maps`: regime maps (plain, adaptive, coexisting), the Fig. 3 labels,
//!   the map's Lyapunov exponents; `cell_rules`: what a written cell can
//!   hold (for `map merge`);
//! * [`studies`]: the Section 5 traces and the Section 6 studies behind
//!   one `Study` trait (with the stable-equilibrium guard);
//! * `design`: the design map, its best cell, boundaries and labels, the
//!   gap sweep and the optimiser.
//!
//! It decides and never draws: the PNGs are `crate::figures`', a layer
//! above. No GUI dependency; the CLI and the app ask the same functions
//! (the app calls [`classify`], [`fig3_curves`], [`regime_map`] and
//! [`hopf_mu`] live). Other modules use the re-exports below, the folders'
//! own paths only for `studies`.

mod attractors;
mod cell_rules;
mod classify;
mod continuation;
mod curves;
mod design;
mod equilibria;
mod error;
mod evidence;
mod impact;
mod impact_curves;
mod job;
mod maps;
mod options;
mod orbits;
mod stick_watch;
pub mod studies;
mod types;

pub use attractors::{
    basins, coord_index, group_outcomes, outcome_line, parse_outcome, recurrence, run_starts,
    run_states, same_attractor, settle_start, validate_basins, AttractorClass, BasinAttractor,
    BasinReport, BasinSpec, SettleBudget, Settled, StartBox, StartOutcome, COORDS, MATCH_TOL,
    MAX_PERIOD, RECUR_TOL,
};
pub use attractors::{
    diagram, diagram_each, lyapunov_spectrum, period_of, validate_diagram, ColumnClass,
    DiagramColumn, DiagramSpec, Direction, Exponent, LyapunovSettings, LyapunovSpectrum,
    RunningEstimate, SectionCoord, SectionKind, SectionPoint,
};
pub use attractors::{
    section_lyapunov, LyapunovMethod, SectionEstimate, SectionLyapunov, SectionName, MIN_QR_STEPS,
    MIN_RETURNS, MIN_WINDOW_PERIODS, SECTION_OFFSET,
};
pub use cell_rules::{check_cell, CellFault};
pub use classify::{
    attractor_orbit_for, branch_start, classify, classify_impacting, cycle_regime, impact_class,
    BranchStart,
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
    contact_held_eigenvalues, equilibrium, hopf_mu, hopf_point, Criticality, Equilibrium,
    HopfCurve, HopfPoint,
};
pub use error::{step_budget_text, AnalysisError, STIFF_BUDGET_RATE};
pub use evidence::{
    aperiodic_verdict, Aperiodic, AperiodicVerdict, Approach, Evidence, LongRun, SectionFill,
    TwoWindows, WindowEstimate,
};
pub use impact::{
    continue_impact_orbit, find_impact_orbit, impact_regime, ImpactOrbit, ImpactRegime, MAX_WINDOWS,
};
pub use impact::{switch_at_doublings, SwitchedBranch};
pub use impact_curves::{
    curve_set, impact_curve_details, impact_curves, plane_impact_curves, CurvePlane, CurveWindow,
    ImpactCurve, PlaneStart,
};
pub use job::JobContext;
pub use maps::{
    cell_basin_spec, coexisting_cells, fig3_labels_on, grid_value, grid_values, map_csv,
    map_header, map_lambda1, map_lyapunov_settings, refined_map, refined_map_levels, regime_map,
    regime_map_rows, MapCell, MapClass, MapExtent, MapLevel, MapResult, MapStrategy, FIG3_LABELS,
    MAP_EVIDENCE_COLUMNS, MAX_MAP_CELLS,
};
pub use options::AnalysisOptions;
pub use orbits::{continue_slip_cycle, find_orbit, slip_cycle, PeriodicOrbit, SlipCycle};
pub use types::{Classification, Curve, CurveKind, Regime};
