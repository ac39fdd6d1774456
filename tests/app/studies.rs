#![cfg(feature = "app")]
//! The Studies panel and the live spectrum (egui_kittest): a study run from
//! the panel, a click on a sweep point setting the parameter, the error
//! line for bad input, the live spectrum's peaks and the readout's lag;
//! and a snapshot of each new panel.

use crate::app_common;
use std::time::Duration;

use crate::cli_common;

use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, SnapshotOptions, SnapshotResults};
use stickslip::app::panels::studies::{StudyKind, SweepSpec};
use stickslip::app::panels::tabs::AnalysisTab;
use stickslip::app::{App, Drive, WINDOW_SIZE};
use stickslip::model::ParamName;

const WAIT: Duration = Duration::from_secs(120);

fn app(scene: &str) -> App {
    app_common::app(scene, Drive::Headless)
}

fn harness(app: App) -> Harness<'static, App> {
    app_common::harness_of(app, 2)
}

fn rendered(app: App) -> Harness<'static, App> {
    app_common::rendered(app, WINDOW_SIZE)
}

/// Clicks the tab, then Run, and waits for the study.
fn run_from_panel(h: &mut Harness<'static, App>) {
    h.get_by_label("Studies").click();
    h.run_steps(2);
    assert_eq!(h.state().panels.tab, AnalysisTab::Studies);
    h.get_by_label("Run study").click();
    h.run_steps(1);
    assert!(h.state_mut().panels.studies.worker.wait(WAIT), "no answer");
    h.run_steps(2);
}

/// Run from the panel at the scene's point (beta 0.4, gamma 1.2, v 0.45,
/// mu 1.0): the spectrum study's answer is shown, the strongest line at
/// 6.16 Hz as the CLI study reports it (the same function), within its
/// 0.05 Hz resolution; no error line.
#[test]
fn spectrum_study_runs_from_the_panel() {
    let mut h = harness(app("beta0.4-gamma1.2"));
    run_from_panel(&mut h);
    let s = &h.state().panels.studies;
    assert_eq!(s.error_line(), None);
    let o = s.outcome().expect("an outcome");
    let text = o.summary.join(" ");
    assert!(text.contains("6.16 Hz"), "{text}");
    assert!(!o.curves[0].1.is_empty());
    h.get_by_label_contains("6.16 Hz");
}

/// The impact-regime scene (impacts on: gap 30 mm, r 0.5): Run in the
/// Studies tab runs the spectrum study with the session's impacts and
/// says so, before and with the answer. The answer is the impacting orbit
/// the readout's classification names: period-1 with one impact per
/// period, the period of shooting on the impact section to the 0.1 ms the
/// panel shows (the study agrees with it to 1e-5 s,
/// tests/analysis_studies_effects.rs), not the machine without impacts'
/// 0.2144 s stick-slip cycle.
#[test]
fn studies_run_with_the_sessions_impacts() {
    let mut h = harness(app("impact-regime"));
    let said = "with impacts (gap 0.03 m, restitution 0.5)";
    run_from_panel(&mut h);
    h.get_by_label_contains(&format!("runs {said}"));
    let o = h
        .state()
        .panels
        .studies
        .outcome()
        .expect("an outcome")
        .clone();
    assert!(o.title.ends_with(said), "{}", o.title);
    assert_eq!(o.effects, said);
    h.get_by_label(&o.title);
    let p = h.state().session.params();
    let law = h
        .state()
        .session
        .requested()
        .effects
        .impact
        .expect("impacts on");
    let period = match stickslip::analysis::impact_regime(
        &p,
        &law,
        &stickslip::analysis::AnalysisOptions::default(),
    )
    .unwrap()
    {
        stickslip::analysis::ImpactRegime::Periodic { orbit, .. } => orbit.period,
        other => panic!("{}", other.label()),
    };
    let text = o.summary.join(" ");
    let shown = format!("period-1, {period:.4} s, 1 impact per period");
    assert!(text.contains(&shown), "{text} (expected {shown})");
    assert!(!text.contains("0.2144 s"), "{text}");
    h.get_by_label_contains(&shown);
}

