//! What both attractor watchers (the plain classifier's and the impacting
//! one's) keep of the body on the belt: the smallest slip velocity
//! y = x1' + v sampled (0 at a stick) and the time stuck.

use crate::sim::{Event, EventKind, Sample};

#[derive(Debug, Clone, Copy)]
pub(crate) struct StickWatch {
    v: f64,
    /// Smallest y seen (infinite before the first sample).
    pub min_y: f64,
    stick_since: Option<f64>,
    /// Time stuck so far (s), open stick not counted until [`Self::close`].
    pub stick_time: f64,
}

impl Default for StickWatch {
    fn default() -> Self {
        Self::new(0.0, None)
    }
}

impl StickWatch {
    /// Watching at belt speed `v`, already stuck since `stuck` if so.
    pub fn new(v: f64, stuck: Option<f64>) -> Self {
        Self {
            v,
            min_y: f64::INFINITY,
            stick_since: stuck,
            stick_time: 0.0,
        }
    }

    pub fn sample(&mut self, s: &Sample) {
        self.min_y = self.min_y.min(s.x[1] + self.v);
    }

    pub fn event(&mut self, e: &Event) {
        match e.kind {
            EventKind::Stick => {
                self.min_y = self.min_y.min(0.0);
                self.stick_since = Some(e.t);
            }
            EventKind::Unstick { .. } => {
                if let Some(t0) = self.stick_since.take() {
                    self.stick_time += e.t - t0;
                }
            }
            _ => {}
        }
    }

    /// Counts a stick still open at `t` (the end of the watch).
    pub fn close(&mut self, t: f64) {
        if let Some(t0) = self.stick_since.take() {
            self.stick_time += t - t0;
            self.min_y = self.min_y.min(0.0);
        }
    }

    /// The smallest y, or v when nothing was sampled.
    pub fn least_y(&self) -> f64 {
        if self.min_y.is_finite() {
            self.min_y
        } else {
            self.v
        }
    }
}
