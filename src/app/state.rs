//! The application state: the scene, the UI's copy of the parameters, the
//! link to the simulation thread and what came back from it.

use std::time::{Duration, Instant};

use crate::model::{Params, State};
use crate::scene::Scene;
use crate::sim::{Mode, SceneSimulator, SimConfig, Stats};

use super::analysis_worker::AnalysisWorker;
use super::cost::CostMeter;
use super::history::History;
use super::sim_thread::{SimCommand, SimThread, SimUpdate};

/// How the app is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// Real time: the simulation thread runs on its clock.
    Live,
    /// Deterministic: the simulation moves only on [`App::run_to`]; wall-clock
    /// figures are not shown (the headless path and snapshot tests).
    Headless,
}

/// The latest state the simulation reported (a copy).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Live {
    pub t: f64,
    pub x: State,
    pub mode: Mode,
    pub friction: f64,
    pub stats: Stats,
    /// The parameters the simulator is running with.
    pub params: Params,
    pub config: SimConfig,
    pub paused: bool,
    /// Wall-clock time the simulation last said it fell behind.
    pub behind_at: Option<Instant>,
}

/// Everything the UI shows and edits.
pub struct App {
    pub scene: Scene,
    pub scene_name: String,
    /// The parameters as edited in the UI (sent to the simulation at once).
    pub params: Params,
    pub config: SimConfig,
    pub speed: f64,
    pub paused: bool,
    pub magnification: f64,
    pub trace_window: f64,
    pub drive: Drive,
    pub live: Option<Live>,
    pub history: History,
    pub cost: CostMeter,
    pub analysis: AnalysisWorker,
    /// The last error (bad scene, refused value, failed step); shown until dismissed.
    pub error: Option<String>,
    /// Text of the scene-file field.
    pub scene_path: String,
    /// Set by the map panel: hover read-out.
    pub map_hover: Option<String>,
    /// The map plot's last transform (screen <-> (v, mu)), for tests and tools.
    pub map_transform: Option<egui_plot::PlotTransform>,
    pub(crate) mechanism: crate::render::MechanismFrame,
    sim: Option<SimThread>,
}

impl App {
    /// Opens `scene`; the simulation thread starts (paused when headless).
    pub fn new(scene: Scene, name: &str, drive: Drive) -> Self {
        let mut app = Self {
            params: scene.params,
            config: scene.sim,
            speed: scene.speed,
            paused: drive == Drive::Headless,
            magnification: scene.magnification,
            trace_window: scene.trace_window,
            scene_name: name.to_string(),
            scene,
            drive,
            live: None,
            history: History::default(),
            cost: CostMeter::default(),
            analysis: AnalysisWorker::new(),
            error: None,
            scene_path: String::new(),
            map_hover: None,
            map_transform: None,
            mechanism: Default::default(),
            sim: None,
        };
        app.start_sim();
        app.request_analysis();
        app
    }

    fn start_sim(&mut self) {
        let s = &self.scene;
        let sim = match SceneSimulator::new(s.params, s.effects, s.initial_state(), s.sim) {
            Ok(sim) => sim,
            Err(e) => {
                self.error = Some(format!("cannot start the simulation: {e}"));
                return;
            }
        };
        match SimThread::spawn(sim, self.speed, self.paused) {
            Ok(t) => self.sim = Some(t),
            Err(e) => self.error = Some(format!("cannot start the simulation thread: {e}")),
        }
    }

    fn send(&mut self, cmd: SimCommand) {
        let sent = self.sim.as_ref().is_some_and(|s| s.send(cmd));
        if !sent {
            self.error = Some("the simulation thread has stopped".into());
        }
    }

