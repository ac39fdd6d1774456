//! The event-driven Filippov driver (after Piiroinen & Kuznetsov).
//!
//! Each [`Mode`] has its own smooth vector field, integrated by an embedded
//! RK pair. After every accepted step the mode's switching functions are
//! checked at both ends of the step and, when their slopes say a dip is
//! possible, inside it; a crossing is located on the dense output and the
//! driver restarts at the state just past the switching point:
//!
//! * slip, y -> 0: sticks when |F_s| <= mu m1 g (Filippov sliding), crosses
//!   into the other slip mode when |F_s| > mu m1 g;
//! * stick, |F_s| -> mu m1 g: slips in the direction of the net force.
//!
//! The effects' own event functions ([`Flow::guard`]) are checked the same
//! way after the friction ones; at the earliest zero the effect's jump map
//! runs, the Filippov logic decides the mode of the new state and the effect
//! settles its discrete state ([`Flow::settle`]).

use crate::model::{Params, State};

use super::flow::{Deferred, Jump};

use super::rk::Rhs;
use super::roots::{bracket_root, min_or_negative};
use super::stepper::{StepCounters, StepFailure, Stepper};
use super::{
    Event, EventKind, Flow, Mode, Observer, Sample, Section, SimConfig, SimError, Stats, Switch,
};

/// One mode's vector field as an ODE right-hand side.
struct ModeRhs<'a, F> {
    flow: &'a F,
    mode: Mode,
}

impl<const N: usize, F: Flow<N>> Rhs<N> for ModeRhs<'_, F> {
    #[inline]
    fn eval(&mut self, _t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self.flow.rhs(self.mode, y, dy);
    }
}

/// A switching function g (>= 0 inside the current mode) and where its
/// zero leads.
#[derive(Clone, Copy)]
enum Guard {
    /// y = x1' + v times the mode's sign.
    SlipVelocity(f64),
    /// mu m1 g - F_s (exit into slip-) or mu m1 g + F_s (exit into slip+).
    StickLimit(f64),
    Section(Section),
    /// The effects' event function of this index.
    Effect(usize),
}

/// A located crossing: the time just past it and the state there.
#[derive(Clone, Copy)]
struct Crossing<const N: usize> {
    t: f64,
    y: [f64; N],
}

/// Where an observer stopped the last run (see [`Observer::control`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop<const N: usize> {
    /// The run reached its end time.
    No,
    /// At an event that changed nothing (a section crossing, a queued
    /// event): the state there.
    AtEvent,
    /// After a switch (a mode change, an impact): the simulator stands
    /// after it; this is the time, mode and full state just before it.
    AfterSwitch { t: f64, mode: Mode, y: [f64; N] },
}

/// Simulates a [`Flow`] through its mode switches.
#[derive(Clone)]
pub struct Simulator<F: Flow<N>, const N: usize> {
    flow: F,
    cfg: SimConfig,
    stepper: Stepper<N>,
    mode: Mode,
    /// Sample grid: t_k = origin + k dt.
    sample_origin: f64,
    next_sample: u64,
    switch_times: [f64; 64],
    switch_count: u64,
    switches: u64,
    sections: u64,
    /// Component work of the steppers replaced by set_config.
    retired: StepCounters,
    /// The caller's time and state. The integrator may be ahead of it (its
    /// last step reaches past `t_now`): output is taken from the dense
    /// output, so how a run is cut into slices does not change its steps.
    t_now: f64,
    y_now: [f64; N],
    /// A mode switch located in the last step, applied when time reaches it.
    pending: Option<(Crossing<N>, Guard)>,
    /// A section crossing located in the last step, reported when time reaches it.
    pending_section: Option<Event>,
    /// Evaluations of the effects' event functions (0 when no effect declares any).
    effect_guard_evals: u64,
    /// An effect's change of state decided outside a run (at a reset or a
    /// parameter change), reported when the run goes on.
    queued: Option<Event>,
    /// Whether (and where) an observer stopped the last run.
    stop: Stop<N>,
}

