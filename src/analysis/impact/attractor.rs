//! What the machine with impacts settles to from its start (stuck to the
//! belt at rest): no impacts, a held contact, a periodic impacting orbit
//! (pinned down by shooting on the impact section, with its multipliers),
//! chattering-and-contact, or irregular impacting.
//!
//! # How it decides
//! After the transient a window of `40 fast periods x returns` is watched
//! and split in halves. The motion counts as settled when both halves
//! agree: impacts in both or in neither, contacts in both or in neither, a
//! window without impacts not growing (the largest |x2 - x1| over the last
//! fifth of its second half not 1% above that of its first half), and,
//! with contacts, the states at the releases repeating (the return map
//! on the release section, contact force zero, at a fixed point: the
//! period is the time between the repeating releases). An unsettled window is followed by another, up to
//! [`MAX_WINDOWS`]: a chattering transient can die into a quiet spell of
//! slowly growing motion and come back as periodic impacts a hundred
//! seconds later, which one window would label chatter-contact or "no
//! impacts". Irregular impacting without contacts is accepted at once (it
//! is what chaotic impacting looks like; waiting would cost every such
//! cell of a map four more windows).

use serde::Serialize;

use crate::model::{Params, State};
use crate::sim::effects::{ImpactEvent, ImpactLaw, Impacting};
use crate::sim::{
    default_initial_state, Event, EventKind, Mode, Observer, Section, SimConfig, Simulator,
    Tolerance,
};

use super::orbit::{find_impact_orbit, ImpactOrbit};
use super::orbit_search::{converging_orbit, MAX_ORBIT_IMPACTS};
use crate::analysis::attractors::{spectrum_from, two_windows, LyapunovSettings, LyapunovSpectrum};
use crate::analysis::evidence::{aperiodic_verdict, Aperiodic, AperiodicVerdict, Approach};
use crate::analysis::options::CLASSIFY_STEPS;
use crate::analysis::stick_watch::StickWatch;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// Most windows watched before the last one decides, settled or not.
pub const MAX_WINDOWS: usize = 5;

/// Most releases over which a repeat of chattering-and-contact motion is
/// looked for (orbits without contacts are searched up to
/// [`MAX_ORBIT_IMPACTS`] impacts per period).
pub const MAX_REPEAT: usize = 64;

/// What the machine with impacts settles to.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ImpactRegime {
    /// No impact after the transient (the gap is wider than the motion).
    NoImpacts,
    /// No impact after the transient, striker and body held in contact.
    ContactHeld,
    /// A stable periodic orbit with `orbit.impacts` impacts per period
    /// that the trajectory approaches (how fast: `approach`).
    Periodic {
        orbit: Box<ImpactOrbit>,
        approach: Approach,
    },
    /// Chattering summed to contact phases on a periodic attractor: the
    /// releases repeat every `contacts_per_period` contacts, `period` s.
    ChatterContact {
        period: f64,
        contacts_per_period: usize,
        impacts_per_second: f64,
        impact_velocity: f64,
        delivered_power: f64,
    },
    /// No orbit closes and lambda1 > 0 beyond its spread over two window
    /// lengths that agree: chaos.
    Chaotic {
        rates: ImpactRates,
        exponents: Box<LyapunovSpectrum>,
        verdict: Box<AperiodicVerdict>,
    },
    /// No orbit closes, two exponents stay at 0 as the window grows and the
    /// section lies on closed curves: motion on a torus.
    QuasiPeriodic {
        rates: ImpactRates,
        exponents: Box<LyapunovSpectrum>,
        verdict: Box<AperiodicVerdict>,
    },
    /// No orbit of up to `searched` impacts per period closed and neither
    /// chaos nor a torus was confirmed (`verdict` says what was seen, None
    /// where the motion changed kind before the exponents were counted):
    /// still settling when the last window ended.
    Transient {
        rates: ImpactRates,
        verdict: Option<Box<AperiodicVerdict>>,
        /// When the deciding window ended (s).
        until: f64,
        searched: usize,
    },
    /// Chattering with contacts whose releases do not repeat: through the
    /// summed chattering the saltation matrices, and so the exponents,
    /// are undefined, so nothing finer can be said.
    Irregular { rates: ImpactRates },
}

/// What the impacts of the deciding window did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ImpactRates {
    pub impacts_per_second: f64,
    /// Mean closing velocity w- (m/s).
    pub impact_velocity: f64,
    /// Energy of the blows per second (W).
    pub delivered_power: f64,
}

