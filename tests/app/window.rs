#![cfg(feature = "app")]
//! The real window under X (Xvfb on CI): it starts, presents non-blank
//! frames (read back from the swapchain), survives a zero-size resize, a
//! minimise/restore and a lost surface (the `STICKSLIP_WINDOW_SELFTEST`
//! schedule), keeps presenting afterwards and exits cleanly on --exit-after.
//!
//! Needs a display: `DISPLAY` set, or `Xvfb` on the PATH (started here).

use crate::cli_common;

use crate::xvfb_common::display;

fn field(line: &str, key: &str) -> u64 {
    line.split_whitespace()
        .find_map(|kv| kv.strip_prefix(&format!("{key}=")))
        .and_then(|v| v.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("no {key} in `{line}`")) as u64
}

/// The window runs, draws non-blank frames, survives the surface tests and exits with status 0.
#[test]
fn window_runs_survives_surface_events_and_exits() {
    let x = display();
    let config = std::env::temp_dir().join(format!("stickslip-config-{}", std::process::id()));
    std::fs::remove_dir_all(&config).ok();
    let out = cli_common::command()
        .args(["--scene", "default", "--exit-after", "7"])
        .env("XDG_CONFIG_HOME", &config)
        .env("DISPLAY", x.name())
        .env("STICKSLIP_WINDOW_SELFTEST", "1")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "exit {:?}\n{stderr}", out.status);
    let closed = stderr
        .lines()
        .find(|l| l.starts_with("window closed:"))
        .expect("frame statistics");
    let selftest = stderr
        .lines()
        .find(|l| l.starts_with("selftest: steps="))
        .expect("selftest summary");
    assert!(field(closed, "frames") >= 3, "{closed}");
    assert!(
        field(closed, "distinct_colours") > 50,
        "blank frame? {closed}"
    );
    assert!(field(closed, "reconfigures") >= 3, "{closed}");
    assert_eq!(field(selftest, "steps"), 5, "{selftest}");
    assert!(
        field(selftest, "frames_after") >= 1,
        "no frame after the surface loss: {selftest}"
    );
    // The panel sizes were saved for the next run.
    let saved = config.join("stickslip/ui.toml");
    assert!(
        stickslip::app::ui_config::load(&saved).is_some(),
        "no usable {}",
        saved.display()
    );
    std::fs::remove_dir_all(&config).ok();
}

/// Paused and untouched, the window draws on demand only: a scene without
/// background analysis presents its first frames and then nothing (a 60 Hz
/// redraw, the old behaviour, presented hundreds in 6 s), while the same
/// scene running keeps animating.
#[test]
fn paused_window_draws_on_demand_only() {
    let x = display();
    let dir = std::env::temp_dir().join(format!("stickslip-idle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("no-analysis.toml");
    std::fs::write(&scene, "[panels]\nmap = false\nreadout = false\n").unwrap();
    // A broken layout file is ignored with a line on stderr, not fatal.
    std::fs::create_dir_all(dir.join("stickslip")).unwrap();
    std::fs::write(dir.join("stickslip/ui.toml"), "controls = [broken").unwrap();
    let run = |paused: bool| {
        let mut cmd = cli_common::command();
        cmd.arg("--scene").arg(&scene).args(["--exit-after", "6"]);
        if paused {
            cmd.arg("--paused");
        }
        let out = cmd
            .env("XDG_CONFIG_HOME", &dir)
            .env("DISPLAY", x.name())
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(out.status.success(), "exit {:?}\n{stderr}", out.status);
        let closed = stderr
            .lines()
            .find(|l| l.starts_with("window closed:"))
            .expect("frame statistics")
            .to_string();
        (field(&closed, "frames"), closed, stderr)
    };
    let (paused, line, stderr) = run(true);
    assert!(
        stderr.contains("ignoring") && stderr.contains("ui.toml"),
        "{stderr}"
    );
    assert!(paused >= 1, "nothing drawn: {line}");
    assert!(paused <= 10, "paused window drew {paused} frames: {line}");
    let (running, line, _) = run(false);
    assert!(
        running >= paused + 5,
        "running window drew {running} frames, paused {paused}: {line}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
