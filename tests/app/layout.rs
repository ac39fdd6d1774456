#![cfg(feature = "app")]
//! Panel sizes persist: what the window drew is saved, and a new app
//! restored from the file draws the same sizes (no GPU needed: the UI runs
//! in a bare egui context).

use stickslip::app::layout::PanelSizes;
use stickslip::app::{ui_config, App, Drive};
use stickslip::scene::Scene;

fn frames(app: &mut App, size: [f32; 2], n: usize) {
    let ctx = egui::Context::default();
    for k in 0..n {
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(size[0], size[1]),
            )),
            time: Some(k as f64 / 60.0),
            ..Default::default()
        };
        let _ = ctx.run_ui(input, |ui| app.ui(ui));
    }
}

fn close(a: &PanelSizes, b: &PanelSizes) -> bool {
    (a.controls - b.controls).abs() <= 1.0
        && (a.analysis - b.analysis).abs() <= 1.0
        && (a.plots - b.plots).abs() <= 1.0
}

fn app() -> App {
    App::new(Scene::load("default").unwrap(), "default", Drive::Headless)
}

#[test]
fn restored_sizes_are_drawn_and_survive_a_save() {
    let size = [1280.0, 800.0];
    let mut fresh = app();
    assert_eq!(fresh.panel_sizes(), None);
    frames(&mut fresh, size, 3);
    let proportional = PanelSizes::for_window(egui::vec2(size[0], size[1]));
    let drawn = fresh.panel_sizes().unwrap();
    assert!(
        close(&drawn, &proportional),
        "{drawn:?} vs {proportional:?}"
    );

    let wanted = PanelSizes {
        controls: 250.0,
        analysis: 340.0,
        plots: 333.0,
    };
    let mut first = app();
    first.restore_panel_sizes(wanted);
    frames(&mut first, size, 3);
    let drawn = first.panel_sizes().unwrap();
    assert!(close(&drawn, &wanted), "{drawn:?} vs {wanted:?}");

    // Across "runs": saved to the file, read back, restored in a new app.
    let dir = std::env::temp_dir().join(format!("stickslip-layout-{}", std::process::id()));
    let path = dir.join("stickslip").join("ui.toml");
    ui_config::save(&path, &drawn).unwrap();
    let mut second = app();
    second.restore_panel_sizes(ui_config::load(&path).unwrap());
    frames(&mut second, size, 3);
    let again = second.panel_sizes().unwrap();
    assert!(close(&again, &drawn), "{again:?} vs {drawn:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A restored size too large for a smaller window is kept in range.
#[test]
fn restored_sizes_are_clamped_to_the_window() {
    let mut a = app();
    a.restore_panel_sizes(PanelSizes {
        controls: 2000.0,
        analysis: 2000.0,
        plots: 2000.0,
    });
    frames(&mut a, [900.0, 600.0], 3);
    let d = a.panel_sizes().unwrap();
    assert!(d.controls <= 0.4 * 900.0 + 1.0, "{d:?}");
    assert!(d.analysis <= 0.45 * 900.0 + 1.0, "{d:?}");
    assert!(d.plots <= 0.65 * 600.0 + 1.0, "{d:?}");
}
