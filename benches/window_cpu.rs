//! CPU of the real window (under Xvfb, on whatever adapter wgpu picks:
//! lavapipe on a machine without a GPU), paused and idle versus running,
//! and the frame rate it settles at.
//!
//! Cases: the default scene with every panel, started paused (`--paused`)
//! and paused later (running, then `STICKSLIP_PAUSE_AFTER` pauses it as
//! the button does), and running; and, labelled, a scene without the map
//! and the readout (no background analysis at all). A paused window
//! whose map and readout are done should cost next to nothing.
//!
//! Each case runs the binary twice, closing after `SHORT` and after
//! `LONG` s; the differences (CPU seconds, frames) over the time between
//! remove the start-up (adapter, fonts, first frames, the map). CPU is the
//! child's user + system time as this process collects it
//! (`/proc/self/stat` cutime and cstime), so it counts every thread of the
//! window, lavapipe's and the analysis workers' included.
//!
//! Run: `cargo build --release && cargo bench --bench window_cpu`
//! (needs `Xvfb` on the PATH); `STICKSLIP_BENCH_BINARY=path` measures
//! another build (e.g. an older commit's, for a before/after).

#[path = "../tests/common/xvfb.rs"]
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

/// The window is measured from `SHORT` to `LONG` seconds after its start
/// (the default scene's map takes some seconds on two cores).
const SHORT: u32 = 15;
const LONG: u32 = 30;

fn binary() -> PathBuf {
    std::env::var_os("STICKSLIP_BENCH_BINARY").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/release/stickslip"),
        PathBuf::from,
    )
}

/// How a case starts.
#[derive(Clone, Copy)]
enum Start {
    Paused,
    Running,
    /// Running, paused at `PAUSE_LATER` s (as the Pause button does).
    PausedLater,
}

/// When the "paused later" case pauses (s).
const PAUSE_LATER: u32 = 5;

/// (CPU seconds, frames) of one window run of `secs`.
fn run(display: &str, scene: &std::path::Path, start: Start, secs: u32) -> (f64, u64) {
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
    match start {
        Start::Paused => {
            cmd.arg("--paused");
        }
        Start::PausedLater => {
            cmd.env("STICKSLIP_PAUSE_AFTER", PAUSE_LATER.to_string());
        }
        Start::Running => {}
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
    let bare = dir.join("no-analysis.toml");
    std::fs::write(&bare, "[panels]\nmap = false\nreadout = false\n").expect("scene");
    let default = dir.join("default.toml");
    std::fs::write(&default, "").expect("scene");
    let span = LONG - SHORT;
    println!("window at 1280x800 under Xvfb, {span} s measured ({LONG} s run minus {SHORT} s run)");
    println!(
        "{:<38} {:>18} {:>12}",
        "case", "CPU (% of a core)", "frames/s"
    );
    let cases = [
        ("default, every panel, --paused", &default, Start::Paused),
        (
            "default, every panel, paused at 5 s",
            &default,
            Start::PausedLater,
        ),
        ("default, every panel, running", &default, Start::Running),
        ("no map or readout, --paused", &bare, Start::Paused),
        ("no map or readout, running", &bare, Start::Running),
    ];
    for (label, scene, start) in cases {
        let (c0, f0) = run(&display, scene, start, SHORT);
        let (c1, f1) = run(&display, scene, start, LONG);
        let cpu = 100.0 * (c1 - c0) / span as f64;
        let fps = f1.saturating_sub(f0) as f64 / span as f64;
        println!("{label:<38} {cpu:>18.1} {fps:>12.2}");
    }
    std::fs::remove_dir_all(&dir).ok();
    drop(xvfb);
}
