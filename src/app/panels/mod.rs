//! The panels, one file each.

pub mod controls;
pub mod error_bar;
pub mod map;
pub mod mechanism;
pub mod phase;
pub mod readout;
pub mod top_bar;
pub mod traces;
