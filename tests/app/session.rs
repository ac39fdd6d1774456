#![cfg(feature = "app")]
//! "Save scene" writes the session as it stands (parameters, effects,
//! integrator, speed, view, map region) and the file reopens identically.

use std::time::Duration;

use stickslip::app::{Drive, Session};
use stickslip::model::Params;
use stickslip::scene::{MapExtent, Scene};
use stickslip::sim::effects::ImpactLaw;
use stickslip::sim::{Method, SimConfig, Tolerance};

const WAIT: Duration = Duration::from_secs(20);

/// Waits until the simulation thread has applied every command sent.
fn settle(s: &mut Session) {
    let g = s.requested().generation;
    assert!(
        s.wait_for(WAIT, |l| l.generation >= g),
        "the simulation did not confirm command {g}"
    );
    s.update();
}

#[test]
fn a_changed_session_saves_and_reopens_identically() {
    let mut s = Session::new(
        Scene::load("default").unwrap(),
        "default",
        Drive::Headless,
        true,
    );
    settle(&mut s);
    let before = s.current_scene();

    // Effects and the map region come with the scene: load a changed one.
    let mut scene = s.current_scene();
    scene.effects.impact = Some(ImpactLaw {
        gap: 0.0125,
        restitution: 0.35,
    });
    scene.effects.energy_audit = true;
    scene.map = MapExtent {
        v: (0.4, 1.6, 7),
        mu: (0.15, 0.55, 5),
    };
    s.set_scene(scene.clone(), "edited");
    // Then what the panels change: parameters, integrator, speed, view.
    let p = Params {
        v: 0.85,
        mu: 0.42,
        c2: 310.0,
        ..s.params()
    };
    s.apply_params(p);
    let cfg = SimConfig {
        tol: Tolerance::new(3e-8),
        method: Method::Dp5,
        ..s.requested().config
    };
    s.apply_config(cfg);
    s.set_speed(2.5);
    s.view_mut().magnification = 12.0;
    s.view_mut().trace_window = 10.0;
    settle(&mut s);
    assert!(s.error().is_none(), "{:?}", s.error());
    assert_eq!(s.scene(), &scene, "the edits went into the scene file");

    let dir = std::env::temp_dir().join(format!("stickslip-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("saved.toml");
    s.save_scene(&path).unwrap();
    let saved = Scene::from_file(&path).unwrap();

    let now = s.current_scene();
    assert_ne!(now, before, "nothing was changed");
    // As the session, each number as set (atol = rtol * 1e-3 without the
    // float noise of that product).
    let expected = stickslip::app::session::save::saved_form(&now).unwrap();
    assert_eq!(saved, expected, "the file does not reopen as the session");
    assert_eq!(saved.params, p);
    assert_eq!(saved.sim.method, Method::Dp5);
    assert_eq!(
        saved.sim.tol,
        Tolerance {
            rtol: 3e-8,
            atol: 3e-11
        }
    );
    assert_eq!(saved.speed, 2.5);
    assert_eq!((saved.magnification, saved.trace_window), (12.0, 10.0));
    assert_eq!(saved.map.v, (0.4, 1.6, 7));
    assert_eq!(saved.effects.impact.map(|i| i.gap), Some(0.0125));
    assert!(saved.effects.energy_audit);

    // A new session on the saved file is the same session, and saves the same file.
    let mut reopened = Session::new(saved.clone(), "saved", Drive::Headless, true);
    settle(&mut reopened);
    assert_eq!(reopened.current_scene(), saved);
    assert_eq!(reopened.live().map(|l| l.params), Some(p));
    let again = dir.join("again.toml");
    reopened.save_scene(&again).unwrap();
    assert_eq!(
        std::fs::read_to_string(&again).unwrap(),
        std::fs::read_to_string(&path).unwrap()
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Saving into a folder that does not exist is an error, not a panic.
#[test]
fn saving_to_an_impossible_path_is_an_error() {
    let s = Session::new(
        Scene::load("default").unwrap(),
        "default",
        Drive::Headless,
        true,
    );
    let path = std::env::temp_dir()
        .join(format!("stickslip-no-such-dir-{}", std::process::id()))
        .join("x.toml");
    assert!(s.save_scene(&path).is_err());
}
