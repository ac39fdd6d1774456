//! The simulation thread: a fixed-timestep accumulator that steps a
//! [`SceneSimulator`] in (scaled) real time.
//!
//! Commands arrive on a channel and apply at once (the thread is never
//! restarted); batches of samples go back on another channel that the UI
//! drains without blocking. Neither side ever waits for the other: when the
//! simulation cannot keep up it drops the backlog, says so in
//! [`SimUpdate::behind`] and carries on.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::model::{Params, State};
use crate::scene::SPEED_RANGE;
use crate::sim::effects::Effects;
use crate::sim::{Event, Mode, Observer, Sample, SceneSimulator, SimConfig, SimError, Stats};

/// Simulated time per fixed step (s): the accumulator's quantum.
pub const FIXED_STEP: f64 = 1.0 / 240.0;
/// Wall-clock period of the thread's loop.
const TICK: Duration = Duration::from_millis(4);
/// Most fixed steps per tick before the backlog is dropped.
const MAX_STEPS_PER_TICK: usize = 2400;
/// Output step of the samples at 1x (s); scaled with the speed above 1x.
pub const BASE_OUTPUT_DT: f64 = 0.002;

/// What the UI asks of the simulation.
#[derive(Debug, Clone)]
pub enum SimCommand {
    SetParams(Params),
    SetConfig(SimConfig),
    SetSpeed(f64),
    Pause(bool),
    /// Advance one fixed step (while paused).
    Step,
    /// Restart from `x0` at t = 0 with the current parameters.
    Reset(State),
    /// Replace the simulator (a new scene).
    Load {
        params: Params,
        effects: Effects,
        x0: State,
        cfg: SimConfig,
        speed: f64,
    },
    /// Switch the effects (the impacts on or off, a new gap or
    /// restitution), keeping the state; where the striker would start inside
    /// the new gap, the run restarts from `fallback`. The history restarts.
    SetEffects {
        effects: Effects,
        fallback: State,
    },
    /// Advance, as fast as possible, to this time and pause there
    /// (the headless path: deterministic, independent of the clock).
    RunTo(f64),
    Quit,
}

/// What the simulation sends back, once per tick that did something.
#[derive(Debug, Clone)]
pub struct SimUpdate {
    pub samples: Vec<Sample>,
    pub events: Vec<Event>,
    pub t: f64,
    pub state: State,
    pub mode: Mode,
    pub friction: f64,
    pub stats: Stats,
    pub params: Params,
    pub config: SimConfig,
    pub speed: f64,
    pub paused: bool,
    /// The simulation fell behind real time and dropped the backlog.
    pub behind: bool,
    /// CPU seconds the thread spent stepping since the last update.
    pub busy: f64,
    /// Wall seconds since the last update.
    pub wall: f64,
    /// Striker and body held together (the impact effect's contact mode).
    pub in_contact: bool,
    /// The effects the simulator runs with.
    pub effects: Effects,
    /// Set after a `Reset` or `Load`: the history before is stale.
    pub restarted: bool,
    /// A refused command or a failed step.
    pub error: Option<SimError>,
    /// Number of the last command applied (see [`SimThread::send`]): the
    /// UI knows which of its requests this update confirms.
    pub generation: u64,
}

/// Collects one tick's output.
#[derive(Default)]
struct Batch {
    samples: Vec<Sample>,
    events: Vec<Event>,
}

impl Observer for Batch {
    fn sample(&mut self, s: &Sample) {
        self.samples.push(*s);
    }
    fn event(&mut self, e: &Event) {
        self.events.push(*e);
    }
}

/// Handle to the running thread; dropping it stops and joins the thread.
pub struct SimThread {
    tx: Sender<(u64, SimCommand)>,
    sent: AtomicU64,
    rx: Receiver<SimUpdate>,
    handle: Option<JoinHandle<()>>,
}

impl SimThread {
    /// Starts the named thread with `sim`; `paused` holds it until told.
    pub fn spawn(sim: SceneSimulator, speed: f64, paused: bool) -> std::io::Result<Self> {
        let (tx, cmd_rx) = mpsc::channel();
        let (up_tx, rx) = mpsc::channel();
        let mut worker = Worker::new(sim, speed, paused, up_tx);
        let handle = std::thread::Builder::new()
            .name("stickslip-sim".into())
            .spawn(move || worker.run(cmd_rx))?;
        Ok(Self {
            tx,
            sent: AtomicU64::new(0),
            rx,
            handle: Some(handle),
        })
    }

