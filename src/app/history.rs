//! The UI's own copy of recent samples and events (the render side never
//! shares the simulator's state).

use std::collections::VecDeque;

use crate::sim::{Event, EventKind, Sample};

/// Longest history kept (simulated seconds).
pub const MAX_SPAN: f64 = 60.0;
/// Most samples kept, whatever the output step.
const MAX_SAMPLES: usize = 30_000;

/// Recent samples, oldest first, and recent events.
#[derive(Debug, Clone, Default)]
pub struct History {
    pub samples: VecDeque<Sample>,
    pub events: VecDeque<Event>,
}

impl History {
    pub fn clear(&mut self) {
        self.samples.clear();
        self.events.clear();
    }

    pub fn extend(&mut self, samples: &[Sample], events: &[Event]) {
        self.samples.extend(samples.iter().copied());
        self.events.extend(events.iter().copied());
        let Some(t_last) = self.samples.back().map(|s| s.t) else {
            return;
        };
        while self.samples.len() > MAX_SAMPLES
            || self
                .samples
                .front()
                .is_some_and(|s| s.t < t_last - MAX_SPAN)
        {
            self.samples.pop_front();
        }
        while self.events.front().is_some_and(|e| e.t < t_last - MAX_SPAN) {
            self.events.pop_front();
        }
    }

    /// Samples with t >= t_from.
    pub fn since(&self, t_from: f64) -> impl Iterator<Item = &Sample> {
        let start = self.samples.partition_point(|s| s.t < t_from);
        self.samples.range(start..)
    }

    /// Samples with t >= t_from, thinned to at most about `max` (plots
    /// need no more points than they have pixels).
    pub fn since_thinned(&self, t_from: f64, max: usize) -> impl Iterator<Item = &Sample> {
        let start = self.samples.partition_point(|s| s.t < t_from);
        let n = self.samples.len() - start;
        let step = n.div_ceil(max.max(1)).max(1);
        self.samples.range(start..).step_by(step)
    }

    /// Mode switches (stick, unstick, cross) per simulated second over the
    /// last `span` seconds ending at `t_now`.
    pub fn switch_rate(&self, t_now: f64, span: f64) -> f64 {
        let n = self
            .events
            .iter()
            .filter(|e| e.t > t_now - span && !matches!(e.kind, EventKind::Section))
            .count();
        let covered = span.min(t_now.max(0.0));
        if covered > 0.0 {
            n as f64 / covered
        } else {
            0.0
        }
    }
}
