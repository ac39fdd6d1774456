//! The analysis library: orbits, branches, curves, maps, attractors, design and studies.
//!
//! One test binary for the subject (issue 23): one link step instead of one
//! per file. Each module is one former test file.

#[path = "../common/cli.rs"]
mod cli_common;

mod claims_checked;
mod design_curves;
mod design_merit;
mod impact_branch;
mod impact_curves;
mod impact_naming;
mod lobes_model;
mod lyapunov;
mod map;
mod map_curves;
mod map_warm_coexisting;
mod optimize;
mod orbits;
mod regimes;
mod section_lyapunov;
mod settle_envelope;
mod studies_effects;
mod studies_model;
mod studies_signal;