impl<F: Flow<N>, const N: usize> Simulator<F, N> {
    /// Starts at t = 0 from the mechanical state `x0`. On y = 0 the
    /// Filippov conditions pick the mode; in stick x1' = -v is imposed.
    pub fn new(flow: F, x0: State, cfg: SimConfig) -> Result<Self, SimError> {
        flow.params().validate()?;
        cfg.validate()?;
        let p = *flow.params();
        let stepper = Stepper::new(cfg.method, cfg.tol, p.max_step());
        let mut sim = Self {
            flow,
            cfg,
            stepper,
            mode: Mode::SlipPos,
            sample_origin: 0.0,
            next_sample: 0,
            switch_times: [f64::NEG_INFINITY; 64],
            switch_count: 0,
            switches: 0,
            sections: 0,
            retired: StepCounters::default(),
            t_now: 0.0,
            y_now: [0.0; N],
            pending: None,
            pending_section: None,
            effect_guard_evals: 0,
            queued: None,
            stop: Stop::No,
        };
        sim.reset(0.0, x0)?;
        Ok(sim)
    }

    /// Restarts at (t, x) with the sample grid anchored at t.
    pub fn reset(&mut self, t: f64, x: State) -> Result<(), SimError> {
        // Bounded and not stiff where its energy leads: a far state would
        // otherwise crawl through millions of steps or underflow.
        self.flow.params().validate_state(&x)?;
        if !t.is_finite() {
            return Err(SimError::Setting {
                name: "t",
                why: "the start time must be finite".into(),
            });
        }
        self.flow.start(&x)?;
        let mut y = self.flow.lift(&x);
        self.mode = self.classify(&mut y);
        self.queued = None;
        self.settle_now(t, &mut y);
        self.sample_origin = t;
        self.next_sample = 0;
        self.switch_times = [f64::NEG_INFINITY; 64];
        self.switch_count = 0;
        self.restart(t, y);
        Ok(())
    }

    /// Picks the mode of a state (imposing x1' = -v when it sticks).
    fn classify(&self, y: &mut [f64; N]) -> Mode {
        let v = self.flow.params().v;
        let rel = y[1] + v;
        if rel > 0.0 {
            Mode::SlipPos
        } else if rel < 0.0 {
            Mode::SlipNeg
        } else {
            let to = self.decide_on_surface(y);
            if to == Mode::Stick {
                y[1] = -v;
                self.flow.constrain(y);
            }
            to
        }
    }

    /// The Filippov decision on y = 0: stick inside |F_s| <= mu m1 g (on its
    /// edge only while the force is not moving out), otherwise slip in the
    /// direction of the net force.
    fn decide_on_surface(&self, y: &[f64; N]) -> Mode {
        let p = self.flow.params();
        let x = self.flow.mechanical(y);
        let fs = self.flow.spring_force(&x);
        let bound = p.static_friction();
        if fs > bound {
            return Mode::SlipNeg;
        }
        if fs < -bound {
            return Mode::SlipPos;
        }
        if fs.abs() < bound {
            return Mode::Stick;
        }
        // On the edge: look at dF_s/dt along the stick field.
        let mut ys = *y;
        ys[1] = -p.v;
        let mut dy = [0.0; N];
        self.flow.rhs(Mode::Stick, &ys, &mut dy);
        let dfs = dot(&self.flow.spring_gradient(), &self.flow.mechanical(&dy));
        if fs >= bound && dfs > 0.0 {
            Mode::SlipNeg
        } else if fs <= -bound && dfs < 0.0 {
            Mode::SlipPos
        } else {
            Mode::Stick
        }
    }

    /// Lets the effects settle outside a run; their event waits in `queued`.
    fn settle_now(&mut self, t: f64, y: &mut [f64; N]) {
        if let Some(kind) = self.flow.settle(self.mode, y) {
            self.mode = self.classify(y);
            self.queued = Some(Event {
                t,
                kind,
                x: self.flow.mechanical(y),
            });
        }
    }

    fn restart(&mut self, t: f64, y: [f64; N]) {
        let mut rhs = ModeRhs {
            flow: &self.flow,
            mode: self.mode,
        };
        self.stepper.reset(&mut rhs, t, y);
        self.t_now = t;
        self.y_now = y;
        self.pending = None;
        self.pending_section = None;
    }

