#![cfg(feature = "app")]
//! The readout's Basins section (issue 16) and the map's hover on a
//! coexisting cell. At v = 1.5 m/s, mu = 0.55, gap 30 mm, r 0.5 two
//! attractors coexist: the orbit with one impact every 0.2006 s and the
//! one with 17 impacts in 6.34 s (`stickslip basins` there: 4 seeded
//! starts already reach both, in about a tenth of a second).

use crate::app_common;
use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use stickslip::analysis::{
    coexisting_cells, AnalysisOptions, AttractorClass, MapCell, MapClass, MapExtent, Regime,
};
use stickslip::app::background::{MapKey, MapPicture};
use stickslip::app::panels::map::hover_text;
use stickslip::app::{App, Drive};
use stickslip::model::{ImpactLaw, Params};
use stickslip::scene::Scene;

const LAW: ImpactLaw = ImpactLaw {
    gap: 0.03,
    restitution: 0.5,
};

/// The impacting scene (gap 30 mm, r 0.5) at v 1.5, mu 0.55, without the
/// map (nothing else to compute), paused.
fn harness() -> Harness<'static, App> {
    let mut scene = Scene::load("impact-regime").unwrap();
    scene.panels.map = false;
    let app = App::with_paused(scene, "impact-regime", Drive::Live, true);
    let mut h = app_common::harness_of(app, 2);
    let mut p = h.state().session.params();
    (p.v, p.mu) = (1.5, 0.55);
    h.state_mut().session.apply_params(p);
    assert_eq!(h.state().session.requested().effects.impact, Some(LAW));
    h.run_steps(2);
    h
}

/// Steps frames until the study is done (the section takes it in).
fn finish(h: &mut Harness<'static, App>) {
    let deadline = Instant::now() + Duration::from_secs(60);
    h.run_steps(2);
    while h.state().panels.readout.basins.busy() {
        assert!(Instant::now() < deadline, "the basins did not finish");
        std::thread::sleep(Duration::from_millis(20));
        h.run_steps(1);
    }
    h.run_steps(2);
}

#[test]
fn basins_find_both_attractors_and_go_stale() {
    let mut h = harness();
    h.get_by_label("Basins: coexisting attractors").click();
    h.run_steps(2);
    h.state_mut().panels.readout.basins.starts = 4;
    h.get_by_label("Find attractors").click();
    finish(&mut h);
    let b = &h.state().panels.readout.basins;
    assert_eq!(b.progress(), (4, 4));
    let r = b.result().expect("a study finished");
    assert_eq!(r.machine.params.v, 1.5);
    assert_eq!(r.machine.impact, Some(LAW));
    let report = r.result.as_ref().expect("the study ran");
    let periodic: Vec<_> = report
        .attractors
        .iter()
        .filter(|a| a.class == AttractorClass::Periodic)
        .collect();
    assert_eq!(periodic.len(), 2, "{:?}", report.attractors);
    // The two orbits of the issue: the period-1 one (T = 0.2006 s as
    // `basins` and `simulate` give it, to its 4 digits) and the 17-impact one.
    let one = periodic.iter().find(|a| a.impacts_per_period == Some(1));
    let many = periodic.iter().find(|a| a.impacts_per_period == Some(17));
    let (one, many) = (one.expect("the 1-impact orbit"), many.expect("17 impacts"));
    assert!(
        (one.period.unwrap() - 0.2006).abs() < 1e-4,
        "{:?}",
        one.period
    );
    assert!(
        (many.period.unwrap() - 6.342).abs() < 1e-3,
        "{:?}",
        many.period
    );
    let total: f64 = report.attractors.iter().map(|a| a.fraction).sum();
    assert!((total - 1.0).abs() < 1e-12, "fractions sum to {total}");
    // Both are listed, named and coloured in the section.
    h.get_by_label("2 coexisting attractors among 4 starts");
    assert!(h.query_all_by_label("periodic").count() >= 2);
    assert!(!b.stale(&h.state().session));

    // Another mu: the study shown is marked stale, not dropped.
    let mut p = h.state().session.params();
    p.mu = 0.5;
    h.state_mut().session.apply_params(p);
    h.run_steps(2);
    assert!(h.state().panels.readout.basins.stale(&h.state().session));
    assert!(h.query_by_label_contains("stale: for v = 1.5").is_some());
}

