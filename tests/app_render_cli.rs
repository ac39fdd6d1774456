#![cfg(feature = "app")]
//! `stickslip render`: the headless path writes a PNG of the whole window,
//! deterministically, and refuses bad input with a message.

use std::process::Command;

fn stickslip() -> Command {
    Command::new(env!("CARGO_BIN_EXE_stickslip"))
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

/// A scene whose simulation fails at once (a non-finite state after the
/// first step) ends within seconds with the error and a
/// non-zero exit code, and the PNG shows the error bar (red pixels in the
/// band under the top bar) as the window does.
#[test]
fn render_of_a_failing_scene_ends_with_the_error() {
    let dir = std::env::temp_dir().join(format!("stickslip-render-fail-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // `v = mu = 1e308` was the second failing scene; it is now refused when
    // the scene loads (too stiff), see `render_of_a_too_stiff_scene_is_refused`.
    for (k, text) in ["initial = [1e300, 0.0, 0.0, 0.0]\n"]
        .into_iter()
        .enumerate()
    {
        let scene = dir.join(format!("fail{k}.toml"));
        std::fs::write(&scene, text).unwrap();
        let out = dir.join(format!("fail{k}.png"));
        let start = std::time::Instant::now();
        let mut child = stickslip()
            .args(["render", "--t", "2", "--size", "960x600", "--scene"])
            .arg(&scene)
            .arg("--out")
            .arg(&out)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Poll instead of waiting forever: the bug was a silent hang.
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            if start.elapsed() > std::time::Duration::from_secs(120) {
                let _ = child.kill();
                panic!("{text}: render still running after 120 s");
            }
            std::thread::sleep(std::time::Duration::from_millis(100));
        };
        let mut err = String::new();
        std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
        assert!(!status.success(), "{text}: exit {status:?}\n{err}");
        assert!(err.contains("error:"), "{text}: {err}");
        assert!(!err.contains("panicked"), "{text}: {err}");
        let (w, h, rgba) = read_png(&out);
        assert_eq!((w, h), (960, 600));
        // The error text is drawn in (220, 60, 60) in the top 80 rows.
        let red = rgba[..(80 * w as usize * 4)]
            .chunks(4)
            .filter(|p| p[0] > 180 && p[1] < 110 && p[2] < 110)
            .count();
        assert!(
            red > 50,
            "{text}: no error bar in the image ({red} red pixels)"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A scene whose parameters are valid numbers but make the model too stiff
/// to step (v = mu = 1e308: a friction slope of 1e308 /s) is refused when it
/// loads, at once, with exit code 2 and the reason, and writes no PNG.
#[test]
fn render_of_a_too_stiff_scene_is_refused() {
    let dir = std::env::temp_dir().join(format!("stickslip-render-stiff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("stiff.toml");
    std::fs::write(&scene, "[params]\nv = 1e308\nmu = 1e308\n").unwrap();
    let out = dir.join("stiff.png");
    let o = stickslip()
        .args(["render", "--t", "2", "--size", "960x600", "--scene"])
        .arg(&scene)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("too stiff"), "{err}");
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).ok();
}
