//! Plots to PNG.
