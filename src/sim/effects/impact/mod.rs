//! Vibro-impact: the striker hits the body across a gap (the paper's
//! Section 2 machine, Fig. 1).
//!
//! # The model
//!
//! The gap function is g(x) = delta - (x2 - x1) >= 0 (free flight while
//! g > 0). An impact is g = 0 reached with closing velocity
//! w = x2' - x1' > 0. Over it Newton's law w+ = -r w- holds and the momentum
//! m1 x1' + m2 x2' is conserved (spring, dashpot and friction forces are
//! bounded, so their impulses vanish); positions do not jump:
//!
//! ```text
//! x1'+ = x1'- + m2 (1 + r) w- / (m1 + m2),   x2'+ = x2'- - m1 (1 + r) w- / (m1 + m2),
//! ```
//!
//! losing 1/2 mu (1 - r^2) w-^2 of kinetic energy, mu = m1 m2 / (m1 + m2).
//! The blow's energy 1/2 mu w-^2 (the relative kinetic energy the contact
//! has to absorb) is the drill's figure of merit, "delivered" below. After
//! the jump the Filippov logic decides the body's mode anew: an impact on a
//! stuck body knocks it off the belt.
//!
//! * A touch at g = 0 with w <= a rounding-level threshold is a graze: the
//!   residue of w is removed (momentum kept), no impact is counted.
//! * Chattering: with r < 1 and a relative acceleration a > 0 pushing the two
//!   together, the rebound r w- returns after 2 r w- / a and the impacts form
//!   a geometric series that accumulates after tau = 2 r w- / (a (1 - r)).
//!   Once tau is below [`CHATTER`] fastest periods the rest of the series is
//!   summed: its momentum exchange ends the relative motion (w = 0, the
//!   energy 1/2 mu w-^2 dissipated), the state is carried tau on to the
//!   accumulation point and contact begins.
//! * Contact: g = 0 held, striker and body move as one mass m1 + m2 under
//!   M x1'' = -k1 x1 - c2 x1' - Fr (the k2 forces are internal); the belt
//!   logic stays the Filippov one with F_s = k1 x1 + c2 x1' (the pair's net
//!   non-friction force). The contact force lambda = F2 - m2 x1'' (F2 the
//!   striker's spring and dashpot force; in slip mu (F2/m2 - F1/m1)) must
//!   stay compressive; where it turns tensile the two separate (release).

mod flow;
mod linear;

use serde::Serialize;

use crate::sim::EventKind;

use super::EffectEvent;

pub use crate::model::ImpactLaw;
pub use flow::Impacting;

/// A summed chattering sequence may last at most this many fastest natural
/// periods: short enough that the relative acceleration is constant over it
/// (the series' assumption) to ~1e-4, long enough that a sequence needs only
/// tens of explicit impacts before it is summed.
pub const CHATTER: f64 = 1e-4;

/// What the impacts of a run did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ImpactTally {
    /// Impacts integrated one by one (a summed chattering sequence counts once).
    pub impacts: u64,
    pub grazes: u64,
    /// Chattering sequences summed to their accumulation point.
    pub chatter_sums: u64,
    pub contacts: u64,
    pub releases: u64,
    /// Sum and maximum of the closing velocities w- (m/s).
    pub sum_w: f64,
    pub max_w: f64,
    /// Kinetic energy the impacts dissipated (J).
    pub dissipated: f64,
    /// Energy of the blows, 1/2 mu w-^2 summed (J).
    pub delivered: f64,
}

/// What the impact layer of a running stack reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactReport {
    pub law: ImpactLaw,
    /// What the impacts did so far.
    pub tally: ImpactTally,
    /// Whether striker and body are held in contact now.
    pub in_contact: bool,
}

/// The impact layer's events.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum ImpactEvent {
    /// The striker hit the body (g = 0 closing); the event's state is the
    /// one after, `before` the velocities (x1', x2') just before.
    Impact { before: [f64; 2] },
    /// g = 0 reached with no closing velocity: a touch, no impact.
    Graze,
    /// Striker and body move together from here (g = 0 held).
    Contact,
    /// The contact force turned tensile: striker and body separate.
    Release,
}

impl ImpactEvent {
    pub fn name(self) -> &'static str {
        match self {
            ImpactEvent::Impact { .. } => "impact",
            ImpactEvent::Graze => "graze",
            ImpactEvent::Contact => "contact",
            ImpactEvent::Release => "release",
        }
    }
}

impl From<ImpactEvent> for EventKind {
    fn from(e: ImpactEvent) -> Self {
        EventKind::Effect(EffectEvent::Impact(e))
    }
}

impl EventKind {
    /// The impact layer's event, if this is one.
    pub fn impact_event(self) -> Option<ImpactEvent> {
        match self {
            EventKind::Effect(EffectEvent::Impact(e)) => Some(e),
            _ => None,
        }
    }

    /// The velocities (x1', x2') just before an impact; None for any other
    /// event.
    pub fn impact(self) -> Option<[f64; 2]> {
        match self.impact_event() {
            Some(ImpactEvent::Impact { before }) => Some(before),
            _ => None,
        }
    }

    /// Whether this is the impact layer's event `e` (an impact whatever its
    /// velocities).
    pub fn is(self, e: ImpactEvent) -> bool {
        self.impact_event()
            .is_some_and(|k| std::mem::discriminant(&k) == std::mem::discriminant(&e))
    }
}
