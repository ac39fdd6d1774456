//! What accuracy costs: steps and right-hand-side evaluations per simulated
//! second, the real-time factor and the simulation thread's CPU share.

use std::collections::VecDeque;

use crate::sim::Stats;

/// Seconds of wall time the live figures average over.
const WINDOW: f64 = 1.0;

#[derive(Debug, Clone, Copy)]
struct Mark {
    t: f64,
    stats: Stats,
    busy: f64,
    wall: f64,
}

/// A rolling record of the simulation's counters.
#[derive(Debug, Clone, Default)]
pub struct CostMeter {
    marks: VecDeque<Mark>,
    /// Cumulative busy and wall seconds.
    busy: f64,
    wall: f64,
}

/// The figures the readout shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    pub steps_per_s: f64,
    pub rhs_per_s: f64,
    pub rejected_fraction: f64,
    /// Simulated seconds per wall second over the window (None: too little data).
    pub real_time_factor: Option<f64>,
    /// Fraction of one core the simulation thread used over the window.
    pub cpu: Option<f64>,
}

impl CostMeter {
    pub fn record(&mut self, t: f64, stats: Stats, busy: f64, wall: f64) {
        self.busy += busy;
        self.wall += wall;
        self.marks.push_back(Mark {
            t,
            stats,
            busy: self.busy,
            wall: self.wall,
        });
        while self.marks.len() > 2 && self.wall - self.marks[1].wall > WINDOW {
            self.marks.pop_front();
        }
    }

    /// The figures over the window, or over the whole run when the window
    /// holds less than a simulated instant (e.g. a single headless jump).
    pub fn cost(&self) -> Option<Cost> {
        let last = self.marks.back()?;
        let first = self.marks.front()?;
        let (dt, ds) = if last.t - first.t > 1e-6 {
            (last.t - first.t, delta(&last.stats, &first.stats))
        } else if last.t > 0.0 {
            (last.t, last.stats)
        } else {
            return None;
        };
        let steps = (ds.accepted_steps + ds.rejected_steps) as f64;
        let dwall = last.wall - first.wall;
        let live = dwall > 0.05 && last.t - first.t > 1e-6;
        Some(Cost {
            steps_per_s: ds.accepted_steps as f64 / dt,
            rhs_per_s: ds.rhs_evals as f64 / dt,
            rejected_fraction: if steps > 0.0 {
                ds.rejected_steps as f64 / steps
            } else {
                0.0
            },
            real_time_factor: live.then(|| dt / dwall),
            cpu: live.then(|| (last.busy - first.busy) / dwall),
        })
    }
}

fn delta(a: &Stats, b: &Stats) -> Stats {
    Stats {
        accepted_steps: a.accepted_steps.saturating_sub(b.accepted_steps),
        rejected_steps: a.rejected_steps.saturating_sub(b.rejected_steps),
        rhs_evals: a.rhs_evals.saturating_sub(b.rhs_evals),
        component_evals: a.component_evals.saturating_sub(b.component_evals),
        dense_preparations: a.dense_preparations.saturating_sub(b.dense_preparations),
        switches: a.switches.saturating_sub(b.switches),
        section_crossings: a.section_crossings.saturating_sub(b.section_crossings),
    }
}
