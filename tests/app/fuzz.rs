#![cfg(feature = "app")]
//! Property-based fuzzing at the edges (proptest, few cases for CI on two
//! cores): scene files with NaN, infinities, 1e308, zero, negative values,
//! huge grids and times, empty strings and unknown keys either load or are
//! refused with a message, never a panic; and any parameter set the UI can
//! send leaves the simulation thread answering within a time budget.

use std::time::{Duration, Instant};

use proptest::prelude::*;
use stickslip::app::{Drive, Session};
use stickslip::model::Params;
use stickslip::scene::Scene;

/// Values at the edges of what a user can type.
fn edge() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("0.0".to_string()),
        Just("-1.0".to_string()),
        Just("1e-300".to_string()),
        Just("\"\"".to_string()),
        Just("100000".to_string()),
        (-10.0f64..10.0).prop_map(|x| format!("{x:e}")),
    ]
}

/// A key of the scene file (some unknown) and where it goes.
fn key() -> impl Strategy<Value = (&'static str, &'static str)> {
    prop_oneof![
        Just(("", "speed")),
        Just(("", "magnification")),
        Just(("", "trace_window")),
        Just(("", "no_such_key")),
        Just(("params", "v")),
        Just(("params", "mu")),
        Just(("params", "m1")),
        Just(("params", "k2")),
        Just(("params", "vcr")),
        Just(("params", "unknown")),
        Just(("sim", "output_dt")),
        Just(("ratios", "beta")),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Any such scene text loads or is refused with a message; never panics.
    #[test]
    fn scene_files_load_or_are_refused(
        entries in proptest::collection::vec((key(), edge()), 0..4),
        initial in proptest::option::of(proptest::collection::vec(edge(), 0..6)),
    ) {
        let mut top = String::new();
        let mut tables = String::new();
        if let Some(xs) = &initial {
            top += &format!("initial = [{}]\n", xs.join(", "));
        }
        for ((table, k), value) in &entries {
            if table.is_empty() {
                top += &format!("{k} = {value}\n");
            } else {
                tables += &format!("[{table}]\n{k} = {value}\n");
            }
        }
        let text = top + &tables;
        match Scene::parse(&text, "fuzz") {
            Ok(_) => {}
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Whatever v and mu the controls or the map send (the sliders' and the
    /// map's ranges and beyond), the simulation thread confirms or refuses
    /// them and keeps answering within 10 s.
    #[test]
    fn sim_thread_stays_responsive(v in prop_oneof![0.0..4.0, Just(0.0), Just(1e6)],
                                  mu in prop_oneof![0.0..1.5, Just(0.0), Just(1e3)]) {
        let mut scene = Scene::load("default").unwrap();
        scene.panels.map = false;
        scene.panels.readout = false;
        let mut s = Session::new(scene, "default", Drive::Headless, true);
        let start = Instant::now();
        s.apply_params(Params { v, mu, ..s.params() });
        // A run of 0.5 s ends (reached, or with the simulator's error).
        let _ = s.run_to(0.5, Duration::from_secs(10));
        prop_assert!(start.elapsed() < Duration::from_secs(12));
        prop_assert!(s.sim_alive());
        // And it still takes a command.
        s.set_paused(true);
        prop_assert!(s.wait_for(Duration::from_secs(5), |l| l.paused));
    }
}