    pub fn t(&self) -> f64 {
        self.t_now
    }

    /// The full composed state (mechanical part first).
    pub fn full_state(&self) -> &[f64; N] {
        &self.y_now
    }

    pub fn state(&self) -> State {
        self.flow.mechanical(&self.y_now)
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn params(&self) -> &Params {
        self.flow.params()
    }

    pub fn flow(&self) -> &F {
        &self.flow
    }

    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }

    /// How often the effects' event functions were evaluated: the work an
    /// effect with guards adds (0 for a composition without one).
    pub fn effect_guard_evals(&self) -> u64 {
        self.effect_guard_evals
    }

    pub fn stats(&self) -> Stats {
        let c = self.stepper.counters() + self.retired;
        Stats {
            accepted_steps: c.accepted,
            rejected_steps: c.rejected,
            rhs_evals: c.evals,
            component_evals: c.evals * N as u64,
            dense_preparations: c.dense_preparations,
            switches: self.switches,
            section_crossings: self.sections,
        }
    }

    /// Applies new parameters at the current time without losing the state:
    /// a stuck body moves on with the new belt speed; the mode is re-decided.
    pub fn set_params(&mut self, p: Params) -> Result<(), SimError> {
        p.validate()?;
        let t = self.t_now;
        let mut y = self.y_now;
        self.flow.set_params(p);
        self.stepper.set_h_max(p.max_step());
        if self.mode == Mode::Stick {
            y[1] = -p.v;
            self.flow.constrain(&mut y);
        }
        self.mode = self.classify(&mut y);
        self.settle_now(t, &mut y);
        self.stepper.forget_step_size();
        self.restart(t, y);
        Ok(())
    }

    /// Rewrites the integrated state at the current time through `f`,
    /// keeping the mode and the layers' discrete state; the integrator
    /// restarts there. For the components a layer only carries along (the
    /// tangent frame the Lyapunov code re-orthonormalises): `f` must leave
    /// the mechanical part as it is.
    pub fn rewrite_state(&mut self, f: impl FnOnce(&mut [f64; N])) {
        let mut y = self.y_now;
        f(&mut y);
        self.restart(self.t_now, y);
    }

    /// Changes tolerance, pair, outputs or guards, keeping the state.
    pub fn set_config(&mut self, cfg: SimConfig) -> Result<(), SimError> {
        cfg.validate()?;
        let t = self.t_now;
        let y = self.y_now;
        self.retired = self.retired + self.stepper.counters();
        if cfg.output_dt != self.cfg.output_dt {
            self.sample_origin = t;
            self.next_sample = 0;
        }
        self.cfg = cfg;
        self.stepper = Stepper::new(cfg.method, cfg.tol, self.flow.params().max_step());
        self.restart(t, y);
        Ok(())
    }

    /// Simulates until `t_end`, reporting samples and events in time order,
    /// or until the observer stops the run at an event ([`Simulator::stop`]
    /// says where).
    pub fn advance_to(&mut self, t_end: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        if !t_end.is_finite() {
            return Err(SimError::Setting {
                name: "t_end",
                why: "must be finite".into(),
            });
        }
        let mut t_end = t_end.max(self.t_now);
        self.stop = Stop::No;
        if let Some(e) = self.queued.take() {
            obs.event(&e);
            if obs.control().is_break() {
                self.stop = Stop::AtEvent;
                return Ok(());
            }
        }
        loop {
            let seg_end = self.pending.as_ref().map_or(self.stepper.t(), |(c, _)| c.t);
            let mut reach = t_end.min(seg_end);
            if let Some(e) = self.pending_section {
                if e.t <= reach {
                    self.sections += 1;
                    obs.event(&e);
                    self.pending_section = None;
                    if obs.control().is_break() {
                        // End on the section, as a run to e.t would.
                        self.stop = Stop::AtEvent;
                        t_end = e.t;
                        reach = e.t;
                    }
                }
            }
            self.emit_samples(reach, obs);
            if t_end <= seg_end {
                self.t_now = t_end;
                if t_end == self.stepper.t() {
                    self.y_now = *self.stepper.y();
                } else {
                    let mut rhs = ModeRhs {
                        flow: &self.flow,
                        mode: self.mode,
                    };
                    self.stepper.dense(&mut rhs, t_end, &mut self.y_now);
                }
                return Ok(());
            }
            if let Some((crossing, guard)) = self.pending.take() {
                let (t, mode, y) = (crossing.t, self.mode, crossing.y);
                self.switch(crossing, guard, obs)?;
                if obs.control().is_break() {
                    self.stop = Stop::AfterSwitch { t, mode, y };
                    return Ok(());
                }
            }
            self.take_step()?;
        }
    }

