#![cfg(feature = "app")]
//! The Diagram tab's design view (issue 17): a 4 x 4 design map over gap
//! 40..60 mm and gamma 0.6..0.8 at v = 1 m/s, mu = 0.3, r = 0.5 (the
//! impacting scene), run to its end on the view's worker. Every cell gets
//! its attractor, the best stable cell is marked where the power is
//! largest, a click on a cell sets both parameters to its values, and
//! without impacts the view refuses before any work. Sixteen cells take
//! a few seconds.

use crate::app_common;
use std::time::{Duration, Instant};

use crate::cli_common;

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use egui_plot::PlotPoint;
use stickslip::analysis::{design_machine, DesignCell};
use stickslip::app::panels::design::DesignPanel;
use stickslip::app::panels::tabs::{AnalysisTab, DiagramView};
use stickslip::app::{App, Drive};
use stickslip::model::{MachineParam, ParamName};
use stickslip::scene::Scene;

fn scene() -> Scene {
    let mut scene = Scene::load("impact-regime").unwrap();
    scene.panels.map = false;
    scene
}

/// The test's grid: 4 x 4 over gap 0.04..0.06 and gamma 0.6..0.8.
fn small(d: &mut DesignPanel) {
    assert_eq!(d.x, MachineParam::Gap, "the gap along x by default");
    assert_eq!(d.y, MachineParam::Physical(ParamName::Gamma));
    // The scene's gap (30 mm) and gamma lie in the default ranges.
    assert_eq!((d.x_from, d.x_to, d.nx), (0.02, 0.07, 24));
    assert_eq!((d.y_from, d.y_to, d.ny), (0.5, 1.0, 24));
    (d.x_from, d.x_to, d.nx) = (0.04, 0.06, 4);
    (d.y_from, d.y_to, d.ny) = (0.6, 0.8, 4);
}

/// A paused harness of `scene` on the design view.
fn harness(scene: Scene) -> Harness<'static, App> {
    let app = App::with_paused(scene, "impact-regime", Drive::Live, true);
    let mut h = app_common::harness_of(app, 2);
    h.get_by_label("Diagram").click();
    h.run_steps(2);
    h.get_by_label("design").click();
    h.run_steps(2);
    let p = &h.state().panels;
    assert_eq!(p.tab, AnalysisTab::Diagram);
    assert_eq!(p.diagram_view, DiagramView::Design);
    h
}

/// Steps frames until the view's workers are done.
fn finish(h: &mut Harness<'static, App>) {
    let deadline = Instant::now() + Duration::from_secs(120);
    h.run_steps(2);
    while h.state().panels.design.busy() {
        assert!(Instant::now() < deadline, "the design map did not finish");
        std::thread::sleep(Duration::from_millis(20));
        h.run_steps(1);
    }
    h.run_steps(2);
}

#[test]
fn design_map_fills_marks_the_best_cell_and_sets_both_parameters() {
    let mut h = harness(scene());
    small(&mut h.state_mut().panels.design);
    h.run_steps(1);
    h.get_by_label("Run design map").click();
    finish(&mut h);
    let d = &h.state().panels.design;
    assert!(d.error.is_none(), "{:?}", d.error);
    assert_eq!(d.progress(), (16, 16));
    let rows = d.rows();
    assert_eq!(rows.len(), 4);
    let cells: Vec<_> = rows.iter().flatten().flatten().cloned().collect();
    assert_eq!(cells.len(), 16, "every row came");
    // Each cell at its grid value (the ends exact), with an attractor
    // (none failed).
    let g = d.grid().expect("a grid");
    for (k, c) in cells.iter().enumerate() {
        let (i, j) = (k % 4, k / 4);
        assert_eq!((c.x, c.y), (g.x.value(i), g.y.value(j)), "cell {k}");
        assert!(c.error.is_none() && c.shown().is_some(), "cell {k}: {c:?}");
    }
    assert_eq!((cells[0].x, cells[0].y), (0.04, 0.6));
    assert_eq!((cells[15].x, cells[15].y), (0.06, 0.8));
    // Gaps to 53 mm impact (period-1 orbits below gamma 0.8, chaotic
    // impacting at 0.8); at 60 mm the striker no longer reaches the body:
    // 0 W, and a class boundary between.
    for c in &cells {
        let m = c.shown().expect("an attractor");
        assert_eq!(m.delivered_power > 0.0, c.x < 0.055, "{c:?}");
    }
    assert!(!d.marks.boundaries.is_empty(), "the classes differ");
    assert!(d
        .marks
        .boundaries
        .iter()
        .any(|[a, b]| a[0] == b[0] && (a[0] - 0.0566667).abs() < 1e-6));

    // The best stable cell is marked, at the largest stable power.
    let best = cells
        .iter()
        .filter(|c| c.shown().is_some_and(|m| m.stable))
        .max_by(|a, b| {
            let p = |c: &DesignCell| c.shown().unwrap().delivered_power;
            p(a).total_cmp(&p(b))
        })
        .expect("a stable cell");
    assert_eq!(d.marks.best, Some([best.x, best.y]));
    let here = d.marks.here.expect("the current point is marked");
    let gamma = h.state().session.params().gamma();
    assert_eq!(here, [0.03, gamma], "the scene's gap and gamma");
    h.get_by_label_contains("best stable cell");

    // Refine: the search over the box finds at least the best cell's
    // power (its first scan holds every cell of the map), is marked, and
    // its margins are in the status line.
    let best_power = best.shown().unwrap().delivered_power;
    h.get_by_label("Refine optimum").click();
    finish(&mut h);
    let d = &h.state().panels.design;
    let o = d.optimum().expect("a search finished");
    let o = o.result.as_ref().expect("an optimum");
    let [x, y] = [o.at[0], o.at[1]];
    assert!(
        (0.04..=0.06).contains(&x) && (0.6..=0.8).contains(&y),
        "{:?}",
        o.at
    );
    assert!(o.merit.stable);
    assert!(
        o.merit.delivered_power >= best_power * (1.0 - 1e-9),
        "optimum {} W below the best cell's {best_power} W",
        o.merit.delivered_power
    );
    assert_eq!(d.marks.optimum, Some([x, y]));
    h.get_by_label_contains("optimum gap = ");

    // A click on a cell (not the best) sets both parameters exactly.
    let pick = &cells[5];
    assert_ne!([pick.x, pick.y], [best.x, best.y]);
    let t = d.transform.expect("the plot was drawn");
    let at = t.position_from_point(&PlotPoint::new(pick.x, pick.y));
    app_common::click(&mut h, at);
    h.run_steps(1);
    let s = &h.state().session;
    let law = s.requested().effects.impact.expect("impacts still on");
    assert_eq!(law.gap, pick.x, "gap set to the cell's value");
    assert_eq!(law.restitution, 0.5, "the restitution kept");
    // The machine the cell was computed for, to the bit (gamma is a ratio
    // of frequencies, set through the masses and stiffnesses: its value
    // read back rounds in the last bits).
    let g = h.state().panels.design.grid().expect("a grid").clone();
    let cell = design_machine(&g.machine, (&g.x, &g.y), (pick.x, pick.y)).unwrap();
    assert_eq!(s.params(), cell.params, "gamma set to the cell's value");
    assert!((s.params().gamma() - pick.y).abs() <= 1e-12);
    let d = &h.state().panels.design;
    assert!(!d.busy(), "a click does not recompute");
    let [hx, hy] = d.marks.here.expect("the current point is marked");
    assert!(
        hx == pick.x && (hy - pick.y).abs() <= 1e-12,
        "marked at ({hx}, {hy})"
    );
    // Moving the axes' parameters keeps the picture current; another
    // parameter makes it stale.
    assert!(!h.state().panels.design.stale(&h.state().session));
    let mut p = h.state().session.params();
    p.mu = 0.35;
    h.state_mut().session.apply_params(p);
    h.run_steps(2);
    h.get_by_label_contains("stale: the other parameters changed");
}

