#![cfg(feature = "app")]
//! The Diagram tab (issue 16): the bifurcation diagram along mu through
//! the current point, run to completion on its worker (one column a pixel
//! of the plot), a column clicked to set mu, a box zoom recomputed over
//! the box at the same number of columns, and back / forward from what was
//! kept. A short transient and few points keep it to about a second.

use crate::app_common;
use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use egui_plot::PlotPoint;
use stickslip::analysis::SectionKind;
use stickslip::app::panels::tabs::AnalysisTab;
use stickslip::app::{App, Drive};
use stickslip::model::{MachineParam, ParamName};
use stickslip::scene::Scene;

/// The default scene without the map (nothing else to compute), live but
/// paused, on the Diagram tab.
fn harness() -> Harness<'static, App> {
    let mut scene = Scene::load("default").unwrap();
    scene.panels.map = false;
    let app = App::with_paused(scene, "default", Drive::Live, true);
    let mut h = app_common::harness_of(app, 3);
    h.get_by_label("Diagram").click();
    h.run_steps(2);
    assert_eq!(h.state().panels.tab, AnalysisTab::Diagram);
    h
}

/// Steps frames until the diagram is done (the panel takes it in).
fn finish(h: &mut Harness<'static, App>) {
    let deadline = Instant::now() + Duration::from_secs(60);
    // The click lands in the next frame.
    h.run_steps(2);
    while h.state().panels.diagram.busy() {
        assert!(Instant::now() < deadline, "the diagram did not finish");
        std::thread::sleep(Duration::from_millis(20));
        h.run_steps(1);
    }
    h.run_steps(2);
}

fn screen(h: &Harness<'static, App>, x: f64, y: f64) -> egui::Pos2 {
    let t = h
        .state()
        .panels
        .diagram
        .transform
        .expect("the plot was drawn");
    t.position_from_point(&PlotPoint::new(x, y))
}

#[test]
fn diagram_runs_sets_the_parameter_and_zooms() {
    let mut h = harness();
    {
        let d = &mut h.state_mut().panels.diagram;
        assert_eq!(d.param, MachineParam::Physical(ParamName::Mu));
        assert_eq!(
            d.section,
            SectionKind::Poincare,
            "no impacts: turning points"
        );
        (d.from, d.to, d.transient, d.points) = (0.2, 0.5, 5.0, 12);
    }
    h.get_by_label("Run diagram").click();
    finish(&mut h);
    let d = &h.state().panels.diagram;
    let cols = d.columns();
    let n = d.line().expect("a line was fixed").columns;
    let frame = d.transform.unwrap().frame().width().round() as usize;
    // One a pixel at Run (the y axis' labels change the plot's width by a
    // few points as the points come).
    assert!(
        n >= 100 && n.abs_diff(frame) <= 30,
        "{n} columns, plot {frame}"
    );
    assert_eq!(cols.len(), n, "every value came");
    assert_eq!(d.progress(), (n, n));
    let with_points = cols.iter().filter(|c| c.points.len() == 12).count();
    assert_eq!(with_points, n, "each value records its 12 turning points");
    let (lo, hi) = cols.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), c| {
        (l.min(c.value), h.max(c.value))
    });
    assert_eq!((lo, hi), (0.2, 0.5));

    // Clicking a column sets mu to its value; the diagram stays.
    let pick = &cols[cols.len() / 3];
    let y = 1e3 * pick.points[0].x[0];
    let at = screen(&h, pick.value, y);
    app_common::click(&mut h, at);
    h.run_steps(1);
    let mu = h.state().session.params().mu;
    let step = 0.3 / (n - 1) as f64;
    assert!(
        (mu - pick.value).abs() <= 1.5 * step,
        "mu {mu}, column {}",
        pick.value
    );
    assert!(
        cols.iter().any(|c| c.value == mu),
        "mu {mu} is a column's value"
    );
    assert!(
        !h.state().panels.diagram.busy(),
        "a click does not recompute"
    );

    // A box from mu 0.3 to 0.4 is recomputed there at n columns.
    let ys: Vec<f64> = cols
        .iter()
        .flat_map(|c| c.points.iter().map(|p| 1e3 * p.x[0]))
        .collect();
    let (ylo, yhi) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), y| {
            (l.min(*y), h.max(*y))
        });
    let (a, b) = (screen(&h, 0.3, yhi), screen(&h, 0.4, ylo));
    let mid = egui::pos2(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
    app_common::drag(&mut h, a, &[mid], b);
    finish(&mut h);
    let d = &h.state().panels.diagram;
    let zoom = d.zoom.current().expect("zoomed");
    let px = d.transform.unwrap().dvalue_dpos()[0].abs();
    assert!(
        (zoom.x.0 - 0.3).abs() <= 2.0 * px && (zoom.x.1 - 0.4).abs() <= 2.0 * px,
        "{zoom:?}"
    );
    let zoomed = d.columns();
    assert_eq!(zoomed.len(), n, "the box at full resolution");
    assert!(zoomed
        .iter()
        .all(|c| zoom.x.0 <= c.value && c.value <= zoom.x.1));
    assert_eq!(
        h.state().session.params().mu,
        mu,
        "a zoom does not move the point"
    );

    // Back shows the whole range again, from what was kept (no new run).
    h.get_by_label("< back").click();
    h.run_steps(2);
    let d = &h.state().panels.diagram;
    assert!(d.zoom.current().is_none());
    assert!(!d.busy());
    assert_eq!(d.columns(), cols);
    h.get_by_label("forward >").click();
    h.run_steps(2);
    assert_eq!(h.state().panels.diagram.columns(), zoomed);
}

/// A section that cannot occur is refused before any work: `impact` with
/// the impacts off.
#[test]
fn impact_section_without_impacts_is_refused() {
    let mut h = harness();
    h.state_mut().panels.diagram.section = SectionKind::Impact;
    h.run_steps(2);
    h.get_by_label("Run diagram").click();
    h.run_steps(2);
    let d = &h.state().panels.diagram;
    let e = d.error.clone().expect("refused");
    assert!(e.contains("impacts are off"), "{e}");
    assert!(d.line().is_none() && !d.busy());
}

/// The Diagram tab as drawn (wgpu, software adapter) with a finished
/// diagram along mu through the default point: `tests/snapshots/diagram-panel.png`.
#[test]
fn diagram_tab_matches_its_snapshot() {
    let scene = Scene::load("default").unwrap();
    let mut app = App::new(scene, "default", Drive::Headless);
    app.session
        .run_to(4.0, Duration::from_secs(120))
        .expect("the default scene runs");
    app.panels.tab = AnalysisTab::Diagram;
    let mut h = app_common::rendered(app, stickslip::app::WINDOW_SIZE);
    h.run_steps(3);
    {
        let d = &mut h.state_mut().panels.diagram;
        (d.from, d.to, d.transient, d.points) = (0.15, 0.45, 20.0, 24);
    }
    h.run_steps(1);
    h.get_by_label("Run diagram").click();
    finish(&mut h);
    assert!(!h.state().panels.diagram.columns().is_empty());
    let options = egui_kittest::SnapshotOptions::new()
        .threshold(0.6)
        .max_failed_pixels(400);
    h.snapshot_options("diagram-panel", &options);
}
