//! The physics of the paper's 2-DOF friction oscillator (Eq. (1)-(3)).
//!
//! Pure Rust, no GUI: parameters with their validation, the friction laws,
//! and the right-hand sides of the body (mass `m1` on the belt) and the
//! striker subsystem (mass `m2`, spring `k2`, dashpot `c2`).

mod error;
mod extent;
mod field;
mod friction;
mod grid;
mod impact_law;
mod machine;
mod mechanics;
mod message;
mod mode;
mod param_name;
mod params;
mod segments;
mod stiffness;

pub use error::ModelError;
pub use extent::MapExtent;
pub use field::Field;
pub use friction::{Friction, FrictionKind, FrictionLaw};
pub use grid::{grid_value, grid_values};
pub use impact_law::ImpactLaw;
pub use machine::{Machine, MachineParam};
pub use mechanics::{energy, serialize_rows, spring_force, State, DIM};
pub use mode::Mode;
pub use param_name::ParamName;
pub use params::{Params, PAPER_C2, PAPER_G, PAPER_K1, PAPER_K2, PAPER_M1, PAPER_M2, PAPER_VCR};
pub use segments::Segments;
pub use stiffness::{
    Rate, StiffCause, MAX_RATE, MAX_SCALE_RATIO, STATE_LIMIT, STATE_NAMES, VELOCITY_LIMIT,
};