    /// Sends a command; its number (1, 2, ...), echoed in
    /// [`SimUpdate::generation`] once applied, or None if the thread has gone.
    pub fn send(&self, cmd: SimCommand) -> Option<u64> {
        let g = self.sent.fetch_add(1, Ordering::Relaxed) + 1;
        self.tx.send((g, cmd)).is_ok().then_some(g)
    }

    /// All updates that have arrived, without blocking.
    pub fn drain(&self) -> Vec<SimUpdate> {
        let mut out = Vec::new();
        loop {
            match self.rx.try_recv() {
                Ok(u) => out.push(u),
                Err(TryRecvError::Empty | TryRecvError::Disconnected) => return out,
            }
        }
    }

    /// Waits up to `timeout` for the next update (headless path and tests only).
    pub fn wait(&self, timeout: Duration) -> Option<SimUpdate> {
        self.rx.recv_timeout(timeout).ok()
    }

    pub fn is_alive(&self) -> bool {
        self.handle.as_ref().is_some_and(|h| !h.is_finished())
    }
}

impl Drop for SimThread {
    fn drop(&mut self) {
        let _ = self.send(SimCommand::Quit);
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// The thread's state.
struct Worker {
    sim: SceneSimulator,
    base_cfg: SimConfig,
    speed: f64,
    paused: bool,
    out: Sender<SimUpdate>,
    batch: Batch,
    behind: bool,
    restarted: bool,
    error: Option<SimError>,
    generation: u64,
    busy: Duration,
    last_send: Instant,
    dirty: bool,
}

impl Worker {
    fn new(sim: SceneSimulator, speed: f64, paused: bool, out: Sender<SimUpdate>) -> Self {
        let base_cfg = *sim.config();
        let mut w = Self {
            sim,
            base_cfg,
            speed: speed.clamp(SPEED_RANGE.0, SPEED_RANGE.1),
            paused,
            out,
            batch: Batch::default(),
            behind: false,
            restarted: true,
            error: None,
            generation: 0,
            busy: Duration::ZERO,
            last_send: Instant::now(),
            dirty: true,
        };
        w.apply_output_dt();
        w
    }

    /// Samples every `BASE_OUTPUT_DT` of wall time at most: the output step
    /// grows with the speed so that 100x does not flood the UI.
    fn apply_output_dt(&mut self) {
        let mut cfg = self.base_cfg;
        cfg.output_dt = Some(BASE_OUTPUT_DT * self.speed.max(1.0));
        if let Err(e) = self.sim.set_config(cfg) {
            self.error = Some(e);
        }
    }

    fn run(&mut self, rx: Receiver<(u64, SimCommand)>) {
        let mut acc = 0.0;
        let mut last = Instant::now();
        loop {
            // Commands: block only while paused (nothing else to do).
            let first = if self.paused {
                match rx.recv_timeout(Duration::from_millis(50)) {
                    Ok(c) => Some(c),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => return,
                }
            } else {
                None
            };
            let mut cmds: Vec<(u64, SimCommand)> = first.into_iter().collect();
            loop {
                match rx.try_recv() {
                    Ok(c) => cmds.push(c),
                    Err(TryRecvError::Empty) => break,
                    Err(TryRecvError::Disconnected) => return,
                }
            }
            for (g, c) in cmds {
                self.generation = g;
                if !self.apply(c) {
                    return;
                }
            }
            let now = Instant::now();
            let elapsed = now - last;
            last = now;
            if self.paused {
                acc = 0.0;
            } else {
                acc += elapsed.as_secs_f64() * self.speed;
                let mut steps = 0;
                let start = Instant::now();
                while acc >= FIXED_STEP {
                    if steps == MAX_STEPS_PER_TICK || start.elapsed() > TICK * 4 {
                        // Cannot keep up: drop the backlog, say so.
                        self.behind = true;
                        acc = 0.0;
                        break;
                    }
                    self.step(FIXED_STEP);
                    acc -= FIXED_STEP;
                    steps += 1;
                }
                self.busy += start.elapsed();
            }
            self.publish();
            if !self.paused {
                std::thread::sleep(TICK.saturating_sub(last.elapsed()));
            }
        }
    }

    /// Applies one command; false on Quit.
    fn apply(&mut self, cmd: SimCommand) -> bool {
        self.dirty = true;
        match cmd {
            SimCommand::SetParams(p) => {
                if let Err(e) = self.sim.set_params(p) {
                    self.error = Some(e);
                }
            }
            SimCommand::SetConfig(cfg) => match cfg.validate() {
                Ok(()) => {
                    self.base_cfg = cfg;
                    self.apply_output_dt();
                }
                Err(e) => self.error = Some(e),
            },
            SimCommand::SetSpeed(s) if s.is_finite() => {
                self.speed = s.clamp(SPEED_RANGE.0, SPEED_RANGE.1);
                self.apply_output_dt();
            }
            SimCommand::SetSpeed(_) => {
                self.error = Some(SimError::Setting {
                    name: "speed",
                    why: "must be a number".into(),
                })
            }
            SimCommand::Pause(p) => self.paused = p,
            SimCommand::Step => {
                let start = Instant::now();
                self.step(FIXED_STEP);
                self.busy += start.elapsed();
            }
            SimCommand::Reset(x0) => self.reset(x0),
            SimCommand::Load {
                params,
                effects,
                x0,
                cfg,
                speed,
            } => match SceneSimulator::new(params, effects, x0, cfg) {
                Ok(sim) => {
                    self.sim = sim;
                    self.base_cfg = cfg;
                    self.speed = speed.clamp(SPEED_RANGE.0, SPEED_RANGE.1);
                    self.apply_output_dt();
                    self.batch = Batch::default();
                    self.restarted = true;
                }
                Err(e) => self.error = Some(e),
            },
            SimCommand::SetEffects { effects, fallback } => {
                let (p, x) = (*self.sim.params(), self.sim.state());
                let built = SceneSimulator::new(p, effects, x, self.base_cfg)
                    .or_else(|_| SceneSimulator::new(p, effects, fallback, self.base_cfg));
                match built {
                    Ok(sim) => {
                        self.sim = sim;
                        self.apply_output_dt();
                        self.batch = Batch::default();
                        self.restarted = true;
                    }
                    Err(e) => self.error = Some(e),
                }
            }
            SimCommand::RunTo(t) => {
                let start = Instant::now();
                if t.is_finite() && t > self.sim.t() {
                    if let Err(e) = self.sim.advance_to(t, &mut self.batch) {
                        self.error = Some(e);
                    }
                }
                self.busy += start.elapsed();
                self.paused = true;
            }
            SimCommand::Quit => return false,
        }
        true
    }

    fn reset(&mut self, x0: State) {
        match self.sim.reset(0.0, x0) {
            Ok(()) => {
                self.batch = Batch::default();
                self.restarted = true;
            }
            Err(e) => self.error = Some(e),
        }
    }

    fn step(&mut self, dt: f64) {
        if let Err(e) = self.sim.advance(dt, &mut self.batch) {
            // A failed step (e.g. chattering) pauses rather than spinning.
            self.error = Some(e);
            self.paused = true;
        }
        self.dirty = true;
    }

    fn publish(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        let x = self.sim.state();
        let mode = self.sim.mode();
        let now = Instant::now();
        let update = SimUpdate {
            samples: std::mem::take(&mut self.batch.samples),
            events: std::mem::take(&mut self.batch.events),
            t: self.sim.t(),
            state: x,
            mode,
            friction: self.sim.friction(mode, &x),
            stats: self.sim.stats(),
            params: *self.sim.params(),
            config: self.base_cfg,
            speed: self.speed,
            paused: self.paused,
            behind: std::mem::take(&mut self.behind),
            busy: std::mem::take(&mut self.busy).as_secs_f64(),
            wall: (now - self.last_send).as_secs_f64(),
            in_contact: self.sim.in_contact(),
            effects: self.sim.effects(),
            restarted: std::mem::take(&mut self.restarted),
            error: self.error.take(),
            generation: self.generation,
        };
        self.last_send = now;
        // The UI has gone: nothing to do but wait for Quit.
        let _ = self.out.send(update);
    }
}