impl ImpactRegime {
    /// Short label for tables.
    pub fn label(&self) -> String {
        match self {
            Self::NoImpacts => "no impacts".into(),
            Self::ContactHeld => "contact held".into(),
            Self::Periodic { orbit, .. } => format!(
                "periodic impacting, {} impact{} per period{}",
                orbit.impacts,
                if orbit.impacts == 1 { "" } else { "s" },
                if orbit.sticks { ", with stick" } else { "" }
            ),
            Self::ChatterContact {
                contacts_per_period,
                ..
            } => format!(
                "chattering and contact, {contacts_per_period} contact{} per period",
                if *contacts_per_period == 1 { "" } else { "s" }
            ),
            Self::Chaotic { exponents, .. } => {
                format!("chaotic impacting, lambda1 = {:.3} /s", exponents.largest())
            }
            Self::QuasiPeriodic { .. } => "quasi-periodic impacting".into(),
            Self::Transient { until, .. } => {
                format!("transient impacting, still settling at t = {until:.0} s")
            }
            Self::Irregular { .. } => "irregular impacting".into(),
        }
    }
}

/// What one half of a window saw.
#[derive(Debug, Default, Clone, Copy)]
struct Half {
    impacts: usize,
    contacts: usize,
    /// Largest |x2 - x1| sampled over the last fifth of the half (the
    /// envelope at its end: growing motion has a larger one in the second
    /// half, decaying or steady motion not).
    tail_z: f64,
}

/// Watches one window: impacts (pre-impact states), contacts, releases
/// (their states), the smallest y = x1' + v and the time stuck.
#[derive(Default)]
struct Attractor {
    /// The window's start and the length of its halves (s).
    start: f64,
    half_len: f64,
    halves: [Half; 2],
    pre: Vec<(f64, State)>,
    /// Upward crossings of x1' = 0 (a second section, for motion with few
    /// impacts per turn).
    turns: Vec<(f64, State)>,
    released: Vec<(f64, State)>,
    stick: StickWatch,
}

impl Attractor {
    fn contacts(&self) -> usize {
        self.halves[0].contacts + self.halves[1].contacts
    }

    fn half(&mut self, t: f64) -> &mut Half {
        &mut self.halves[usize::from(t >= self.start + self.half_len)]
    }

    /// Whether the two halves agree (see the module docs).
    fn settled(&self) -> bool {
        let [a, b] = self.halves;
        if (a.impacts > 0) != (b.impacts > 0) || (a.contacts > 0) != (b.contacts > 0) {
            return false;
        }
        if a.impacts == 0 && b.impacts == 0 {
            return b.tail_z <= a.tail_z * (1.0 + 1e-2) + 1e-12;
        }
        a.contacts == 0 || repeat(&self.released).is_some()
    }
}

impl Observer for Attractor {
    fn sample(&mut self, s: &crate::sim::Sample) {
        self.stick.sample(s);
        let z = (s.x[2] - s.x[0]).abs();
        let into = ((s.t - self.start) / self.half_len).fract();
        if into >= 0.8 {
            let h = self.half(s.t);
            h.tail_z = h.tail_z.max(z);
        }
    }
    fn event(&mut self, e: &Event) {
        self.stick.event(e);
        if e.kind == EventKind::Section {
            self.turns.push((e.t, e.x));
        }
        match e.kind.impact_event() {
            Some(ImpactEvent::Impact { before: [u1, u2] }) => {
                self.half(e.t).impacts += 1;
                self.pre.push((e.t, [e.x[0], u1, e.x[2], u2]));
            }
            Some(ImpactEvent::Contact) => {
                self.half(e.t).contacts += 1;
            }
            Some(ImpactEvent::Release) => {
                self.released.push((e.t, e.x));
            }
            _ => {}
        }
    }
}

/// The k <= 8, smallest first, with which the last states nearly repeat
/// (1e-4 of their size, as the impact section's first guesses).
fn repeats(states: &[(f64, State)]) -> impl Iterator<Item = usize> + '_ {
    let n = states.len();
    let scale = |x: &State| 1e-3 + x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    (1..=MAX_REPEAT.min(n.saturating_sub(1))).filter(move |&k| {
        let (a, b) = (states[n - 1 - k].1, states[n - 1].1);
        let gap = (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
        gap < 1e-4 * scale(&b)
    })
}

/// The smallest such k.
fn repeat(states: &[(f64, State)]) -> Option<usize> {
    repeats(states).next()
}

/// What the window after the transient showed besides the regime.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WindowStats {
    /// Smallest y = x1' + v seen (samples every 1/40 fast period, and 0 at a stick).
    pub min_y: f64,
    /// Time stuck / window length.
    pub stick_fraction: f64,
    /// Contacts entered and released in the window.
    pub contacts: usize,
    pub releases: usize,
    /// Length of the window (s) and when it ended.
    pub window: f64,
    pub end: f64,
    /// The state then: on the attractor (a warm start for a neighbour).
    pub state: State,
}