/// Without impacts the view says so, and Run and Refine refuse before
/// any work.
#[test]
fn without_impacts_the_design_map_is_refused() {
    let mut s = scene();
    s.effects.impact = None;
    let mut h = harness(s);
    h.get_by_label_contains("switch the impacts on");
    h.get_by_label("Run design map").click();
    h.run_steps(2);
    let d = &h.state().panels.design;
    let e = d.error.clone().expect("refused");
    assert!(e.contains("switch the impacts on"), "{e}");
    assert!(!d.busy() && d.grid().is_none());
    h.get_by_label("Refine optimum").click();
    h.run_steps(2);
    let d = &h.state().panels.design;
    assert!(d.error.as_deref().is_some_and(|e| e.contains("impacts")));
    assert!(!d.busy() && d.optimum().is_none());
}

/// The design view as drawn (wgpu, software adapter), the 4 x 4 map
/// finished: `tests/snapshots/design-panel.png`.
#[test]
fn design_view_matches_its_snapshot() {
    let mut app = App::new(scene(), "impact-regime", Drive::Headless);
    app.session
        .run_to(2.0, Duration::from_secs(120))
        .expect("the scene runs");
    app.panels.tab = AnalysisTab::Diagram;
    app.panels.diagram_view = DiagramView::Design;
    let mut h = app_common::rendered(app, stickslip::app::WINDOW_SIZE);
    h.run_steps(3);
    small(&mut h.state_mut().panels.design);
    h.run_steps(1);
    h.get_by_label("Run design map").click();
    finish(&mut h);
    assert_eq!(h.state().panels.design.progress(), (16, 16));
    let options = egui_kittest::SnapshotOptions::new()
        .threshold(0.6)
        .max_failed_pixels(400);
    h.snapshot_options("design-panel", &options);
}

/// The design view and `stickslip design --json` over the same 4 x 4 grid
/// of the same machine pick the same best cell: the analysis'
/// [`best_cell`](stickslip::analysis::best_cell) (the largest power on a
/// stable attractor, any attractor of a cell), and the view's status line
/// names its power as the CLI's JSON does.
#[test]
fn design_view_and_cli_pick_the_same_best_cell() {
    let mut h = harness(scene());
    small(&mut h.state_mut().panels.design);
    h.run_steps(1);
    h.get_by_label("Run design map").click();
    finish(&mut h);
    let d = &h.state().panels.design;
    assert!(d.error.is_none(), "{:?}", d.error);
    let shown = d.marks.best.expect("the view marks a best cell");
    let args = [
        "design",
        "--x",
        "gap",
        "0.04:0.06:4",
        "--y",
        "gamma",
        "0.6:0.8:4",
        "--v",
        "1",
        "--mu",
        "0.3",
        "--impact-gap",
        "0.03",
        "--restitution",
        "0.5",
        "--json",
    ];
    let (code, out, err) = cli_common::run(&args);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let best = &doc["best"];
    let at = [best["x"].as_f64(), best["y"].as_f64()];
    assert_eq!(
        at,
        [Some(shown[0]), Some(shown[1])],
        "CLI {best} vs view {shown:?}"
    );
    let power = best["merit"]["delivered_power"].as_f64().expect("a power");
    h.get_by_label_contains(&format!("best stable cell {power:.4} W"));
}
