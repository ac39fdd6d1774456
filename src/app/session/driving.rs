//! Driving the session: the per-frame logic (drain the channels, ask for
//! the analysis the panels need) and the headless waits.

use std::time::{Duration, Instant};

use super::{Drive, Live, Session};
use crate::app::background::map_extent;
use crate::app::cost::CostMeter;
use crate::app::error::AppError;
use crate::app::sim_thread::{SimCommand, SimUpdate};
use crate::sim::SimError;

/// Longest a headless frame waits for the map it asked for.
const HEADLESS_MAP_WAIT: Duration = Duration::from_secs(300);

impl Session {
    /// The per-frame logic: takes in whatever the simulation and the
    /// analysis sent (never blocking) and starts the analysis the visible
    /// panels need. True when something new arrived (a frame is due).
    pub fn update(&mut self) -> bool {
        let updates = match self.sim.as_ref() {
            Some(s) => s.drain(),
            None => Vec::new(),
        };
        let mut changed = !updates.is_empty();
        for u in updates {
            self.ingest(u);
        }
        changed |= self.analysis.poll();
        self.request_analysis();
        // Headless frames are deterministic: they show the finished map.
        if self.drive == Drive::Headless && self.analysis.map_busy() {
            if !self.analysis.wait_map(HEADLESS_MAP_WAIT) {
                self.error = Some(AppError::Thread(format!(
                    "the regime map did not finish within {HEADLESS_MAP_WAIT:?}"
                )));
            }
            changed = true;
        }
        changed
    }

    /// Starts the background analysis the visible panels need (a no-op
    /// when it was asked for these parameters already).
    fn request_analysis(&mut self) {
        let panels = self.view.panels;
        let r = &self.requested;
        let impact = r.effects.impact;
        let region = r.map_region.unwrap_or(self.scene.map);
        let extent = map_extent(region, impact.is_some());
        let asked =
            self.analysis
                .request_with(&r.params, impact, &extent, panels.map, panels.readout);
        if let Err(e) = asked {
            self.error = Some(AppError::Thread(e));
        }
    }

    fn ingest(&mut self, u: SimUpdate) {
        if u.restarted {
            self.history.clear();
            self.cost = CostMeter::default();
        }
        self.history.extend(&u.samples, &u.events);
        self.cost.record(u.t, u.stats, u.busy, u.wall);
        let behind_at = if u.behind {
            Some(Instant::now())
        } else {
            self.live.and_then(|l| l.behind_at)
        };
        if let Some(e) = u.error {
            self.error = Some(e.into());
        }
        if u.generation == self.requested.generation {
            // Caught up: what the thread runs with is what is requested.
            self.requested.params = u.params;
            self.requested.config = u.config;
            self.requested.speed = u.speed;
            self.requested.paused = u.paused;
        }
        self.live = Some(Live {
            t: u.t,
            x: u.state,
            mode: u.mode,
            friction: u.friction,
            stats: u.stats,
            params: u.params,
            config: u.config,
            speed: u.speed,
            paused: u.paused,
            generation: u.generation,
            behind_at,
            in_contact: u.in_contact,
            effects: u.effects,
        });
    }

    /// Headless: advances the simulation to `t` and waits for it and for
    /// the background analysis, up to `timeout`. A failed simulation ends
    /// the wait at once with its error (which stays in the error bar).
    pub fn run_to(&mut self, t: f64, timeout: Duration) -> Result<(), AppError> {
        if let Some(AppError::Sim(e)) = &self.error {
            return Err(AppError::Sim(e.clone()));
        }
        self.send(SimCommand::RunTo(t));
        let target = self.requested.generation;
        let deadline = Instant::now() + timeout;
        loop {
            let Some(sim) = self.sim.as_ref() else {
                let why = self
                    .error
                    .as_ref()
                    .map_or(String::new(), |e| format!(": {e}"));
                return Err(AppError::Thread(format!(
                    "the simulation did not start{why}"
                )));
            };
            if Instant::now() >= deadline {
                return Err(AppError::Thread(format!(
                    "the simulation did not reach t = {t} s within {timeout:?}"
                )));
            }
            let Some(u) = sim.wait(Duration::from_millis(50)) else {
                if !sim.is_alive() {
                    return Err(AppError::Thread("the simulation thread has stopped".into()));
                }
                continue;
            };
            let failed: Option<SimError> = u.error.clone();
            let done = u.generation >= target;
            self.ingest(u);
            if let Some(e) = failed {
                return Err(AppError::Sim(e));
            }
            if done {
                break;
            }
        }
        self.request_analysis();
        if self
            .analysis
            .wait(deadline.saturating_duration_since(Instant::now()))
        {
            self.analysis.poll();
            Ok(())
        } else {
            Err(AppError::Thread(format!(
                "the analysis did not finish within {timeout:?}"
            )))
        }
    }

    /// Headless or tests: waits until the simulation reports `pred`.
    pub fn wait_for(&mut self, timeout: Duration, pred: impl Fn(&Live) -> bool) -> bool {
        let deadline = Instant::now() + timeout;
        while Instant::now() < deadline {
            if self.live.as_ref().is_some_and(&pred) {
                return true;
            }
            if let Some(u) = self
                .sim
                .as_ref()
                .and_then(|s| s.wait(Duration::from_millis(20)))
            {
                self.ingest(u);
            }
        }
        self.live.as_ref().is_some_and(pred)
    }
}
