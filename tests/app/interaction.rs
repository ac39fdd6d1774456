#![cfg(feature = "app")]
//! Interaction tests (egui_kittest, no GPU needed: the mechanism callback
//! draws nothing without its pipeline): clicks on the map, slider drags and
//! bad scenes, checked against what the simulation thread reports back.

use std::time::Duration;

use crate::app_common::{click, drag, harness};

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use stickslip::app::Drive;

const WAIT: Duration = Duration::from_secs(20);

/// A click at the screen position of (v, mu) = (1.25, 0.45) on the map sets
/// the UI's and the simulation's parameters to that point (within one pixel).
#[test]
fn click_on_map_sets_v_and_mu() {
    let mut h = harness("default", Drive::Headless);
    let transform = h.state().panels.map.transform.expect("the map was drawn");
    let target = egui_plot::PlotPoint::new(1.25, 0.45);
    let pos = transform.position_from_point(&target);
    click(&mut h, pos);
    let [dv, dmu] = transform.dvalue_dpos();
    let p = h.state().session.params();
    assert!(
        (p.v - 1.25).abs() <= dv.abs(),
        "v = {} (one pixel = {dv})",
        p.v
    );
    assert!(
        (p.mu - 0.45).abs() <= dmu.abs(),
        "mu = {} (one pixel = {dmu})",
        p.mu
    );
    let (v, mu) = (p.v, p.mu);
    let app = &mut h.state_mut().session;
    assert!(
        app.wait_for(WAIT, |l| l.params.v == v && l.params.mu == mu),
        "the simulation did not take (v, mu)"
    );
}

/// Dragging the v slider to the right raises v, and the running simulation
/// thread reports the new value (the change applied without a restart).
#[test]
fn dragging_the_v_slider_changes_the_simulation() {
    let mut h = harness("default", Drive::Live);
    let before = h.state().session.params().v;
    let rect = h.get_by_role_and_label(Role::Slider, "v (m/s)").rect();
    let from = egui::pos2(rect.left() + rect.width() * 0.25, rect.center().y);
    let to = egui::pos2(rect.left() + rect.width() * 0.75, rect.center().y);
    drag(&mut h, from, &[], to);
    let after = h.state().session.params().v;
    assert!(after > before + 0.5, "v went from {before} to {after}");
    let t_before = h.state().session.live().map_or(0.0, |l| l.t);
    let app = &mut h.state_mut().session;
    assert!(
        app.wait_for(WAIT, |l| l.params.v == after),
        "the simulation did not take v = {after}"
    );
    // The thread kept running (not restarted): time went on from where it was.
    assert!(
        app.wait_for(WAIT, |l| l.t > t_before),
        "the simulation stopped"
    );
    assert!(app.sim_alive());
}

/// A malformed scene file leaves the app running on its current scene,
/// with an error naming the problem on screen.
#[test]
fn bad_scene_shows_an_error_and_keeps_running() {
    let dir = std::env::temp_dir().join(format!("stickslip-bad-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, "speed = \"very fast\"\n[params]\nmu = 0.3\n").unwrap();
    let mut h = harness("point-iii", Drive::Live);
    let before = h.state().session.params();
    h.state_mut().session.load_scene(path.to_str().unwrap());
    h.run_steps(2);
    assert!(
        h.query_by_label_contains("Error:").is_some(),
        "no error on screen"
    );
    let shown = h
        .state()
        .session
        .error()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(shown.contains("speed"), "error shown: {shown}");
    assert_eq!(h.state().session.scene_name(), "point-iii");
    assert_eq!(h.state().session.params(), before);
    // Unknown names too, and the UI and the simulation still run.
    h.state_mut().session.load_scene("no-such-scene");
    h.run_steps(2);
    assert!(h
        .query_by_label_contains("Error: no scene `no-such-scene`")
        .is_some());
    let app = &mut h.state_mut().session;
    let t0 = app.live().map_or(0.0, |l| l.t);
    assert!(
        app.wait_for(WAIT, |l| l.t > t0 + 0.05),
        "the simulation stopped after a bad scene"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// A NaN typed into a parameter is refused with a message; the simulation keeps the last good value.
#[test]
fn non_finite_parameter_is_refused() {
    let mut h = harness("default", Drive::Headless);
    let mut p = h.state().session.params();
    p.mu = f64::NAN;
    h.state_mut().session.apply_params(p);
    h.run_steps(2);
    assert!(h.query_by_label_contains("Error: parameter `mu`").is_some());
    assert!(h.state().session.params().mu.is_finite());
}
