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
}
