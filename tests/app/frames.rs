#![cfg(feature = "app")]
//! `stickslip render --frames N`: a PNG sequence and an animated GIF of the
//! running window, from the same render function as the single picture;
//! bad values exit with code 2 and say why.

use crate::cli_common;
use std::path::{Path, PathBuf};
use std::process::Output;

fn stickslip(args: &[&str]) -> Output {
    cli_common::command().args(args).output().unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-frames-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// A scene that shows only the top bar and the mechanism, so a change
/// below the top bar is the mechanism moving.
fn mechanism_only(dir: &Path) -> String {
    let path = dir.join("mechanism.toml");
    std::fs::write(
        &path,
        "[panels]\ncontrols = false\nphase = false\ntraces = false\nmap = false\nreadout = false\n",
    )
    .unwrap();
    path.display().to_string()
}

/// The lower half of the frame: the mechanism only, well below the top
/// bar (which wraps in a small window) and its clock.
fn below_top_bar(img: &(u32, u32, Vec<u8>)) -> &[u8] {
    &img.2[(img.1 / 2 * img.0 * 4) as usize..]
}

#[test]
fn frames_are_a_png_sequence_and_a_gif() {
    let dir = tmp("ok");
    let scene = mechanism_only(&dir);
    let frames = dir.join("frames");
    let gif = dir.join("anim.gif");
    let o = stickslip(&[
        "render",
        "--scene",
        &scene,
        "--t",
        "1",
        "--frames",
        "3",
        "--fps",
        "10",
        "--size",
        "480x360",
        "--out",
        frames.to_str().unwrap(),
        "--gif",
        gif.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let imgs: Vec<_> = (0..3)
        .map(|k| read_png(&frames.join(format!("frame_{k:05}.png"))))
        .collect();
    assert!(!frames.join("frame_00003.png").exists());
    for img in &imgs {
        assert_eq!((img.0, img.1), (480, 360));
    }
    // 0.1 s of simulated time apart: the mechanism is drawn elsewhere.
    for (a, b) in [(0, 1), (1, 2), (0, 2)] {
        assert!(
            below_top_bar(&imgs[a]) != below_top_bar(&imgs[b]),
            "frames {a} and {b} show the mechanism at the same place"
        );
    }
    // Frame 0 is the single picture at --t: one render function.
    let single = dir.join("single.png");
    let o = stickslip(&[
        "render",
        "--scene",
        &scene,
        "--t",
        "1",
        "--size",
        "480x360",
        "--out",
        single.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert!(
        read_png(&single).2 == imgs[0].2,
        "frame 0 differs from render --t 1"
    );

    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts
        .read_info(std::io::BufReader::new(std::fs::File::open(&gif).unwrap()))
        .unwrap();
    assert_eq!((d.width(), d.height()), (480, 360));
    let mut n = 0;
    while let Some(f) = d.read_next_frame().unwrap() {
        assert_eq!(f.delay, 10, "1/10 s per frame in hundredths");
        assert_eq!((f.width, f.height), (480, 360));
        n += 1;
    }
    assert_eq!(n, 3);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_frame_values_exit_2_with_a_message() {
    let dir = tmp("bad");
    let out = dir.join("frames");
    let out = out.to_str().unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let under_file = file.join("frames");
    let under_file = under_file.to_str().unwrap();
    let no_dir_gif = dir.join("missing").join("a.gif");
    let no_dir_gif = no_dir_gif.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--frames", "0", "--out", out], "--frames"),
        (&["--frames", "10001", "--out", out], "--frames"),
        (
            &["--frames", "99999999999999999999999", "--out", out],
            "frames",
        ),
        (&["--frames", "-3", "--out", out], "frames"),
        (&["--frames", "3", "--fps", "0", "--out", out], "--fps"),
        (&["--frames", "3", "--fps", "-25", "--out", out], "--fps"),
        (&["--frames", "3", "--fps", "NaN", "--out", out], "--fps"),
        (&["--frames", "3", "--fps", "inf", "--out", out], "--fps"),
        (&["--frames", "3", "--fps", "1000", "--out", out], "--fps"),
        (
            &["--frames", "10000", "--fps", "0.01", "--out", out],
            "beyond",
        ),
        (&["--frames", "3", "--out", under_file], "--out"),
        (&["--frames", "3", "--gif", no_dir_gif], "--gif"),
        (&["--frames", "3"], "--out"),
        (&["--gif", no_dir_gif, "--out", out], "--frames"),
    ];
    for (args, says) in cases {
        let mut all = vec!["render", "--size", "64x64"];
        all.extend_from_slice(args);
        let o = stickslip(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?} should mention {says}: {err}");
    }
    assert!(!Path::new(out).join("frame_00000.png").exists());
    std::fs::remove_dir_all(&dir).ok();
}
