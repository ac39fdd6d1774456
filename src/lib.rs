//! # stickslip
//!
//! Explore the friction-driven stick-slip oscillator of Batako, Lalor &
//! Piiroinen (J. Sound Vib. 308, 2007): a body (mass m1) on a belt moving at
//! speed v, held by a spring k1, driving a striker (mass m2) through a
//! spring k2 and a lever with a dashpot c2.
//!
//! ```text
//! m1 x1'' = -k1 x1 - k2 (x1 - x2) - Fr(y),      y = x1' + v       (1)
//! m2 x2'' = -c2 x2' - k2 (x2 - x1)
//! Fr(y)   = mu m1 g (1 - |y|/vcr + |y|^3/(3 vcr^3)) sgn(y),  y != 0 (2)
//! Fr(0)   = min(|F_s|, mu m1 g) sgn(F_s),  F_s = k1 x1 + k2 (x1 - x2) (3)
//! ```
//!
//! * [`model`]: parameters (with the Section 6 ratios beta = m2/m1,
//!   gamma = omega2/omega1), friction laws, the right-hand sides;
//! * [`sim`]: the event-driven Filippov simulator with DOPRI5 and DOP853;
//! * [`analysis`]: equilibria, Hopf curve, periodic orbits, continuation,
//!   regime maps, the Section 6 studies: it decides, never draws;
//! * [`figures`]: every PNG (plotters), above the analysis; [`theme`]
//!   holds the colours, `figures::palette` which colour each kind gets;
//! * [`scene`]: the scene files the app and `render` load;
//! * `app` and `render` (feature `app`): the interactive visualiser and its
//!   headless render path.
//!
//! The physics, the simulator and the analysis have no GUI dependency.

pub mod analysis;
pub mod cli;
pub mod figures;
pub mod model;
pub mod plot;
pub mod scene;
pub mod sim;
pub mod table;
pub mod theme;
pub mod units;

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "app")]
pub mod render;
