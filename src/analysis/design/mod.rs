//! The drill's design instrument: the figure of merit (delivered power,
//! blow energy, impacts per second) of the attractors at a point, and the
//! gap study built on it.

pub(super) mod gap_sweep;
pub(super) mod merit;

pub use gap_sweep::{gap_sweep, grazing_gap, GapPoint, GapSweep};
pub use merit::{merit_at, Merit, MeritClass, MeritStart, WARM_TRANSIENT};
