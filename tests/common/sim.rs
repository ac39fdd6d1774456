//! Helpers shared by the simulator tests (included with `mod sim_common;`).
#![allow(dead_code)]

use stickslip::model::{Params, State};
use stickslip::sim::effects::{BodyAlone, BodyStriker, EnergyAudit};
use stickslip::sim::{Event, EventKind, Method, Recorder, SimConfig, Simulator, Tolerance};

pub fn cfg(rtol: f64, method: Method) -> SimConfig {
    SimConfig {
        tol: Tolerance::new(rtol),
        method,
        ..SimConfig::default()
    }
}

pub fn full(p: Params, x0: State, c: SimConfig) -> Simulator<BodyStriker, 4> {
    Simulator::new(BodyStriker::new(p), x0, c).expect("valid setup")
}

pub fn body(p: Params, x0: State, c: SimConfig) -> Simulator<BodyAlone, 2> {
    Simulator::new(BodyAlone::new(p), x0, c).expect("valid setup")
}

pub fn audited(p: Params, x0: State, c: SimConfig) -> Simulator<EnergyAudit, 6> {
    Simulator::new(EnergyAudit::new(p), x0, c).expect("valid setup")
}

/// Events of a full run from the default start to t_end.
pub fn events(p: Params, c: SimConfig, t_end: f64) -> Vec<Event> {
    let mut sim = full(p, stickslip::sim::default_initial_state(p.v), c);
    let mut rec = Recorder::default();
    sim.advance_to(t_end, &mut rec).expect("run completes");
    rec.events
}

/// Times of the events of one kind.
pub fn times(events: &[Event], kind: EventKind) -> Vec<f64> {
    events
        .iter()
        .filter(|e| e.kind.same_kind(kind))
        .map(|e| e.t)
        .collect()
}

/// Mean spacing of successive times inside [a, b].
pub fn mean_period(ts: &[f64], a: f64, b: f64) -> f64 {
    let w: Vec<f64> = ts.iter().copied().filter(|t| *t >= a && *t <= b).collect();
    assert!(w.len() >= 3, "too few cycles in [{a}, {b}]");
    (w[w.len() - 1] - w[0]) / (w.len() - 1) as f64
}
