//! The visualiser: an egui UI around the animated mechanism, fed by a
//! simulation thread and background analysis.
//!
//! * [`state`]: the [`App`] (scene, edited parameters, links to the threads);
//! * [`sim_thread`]: the fixed-timestep simulation thread;
//! * [`analysis_worker`]: the regime map, curves and classification threads;
//! * [`history`], [`cost`]: what the UI keeps of the run;
//! * [`panels`]: one file per panel; [`layout`] places them;
//! * [`window`]: the winit + wgpu window; [`frame_stats`]: its frame timing.

pub mod analysis_worker;
pub mod cost;
pub mod frame_stats;
pub mod history;
pub mod layout;
pub mod panels;
pub mod sim_thread;
pub mod state;
pub mod window;

pub use layout::WINDOW_SIZE;
pub use state::{App, Drive, Live};
