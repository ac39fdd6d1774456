//! The app: egui_kittest harnesses, the headless render path and the real window.
//!
//! One test binary for the subject (issue 23): one link step instead of one
//! per file. Each module is one former test file.
#![cfg(feature = "app")]

#[path = "../common/app.rs"]
mod app_common;
#[path = "../common/cli.rs"]
mod cli_common;
#[path = "../common/xvfb.rs"]
mod xvfb_common;

mod basins;
mod branch;
mod cancel;
mod cli_fuzz;
mod design;
mod diagram;
mod frames;
mod fuzz;
mod idle;
mod impact;
mod interaction;
mod layout;
mod map;
mod render_cli;
mod save;
mod scenes;
mod session;
mod sim_thread;
mod sliders;
mod snapshots;
mod studies;
mod window;
