//! The drill's design instrument: the figure of merit and its optimum.

pub mod optimize;
