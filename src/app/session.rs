//! The session: what the panels share, with one owner for each part.
//!
//! * The UI edits one set, [`Requested`] (parameters, integrator, speed,
//!   pause, effects, and the map region the analysis computes), and only
//!   through the command methods, which validate a value and send it at
//!   once, numbered, to the simulation thread (the map region goes to the
//!   analysis at the next [`Session::update`]).
//! * The simulation thread owns the confirmed set and echoes it with the
//!   number of the last command it applied ([`Live`]). Once it has caught
//!   up, the requested parameters, integrator, speed and pause are replaced
//!   by the confirmed ones, so a value it refused or clamped rolls back by
//!   itself. (The effects are not: the panels keep showing the effects
//!   asked for, and a refused switch is reported in the error bar.)
//! * The [`Scene`] is the file the session was opened on, never edited:
//!   the initial state Reset starts from, and the base Save fills in with
//!   the requested set ([`Session::current_scene`], built at save time).
//! * How a panel looks (the map's zoom, the 3-D camera, text fields) is the
//!   panel's own state; the session keeps only the view settings saved
//!   with the scene ([`ViewSettings`]).
//!
//! The fields are private, so no panel can keep or edit a copy that goes
//! stale: panels read through the accessors and change through the
//! commands. The threads talk through channels, drained without blocking;
//! only the headless path waits for them.

use std::time::{Duration, Instant};

use crate::model::{Params, State};
use crate::scene::{MapExtent, Scene, ShownPanels};
use crate::sim::effects::Effects;
use crate::sim::{Mode, SceneSimulator, SimConfig, Stats};

use super::background::Analysis;
use super::cost::CostMeter;
use super::error::AppError;
use super::history::History;
use super::sim_thread::{SimCommand, SimThread};

mod driving;
pub mod save;

/// How the app is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// Real time: the simulation thread runs on its clock.
    Live,
    /// Deterministic: the simulation moves only on [`Session::run_to`];
    /// wall-clock figures are not shown (the headless path and snapshot tests).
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
    /// The parameters the simulator is running with (confirmed).
    pub params: Params,
    pub config: SimConfig,
    pub speed: f64,
    pub paused: bool,
    /// Number of the last command the thread applied.
    pub generation: u64,
    /// Wall-clock time the simulation last said it fell behind.
    pub behind_at: Option<Instant>,
    /// Striker and body held together (impact effect, contact mode).
    pub in_contact: bool,
    /// The effects the simulator runs with (confirmed).
    pub effects: Effects,
}

/// What the UI has asked the simulation and the analysis for: the one
/// set the panels edit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Requested {
    pub params: Params,
    pub config: SimConfig,
    pub speed: f64,
    pub paused: bool,
    /// The effects (the Parameters panel's impact switch, gap and restitution).
    pub effects: Effects,
    /// The region of the regime map the map panel shows, at its pixel
    /// resolution; None until the panel is laid out: the scene's extent.
    pub map_region: Option<MapExtent>,
    /// Number of the last command sent (0: none yet).
    pub generation: u64,
}

impl Requested {
    /// What `scene` asks for; `paused` as given.
    fn of(scene: &Scene, paused: bool) -> Self {
        Self {
            params: scene.params,
            config: scene.sim,
            speed: scene.speed,
            paused,
            effects: scene.effects,
            map_region: None,
            generation: 0,
        }
    }
}

/// How the scene is looked at (saved with the scene).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSettings {
    /// Drawing magnification of the displacements.
    pub magnification: f64,
    /// Seconds of history in the time traces.
    pub trace_window: f64,
    /// Which panels the window shows.
    pub panels: ShownPanels,
}

impl ViewSettings {
    fn of(scene: &Scene) -> Self {
        Self {
            magnification: scene.magnification,
            trace_window: scene.trace_window,
            panels: scene.panels,
        }
    }
}

/// Everything the panels share (see the module's ownership rule).
pub struct Session {
    /// The file the session was opened on (never edited).
    scene: Scene,
    scene_name: String,
    /// Counts scene loads, so panels with their own state can follow.
    scene_serial: u64,
    drive: Drive,
    requested: Requested,
    view: ViewSettings,
    /// The latest confirmed state; None before the first update.
    live: Option<Live>,
    history: History,
    cost: CostMeter,
    analysis: Analysis,
    /// The last error (bad scene, refused value, failed step); shown until dismissed.
    error: Option<AppError>,
    sim: Option<SimThread>,
}

impl Session {
    /// Opens `scene`; the simulation thread starts paused when headless or
    /// when `paused` is set.
    pub fn new(scene: Scene, name: &str, drive: Drive, paused: bool) -> Self {
        let mut s = Self {
            requested: Requested::of(&scene, paused || drive == Drive::Headless),
            view: ViewSettings::of(&scene),
            scene_name: name.to_string(),
            scene_serial: 0,
            scene,
            drive,
            live: None,
            history: History::default(),
            cost: CostMeter::default(),
            analysis: Analysis::new(),
            error: None,
            sim: None,
        };
        s.start_sim();
        s
    }

    fn start_sim(&mut self) {
        let s = &self.scene;
        let sim = match SceneSimulator::new(s.params, s.effects, s.initial_state(), s.sim) {
            Ok(sim) => sim,
            Err(e) => {
                self.error = Some(e.into());
                return;
            }
        };
        let r = &self.requested;
        match SimThread::spawn(sim, r.speed, r.paused) {
            Ok(t) => self.sim = Some(t),
            Err(e) => {
                self.error = Some(AppError::Thread(format!(
                    "cannot start the simulation thread: {e}"
                )))
            }
        }
    }

