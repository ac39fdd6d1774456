#![cfg(feature = "app")]
//! The impact effect in the app (egui_kittest, no GPU): the Parameters
//! panel's gap slider and impact switch reach the simulation thread, and
//! the readout's classification of an impact scene is the impacting one.

use std::time::Duration;

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use stickslip::analysis::Regime;
use stickslip::app::{App, Drive, WINDOW_SIZE};
use stickslip::scene::Scene;

const WAIT: Duration = Duration::from_secs(30);

fn harness(scene: &str, drive: Drive) -> Harness<'static, App> {
    let app = App::new(Scene::load(scene).unwrap(), scene, drive);
    let mut h = Harness::builder()
        .with_size(WINDOW_SIZE)
        .with_max_steps(16)
        .build_ui_state(|ui, app: &mut App| app.frame(ui), app);
    h.run_steps(3);
    h
}

/// Dragging the gap slider (logarithmic, 0.1 mm to 0.2 m) from 10 % to 90 %
/// of its width widens the gap from the scene's 30 mm to about 94 mm, and
/// the simulation thread reports running with that gap; the impact switch
/// then turns the impacts off in the simulation.
#[test]
fn gap_slider_and_switch_change_the_simulation() {
    let mut h = harness("impact-regime", Drive::Live);
    let before = h.state().session.scene.effects.impact.unwrap().gap;
    let rect = h.get_by_role_and_label(Role::Slider, "gap (m)").rect();
    let from = egui::pos2(rect.left() + rect.width() * 0.1, rect.center().y);
    let to = egui::pos2(rect.left() + rect.width() * 0.9, rect.center().y);
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    h.hover_at(to);
    h.run_steps(1);
    h.drop_at(to);
    h.run_steps(2);
    let after = h.state().session.scene.effects.impact.unwrap().gap;
    assert!(after > 0.05, "gap went from {before} to {after}");
    let app = &mut h.state_mut().session;
    assert!(
        app.wait_for(WAIT, |l| l.effects.impact.is_some_and(|i| i.gap == after)),
        "the simulation did not take the gap {after}"
    );
    h.get_by_role_and_label(Role::CheckBox, "impacts").click();
    h.run_steps(2);
    assert!(h.state().session.scene.effects.impact.is_none());
    let app = &mut h.state_mut().session;
    assert!(
        app.wait_for(WAIT, |l| l.effects.impact.is_none()),
        "the simulation kept its impacts"
    );
    assert!(app.sim_alive());
}

/// The readout classifies an impact scene with its impacts: the
/// impact-regime scene (30 mm, r 0.5) is a slip cycle with one impact per
/// period, where the machine without impacts is a stick-slip cycle (IV).
#[test]
fn readout_classifies_with_impacts() {
    let mut h = harness("impact-regime", Drive::Headless);
    let app = &mut h.state_mut().session;
    app.run_to(0.5, WAIT).unwrap();
    let c = app
        .analysis
        .classification()
        .expect("the point was classified");
    let k = c.result.as_ref().unwrap();
    assert_eq!(k.regime, Regime::Impact1, "{k:?}");
    assert_eq!(c.impact, app.scene.effects.impact);
}
