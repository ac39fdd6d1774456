//! The design studies of the paper's Section 6 (Figs. 10-17), one file per
//! study, plus the signal tools they share. Each study is a pure function
//! of the parameters and its options; the command line and the app run it
//! through [`Study`], which refuses a study of the steady oscillation at a
//! stable equilibrium.

pub mod lobes;
pub mod modes;
pub mod modulation;
pub mod poincare;
pub mod section5;
pub mod settle;
pub mod signal;
pub mod spectrum;
pub mod steady;
pub mod study;

pub use poincare::{periodicity, Periodicity};
pub use steady::{record, record_from_start, RunSpec, Trace};
pub use study::{steady_oscillation, Lobes, Modes, Modulation, Settle, Spectrum, Study};