/// A gamma sweep of the modes study (0.6 to 0.9, 3 points, beta 0.3; past
/// gamma 1.0 the attractor here is the stable equilibrium, which the tab
/// refuses as the CLI does): the lag is plotted per point, and a click on
/// the point at gamma 0.9 sets gamma = 0.9 in the session (and the
/// simulation takes it).
#[test]
fn click_on_a_sweep_point_sets_the_parameter() {
    let mut h = harness(app("beta0.3-gamma1.0"));
    {
        let s = &mut h.state_mut().panels.studies;
        s.kind = StudyKind::Modes;
        s.sweeping = true;
        s.sweep = SweepSpec {
            param: ParamName::Gamma,
            from: 0.6,
            to: 0.9,
            points: 3,
        };
    }
    run_from_panel(&mut h);
    let o = h.state().panels.studies.outcome().unwrap().clone();
    assert_eq!(o.points.len(), 3, "{:?}", o.problem);
    let target = o.points[2];
    assert!((target[0] - 0.9).abs() < 1e-9);
    let t = h
        .state()
        .panels
        .studies
        .transform
        .expect("the plot was drawn");
    let pos = t.position_from_point(&egui_plot::PlotPoint::new(target[0], target[1]));
    app_common::click(&mut h, pos);
    let p = h.state().session.params();
    assert!((p.gamma() - 0.9).abs() < 1e-9, "gamma = {}", p.gamma());
    assert!((p.beta() - 0.3).abs() < 1e-9, "beta = {}", p.beta());
    let session = &mut h.state_mut().session;
    assert!(session.wait_for(WAIT, |l| (l.params.gamma() - 0.9).abs() < 1e-9));
}

/// A sweep of zero points and a sweep to gamma <= 0 are refused with an
/// error line (nothing runs); a settling study whose point does not
/// settle within the time limit says so in the error line.
#[test]
fn bad_input_shows_an_error_line() {
    let mut h = harness(app("default"));
    for (spec, says) in [
        ((ParamName::Gamma, 0.5, 1.0, 0), "at least one point"),
        ((ParamName::Gamma, -1.0, 1.0, 3), "gamma must be positive"),
    ] {
        {
            let s = &mut h.state_mut().panels.studies;
            s.sweeping = true;
            s.sweep = SweepSpec {
                param: spec.0,
                from: spec.1,
                to: spec.2,
                points: spec.3,
            };
        }
        h.run_steps(1);
        h.get_by_label("Studies").click();
        h.run_steps(1);
        h.get_by_label("Run study").click();
        h.run_steps(2);
        let s = &h.state().panels.studies;
        assert!(!s.worker.busy());
        let line = s.error_line().unwrap_or_default();
        assert!(line.contains(says), "{line}");
        h.get_by_label_contains(says);
    }
    // v = 2.6, mu = 0.2: the equilibrium is stable, no settling time.
    let mut p = h.state().session.params();
    p.v = 2.6;
    p.mu = 0.2;
    h.state_mut().session.apply_params(p);
    {
        let s = &mut h.state_mut().panels.studies;
        s.sweeping = false;
        s.kind = StudyKind::Settle;
    }
    h.run_steps(2);
    h.get_by_label("Run study").click();
    h.run_steps(1);
    assert!(h.state_mut().panels.studies.worker.wait(WAIT));
    h.run_steps(2);
    let line = h.state().panels.studies.error_line().unwrap_or_default();
    assert!(
        line.starts_with("settle:") && line.contains("stable"),
        "{line}"
    );
}

/// The live spectrum of the running point III (v 0.6, mu 0.6) has its
/// strongest peak at the stick-slip cycle's frequency from shooting,
/// within two bins of the trace window's resolution, labelled in Hz; the
/// readout shows the lag of x2 behind x1 with its mode.
#[test]
fn live_spectrum_and_lag() {
    let mut a = app("point-iii");
    a.session.view_mut().trace_window = 10.0;
    a.session.run_to(12.0, WAIT).unwrap();
    let mut h = harness(a);
    h.get_by_label("Spectrum").click();
    h.run_steps(2);
    let sp = &h.state().panels.spectrum;
    let res = sp.resolution_hz.expect("a spectrum");
    let p = h.state().session.params();
    let orbit = stickslip::analysis::attractor_orbit_for(
        &p,
        &stickslip::analysis::AnalysisOptions::default(),
    )
    .unwrap();
    let f = 1.0 / orbit.period;
    let top = sp.peaks.first().expect("a peak").freq_hz;
    assert!(
        (top - f).abs() < 2.0 * res,
        "{top} Hz vs {f} Hz (bin {res})"
    );
    h.get_by_label_contains(&format!("{top:.2} Hz"));
    h.get_by_label_contains("x2 behind x1:");
}