/// A parameter change while a study runs cancels it; nothing arrives.
#[test]
fn a_parameter_change_cancels_a_running_study() {
    let mut h = harness();
    h.get_by_label("Basins: coexisting attractors").click();
    h.run_steps(1);
    {
        let app = h.state_mut();
        app.panels.readout.basins.starts = 512;
        app.panels.readout.basins.run(&app.session);
    }
    h.run_steps(1);
    assert!(h.state().panels.readout.basins.busy());
    let mut p = h.state().session.params();
    p.mu = 0.5;
    h.state_mut().session.apply_params(p);
    h.run_steps(2);
    let b = &h.state().panels.readout.basins;
    assert!(!b.busy(), "cancelled");
    assert!(b.result().is_none(), "no study arrived");
    let why = b.stopped.clone().unwrap_or_default();
    assert!(why.contains("parameters changed"), "{why}");
}

/// The map's hover on a `coexisting` cell names both attractors: a cell
/// that `map --starts 4` turns coexisting at (1.5, 0.55), and one that the
/// neighbour starts turn coexisting (the equilibrium and a cycle).
#[test]
fn hover_on_a_coexisting_cell_names_both_attractors() {
    let p = Params {
        v: 1.5,
        mu: 0.55,
        ..Scene::load("impact-regime").unwrap().params
    };
    let opts = AnalysisOptions {
        impact: Some(LAW),
        ..AnalysisOptions::default()
    };
    let cell = MapCell {
        v: 1.5,
        mu: 0.55,
        regime: Regime::Other,
        detail: "irregular impacting".into(),
        period: None,
        min_y: 0.1,
        stick_fraction: 0.0,
        evidence: None,
    };
    let cells = coexisting_cells(&p, vec![cell], None, 4, &opts).expect("the basins ran");
    let extent = MapExtent {
        v: (1.5, 1.5, 1),
        mu: (0.55, 0.55, 1),
    };
    let map = |cells: Vec<MapCell>| MapPicture {
        key: MapKey::new(&p, Some(LAW), &extent),
        extent,
        computed: vec![true; cells.len()],
        cells,
        curves: vec![],
        curves_error: None,
        level: 0,
        levels: 1,
        complete: true,
    };
    assert_eq!(cells[0].class(), MapClass::Coexisting);
    let text = hover_text(Some(&map(cells)), 1.5, 0.55);
    assert!(
        text.starts_with("v = 1.500, mu = 0.550: coexisting: "),
        "{text}"
    );
    assert!(text.contains("periodic 0.2006 s 1 impact"), "{text}");
    assert!(text.contains("periodic 6.3419 s 17 impacts"), "{text}");
    assert_eq!(text.matches("coexisting").count(), 1, "said once: {text}");

    let warm = MapCell {
        detail: "coexisting: stable equilibrium and stick-slip cycle".into(),
        period: Some(1.234),
        ..cell_at(1.5, 0.55)
    };
    let text = hover_text(Some(&map(vec![warm])), 1.5, 0.55);
    assert!(
        text.contains("stable equilibrium and stick-slip cycle; the classified orbit's figures: period 1.2340 s"),
        "{text}"
    );
}

fn cell_at(v: f64, mu: f64) -> MapCell {
    MapCell {
        v,
        mu,
        regime: Regime::Other,
        detail: String::new(),
        period: None,
        min_y: 0.0,
        stick_fraction: 0.0,
        evidence: None,
    }
}
