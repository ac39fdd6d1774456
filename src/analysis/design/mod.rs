//! The drill's design instrument: the figure of merit (delivered power,
//! blow energy, impacts per second) of the attractors at a point, the
//! design map of it over two parameters, and the gap study.

pub(super) mod csv;
pub(super) mod gap_sweep;
pub(super) mod map;
pub(super) mod merit;

pub use csv::{design_csv, design_header, DESIGN_COLUMNS};
pub use gap_sweep::{gap_sweep, grazing_gap, GapPoint, GapSweep};
pub use map::{design_machine, design_rows, validate_design, DesignAxis, DesignCell};
pub use merit::{merit_at, Merit, MeritClass, MeritStart, WARM_TRANSIENT};