/// Simulates from the machine's start (stuck to the belt at rest) past the
/// transient and decides what the impacts do; a periodic attractor is
/// pinned down by shooting with its multipliers.
pub fn impact_regime(
    p: &Params,
    law: &ImpactLaw,
    opts: &AnalysisOptions,
) -> Result<ImpactRegime, AnalysisError> {
    impact_attractor(p, law, opts).map(|(r, _)| r)
}

/// [`impact_regime`] with what the deciding window saw besides the impacts.
pub(crate) fn impact_attractor(
    p: &Params,
    law: &ImpactLaw,
    opts: &AnalysisOptions,
) -> Result<(ImpactRegime, WindowStats), AnalysisError> {
    impact_attractor_from(p, law, default_initial_state(p.v), opts)
}

/// [`impact_attractor`] from the state `x0` instead of the stuck start
/// (a warm start on a neighbour's orbit).
pub(crate) fn impact_attractor_from(
    p: &Params,
    law: &ImpactLaw,
    x0: State,
    opts: &AnalysisOptions,
) -> Result<(ImpactRegime, WindowStats), AnalysisError> {
    watch_attractor(p, law, x0, opts).map_err(|e| e.over_budget(p, "the impacting classification"))
}

/// [`impact_attractor_from`] before a spent budget is named.
fn watch_attractor(
    p: &Params,
    law: &ImpactLaw,
    x0: State,
    opts: &AnalysisOptions,
) -> Result<(ImpactRegime, WindowStats), AnalysisError> {
    p.validate()?;
    law.validate()?;
    // One budget for the transient and every window: chattering or a
    // stiff set stops in seconds with the cause named, not after hours.
    let cfg = SimConfig {
        tol: Tolerance::new(opts.sim_rtol.min(1e-8)),
        max_steps: Some(CLASSIFY_STEPS),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(*p, *law), x0, cfg)?;
    // In 1 s slices, so a cancelled request stops soon.
    while sim.t() < opts.transient {
        opts.cancel.check()?;
        sim.advance_to((sim.t() + 1.0).min(opts.transient), &mut ())?;
    }
    sim.set_config(SimConfig {
        output_dt: Some(p.fast_period() / 40.0),
        section: Some(Section::body_velocity_rising()),
        ..cfg
    })?;
    let window = 40.0 * p.fast_period() * opts.returns as f64;
    let mut start = sim.t();
    let mut attempt = 1;
    let (mut seen, before) = loop {
        opts.cancel.check()?;
        let before = sim.flow().tally();
        let mut seen = Attractor {
            start,
            half_len: 0.5 * window,
            stick: StickWatch::new(p.v, (sim.mode() == Mode::Stick).then_some(start)),
            ..Attractor::default()
        };
        sim.advance_to(start + window, &mut seen)?;
        if seen.settled() || attempt >= MAX_WINDOWS {
            break (seen, before);
        }
        attempt += 1;
        start = sim.t();
    };
    seen.stick.close(sim.t());
    let stats = WindowStats {
        min_y: seen.stick.least_y(),
        stick_fraction: (seen.stick.stick_time / window).clamp(0.0, 1.0),
        contacts: seen.contacts(),
        releases: seen.released.len(),
        window,
        end: sim.t(),
        state: sim.state(),
    };
    let after = sim.flow().tally();
    let rate = (after.impacts - before.impacts) as f64 / window;
    let power = (after.delivered - before.delivered) / window;
    let count = (after.impacts - before.impacts).max(1) as f64;
    let velocity = (after.sum_w - before.sum_w) / count;
    let rates = ImpactRates {
        impacts_per_second: rate,
        impact_velocity: velocity,
        delivered_power: power,
    };
    if seen.pre.is_empty() {
        let r = if sim.flow().in_contact() {
            ImpactRegime::ContactHeld
        } else {
            ImpactRegime::NoImpacts
        };
        return Ok((r, stats));
    }
    if seen.contacts() > 0 {
        let r = match repeat(&seen.released) {
            Some(k) => {
                let n = seen.released.len();
                ImpactRegime::ChatterContact {
                    period: seen.released[n - 1].0 - seen.released[n - 1 - k].0,
                    contacts_per_period: k,
                    impacts_per_second: rate,
                    impact_velocity: velocity,
                    delivered_power: power,
                }
            }
            None => ImpactRegime::Irregular { rates },
        };
        return Ok((r, stats));
    }
    let mut pre = seen.pre;
    let mut turns = seen.turns;
    let mut stats = stats;
    if let Some((orbit, approach)) = converging_orbit(p, law, &pre, opts)? {
        return Ok((ImpactRegime::Periodic { orbit, approach }, stats));
    }
    let mut verdict: Option<Box<AperiodicVerdict>> = None;
    loop {
        // One more window: the orbit search and the exponents look at the
        // last two, so a slow approach or a long orbit shows.
        attempt += 1;
        opts.cancel.check()?;
        let mut more = Attractor {
            start: sim.t(),
            half_len: 0.5 * window,
            ..Attractor::default()
        };
        sim.advance_to(sim.t() + window, &mut more)?;
        stats.end = sim.t();
        stats.state = sim.state();
        let transient = |verdict| ImpactRegime::Transient {
            rates,
            verdict,
            until: stats.end,
            searched: MAX_ORBIT_IMPACTS,
        };
        if more.contacts() > 0 || more.pre.is_empty() {
            // The motion changed its kind: still a transient.
            return Ok((transient(verdict), stats));
        }
        pre.extend(more.pre);
        turns.extend(more.turns);
        keep_recent(&mut pre, stats.end - 2.0 * window);
        keep_recent(&mut turns, stats.end - 2.0 * window);
        if let Some((orbit, approach)) = converging_orbit(p, law, &pre, opts)? {
            return Ok((ImpactRegime::Periodic { orbit, approach }, stats));
        }
        // The exponents after the second window, and again after the last
        // (a transient may have ended): windows between only search orbits.
        if verdict.is_some() && attempt < MAX_WINDOWS {
            continue;
        }
        let section = if turns.len() > pre.len() {
            &turns
        } else {
            &pre
        };
        let points: Vec<State> = section.iter().map(|s| s.1).collect();
        let Named {
            spectrum,
            verdict: v,
        } = name_aperiodic(p, law, sim.state(), &points, window, opts)?;
        let (exponents, v) = (Box::new(spectrum), Box::new(v));
        match v.class {
            Aperiodic::Chaotic => {
                let r = ImpactRegime::Chaotic {
                    rates,
                    exponents,
                    verdict: v,
                };
                return Ok((r, stats));
            }
            Aperiodic::QuasiPeriodic => {
                let r = ImpactRegime::QuasiPeriodic {
                    rates,
                    exponents,
                    verdict: v,
                };
                return Ok((r, stats));
            }
            Aperiodic::Transient => verdict = Some(v),
        }
        if attempt >= MAX_WINDOWS {
            return Ok((transient(verdict), stats));
        }
    }
}

