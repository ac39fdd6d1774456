//! The visualiser: an egui UI around the animated mechanism, fed by a
//! simulation thread and background analysis.
//!
//! * [`session`]: what the panels share, behind accessors and commands
//!   (the scene file, the requested and the confirmed set, links to the
//!   threads);
//! * [`sim_thread`]: the fixed-timestep simulation thread;
//! * [`worker`]: one latest-request background thread, reused by
//!   [`analysis`] (the regime map and the classification);
//! * [`history`], [`cost`]: what the UI keeps of the run;
//! * [`panels`]: one file per panel, each with its own state; [`layout`]
//!   holds the [`App`] and places them;
//! * [`window`]: the winit + wgpu window; [`frame_stats`]: its frame timing.

pub mod background;
pub mod cost;
pub mod error;
pub mod frame_stats;
pub mod history;
pub mod layout;
pub mod panels;
pub mod session;
pub mod sim_thread;
pub mod ui_config;
pub mod window;
pub mod worker;

pub use error::AppError;
pub use layout::{App, WINDOW_SIZE};
pub use session::{Drive, Live, Session};