    /// Whether the observer stopped the last run, and where.
    pub fn stop(&self) -> Stop<N> {
        self.stop
    }

    /// Simulates a further `duration` seconds (the real-time thread's call).
    pub fn advance(&mut self, duration: f64, obs: &mut impl Observer) -> Result<(), SimError> {
        let t_end = self.t() + duration.max(0.0);
        self.advance_to(t_end, obs)
    }

    /// One accepted step, unbounded in time, and the switch and section
    /// crossings in it.
    fn take_step(&mut self) -> Result<(), SimError> {
        if let Some(budget) = self.cfg.max_steps {
            let c = self.stepper.counters() + self.retired;
            if c.accepted + c.rejected >= budget {
                return Err(SimError::StepBudget {
                    t: self.t_now,
                    steps: budget,
                });
            }
        }
        let mut rhs = ModeRhs {
            flow: &self.flow,
            mode: self.mode,
        };
        self.stepper
            .step(&mut rhs, f64::INFINITY)
            .map_err(|e| match e {
                StepFailure::StepTooSmall { t, h } => SimError::StepTooSmall { t, h },
                StepFailure::NotFinite { t } => SimError::NotFinite { t },
            })?;

        // The mode's switching functions; keep the earliest crossing.
        let bound = self.flow.params().static_friction();
        let (g1, g2) = match self.mode {
            Mode::SlipPos => (Guard::SlipVelocity(1.0), None),
            Mode::SlipNeg => (Guard::SlipVelocity(-1.0), None),
            Mode::Stick => (Guard::StickLimit(-1.0), Some(Guard::StickLimit(1.0))),
        };
        let mut hit = self.locate(g1, bound, true).map(|c| (c, g1));
        if let Some(g2) = g2 {
            if let Some(c2) = self.locate(g2, bound, true) {
                if hit.as_ref().is_none_or(|(c1, _)| c2.t < c1.t) {
                    hit = Some((c2, g2));
                }
            }
        }
        for i in 0..self.flow.guard_count() {
            if let Some(c) = self.locate_effect(i) {
                if hit.as_ref().is_none_or(|(c1, _)| c.t < c1.t) {
                    hit = Some((c, Guard::Effect(i)));
                }
            }
        }
        let seg_end = hit.as_ref().map_or(self.stepper.t(), |(c, _)| c.t);
        if let Some(section) = self.cfg.section {
            let guard = Guard::Section(Section {
                direction: -section.direction,
                ..section
            });
            if let Some(c) = self.locate(guard, bound, false) {
                if c.t <= seg_end {
                    self.pending_section = Some(Event {
                        t: c.t,
                        kind: EventKind::Section,
                        x: self.flow.mechanical(&c.y),
                    });
                }
            }
        }
        self.pending = hit;
        Ok(())
    }

    /// Value of a guard at a full state.
    #[inline]
    fn guard_value(&self, guard: Guard, bound: f64, y: &[f64; N]) -> f64 {
        let x = self.flow.mechanical(y);
        match guard {
            Guard::SlipVelocity(sign) => sign * (x[1] + self.flow.params().v),
            Guard::StickLimit(sign) => bound + sign * self.flow.spring_force(&x),
            Guard::Section(s) => s.value(&x),
            Guard::Effect(i) => self.flow.guard(i, self.mode, y),
        }
    }

