//! What the long-run motion is: its Lyapunov spectrum (and lambda1 again
//! from a section's return map), and how it changes
//! along a parameter (bifurcation diagrams with attractor following).

mod basin_tile;
mod basins;
mod diagram;
mod lyapunov;
mod section_coord;
mod section_lyapunov;
mod settle;
mod start_box;
mod windows;

pub use basin_tile::{outcome_line, parse_outcome};
pub use basins::{
    basins, group_outcomes, run_starts, run_states, same_attractor, validate_basins,
    AttractorClass, BasinAttractor, BasinReport, BasinSpec, MATCH_TOL,
};
pub use diagram::{
    diagram, diagram_each, period_of, validate as validate_diagram, ColumnClass, DiagramColumn,
    DiagramSpec, Direction, SectionKind, SectionPoint,
};
pub(crate) use lyapunov::spectrum_from;
pub use lyapunov::{
    lyapunov_spectrum, Exponent, LyapunovSettings, LyapunovSpectrum, RunningEstimate, MIN_QR_STEPS,
    MIN_WINDOW_PERIODS,
};
pub use section_coord::SectionCoord;
pub use section_lyapunov::{
    section_lyapunov, LyapunovMethod, SectionEstimate, SectionLyapunov, SectionName, MIN_RETURNS,
    OFFSET as SECTION_OFFSET,
};
pub use settle::{
    recurrence, settle_start, SettleBudget, Settled, StartOutcome, MAX_PERIOD, RECUR_TOL,
};
pub use start_box::{coord_index, StartBox, COORDS};
pub use windows::two_windows;
