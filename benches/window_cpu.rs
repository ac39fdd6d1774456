//! CPU of the real window (under Xvfb, on whatever adapter wgpu picks:
//! lavapipe on a machine without a GPU), paused and idle versus running,
//! and the frame rate it settles at.
//!
//! Each case runs the binary twice, closing after 4 s and after 12 s; the
//! differences (CPU seconds, frames) over the 8 s between remove the
//! start-up (adapter, fonts, first frames). CPU is the child's user +
//! system time as this process collects it (`/proc/self/stat` cutime and
//! cstime), so it counts every thread of the window, lavapipe's included.
//! The scene has no map and no readout, so no background analysis runs.
//!
//! Run: `cargo build --release && cargo bench --bench window_cpu`
//! (needs `Xvfb` on the PATH).

#[path = "../tests/xvfb_common/mod.rs"]
mod xvfb_common;

use std::path::PathBuf;
use std::process::Command;

fn children_cpu() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let rest = stat.rsplit_once(')').map_or("", |r| r.1);
    let f: Vec<&str> = rest.split_whitespace().collect();
    // Fields 16 and 17 of stat (cutime, cstime) are 14 and 15 after ')'.
    let ticks: f64 = [13, 14]
        .iter()
        .filter_map(|&i| f.get(i).and_then(|v| v.parse::<f64>().ok()))
        .sum();
    ticks / 100.0
}

fn binary() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/release/stickslip")
}

/// (CPU seconds, frames) of one window run of `secs`.
fn run(display: &str, scene: &std::path::Path, paused: bool, secs: u32) -> (f64, u64) {
    let before = children_cpu();
    let mut cmd = Command::new(binary());
    cmd.arg("--scene")
        .arg(scene)
        .args(["--exit-after", &secs.to_string()])
        // A layout of its own: the user's saved panel sizes play no part.
        .env(
            "XDG_CONFIG_HOME",
            std::env::temp_dir().join("stickslip-bench-config"),
        );
    if paused {
        cmd.arg("--paused");
    }
    let out = cmd
        .env("DISPLAY", display)
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("run the stickslip binary (cargo build --release first)");
    let cpu = children_cpu() - before;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let frames = stderr
        .lines()
        .find(|l| l.starts_with("window closed:"))
        .and_then(|l| {
            l.split_whitespace()
                .find_map(|kv| kv.strip_prefix("frames="))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or_else(|| panic!("no frame statistics:\n{stderr}"));
    (cpu, frames)
}

fn main() {
    let xvfb = xvfb_common::start_xvfb(300);
    let display = xvfb.name().to_string();
    let dir = std::env::temp_dir().join(format!("stickslip-window-cpu-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let scene = dir.join("no-analysis.toml");
    std::fs::write(&scene, "[panels]\nmap = false\nreadout = false\n").expect("scene");
    println!("window at 1280x800 under Xvfb, 8 s measured (12 s run minus 4 s run)");
    println!(
        "{:<10} {:>18} {:>12}",
        "state", "CPU (% of a core)", "frames/s"
    );
    for (label, paused) in [("paused", true), ("running", false)] {
        let (c4, f4) = run(&display, &scene, paused, 4);
        let (c12, f12) = run(&display, &scene, paused, 12);
        let cpu = 100.0 * (c12 - c4) / 8.0;
        let fps = f12.saturating_sub(f4) as f64 / 8.0;
        println!("{label:<10} {cpu:>18.1} {fps:>12.2}");
    }
    std::fs::remove_dir_all(&dir).ok();
    drop(xvfb);
}
