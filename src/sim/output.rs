//! What a run produces: samples, events and counters.

use std::ops::ControlFlow;

use serde::Serialize;

use crate::model::State;

use super::effects::EffectEvent;
use super::Mode;

/// The state at one output time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    pub t: f64,
    pub x: State,
    pub mode: Mode,
    /// Friction force Fr acting on the body (N); in stick, the balancing force.
    pub friction: f64,
}

/// Kinds of events the driver reports: its own (the friction switches and
/// the Poincare section) and, generically, the events an effect layer
/// declares ([`EffectEvent`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum EventKind {
    /// Slip ended on y = 0 inside the sticking region: the body sticks.
    Stick,
    /// Stick ended at |F_s| = mu m1 g; the body slips into `to`.
    Unstick { to: Mode },
    /// The trajectory crossed y = 0 outside the sticking region into `to`.
    Cross { to: Mode },
    /// A crossing of the configured Poincare section.
    Section,
    /// An event of an effect layer (an impact, a contact, ...).
    Effect(EffectEvent),
}

impl EventKind {
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Stick => "stick",
            EventKind::Unstick { to: Mode::SlipPos } => "slip+",
            EventKind::Unstick { .. } => "slip-",
            EventKind::Cross { to: Mode::SlipPos } => "cross+",
            EventKind::Cross { .. } => "cross-",
            EventKind::Section => "section",
            EventKind::Effect(e) => e.name(),
        }
    }

    /// Whether two events are of one kind whatever data they carry (an
    /// impact is an impact at any closing velocity).
    pub fn same_kind(self, other: EventKind) -> bool {
        self.name() == other.name()
    }
}

/// One event: its time, kind and the mechanical state there (after a jump,
/// the state after it; what came before, where it matters, is in `kind`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Event {
    pub t: f64,
    pub kind: EventKind,
    pub x: State,
}

/// Work counters of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    pub accepted_steps: u64,
    pub rejected_steps: u64,
    /// Evaluations of the right-hand side (of the whole composed flow).
    pub rhs_evals: u64,
    /// Right-hand-side evaluations times the state dimension: the work in
    /// state components, which shows what each effect adds.
    pub component_evals: u64,
    /// Steps whose continuous extension was built (outputs, events).
    pub dense_preparations: u64,
    /// Mode changes (stick, unstick, cross) and effect jumps (impact,
    /// graze, contact, release): each restarts the integrator.
    pub switches: u64,
    /// Poincare section crossings.
    pub section_crossings: u64,
}

/// Receives a run's output as it is produced, so that callers choose what
/// to keep (a CSV writer, a ring buffer for the UI, nothing), and may stop
/// the run once it has seen what it waits for.
pub trait Observer {
    fn sample(&mut self, _s: &Sample) {}
    fn event(&mut self, _e: &Event) {}
    /// Asked after each event (after a whole switch, with the events it
    /// reports): `Break` ends the run there. The simulator then stands at
    /// the event: at a section crossing, the state on the section; after
    /// a switch, the state after it, the one before kept in
    /// [`Simulator::stop`](super::Simulator::stop). The default never stops.
    #[inline]
    fn control(&self) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

/// Ignores everything.
impl Observer for () {}

/// A borrowed observer observes (so a `&mut dyn Observer` can be passed on).
impl<O: Observer + ?Sized> Observer for &mut O {
    fn sample(&mut self, s: &Sample) {
        (**self).sample(s);
    }
    fn event(&mut self, e: &Event) {
        (**self).event(e);
    }
    #[inline]
    fn control(&self) -> ControlFlow<()> {
        (**self).control()
    }
}

/// Keeps everything in memory.
#[derive(Debug, Clone, Default)]
pub struct Recorder {
    pub samples: Vec<Sample>,
    pub events: Vec<Event>,
}

impl Observer for Recorder {
    fn sample(&mut self, s: &Sample) {
        self.samples.push(*s);
    }
    fn event(&mut self, e: &Event) {
        self.events.push(*e);
    }
}

/// Keeps only the events.
#[derive(Debug, Clone, Default)]
pub struct EventLog {
    pub events: Vec<Event>,
}

impl Observer for EventLog {
    fn event(&mut self, e: &Event) {
        self.events.push(*e);
    }
}