    /// Slope of a guard along a derivative.
    #[inline]
    fn guard_slope(&self, guard: Guard, dy: &[f64; N]) -> f64 {
        let dx = self.flow.mechanical(dy);
        match guard {
            Guard::SlipVelocity(sign) => sign * dx[1],
            Guard::StickLimit(sign) => sign * dot(&self.flow.spring_gradient(), &dx),
            Guard::Section(s) => s.value(&dx) - s.offset * f64::from(s.direction),
            // Effect guards take their slopes from the effect (locate_effect).
            Guard::Effect(_) => 0.0,
        }
    }

    /// Finds the first point in the last step where the guard turns
    /// negative. With `mode_guard`, a guard already negative at the start of
    /// the step fires at once (a section already past does not).
    fn locate(&mut self, guard: Guard, bound: f64, mode_guard: bool) -> Option<Crossing<N>> {
        let (t0, t1) = (self.stepper.t_prev(), self.stepper.t());
        let y0 = *self.stepper.y_prev();
        let y1 = *self.stepper.y();
        let g0 = self.guard_value(guard, bound, &y0);
        let g1 = self.guard_value(guard, bound, &y1);
        if g0 < 0.0 {
            return mode_guard.then_some(Crossing { t: t0, y: y0 });
        }
        let d1 = self.guard_slope(guard, self.stepper.f());
        if g1 == 0.0 && d1 < 0.0 {
            return Some(Crossing { t: t1, y: y1 });
        }
        // Search interval [t0, tr] with g(tr) < 0, or none.
        let right = if g1 < 0.0 {
            Some((t1, g1))
        } else {
            let d0 = self.guard_slope(guard, self.stepper.f_prev());
            if d0 < 0.0 && d1 > 0.0 {
                // A dip inside the step: grazing or a double crossing.
                let (tm, gm) = min_or_negative(|t| self.guard_at(guard, bound, t), t0, t1);
                (gm < 0.0).then_some((tm, gm))
            } else {
                None
            }
        }?;
        let (_, t_right) = self.first_zero(guard, bound, (t0, g0), right);
        let mut y = [0.0; N];
        let mut rhs = ModeRhs {
            flow: &self.flow,
            mode: self.mode,
        };
        self.stepper.dense(&mut rhs, t_right, &mut y);
        Some(Crossing { t: t_right, y })
    }

    /// Finds the first zero of an effect's event function in the last step.
    ///
    /// Unlike the friction guards, a value <= 0 at the start of the step
    /// fires at once only while it is still falling: right after its own
    /// jump (a rebound from g = 0) the guard sits at zero moving away, and a
    /// zero can only come after its maximum in the step.
    fn locate_effect(&mut self, i: usize) -> Option<Crossing<N>> {
        let (t0, t1) = (self.stepper.t_prev(), self.stepper.t());
        let y0 = *self.stepper.y_prev();
        let y1 = *self.stepper.y();
        let mode = self.mode;
        self.effect_guard_evals += 4;
        let g0 = self.flow.guard(i, mode, &y0);
        let g1 = self.flow.guard(i, mode, &y1);
        let d0 = self.flow.guard_slope(i, mode, &y0, self.stepper.f_prev());
        let d1 = self.flow.guard_slope(i, mode, &y1, self.stepper.f());
        if g0 <= 0.0 && d0 < 0.0 {
            return Some(Crossing { t: t0, y: y0 });
        }
        let guard = Guard::Effect(i);
        let bound = self.flow.params().static_friction();
        let (ta, ga) = if g0 <= 0.0 {
            if g1 >= 0.0 {
                return None;
            }
            // Rising from zero and negative at the end: a point above zero
            // before the crossing, or none (it never left: a touch).
            let (tm, neg) = min_or_negative(|t| -self.guard_at(guard, bound, t), t0, t1);
            if neg >= 0.0 {
                return Some(self.effect_crossing(i, tm));
            }
            (tm, -neg)
        } else {
            (t0, g0)
        };
        let right = if g1 < 0.0 {
            Some((t1, g1))
        } else if d0 < 0.0
            && d1 > 0.0
            // A dip can reach zero only if the values are small against
            // what the slopes can take off over the step (a wide margin
            // over the cubic Hermite bound h (|d0| + |d1|) / 4): a gap far
            // from the motion costs no dense output.
            && ga.min(g1) <= 2.0 * (t1 - ta) * (d0.abs() + d1.abs()) + 2.0 * (g1 - ga).abs()
        {
            let (tm, gm) = min_or_negative(|t| self.guard_at(guard, bound, t), ta, t1);
            (gm < 0.0).then_some((tm, gm))
        } else {
            None
        }?;
        let (before, after) = self.first_zero(guard, bound, (ta, ga), right);
        let t = if self.flow.guard_before(i) {
            before
        } else {
            after
        };
        Some(self.effect_crossing(i, t))
    }

