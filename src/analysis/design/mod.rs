//! The drill's design instrument: the figure of merit (delivered power,
//! blow energy, impacts per second) of the attractors at a point, the gap
//! study built on it, and the optimum over a box with its margins.

pub(super) mod gap_sweep;
pub(super) mod margins;
pub(super) mod merit;
pub(super) mod optimize;
pub(super) mod optimum;

pub use gap_sweep::{gap_sweep, grazing_gap, GapPoint, GapSweep};
pub use margins::{margins, Limit, Margin};
pub use merit::{merit_at, Merit, MeritClass, MeritStart, WARM_TRANSIENT};
pub use optimize::{maximize, Evaluated, Maximum, SearchOptions};
pub use optimum::{optimize_power, PowerOptimum};
