//! The figures of the studies (`analysis::studies`), one file per study:
//! each draws a study's result, computed elsewhere, to a PNG.

pub mod lobes;
pub mod modes;
pub mod modulation;
pub mod section5;
pub mod settle;
pub mod spectrum;
