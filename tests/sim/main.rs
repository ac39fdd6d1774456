//! The simulator: closed forms, invariants, hard cases and the effects.
//!
//! One test binary for the subject (issue 23): one link step instead of one
//! per file. Each module is one former test file.

#[path = "../common/cli.rs"]
mod cli_common;
#[path = "../common/sim.rs"]
mod sim_common;

mod chatter_contact;
mod effects;
mod hard_cases;
mod impact;
mod impact_analysis;
mod impact_regimes;
