//! Continuation: one engine, one one-parameter driver, one branch type,
//! one set of test functions, and two-parameter curve tracing.
//!
//! * [`engine`]: the [`Problem`] trait (F(z) = 0, F in R^(n-1)), Keller's
//!   pseudo-arclength predictor-corrector and its step control;
//! * [`driver`]: follows any [`BranchProblem`] (a one-parameter problem
//!   that records its orbit at a point) over a range, both ways, with the
//!   special points bisected ([`specials`]: fold, period doubling,
//!   Neimark-Sacker, stick onset, grazing) and period-doubling branch
//!   switching ([`switch`]);
//! * [`branch`]: the one result type, [`Branch`] of [`BranchPoint`]s with
//!   its [`SpecialPoint`]s and [`BranchEnd`]s; [`measure`]: what a plot of
//!   a branch shows upwards;
//! * [`multipliers`]: the fold, period-doubling and Neimark-Sacker test
//!   functions, for the driver and the augmented systems alike;
//! * [`curves`]: two-parameter curves traced both ways and clipped.
//!
//! The problems stay with their subject. Six use the engine: the cycles
//! without impacts in one parameter (`orbits::problems::CycleProblem`) and
//! the GS and SS curves (`orbits::problems`); the GI curve
//! (`curves::grazing_impact`); the impacting orbits in one parameter
//! (`impact::branch`); the impacting orbits' fold, PD, NS and grazing
//! curves (`impact_curves::problems`). The first and fourth are driven
//! by [`driver`], the others traced by [`curves`].

pub(crate) mod branch;
pub(crate) mod curves;
pub(crate) mod driver;
pub(crate) mod engine;
pub(crate) mod measure;
pub(crate) mod multipliers;
pub(crate) mod specials;
pub(crate) mod switch;

pub use branch::{Branch, BranchEnd, BranchPoint, SpecialKind, SpecialPoint};
pub use curves::CURVE_TOL;
pub use driver::MAX_BRANCH_STEPS;
pub use measure::Measure;

pub(crate) use driver::{branch_steps, follow, lambda_scale, start_value, BranchProblem, Legs};
pub(crate) use engine::{section_jacobian, trace, ChordTol, Problem, Steps};
