#![cfg(feature = "app")]
//! `stickslip render`: the headless path writes a PNG of the whole window,
//! deterministically, and refuses bad input with a message.

use crate::cli_common;
use std::process::Command;

fn stickslip() -> Command {
    cli_common::command()
}

fn read_png(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    (info.width, info.height, buf)
}

/// Rendering the same scene at the same time twice gives the same pixels,
/// at the requested size, and the frame is not blank.
#[test]
fn render_is_deterministic() {
    let dir = std::env::temp_dir().join(format!("stickslip-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut images = Vec::new();
    for k in 0..2 {
        let out = dir.join(format!("r{k}.png"));
        let status = stickslip()
            .args([
                "render",
                "--scene",
                "point-iii",
                "--t",
                "2.5",
                "--size",
                "960x600",
                "--out",
            ])
            .arg(&out)
            .status()
            .unwrap();
        assert!(status.success());
        images.push(read_png(&out));
    }
    assert_eq!((images[0].0, images[0].1), (960, 600));
    assert!(images[0].2 == images[1].2, "two renders differ");
    let colours: std::collections::HashSet<&[u8]> = images[0].2.chunks(4).collect();
    assert!(
        colours.len() > 100,
        "only {} colours: blank frame?",
        colours.len()
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// A bad scene or size exits with code 2 and says why.
#[test]
fn render_refuses_bad_input() {
    let out = std::env::temp_dir().join("stickslip-never-written.png");
    let o = stickslip()
        .args(["render", "--scene", "nope", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no scene `nope`"));
    let o = stickslip()
        .args(["render", "--size", "12x", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    // A simulated time of 1e300 s would keep the simulation busy forever:
    // refused at once, not waited on.
    for t in ["1e300", "1e5", "-1", "nan"] {
        let o = stickslip()
            .args(["render", &format!("--t={t}"), "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "--t {t}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("--t"),
            "--t {t}"
        );
        assert!(!out.exists());
    }
}

/// Renders the scene `text` to a PNG and returns the exit code, stderr and
/// whether the PNG was written.
fn render_scene(name: &str, text: &str) -> (Option<i32>, String, bool) {
    let dir = std::env::temp_dir().join(format!("stickslip-render-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join(format!("{name}.toml"));
    std::fs::write(&scene, text).unwrap();
    let out = dir.join(format!("{name}.png"));
    let o = stickslip()
        .args(["render", "--t", "2", "--size", "960x600", "--scene"])
        .arg(&scene)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let written = out.exists();
    std::fs::remove_dir_all(&dir).ok();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        written,
    )
}

/// A scene whose initial state is far out of range (x1 = 1e300 m) used to
/// fail in its first step (a non-finite state); the state is now checked
/// when the scene loads: refused at once, exit code 2, the scene key
/// `initial` named, no PNG written. (The window's error bar for a scene
/// that fails is `app_interaction::bad_scene_shows_an_error_and_keeps_running`.)
#[test]
fn render_of_a_scene_with_a_far_initial_state_is_refused() {
    let start = std::time::Instant::now();
    let (code, err, written) = render_scene("far", "initial = [1e300, 0.0, 0.0, 0.0]\n");
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("initial") && !err.contains("panicked"),
        "{err}"
    );
    assert!(!written);
    assert!(start.elapsed() < std::time::Duration::from_secs(60));
}

/// A scene whose parameters are valid numbers but make the model too stiff
/// to step (v = mu = 1e308: a friction slope of 1e308 /s) is refused when it
/// loads, at once, with exit code 2 and the reason, and writes no PNG.
#[test]
fn render_of_a_too_stiff_scene_is_refused() {
    let (code, err, written) = render_scene("stiff", "[params]\nv = 1e308\nmu = 1e308\n");
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("too stiff"), "{err}");
    assert!(!written);
}