/// The two new panels as they look (1280 x 800): the Studies tab after a
/// gamma sweep of the spectrum study, and the Spectrum tab of point III.
#[test]
fn new_panels_match_their_snapshots() {
    let options = SnapshotOptions::new().threshold(0.6).max_failed_pixels(400);
    let mut results = SnapshotResults::new();
    let mut a = app("beta0.4-gamma1.2");
    a.session.run_to(4.0, WAIT).unwrap();
    a.panels.tab = AnalysisTab::Studies;
    a.panels.studies.sweeping = true;
    a.panels.studies.sweep = SweepSpec {
        param: ParamName::Gamma,
        from: 1.0,
        to: 1.4,
        points: 5,
    };
    let p = a.session.params();
    let effects = a.session.requested().effects;
    a.panels.studies.start(&p, &effects);
    assert!(a.panels.studies.worker.wait(WAIT));
    let mut h = rendered(a);
    h.run();
    results.add(h.try_snapshot_options("studies-panel", &options));
    let mut a = app("point-iii");
    a.session.run_to(4.0, WAIT).unwrap();
    a.panels.tab = AnalysisTab::Spectrum;
    let mut h = rendered(a);
    h.run();
    results.add(h.try_snapshot_options("spectrum-panel", &options));
    results.unwrap();
}

/// The 3-D phase view of point III at t = 4 s (5 s window), as drawn by
/// wgpu through the one render state: once as it opens, once after a
/// drag that turns it (the curve seen from another side); the camera
/// turned as the drag said (its math is unit-tested in the library).
#[test]
fn phase3d_view_matches_its_snapshots() {
    let options = SnapshotOptions::new().threshold(0.6).max_failed_pixels(400);
    let mut results = SnapshotResults::new();
    let mut a = app("point-iii");
    a.session.run_to(4.0, WAIT).unwrap();
    a.panels.tab = AnalysisTab::Phase3d;
    let mut h = rendered(a);
    h.run();
    assert!(h.state().panels.phase3d.segments > 100);
    results.add(h.try_snapshot_options("phase3d-panel", &options));
    let before = h.state().panels.phase3d.camera;
    let c = h.get_by_label_contains("drag to turn").rect();
    // The view sits just above its caption.
    let from = egui::pos2(c.center().x, c.top() - 120.0);
    let to = from + egui::vec2(-80.0, 40.0);
    h.hover_at(from);
    h.run();
    h.drag_at(from);
    h.run();
    h.hover_at(to);
    h.run();
    h.drop_at(to);
    h.run();
    let after = h.state().panels.phase3d.camera;
    assert!(
        after.yaw != before.yaw && after.pitch > before.pitch,
        "{before:?} -> {after:?}"
    );
    results.add(h.try_snapshot_options("phase3d-turned", &options));
    results.unwrap();
}

/// At a stable equilibrium (the point-i scene: the paper's point I,
/// v 2.5, mu 0.2) the Studies tab and `stickslip study modes` refuse
/// alike: the analysis' guard
/// ([`Study::run`](stickslip::analysis::studies::Study::run)) says there
/// is no oscillation at steady state, in the same words, and the CLI
/// exits with 2.
#[test]
fn studies_tab_and_cli_refuse_a_stable_equilibrium_alike() {
    let mut h = harness(app("point-i"));
    h.state_mut().panels.studies.kind = StudyKind::Modes;
    h.run_steps(2);
    run_from_panel(&mut h);
    let s = &h.state().panels.studies;
    let line = s.error_line().expect("the tab refuses");
    assert!(line.contains("no oscillation at steady state"), "{line}");
    assert!(s.outcome().is_none());
    let (code, _, err) = cli_common::run(&["study", "modes", "--v", "2.5", "--mu", "0.2"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(&line),
        "the CLI says `{err}`, the tab `{line}`"
    );
}