/// Drops the states before `t0`.
fn keep_recent(v: &mut Vec<(f64, State)>, t0: f64) {
    let from = v.iter().position(|s| s.0 >= t0).unwrap_or(v.len());
    v.drain(..from);
}

/// `orbit` on its least number of impacts. Shooting on k impacts also
/// converges on an orbit of d impacts (d dividing k) run k/d times, and
/// the window's states can repeat first at such a k: a slow spiral onto
/// the orbit (complex multipliers near a quarter turn) comes back nearly
/// in place after four impacts before it does after one. Where the
/// closing velocities repeat every d impacts and shooting on d closes on
/// the same orbit (k/d of its periods make the first's), that is the
/// orbit.
pub(super) fn least_period(
    p: &Params,
    law: &ImpactLaw,
    orbit: ImpactOrbit,
    opts: &AnalysisOptions,
) -> ImpactOrbit {
    let k = orbit.impacts;
    let w = &orbit.impact_velocities;
    for d in (1..k).filter(|d| k % d == 0) {
        let repeats = (d..w.len()).all(|i| (w[i] - w[i - d]).abs() <= 1e-6 * w[i].abs() + 1e-9);
        if !repeats {
            continue;
        }
        if let Ok(o) = find_impact_orbit(p, law, orbit.x0, d, opts) {
            let cover = o.period * (k / d) as f64;
            if o.stable && (cover - orbit.period).abs() <= 1e-6 * orbit.period {
                return o;
            }
        }
    }
    orbit
}

/// A spectrum run and the verdict on it.
struct Named {
    spectrum: LyapunovSpectrum,
    verdict: AperiodicVerdict,
}

/// No orbit closes on the last two windows' impacts and there are no
/// contacts: the Lyapunov spectrum over one more window (read at its half
/// and its end) from where they ended,
/// and the section points, tell chaos from a torus from motion still
/// settling ([`aperiodic_verdict`]).
fn name_aperiodic(
    p: &Params,
    law: &ImpactLaw,
    x: State,
    section: &[State],
    window: f64,
    opts: &AnalysisOptions,
) -> Result<Named, AnalysisError> {
    // One window counted, read at its half and its end: the map's cost of
    // an aperiodic cell stays that of one spectrum over a window.
    let settings = LyapunovSettings {
        transient: 0.1 * window,
        time: window,
        rtol: opts.sim_rtol.min(1e-8),
        ..LyapunovSettings::default()
    };
    let spectrum = spectrum_from(Impacting::new(*p, *law), x, &settings, opts)?;
    let verdict = aperiodic_verdict(two_windows(&spectrum), section);
    Ok(Named { spectrum, verdict })
}