    fn send(&mut self, cmd: SimCommand) {
        match self.sim.as_ref().and_then(|s| s.send(cmd)) {
            Some(g) => self.requested.generation = g,
            None => self.error = Some(AppError::Thread("the simulation thread has stopped".into())),
        }
    }
}

/// What the panels read.
impl Session {
    /// The scene file the session was opened on, as it was read (the
    /// current values are [`Session::requested`]'s).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The name or path the scene was opened by.
    pub fn scene_name(&self) -> &str {
        &self.scene_name
    }

    /// Counts scene loads, so a panel with its own state can follow one.
    pub fn scene_serial(&self) -> u64 {
        self.scene_serial
    }

    pub fn drive(&self) -> Drive {
        self.drive
    }

    /// What the UI has asked for (confirmed values once applied).
    pub fn requested(&self) -> &Requested {
        &self.requested
    }

    /// The parameters every panel shows (requested; confirmed once applied).
    pub fn params(&self) -> Params {
        self.requested.params
    }

    /// The latest state the simulation reported; None before the first.
    pub fn live(&self) -> Option<&Live> {
        self.live.as_ref()
    }

    pub fn view(&self) -> &ViewSettings {
        &self.view
    }

    /// The view settings, to change (plain values, nothing to validate).
    pub fn view_mut(&mut self) -> &mut ViewSettings {
        &mut self.view
    }

    pub fn history(&self) -> &History {
        &self.history
    }

    pub fn cost(&self) -> &CostMeter {
        &self.cost
    }

    /// The regime map and the classification of the current point.
    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }

    /// The last error, shown until dismissed.
    pub fn error(&self) -> Option<&AppError> {
        self.error.as_ref()
    }

    /// Whether the simulation has applied everything the UI sent.
    pub fn in_sync(&self) -> bool {
        self.live
            .is_some_and(|l| l.generation == self.requested.generation)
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

    /// Whether the simulation is running (not paused) as far as the UI knows.
    pub fn running(&self) -> bool {
        !self.requested.paused && self.sim_alive()
    }

    /// The scene as it stands now: the requested set, the view settings
    /// and the map's box as the panel shows it (zoomed or not, in the
    /// file's cell counts) over what the file said (its title, description
    /// and initial state).
    pub fn current_scene(&self) -> Scene {
        let r = &self.requested;
        let own = self.scene.map;
        let map = r
            .map_region
            .map_or(own, |m| save::retiled(&m, own.v.2, own.mu.2));
        Scene {
            params: r.params,
            // The ratios are already in the parameters (m2, k2).
            ratios: None,
            sim: r.config,
            speed: r.speed,
            effects: r.effects,
            magnification: self.view.magnification,
            trace_window: self.view.trace_window,
            panels: self.view.panels,
            map,
            ..self.scene.clone()
        }
    }
}

/// What the panels change: each command validates, updates the requested
/// set and sends it on.
impl Session {
    /// Switches to another scene; the current one stays if `scene` fails.
    pub fn load_scene(&mut self, name_or_path: &str) {
        match Scene::load(name_or_path) {
            Ok(scene) => self.set_scene(scene, name_or_path),
            Err(e) => self.error = Some(e.into()),
        }
    }

    /// Replaces the scene (parameters, effects, speed, view) and restarts
    /// the run; the pause stays as it is.
    pub fn set_scene(&mut self, scene: Scene, name: &str) {
        self.requested = Requested {
            paused: self.requested.paused,
            generation: self.requested.generation,
            ..Requested::of(&scene, false)
        };
        self.view = ViewSettings::of(&scene);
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
        self.scene_serial += 1;
    }

    /// Applies edited parameters (validated first; a bad value is refused
    /// with a message and the simulation keeps the last good ones).
    pub fn apply_params(&mut self, p: Params) {
        match p.validate() {
            Ok(()) => {
                self.requested.params = p;
                self.send(SimCommand::SetParams(p));
            }
            Err(e) => self.error = Some(e.into()),
        }
    }

    /// Switches the effects (the Parameters panel's impact switch, gap and
    /// restitution): validated first, then the simulation continues from
    /// its state with them (from the scene's start where the striker would
    /// be inside the new gap), and the analysis follows them.
    pub fn apply_effects(&mut self, effects: Effects) {
        match effects.validate() {
            Ok(()) => {
                self.requested.effects = effects;
                let fallback = self.scene.initial_state();
                self.send(SimCommand::SetEffects { effects, fallback });
            }
            Err(e) => self.error = Some(e.into()),
        }
    }

    pub fn apply_config(&mut self, cfg: SimConfig) {
        match cfg.validate() {
            Ok(()) => {
                self.requested.config = cfg;
                self.send(SimCommand::SetConfig(cfg));
            }
            Err(e) => self.error = Some(e.into()),
        }
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.requested.speed = speed;
        self.send(SimCommand::SetSpeed(speed));
    }

    pub fn set_paused(&mut self, paused: bool) {
        self.requested.paused = paused;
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
            .unwrap_or_else(|| crate::sim::default_initial_state(self.requested.params.v));
        self.send(SimCommand::Reset(x0));
        self.history.clear();
        self.cost = CostMeter::default();
    }

    /// The region the map panel shows (its zoom at its pixel resolution):
    /// the map is computed there from the next [`Session::update`] on.
    pub fn set_map_region(&mut self, region: MapExtent) {
        self.requested.map_region = Some(region);
    }

    /// Shows `e` in the error bar (a failure the session did not see).
    pub fn report(&mut self, e: AppError) {
        self.error = Some(e);
    }

    pub fn dismiss_error(&mut self) {
        self.error = None;
    }
}