    /// Switches to another scene; the current one stays if `scene` fails.
    pub fn load_scene(&mut self, name_or_path: &str) {
        match Scene::load(name_or_path) {
            Ok(scene) => self.set_scene(scene, name_or_path),
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Replaces the scene (parameters, speed, panels) and restarts the run.
    pub fn set_scene(&mut self, scene: Scene, name: &str) {
        self.params = scene.params;
        self.config = scene.sim;
        self.speed = scene.speed;
        self.magnification = scene.magnification;
        self.trace_window = scene.trace_window;
        self.scene_name = name.to_string();
        self.send(SimCommand::Load {
            params: scene.params,
            effects: scene.effects,
            x0: scene.initial_state(),
            cfg: scene.sim,
            speed: scene.speed,
        });
        self.scene = scene;
        self.history.clear();
        self.cost = CostMeter::default();
        self.error = None;
        self.request_analysis();
    }

    /// Applies edited parameters (validated first; a bad value is refused
    /// with a message and the simulation keeps the last good ones).
    pub fn apply_params(&mut self, p: Params) {
        match p.validate() {
            Ok(()) => {
                self.params = p;
                self.send(SimCommand::SetParams(p));
                self.request_analysis();
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    pub fn apply_config(&mut self, cfg: SimConfig) {
        match cfg.validate() {
            Ok(()) => {
                self.config = cfg;
                self.send(SimCommand::SetConfig(cfg));
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.speed = speed;
        self.send(SimCommand::SetSpeed(speed));
    }

    pub fn set_paused(&mut self, paused: bool) {
        self.paused = paused;
        self.send(SimCommand::Pause(paused));
    }

    pub fn single_step(&mut self) {
        self.set_paused(true);
        self.send(SimCommand::Step);
    }

    /// Restarts from the scene's initial state with the current parameters.
    pub fn reset(&mut self) {
        let x0 = self
            .scene
            .initial
            .unwrap_or_else(|| crate::sim::default_initial_state(self.params.v));
        self.send(SimCommand::Reset(x0));
        self.history.clear();
        self.cost = CostMeter::default();
    }

    /// Starts the background analysis the visible panels need.
    pub fn request_analysis(&mut self) {
        let panels = self.scene.panels;
        self.analysis
            .request(&self.params, &self.scene.map, panels.map, panels.readout);
    }

    /// Takes in whatever the simulation and the analysis sent, never blocking.
    pub fn poll(&mut self) {
        let updates = match self.sim.as_ref() {
            Some(s) => s.drain(),
            None => Vec::new(),
        };
        for u in updates {
            self.ingest(u);
        }
        self.analysis.poll();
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
            self.error = Some(e);
        }
        self.paused = u.paused;
        self.live = Some(Live {
            t: u.t,
            x: u.state,
            mode: u.mode,
            friction: u.friction,
            stats: u.stats,
            params: u.params,
            config: u.config,
            paused: u.paused,
            behind_at,
        });
    }

    /// Headless: advances the simulation to `t` and waits for it (and for
    /// the background analysis, up to `timeout`). Returns false on timeout.
    pub fn run_to(&mut self, t: f64, timeout: Duration) -> bool {
        self.send(SimCommand::RunTo(t));
        let deadline = Instant::now() + timeout;
        let mut reached = false;
        while Instant::now() < deadline {
            let Some(sim) = self.sim.as_ref() else { break };
            if let Some(u) = sim.wait(Duration::from_millis(50)) {
                let done = u.t >= t - 1e-12 && u.paused;
                self.ingest(u);
                if done {
                    reached = true;
                    break;
                }
            }
        }
        reached
            && self
                .analysis
                .wait(deadline.saturating_duration_since(Instant::now()))
    }

    /// Whether the simulation said it fell behind in the last second.
    pub fn is_behind(&self) -> bool {
        self.live
            .and_then(|l| l.behind_at)
            .is_some_and(|at| at.elapsed() < Duration::from_secs(1))
    }

    /// Whether the simulation thread is running.
    pub fn sim_alive(&self) -> bool {
        self.sim.as_ref().is_some_and(|s| s.is_alive())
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
