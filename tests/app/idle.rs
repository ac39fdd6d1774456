//! A paused window is idle: once the map and the readout are done, the
//! default scene with every panel shown asks for nothing more (issue 18:
//! it drew two frames a second forever, the map asking for itself again
//! at 277 and 278 cells as the panel's width followed the map's status),
//! on the Map tab, on the Diagram tab with a finished diagram, and on its
//! branch view with a finished branch and a finished basins study in the
//! readout, and on its design view with a finished design map and
//! optimum (the impacting scene, without its map).

use std::time::{Duration, Instant};

use egui_kittest::Harness;
use stickslip::app::panels::tabs::{AnalysisTab, DiagramView};
use stickslip::app::{App, Drive, WINDOW_SIZE};
use stickslip::scene::Scene;

/// The app and whether each of its updates reported a change.
type State = (App, Vec<bool>);

/// Whether the map shown (if the scene shows it) is the finished one
/// asked for and the current point is classified.
fn done(app: &App) -> bool {
    let a = app.session.analysis();
    let map = matches!(a.map(), Some(Ok(m)) if m.complete) && a.map_is_current();
    let map = map || !app.session.view().panels.map;
    map && a.classification().is_some() && !a.busy()
}

/// Whether a panel's own worker is still running.
fn panels_busy(app: &App) -> bool {
    let p = &app.panels;
    p.diagram.busy() || p.branch.busy() || p.design.busy() || p.readout.basins.busy()
}

/// The paused default scene with every panel, after `setup` (run on the
/// app once the first frames are drawn) and once everything it started
/// is done.
fn settled(setup: impl FnOnce(&mut App)) -> Harness<'static, State> {
    let scene = Scene::load("default").expect("the default scene");
    let shown = scene.panels;
    assert!(shown.map && shown.readout && shown.controls && shown.phase && shown.traces);
    settled_on(scene, setup)
}

/// [`settled`] on `scene`.
fn settled_on(scene: Scene, setup: impl FnOnce(&mut App)) -> Harness<'static, State> {
    let app = App::with_paused(scene, "default", Drive::Live, true);
    let mut h = Harness::builder()
        .with_size(WINDOW_SIZE)
        .with_max_steps(16)
        .build_ui_state(
            |ui, s: &mut State| {
                let changed = s.0.update();
                s.1.push(changed);
                s.0.ui(ui);
            },
            (app, Vec::new()),
        );
    h.run_steps(3);
    setup(&mut h.state_mut().0);
    h.run_steps(3);
    let deadline = Instant::now() + Duration::from_secs(300);
    while !done(&h.state().0) || panels_busy(&h.state().0) {
        assert!(Instant::now() < deadline, "the analysis did not finish");
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    // A few frames for the layout to follow the finished map.
    h.run_steps(3);
    h
}

/// Twenty frames later nothing changed, nothing was asked for again and
/// no frame was asked for.
fn assert_idle(h: &mut Harness<'static, State>) {
    let region = h.state().0.session.requested().map_region;
    let before = h.state().1.len();
    for _ in 0..20 {
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    let s = h.state();
    let changes = s.1[before..].iter().filter(|c| **c).count();
    assert_eq!(changes, 0, "paused and done, yet updates reported changes");
    assert_eq!(s.0.session.requested().map_region, region, "map re-asked");
    assert!(done(&s.0), "analysis started again while idle");
    assert!(!panels_busy(&s.0), "a panel's worker started again");
    assert!(!h.ctx.has_requested_repaint(), "a frame was asked for");
}

#[test]
fn paused_default_scene_settles_and_stays_idle() {
    let mut h = settled(|_| {});
    assert_idle(&mut h);
}

/// On the Diagram tab, with a small diagram run to its end.
#[test]
fn paused_on_the_diagram_tab_stays_idle() {
    let mut h = settled(|app| {
        app.panels.tab = AnalysisTab::Diagram;
        let d = &mut app.panels.diagram;
        (d.transient, d.points) = (5.0, 8);
        d.run(&app.session, 60);
    });
    assert_eq!(h.state().0.panels.diagram.columns().len(), 60);
    assert_idle(&mut h);
}

/// On the Diagram tab's branch view, with a branch continued to its ends
/// and a basins study (4 starts) finished in the readout.
#[test]
fn paused_on_the_branch_view_stays_idle() {
    let mut scene = Scene::load("impact-regime").expect("the impacting scene");
    scene.panels.map = false;
    let mut h = settled_on(scene, |app| {
        app.panels.tab = AnalysisTab::Diagram;
        app.panels.diagram_view = DiagramView::Branch;
        let b = &mut app.panels.branch;
        (b.from, b.to) = (0.25, 0.35);
        b.run(&app.session);
        let basins = &mut app.panels.readout.basins;
        basins.starts = 4;
        basins.run(&app.session);
    });
    let p = &h.state().0.panels;
    assert!(p.branch.branch().is_some_and(|b| b.points.len() > 2));
    assert!(p.readout.basins.result().is_some_and(|r| r.result.is_ok()));
    assert_idle(&mut h);
}

/// On the Diagram tab's design view, with a 3 x 3 design map and the
/// optimum over its box finished.
#[test]
fn paused_on_the_design_view_stays_idle() {
    let mut scene = Scene::load("impact-regime").expect("the impacting scene");
    scene.panels.map = false;
    let mut h = settled_on(scene, |app| {
        app.panels.tab = AnalysisTab::Diagram;
        app.panels.diagram_view = DiagramView::Design;
        let d = &mut app.panels.design;
        (d.x_from, d.x_to, d.nx) = (0.04, 0.06, 3);
        (d.y_from, d.y_to, d.ny) = (0.6, 0.8, 3);
        d.run(&app.session);
        d.refine(&app.session);
    });
    let d = &h.state().0.panels.design;
    assert_eq!(d.progress(), (9, 9));
    assert!(d.optimum().is_some_and(|o| o.result.is_ok()));
    assert!(d.marks.best.is_some() && d.marks.optimum.is_some());
    assert_idle(&mut h);
}
