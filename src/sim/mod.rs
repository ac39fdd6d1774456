//! The event-driven Filippov simulator.
//!
//! # The system
//!
//! With state x = (x1, x1', x2, x2') and relative velocity y = x1' + v,
//! Eq. (1) of the paper reads
//!
//! ```text
//! m1 x1'' = -k1 x1 - k2 (x1 - x2) - Fr(y)
//! m2 x2'' = -c2 x2' - k2 (x2 - x1)
//! ```
//!
//! and is a Filippov system with switching surface Σ = {y = 0}. Off Σ,
//! Fr(y) = mu m1 g phi(y) (Eq. (2); phi is the [`FrictionLaw`](crate::model::FrictionLaw)).
//! On Σ, with F_s = k1 x1 + k2 (x1 - x2), Eq. (3) makes the friction
//! set-valued: the body *sticks* (x1' = -v exactly, x1'' = 0, Fr = -F_s)
//! while |F_s| <= mu m1 g, and the striker moves on under its own equation.
//! The three smooth fields, one per [`Mode`], are
//!
//! * slip+ (y > 0): Fr = mu m1 g phi+(y), phi+ the law's y > 0 branch;
//! * slip- (y < 0): Fr = -mu m1 g phi+(-y);
//! * stick (y = 0): x1' = -v, x1'' = 0.
//!
//! Each is integrated on its own (extended smoothly past Σ, so that RK
//! stages never see the jump); the switching functions are
//! h_slip = ±y and h_stick = mu m1 g ∓ F_s, located by root finding on the
//! dense output. At y = 0 the Filippov conditions decide: the slip+ field
//! points into Σ iff F_s > -mu m1 g, the slip- field iff F_s < mu m1 g, so
//! the body sticks iff |F_s| <= mu m1 g and otherwise crosses Σ.
//!
//! # Impacts (the vibro-impact machine of the paper's Section 2)
//!
//! With the impact effect ([`effects::Impacting`]) on, the striker hits the
//! body across a gap delta >= 0: the gap function g = delta - (x2 - x1)
//! stays >= 0, and g = 0 reached with closing velocity w = x2' - x1' > 0 is
//! an impact. Newton's law w+ = -r w- (restitution r in [0, 1]) with the
//! momentum m1 x1' + m2 x2' conserved gives the jump; positions do not
//! jump, and the energy 1/2 mu (1 - r^2) w-^2 (mu = m1 m2 / (m1 + m2)) is
//! lost. After the jump the Filippov logic decides the mode anew (an impact
//! knocks a stuck body off the belt). A touch with w = 0 is a graze, not an
//! impact. Chattering (impacts accumulating for r < 1) is summed by its
//! geometric series to the accumulation point, where a contact mode begins:
//! g = 0 held, the two moving as one mass m1 + m2 on the belt with the same
//! stick/slip logic, until the contact force turns tensile (release).
//!
//! # Composition
//!
//! A [`Flow`] is one stack of effect layers ([`effects`]): each layer wraps
//! an inner flow and brings its own part of the field, its Jacobian, event
//! functions, jump maps and events ([`Flow::guard`], [`Flow::jump`],
//! [`EventKind::Effect`]). The driver [`Simulator`] is generic over the
//! stack, so an effect that is off is not in the code that runs;
//! [`SceneSimulator`] stacks the layers a scene asks for. The variational
//! equations ([`effects::Variational`]) are written once for any stack
//! whose layers are [`effects::Linearised`]. The recipe for a new effect is
//! in [`effects`].

mod config;
pub mod effects;
mod error;
mod filippov;
mod flow;
mod output;
pub mod rk;
pub mod roots;
mod scene_sim;
pub mod smoothed;
mod stepper;

pub use crate::model::Mode;
pub use config::{Section, SimConfig};
pub use error::SimError;
pub use filippov::{Simulator, Stop};
pub use flow::{Deferred, Flow, Jump, Switch};
pub use output::{Event, EventKind, EventLog, Observer, Recorder, Sample, Stats};
pub use rk::{Method, Tolerance};
pub use scene_sim::SceneSimulator;

/// The default initial state: x1 = x2 = 0, the striker at rest and the body
/// stuck to the belt (x1' = -v), as the paper's machine starts.
pub fn default_initial_state(v: f64) -> crate::model::State {
    [0.0, -v, 0.0, 0.0]
}
