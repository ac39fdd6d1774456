//! The drill's design instrument: the figure of merit (delivered power,
//! blow energy, impacts per second) of the attractors at a point, the
//! design map of it over two parameters, the gap study, and the optimum
//! over a box with its margins.

pub(super) mod csv;
pub(super) mod gap_sweep;
pub(super) mod map;
pub(super) mod margins;
pub(super) mod merit;
pub(super) mod optimize;
pub(super) mod optimum;
pub(super) mod plane;
pub(super) mod summary;

pub use csv::{design_csv, design_header, DESIGN_COLUMNS};
pub use gap_sweep::{gap_sweep, grazing_gap, GapPoint, GapSweep};
pub use map::{design_machine, design_rows, validate_design, DesignAxis, DesignCell};
pub use margins::{margins, Limit, Margin};
pub use merit::{merit_at, Merit, MeritClass, MeritStart, WARM_TRANSIENT};
pub use optimize::{maximize, Evaluated, Maximum, SearchOptions};
pub use optimum::{optimize_power, PowerOptimum};
pub use plane::{design_curve_starts, design_plane};
pub use summary::{
    best_cell, class_text, design_marks, BestCell, ClassKey, DesignMarks, DesignPixel,
};