    /// The state of the last step at t, as a crossing of effect guard `i`.
    fn effect_crossing(&mut self, _i: usize, t: f64) -> Crossing<N> {
        let mut y = [0.0; N];
        if t == self.stepper.t() {
            y = *self.stepper.y();
        } else {
            let mut rhs = ModeRhs {
                flow: &self.flow,
                mode: self.mode,
            };
            self.stepper.dense(&mut rhs, t, &mut y);
        }
        Crossing { t, y }
    }

    /// The guard on the dense output of the last step.
    /// The first zero of the guard between `left` (g >= 0) and `right`
    /// (g < 0), as the bracket (last t with g >= 0, first with g < 0) to
    /// 4 ulps: the first sign change on a grid of 4 points, then refined.
    fn first_zero(
        &mut self,
        guard: Guard,
        bound: f64,
        left: (f64, f64),
        right: (f64, f64),
    ) -> (f64, f64) {
        const GRID: usize = 4;
        let ((mut ta, mut ga), (mut tb, mut gb)) = (left, right);
        for j in 1..GRID {
            let t = left.0 + (right.0 - left.0) * j as f64 / GRID as f64;
            let g = self.guard_at(guard, bound, t);
            if g < 0.0 {
                (tb, gb) = (t, g);
                break;
            }
            (ta, ga) = (t, g);
        }
        let tol = 4.0 * f64::EPSILON * tb.abs().max(1.0);
        bracket_root(|t| self.guard_at(guard, bound, t), ta, ga, tb, gb, tol)
    }

    fn guard_at(&mut self, guard: Guard, bound: f64, t: f64) -> f64 {
        let mut y = [0.0; N];
        let mut rhs = ModeRhs {
            flow: &self.flow,
            mode: self.mode,
        };
        self.stepper.dense(&mut rhs, t, &mut y);
        if matches!(guard, Guard::Effect(_)) {
            self.effect_guard_evals += 1;
        }
        self.guard_value(guard, bound, &y)
    }

    /// Emits the samples of the grid up to t_hi from the last step.
    fn emit_samples(&mut self, t_hi: f64, obs: &mut impl Observer) {
        let Some(dt) = self.cfg.output_dt else {
            return;
        };
        loop {
            let tk = self.sample_origin + self.next_sample as f64 * dt;
            if tk > t_hi * (1.0 + 1e-15) + 1e-300 {
                break;
            }
            let mut y = [0.0; N];
            let mut rhs = ModeRhs {
                flow: &self.flow,
                mode: self.mode,
            };
            if tk >= self.stepper.t_prev() {
                self.stepper
                    .dense(&mut rhs, tk.min(self.stepper.t()), &mut y);
            } else {
                y = *self.stepper.y_prev();
            }
            let x = self.flow.mechanical(&y);
            obs.sample(&Sample {
                t: tk,
                x,
                mode: self.mode,
                friction: self.friction(self.mode, &x),
            });
            self.next_sample += 1;
        }
    }

