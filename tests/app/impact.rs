#![cfg(feature = "app")]
//! The impact effect in the app (egui_kittest, no GPU): the Parameters
//! panel's gap slider and impact switch reach the simulation thread, and
//! the readout's classification of an impact scene is the impacting one.

use std::time::Duration;

use crate::app_common::{drag, harness};

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use stickslip::analysis::Regime;
use stickslip::app::{App, Drive};

const WAIT: Duration = Duration::from_secs(30);

/// Dragging the gap slider (logarithmic, 0.1 mm to 0.2 m) from 10 % to 90 %
/// of its width widens the gap from the scene's 30 mm to about 94 mm, and
/// the simulation thread reports running with that gap; the impact switch
/// then turns the impacts off in the simulation.
/// The app's map cache is one per process (8 maps): the tests of this
/// file run one at a time, so that another test's maps cannot evict the
/// map `map_follows_the_impact_effect` expects to find cached.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn one_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

#[test]
fn gap_slider_and_switch_change_the_simulation() {
    let _serial = one_at_a_time();
    let mut h = harness("impact-regime", Drive::Live);
    let before = h.state().session.requested().effects.impact.unwrap().gap;
    let rect = h.get_by_role_and_label(Role::Slider, "gap (m)").rect();
    let from = egui::pos2(rect.left() + rect.width() * 0.1, rect.center().y);
    let to = egui::pos2(rect.left() + rect.width() * 0.9, rect.center().y);
    drag(&mut h, from, &[], to);
    let after = h.state().session.requested().effects.impact.unwrap().gap;
    assert!(after > 0.05, "gap went from {before} to {after}");
    let app = &mut h.state_mut().session;
    assert!(
        app.wait_for(WAIT, |l| l.effects.impact.is_some_and(|i| i.gap == after)),
        "the simulation did not take the gap {after}"
    );
    h.get_by_role_and_label(Role::CheckBox, "impacts").click();
    h.run_steps(2);
    assert!(h.state().session.requested().effects.impact.is_none());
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
    let _serial = one_at_a_time();
    let mut h = harness("impact-regime", Drive::Headless);
    let app = &mut h.state_mut().session;
    app.run_to(0.5, WAIT).unwrap();
    let c = app
        .analysis()
        .classification()
        .expect("the point was classified");
    let k = c.result.as_ref().unwrap();
    assert_eq!(k.regime, Regime::Impact1, "{k:?}");
    assert_eq!(c.impact, app.requested().effects.impact);
}

/// The map follows the impact effect. In the impact-regime scene the map
/// shown is the impacting one: computed with the scene's impact law, over
/// the panel's box at most `IMPACT_MAP_SIDE` cells a side, with impacting
/// areas, and a computed cell's regime is what the classifier with
/// impacts gives at its (v, mu). Switching the impacts off brings the map
/// without impacts at the panel's pixel resolution (no impacting cell,
/// the same box); switching them on again shows the first map (cached).
#[test]
fn map_follows_the_impact_effect() {
    let _serial = one_at_a_time();
    use stickslip::analysis::{classify, AnalysisOptions};
    use stickslip::app::background::IMPACT_MAP_SIDE;
    use stickslip::app::panels::map::MAX_SIDE;
    let mut h = harness("impact-regime", Drive::Headless);
    h.run_steps(2);
    let law = h.state().session.requested().effects.impact.unwrap();
    let map = |h: &Harness<'static, App>| match h.state().session.analysis().map() {
        Some(Ok(m)) if h.state().session.analysis().map_is_current() => m.clone(),
        other => panic!("no current map: {:?}", other.map(|r| r.is_ok())),
    };
    let edges = |e: &stickslip::analysis::MapExtent| {
        let (dv, dm) = e.steps();
        [
            e.v.0 - 0.5 * dv,
            e.v.1 + 0.5 * dv,
            e.mu.0 - 0.5 * dm,
            e.mu.1 + 0.5 * dm,
        ]
    };
    let with = map(&h);
    assert!(with.complete);
    let (nv, nm) = (with.extent.v.2, with.extent.mu.2);
    assert!(
        nv <= IMPACT_MAP_SIDE && nm <= IMPACT_MAP_SIDE && nv >= 32,
        "{:?}",
        with.extent
    );
    let impacting = with
        .cells
        .iter()
        .filter(|c| c.regime.is_impacting())
        .count();
    assert!(
        impacting > with.cells.len() / 10,
        "{impacting} impacting cells"
    );
    let k = with
        .computed
        .iter()
        .zip(&with.cells)
        .position(|(c, cell)| *c && cell.regime == Regime::Impact1)
        .expect("a computed impact-1 cell");
    let cell = &with.cells[k];
    let p = stickslip::model::Params {
        v: cell.v,
        mu: cell.mu,
        ..h.state().session.params()
    };
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    assert_eq!(classify(&p, &opts).unwrap().regime, cell.regime);

    h.get_by_role_and_label(Role::CheckBox, "impacts").click();
    h.run_steps(3);
    let without = map(&h);
    assert!(without.cells.iter().all(|c| !c.regime.is_impacting()));
    let frame = h.state().panels.map.transform.unwrap().frame().size();
    let side = |x: f32| (x.round() as usize).min(MAX_SIDE);
    assert_eq!(
        (without.extent.v.2, without.extent.mu.2),
        (side(frame.x), side(frame.y))
    );
    assert!(without.extent.v.2 > IMPACT_MAP_SIDE);
    for (a, b) in edges(&with.extent).iter().zip(edges(&without.extent)) {
        assert!(
            (a - b).abs() < 1e-9,
            "{:?} against {:?}",
            with.extent,
            without.extent
        );
    }

    h.get_by_role_and_label(Role::CheckBox, "impacts").click();
    h.run_steps(3);
    let again = map(&h);
    assert!(std::sync::Arc::ptr_eq(&again, &with), "not the cached map");
}
