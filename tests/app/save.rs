#![cfg(feature = "app")]
//! Save from the top bar (issue 18: it wrote `scene.toml` into the working
//! directory without a word, overwrote what was there, lost the map's zoom
//! and wrote `atol = 0.0000000000010000000000000002`): it says where it
//! wrote, asks before overwriting, keeps the zoomed box and the
//! parameters, and writes the numbers as set.

use crate::app_common;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use stickslip::app::panels::map::ViewBox;
use stickslip::app::{App, Drive};
use stickslip::scene::Scene;

/// A fresh folder for this test's files.
fn folder(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("stickslip-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// The window on `scene`, live but paused, so no frame waits for a map.
fn harness(scene: &str) -> Harness<'static, App> {
    let app = App::with_paused(Scene::load(scene).unwrap(), scene, Drive::Live, true);
    app_common::harness_of(app, 3)
}

/// Noise a computed float leaves in its shortest form: among its
/// significant digits a long run of 0s or 9s before a last digit
/// (`0.0000000000010000000000000002`, `0.30000000000000004`).
fn noisy(text: &str) -> Option<&str> {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .find(|t| {
            let digits = t.trim_start_matches(['0', '.']).trim_end_matches('0');
            digits.contains("00000000") || digits.contains("99999999")
        })
}

/// The zoomed box and edited parameters survive a save and a load; the
/// message gives the full path; the file has no float noise.
#[test]
fn save_then_load_keeps_the_zoom_and_the_parameters() {
    let mut h = harness("default");
    let zoom = ViewBox::from_corners([1.0, 0.25], [1.6, 0.55]).unwrap();
    h.state_mut().panels.map.zoom.push(Some(zoom));
    let mut p = h.state().session.params();
    p.mu = 0.45;
    p.set_ratios(0.3, 1.2);
    h.state_mut().session.apply_params(p);
    h.run_steps(3);
    let dir = folder("save-zoom");
    let path = dir.join("zoomed.toml");
    h.state_mut().panels.top_bar.scene_path = path.display().to_string();
    h.run_steps(1);
    h.get_by_label("Save").click();
    h.run_steps(2);
    let message = format!("saved to {}", path.display());
    h.get_by_label(&message);

    let text = std::fs::read_to_string(&path).expect("the file was written");
    println!("{text}");
    assert_eq!(noisy(&text), None, "float noise in the file");
    assert!(text.contains("atol = 0.000000000001\n"), "{text}");

    h.state_mut()
        .session
        .load_scene(&path.display().to_string());
    h.run_steps(3);
    let s = &h.state().session;
    assert!(s.error().is_none(), "{:?}", s.error());
    let view = h.state().panels.map.view(s);
    for (a, b) in [(view.v, zoom.v), (view.mu, zoom.mu)] {
        assert!(
            (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12,
            "{view:?}"
        );
    }
    // The parameters as set, to the last places (m2 and k2 from the ratios
    // to a few units of 1e-15, what cleaning the noise may change).
    let q = s.params();
    assert_eq!((q.v, q.mu, q.m1, q.k1, q.c2), (p.v, p.mu, p.m1, p.k1, p.c2));
    assert!((q.beta() - 0.3).abs() < 1e-14 && (q.gamma() - 1.2).abs() < 1e-14);
    std::fs::remove_dir_all(&dir).ok();
}

/// A file that is there is overwritten only after the confirm; Cancel
/// keeps it.
#[test]
fn an_existing_file_is_kept_until_the_overwrite_is_confirmed() {
    let mut h = harness("point-iii");
    let dir = folder("save-confirm");
    let path = dir.join("there.toml");
    std::fs::write(&path, "mine").unwrap();
    h.state_mut().panels.top_bar.scene_path = path.display().to_string();
    h.run_steps(1);
    h.get_by_label("Save").click();
    h.run_steps(2);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "mine");
    h.get_by_label(&format!("{} exists: overwrite it?", path.display()));
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "mine");

    h.get_by_label("Save").click();
    h.run_steps(2);
    h.get_by_label("Overwrite").click();
    h.run_steps(2);
    let written = Scene::from_file(&path).expect("the scene was written");
    assert_eq!(written.params, h.state().session.params());
    h.get_by_label(&format!("saved to {}", path.display()));
    std::fs::remove_dir_all(&dir).ok();
}
