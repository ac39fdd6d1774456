//! The visualiser.
