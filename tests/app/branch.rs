#![cfg(feature = "app")]
//! The Diagram tab's branch view (issue 17): the period-1 impacting orbit
//! at v = 1.5 m/s, mu = 0.4 (gap 30 mm, r 0.5) continued in mu over 0.25
//! to 0.6 on its worker. Its special points are those `stickslip orbit
//! --continue mu` finds there (located by bisection to 1e-10): the
//! Neimark-Sacker point at mu = 0.3152 and the grazing at mu = 0.5357
//! (the figures, to their 4 digits: 1e-4); each is marked and
//! labelled on the plot, and a click on the branch sets mu. The branch
//! takes a fraction of a second.

use crate::app_common;
use std::time::{Duration, Instant};

use crate::cli_common;

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use egui_plot::PlotPoint;
use stickslip::analysis::BranchMeasure;
use stickslip::analysis::{Branch, SpecialKind};
use stickslip::app::panels::branch::specials;
use stickslip::app::panels::tabs::{AnalysisTab, DiagramView};
use stickslip::app::{App, Drive};
use stickslip::model::{MachineParam, ParamName};
use stickslip::scene::Scene;

/// The impacting scene at v 1.5, mu 0.4, on the branch view, mu from
/// 0.25 to 0.6; `app` makes the harness.
fn setup(h: &mut Harness<'static, App>) {
    open_branch_view(h, (1.5, 0.4), (0.25, 0.6));
}

/// Sets (v, mu), opens the Diagram tab's branch view and sets the range
/// of mu (the view's default parameter) it continues over.
fn open_branch_view(h: &mut Harness<'static, App>, (v, mu): (f64, f64), range: (f64, f64)) {
    let mut p = h.state().session.params();
    (p.v, p.mu) = (v, mu);
    h.state_mut().session.apply_params(p);
    h.run_steps(2);
    h.get_by_label("Diagram").click();
    h.run_steps(2);
    h.get_by_label("branch").click();
    h.run_steps(2);
    let app = h.state_mut();
    assert_eq!(app.panels.tab, AnalysisTab::Diagram);
    assert_eq!(app.panels.diagram_view, DiagramView::Branch);
    let b = &mut app.panels.branch;
    assert_eq!(b.param, MachineParam::Physical(ParamName::Mu));
    (b.from, b.to) = range;
    h.run_steps(1);
}

fn scene() -> Scene {
    let mut scene = Scene::load("impact-regime").unwrap();
    scene.panels.map = false;
    scene
}

/// Steps frames until the branch is done.
fn finish(h: &mut Harness<'static, App>) {
    let deadline = Instant::now() + Duration::from_secs(60);
    h.run_steps(2);
    while h.state().panels.branch.busy() {
        assert!(Instant::now() < deadline, "the branch did not finish");
        std::thread::sleep(Duration::from_millis(20));
        h.run_steps(1);
    }
    h.run_steps(2);
}

#[test]
fn branch_finds_ns_and_grazing_and_sets_mu() {
    let app = App::with_paused(scene(), "impact-regime", Drive::Live, true);
    let mut h = app_common::harness_of(app, 2);
    setup(&mut h);
    h.get_by_label("Run branch").click();
    finish(&mut h);
    let panel = &h.state().panels.branch;
    let b = panel.branch().expect("a branch");
    let at = |k: SpecialKind| b.specials.iter().find(|s| s.kind == k).map(|s| s.value);
    let ns = at(SpecialKind::NeimarkSacker).expect("an NS point");
    let graze = at(SpecialKind::Grazing).expect("a grazing");
    assert!((ns - 0.3152).abs() < 1e-4, "NS at {ns}");
    assert!((graze - 0.5357).abs() < 1e-4, "grazing at {graze}");
    // Unstable below NS, stable above it.
    assert!(b.points.iter().any(|p| !p.stable && p.value < ns));
    assert!(b.points.iter().any(|p| p.stable && p.value > ns));
    // Both marked and labelled where the plot puts them.
    let marks = specials(b, BranchMeasure::Period);
    let labels: Vec<&str> = marks.iter().map(|(l, _)| *l).collect();
    assert!(
        labels.contains(&"NS") && labels.contains(&"G"),
        "{labels:?}"
    );
    for (l, [x, y]) in &marks {
        assert!(
            x.is_finite() && y.is_finite() && *y > 0.0,
            "{l} at ({x}, {y})"
        );
    }
    h.get_by_label_contains("NS at 0.3152");
    h.get_by_label_contains("G at 0.5357");

    // A click on a branch point sets mu to its value.
    let pick = &b.points[b.points.len() / 2];
    let t = panel.transform.expect("the plot was drawn");
    let pos = t.position_from_point(&PlotPoint::new(pick.value, pick.period));
    let want = pick.value;
    app_common::click(&mut h, pos);
    h.run_steps(1);
    let mu = h.state().session.params().mu;
    assert_eq!(mu, want, "mu set to the point's value");
    assert!(
        !h.state().panels.branch.busy(),
        "a click does not recompute"
    );
}