    /// Friction force on the body in a mode (the balancing force in stick).
    pub fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.flow.friction(mode, x)
    }

    fn switch(
        &mut self,
        c: Crossing<N>,
        guard: Guard,
        obs: &mut impl Observer,
    ) -> Result<(), SimError> {
        let from = self.mode;
        let mut y = c.y;
        let (to, kind, normal) = match guard {
            Guard::SlipVelocity(_) => {
                let to = match self.decide_on_surface(&y) {
                    // Field pushes back into the same side: a touch at the
                    // edge of the sticking region; stick and let the stick
                    // guards decide at once.
                    m if m == from => Mode::Stick,
                    m => m,
                };
                let kind = if to == Mode::Stick {
                    EventKind::Stick
                } else {
                    EventKind::Cross { to }
                };
                (to, kind, [0.0, 1.0, 0.0, 0.0])
            }
            Guard::StickLimit(sign) => {
                let to = if sign < 0.0 {
                    Mode::SlipNeg
                } else {
                    Mode::SlipPos
                };
                (to, EventKind::Unstick { to }, self.flow.spring_gradient())
            }
            Guard::Section(_) => return Ok(()),
            Guard::Effect(i) => return self.effect_jump(c, i, obs),
        };
        if to == Mode::Stick {
            y[1] = -self.flow.params().v;
            self.flow.constrain(&mut y);
        }
        self.flow.on_switch(&Switch { from, to, normal }, &mut y);
        self.mode = to;
        self.switches += 1;
        obs.event(&Event {
            t: c.t,
            kind,
            x: self.flow.mechanical(&y),
        });
        self.zeno_guard(c.t)?;
        self.settle(c.t, &mut y, obs);
        self.restart(c.t, y);
        Ok(())
    }

    /// An effect's guard reached zero: its jump map, the Filippov decision
    /// on the new state, a summed Zeno sequence if the effect found one.
    fn effect_jump(
        &mut self,
        c: Crossing<N>,
        i: usize,
        obs: &mut impl Observer,
    ) -> Result<(), SimError> {
        let mut y = c.y;
        let Jump { event, then } = self.flow.jump(i, self.mode, &mut y);
        self.mode = self.classify(&mut y);
        self.switches += 1;
        obs.event(&Event {
            t: c.t,
            kind: event,
            x: self.flow.mechanical(&y),
        });
        self.zeno_guard(c.t)?;
        let mut t = c.t;
        if let Some(Deferred { after: tau, event }) = then {
            // Second order (midpoint) along the new field: tau is below the
            // effect's chattering time, orders of magnitude under any step.
            let mode = self.mode;
            let (mut k1, mut k2) = ([0.0; N], [0.0; N]);
            self.flow.rhs(mode, &y, &mut k1);
            let mut mid = y;
            for (m, k) in mid.iter_mut().zip(&k1) {
                *m += 0.5 * tau * k;
            }
            self.flow.rhs(mode, &mid, &mut k2);
            for (v, k) in y.iter_mut().zip(&k2) {
                *v += tau * k;
            }
            if mode == Mode::Stick {
                y[1] = -self.flow.params().v;
            }
            self.flow.constrain(&mut y);
            t += tau;
            self.mode = self.classify(&mut y);
            self.switches += 1;
            obs.event(&Event {
                t,
                kind: event,
                x: self.flow.mechanical(&y),
            });
        }
        self.settle(t, &mut y, obs);
        self.restart(t, y);
        Ok(())
    }

    /// Lets the effects change their discrete state after a Filippov
    /// decision; each change is reported and the mode decided again (a
    /// contact entered and left at once ends the loop).
    #[inline]
    fn settle(&mut self, t: f64, y: &mut [f64; N], obs: &mut impl Observer) {
        for _ in 0..3 {
            let Some(kind) = self.flow.settle(self.mode, y) else {
                return;
            };
            self.mode = self.classify(y);
            self.switches += 1;
            obs.event(&Event {
                t,
                kind,
                x: self.flow.mechanical(y),
            });
        }
    }

    fn zeno_guard(&mut self, t: f64) -> Result<(), SimError> {
        let ring = self.switch_times.len();
        let k = self.cfg.zeno_count.min(ring);
        let idx = (self.switch_count as usize) % ring;
        self.switch_times[idx] = t;
        self.switch_count += 1;
        if self.switch_count as usize >= k {
            let oldest = self.switch_times[(self.switch_count as usize - k) % ring];
            let span = t - oldest;
            if span < self.cfg.zeno_span {
                return Err(SimError::Zeno { t, count: k, span });
            }
        }
        Ok(())
    }
}

#[inline]
fn dot(a: &State, b: &State) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}
