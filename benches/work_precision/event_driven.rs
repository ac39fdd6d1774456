//! Accuracy and cost of the event-driven Filippov simulator on the paper's
//! stick-slip cycle (v = 1.0 m/s, mu = 0.3).

use stickslip::model::{Params, State};
use stickslip::sim::effects::BodyStriker;
use stickslip::sim::{
    default_initial_state, Event, EventKind, EventLog, Method, Section, SimConfig, SimError,
    Simulator, Stats, Tolerance,
};

use super::timing::{median_time, Timing};

/// The run: 0..T_END s from the machine at rest, stuck to the belt.
pub const T_END: f64 = 40.0;
/// The cycles are measured in [WINDOW_START, T_END], after the transient
/// (the striker's dashpot needs ~15 s to bring the orbit onto the cycle to 1e-8).
pub const WINDOW_START: f64 = 20.0;
/// Event times are compared over the first this many mode switches.
pub const FIRST_EVENTS: usize = 20;

pub fn params() -> Params {
    Params::paper(1.0, 0.3)
}

/// What one run measures.
#[derive(Debug, Clone)]
pub struct Measured {
    /// Mean period over the complete cycles in the window (s).
    pub period: f64,
    /// Mean stick time per cycle over the same cycles (s).
    pub stick: f64,
    /// The first mode switches (stick, unstick, cross): time and kind.
    pub events: Vec<(f64, EventKind)>,
    /// Section crossings (x1' = 0 rising) in the window: time and state.
    pub sections: Vec<(f64, State)>,
    pub stats: Stats,
}

/// Errors of a run against the reference.
#[derive(Debug, Clone, Copy)]
pub struct Errors {
    /// |T - T_ref| / T_ref.
    pub period: f64,
    /// |S - S_ref| / S_ref, S the mean stick time per cycle.
    pub stick: f64,
    /// max |t_i - t_ref,i| over the first 20 switches (s); infinite when the
    /// sequence of kinds differs.
    pub events: f64,
    /// max over the section crossings in the window of
    /// ||x - x_ref||_inf / ||x_ref||_inf (crossings matched by time).
    pub section: f64,
}

pub fn config(method: Method, rtol: f64) -> SimConfig {
    SimConfig {
        tol: Tolerance::new(rtol),
        method,
        section: Some(Section::body_velocity_rising()),
        ..SimConfig::default()
    }
}

/// Simulates 0..T_END and measures the cycle.
pub fn run(method: Method, rtol: f64) -> Result<Measured, SimError> {
    let p = params();
    let mut sim = Simulator::new(
        BodyStriker::new(p),
        default_initial_state(p.v),
        config(method, rtol),
    )?;
    let mut log = EventLog::default();
    sim.advance_to(T_END, &mut log)?;
    Ok(measure(&log.events, sim.stats()))
}

fn measure(events: &[Event], stats: Stats) -> Measured {
    let sections: Vec<(f64, State)> = events
        .iter()
        .filter(|e| e.kind == EventKind::Section && e.t >= WINDOW_START)
        .map(|e| (e.t, e.x))
        .collect();
    let (mut period, mut stick) = (f64::NAN, f64::NAN);
    if sections.len() >= 2 {
        let (a, b) = (sections[0].0, sections[sections.len() - 1].0);
        let cycles = (sections.len() - 1) as f64;
        period = (b - a) / cycles;
        // Stick intervals, clipped to [a, b].
        let mut total = 0.0;
        let mut since: Option<f64> = None;
        for e in events {
            match e.kind {
                EventKind::Stick => since = Some(e.t),
                EventKind::Unstick { .. } => {
                    if let Some(s) = since.take() {
                        total += (e.t.min(b) - s.max(a)).max(0.0);
                    }
                }
                _ => {}
            }
        }
        stick = total / cycles;
    }
    let first = events
        .iter()
        .filter(|e| e.kind != EventKind::Section)
        .take(FIRST_EVENTS)
        .map(|e| (e.t, e.kind))
        .collect();
    Measured {
        period,
        stick,
        events: first,
        sections,
        stats,
    }
}

pub fn errors(m: &Measured, r: &Measured) -> Errors {
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    let events = if m.events.len() != r.events.len()
        || m.events.iter().zip(&r.events).any(|(a, b)| a.1 != b.1)
    {
        f64::INFINITY
    } else {
        m.events
            .iter()
            .zip(&r.events)
            .map(|(a, b)| (a.0 - b.0).abs())
            .fold(0.0, f64::max)
    };
    let mut section: f64 = if m.sections.is_empty() {
        f64::INFINITY
    } else {
        0.0
    };
    for (tr, xr) in &r.sections {
        let Some((_, x)) = m
            .sections
            .iter()
            .min_by(|a, b| (a.0 - tr).abs().total_cmp(&(b.0 - tr).abs()))
        else {
            break;
        };
        let scale = xr.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
        let diff = x
            .iter()
            .zip(xr)
            .fold(0.0_f64, |s, (a, b)| s.max((a - b).abs()));
        section = section.max(diff / scale);
    }
    Errors {
        period: rel(m.period, r.period),
        stick: rel(m.stick, r.stick),
        events,
        section,
    }
}

/// Wall times (s) of a whole run of T_END simulated seconds.
pub fn time_run(method: Method, rtol: f64) -> Timing {
    median_time(5, 61, 0.6, || {
        run(method, rtol).map(|m| m.stats.accepted_steps)
    })
    .0
}
