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

    /// The impacts of the last `span` seconds ending at `t_now`: impacts per
    /// second, the last closing velocity w- (m/s) and the blows' energy
    /// 1/2 mu w-^2 per second (W), mu the reduced mass.
    pub fn impact_figures(&self, t_now: f64, span: f64, reduced_mass: f64) -> ImpactFigures {
        let mut f = ImpactFigures::default();
        let mut energy = 0.0;
        for e in self.events.iter().filter(|e| e.t > t_now - span) {
            if let Some([u1, u2]) = e.kind.impact() {
                f.count += 1;
                f.last_velocity = Some(u2 - u1);
                energy += 0.5 * reduced_mass * (u2 - u1) * (u2 - u1);
            }
        }
        let covered = span.min(t_now.max(0.0));
        if covered > 0.0 {
            f.per_second = f.count as f64 / covered;
            f.delivered_power = energy / covered;
        }
        f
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

/// What [`History::impact_figures`] reports.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ImpactFigures {
    pub count: usize,
    pub per_second: f64,
    pub last_velocity: Option<f64>,
    pub delivered_power: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::effects::ImpactEvent;
    use crate::sim::Event;

    /// Two impacts in the last second: the rate, the last velocity and the
    /// blows' energy per second follow from their `before` velocities.
    #[test]
    fn impact_figures_from_events() {
        let mut h = History::default();
        let ev = |t: f64, kind| Event {
            t,
            kind,
            x: [0.0; 4],
        };
        let impact = |before| ImpactEvent::Impact { before }.into();
        h.extend(
            &[],
            &[
                ev(0.2, impact([0.0, 2.0])),
                ev(0.5, EventKind::Stick),
                ev(0.7, impact([-1.0, 0.0])),
            ],
        );
        let f = h.impact_figures(1.0, 1.0, 0.5);
        assert_eq!(f.count, 2);
        assert_eq!(f.per_second, 2.0);
        assert_eq!(f.last_velocity, Some(1.0));
        assert!((f.delivered_power - 0.25 * (4.0 + 1.0)).abs() < 1e-15);
    }
}