/// Runs the branch view of the default scene (no impacts) at (v, mu) over
/// mu in `range` and returns what it gave: the branch or the refusal.
fn app_branch(v: f64, mu: f64, range: (f64, f64)) -> Result<Branch, String> {
    let app = App::with_paused(
        Scene::load("default").unwrap(),
        "default",
        Drive::Live,
        true,
    );
    let mut h = app_common::harness_of(app, 2);
    open_branch_view(&mut h, (v, mu), range);
    h.get_by_label("Run branch").click();
    finish(&mut h);
    let panel = &h.state().panels.branch;
    assert_eq!(panel.error, None, "refused before any work");
    panel.result().expect("a result").result.clone()
}

/// `stickslip orbit --v V --mu MU --continue mu --range A:B --json` (the
/// default scene's machine): the exit code, the branch's JSON and stderr.
fn cli_branch(v: f64, mu: f64, (a, b): (f64, f64)) -> (i32, serde_json::Value, String) {
    let (v, mu, range) = (v.to_string(), mu.to_string(), format!("{a}:{b}"));
    let (code, out, err) = cli_common::run(&[
        "orbit",
        "--v",
        &v,
        "--mu",
        &mu,
        "--continue",
        "mu",
        "--range",
        &range,
        "--json",
    ]);
    let json = serde_json::from_str(&out).unwrap_or(serde_json::Value::Null);
    (code, json, err)
}

/// The branch view and `orbit --continue` start from the same orbit, the
/// one `analysis::branch_start` picks (issue 23: the app used to refuse
/// every branch without impacts, which the CLI continues). Without
/// impacts at v 1, mu 0.17 both continue the cycle without impacts in mu
/// over 0.153 to 0.2 and give the same branch point for point (the same
/// computation: equal to 1e-12) with the same special points; at the
/// stable equilibrium (v 2.5, mu 0.2) both refuse, the CLI with exit 2,
/// in the same words.
#[test]
fn branch_view_and_cli_start_from_the_same_orbit() {
    let range = (0.153, 0.2);
    let app = app_branch(1.0, 0.17, range).expect("the cycle without impacts");
    let (code, json, err) = cli_branch(1.0, 0.17, range);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json["orbit"], "without impacts");
    let points = json["points"].as_array().expect("points");
    assert_eq!(points.len(), app.points.len());
    assert!(points.len() > 5);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    for (c, a) in points.iter().zip(&app.points) {
        assert_eq!(c["impacts"], 0);
        let (value, period) = (c["value"].as_f64().unwrap(), c["period"].as_f64().unwrap());
        assert!(
            close(value, a.value) && close(period, a.period),
            "{c} vs {a:?}"
        );
    }
    let specials = json["specials"].as_array().expect("specials");
    assert_eq!(specials.len(), app.specials.len());
    assert!(app
        .specials
        .iter()
        .any(|s| s.kind == SpecialKind::StickOnset));
    for (c, a) in specials.iter().zip(&app.specials) {
        assert!(close(c["value"].as_f64().unwrap(), a.value), "{c} vs {a:?}");
    }

    let refused = app_branch(2.5, 0.2, (0.15, 0.25)).expect_err("no cycle to continue");
    assert!(refused.contains("stable equilibrium"), "{refused}");
    let (code, _, err) = cli_branch(2.5, 0.2, (0.15, 0.25));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(&refused),
        "the CLI says `{err}`, the app `{refused}`"
    );
}

/// The branch view as drawn (wgpu, software adapter), the period against
/// mu with NS and G marked: `tests/snapshots/branch-panel.png`.
#[test]
fn branch_view_matches_its_snapshot() {
    let mut app = App::new(scene(), "impact-regime", Drive::Headless);
    let mut p = app.session.params();
    (p.v, p.mu) = (1.5, 0.4);
    app.session.apply_params(p);
    app.session
        .run_to(2.0, Duration::from_secs(120))
        .expect("the scene runs");
    app.panels.tab = AnalysisTab::Diagram;
    app.panels.diagram_view = DiagramView::Branch;
    let mut h = app_common::rendered(app, stickslip::app::WINDOW_SIZE);
    h.run_steps(3);
    {
        let b = &mut h.state_mut().panels.branch;
        (b.from, b.to) = (0.25, 0.6);
    }
    h.run_steps(1);
    h.get_by_label("Run branch").click();
    finish(&mut h);
    assert!(h.state().panels.branch.branch().is_some());
    let options = egui_kittest::SnapshotOptions::new()
        .threshold(0.6)
        .max_failed_pixels(400);
    h.snapshot_options("branch-panel", &options);
}
