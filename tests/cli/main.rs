//! The command line, run as a separate process through `common/cli.rs`.
//!
//! One test binary for the subject (issue 23): one link step instead of one
//! per file. Each module is one former test file.

#[path = "../common/cli.rs"]
mod cli_common;

mod attractor_tiles;
mod basins;
mod branch;
mod budgets;
mod commands;
mod deadlines;
mod design;
mod diagram;
mod diagram_png;
mod docs;
mod evidence;
mod exit_codes;
mod fuzz;
mod limits;
mod lyapunov;
mod lyapunov_json;
mod map_coexisting;
mod map_tiles;
mod optimize;
mod output;
mod refusals;
mod simulate;
mod studies;
mod validation;
