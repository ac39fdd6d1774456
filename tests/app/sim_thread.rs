#![cfg(feature = "app")]
//! The simulation thread: deterministic when driven by `RunTo`, exact
//! fixed steps when paused, parameter changes applied in place, and a
//! clean join on drop.

use std::time::{Duration, Instant};

use stickslip::app::sim_thread::{SimCommand, SimThread, SimUpdate, FIXED_STEP};
use stickslip::model::Params;
use stickslip::sim::effects::Effects;
use stickslip::sim::{default_initial_state, SceneSimulator, SimConfig};

fn spawn(paused: bool) -> SimThread {
    let p = Params::default();
    let sim = SceneSimulator::new(
        p,
        Effects::default(),
        default_initial_state(p.v),
        SimConfig::default(),
    )
    .unwrap();
    SimThread::spawn(sim, 1.0, paused).unwrap()
}

/// Waits for the first update satisfying `pred`, collecting all samples on the way.
fn until(t: &SimThread, pred: impl Fn(&SimUpdate) -> bool) -> (SimUpdate, Vec<[f64; 4]>) {
    let deadline = Instant::now() + Duration::from_secs(30);
    let mut xs = Vec::new();
    while Instant::now() < deadline {
        if let Some(u) = t.wait(Duration::from_millis(100)) {
            xs.extend(u.samples.iter().map(|s| s.x));
            if pred(&u) {
                return (u, xs);
            }
        }
    }
    panic!("no such update within 30 s");
}

/// Two threads driven to the same time produce bit-identical samples (no clock involved).
#[test]
fn run_to_is_deterministic() {
    let runs: Vec<Vec<[f64; 4]>> = (0..2)
        .map(|_| {
            let t = spawn(true);
            t.send(SimCommand::RunTo(1.5));
            until(&t, |u| u.t >= 1.5 && u.paused).1
        })
        .collect();
    assert!(runs[0].len() > 100);
    assert_eq!(runs[0], runs[1]);
}

/// While paused, Step advances simulated time by exactly one fixed step.
#[test]
fn step_advances_one_fixed_step() {
    let t = spawn(true);
    t.send(SimCommand::RunTo(0.5));
    let (u0, _) = until(&t, |u| u.t >= 0.5);
    t.send(SimCommand::Step);
    let (u1, _) = until(&t, |u| u.t > u0.t);
    assert!(
        (u1.t - u0.t - FIXED_STEP).abs() < 1e-12,
        "{} -> {}",
        u0.t,
        u1.t
    );
}

/// New parameters apply to the running simulator without resetting its time.
#[test]
fn set_params_applies_in_place() {
    let t = spawn(false);
    let (u0, _) = until(&t, |u| u.t > 0.1);
    t.send(SimCommand::SetParams(Params::paper(1.7, 0.45)));
    let (u1, _) = until(&t, |u| u.params.v == 1.7 && u.params.mu == 0.45);
    assert!(u1.t >= u0.t, "time went back from {} to {}", u0.t, u1.t);
    assert!(!u1.restarted);
}

/// A refused setting is reported and the thread keeps going; dropping joins it.
#[test]
fn bad_setting_is_reported_and_drop_joins() {
    let t = spawn(true);
    t.send(SimCommand::SetSpeed(f64::NAN));
    let (u, _) = until(&t, |u| u.error.is_some());
    assert!(u.error.unwrap().to_string().contains("speed"));
    t.send(SimCommand::RunTo(0.2));
    until(&t, |u| u.t >= 0.2);
    assert!(t.is_alive());
    let start = Instant::now();
    drop(t);
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "join took {:?}",
        start.elapsed()
    );
}
