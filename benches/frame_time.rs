//! Frame time of the whole window (1280x800) on whatever adapter wgpu
//! picks (the software rasterizer on a machine without a GPU), the egui CPU
//! side alone, and the simulation thread's CPU use at 1x real time.
//!
//! `cargo bench --bench frame_time` prints a table.

use std::time::{Duration, Instant};

use stickslip::app::{App, Drive};
use stickslip::render::headless::{window_options, Headless};
use stickslip::scene::Scene;

const SIZE: [u32; 2] = [1280, 800];
const FRAMES: usize = 60;

fn stats(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    (
        mean,
        v[v.len() / 2],
        v[(v.len() * 95 / 100).min(v.len() - 1)],
    )
}

/// CPU seconds used so far by this process's thread named `name` (Linux).
fn thread_cpu(name: &str) -> Option<f64> {
    let tick = 100.0; // USER_HZ on Linux
    for task in std::fs::read_dir("/proc/self/task").ok()? {
        let dir = task.ok()?.path();
        let comm = std::fs::read_to_string(dir.join("comm")).ok()?;
        if comm.trim() == name {
            let stat = std::fs::read_to_string(dir.join("stat")).ok()?;
            let rest = stat.rsplit_once(')')?.1;
            let f: Vec<&str> = rest.split_whitespace().collect();
            let (u, s): (f64, f64) = (f.get(11)?.parse().ok()?, f.get(12)?.parse().ok()?);
            return Some((u + s) / tick);
        }
    }
    None
}

fn main() {
    let scene = Scene::load("default").expect("default scene");
    let mut app = App::new(scene.clone(), "default", Drive::Headless);
    app.session
        .run_to(5.0, Duration::from_secs(120))
        .expect("simulation/analysis did not finish");
    // The window's renderer options (hardware texture filtering).
    let mut headless = Headless::with_options(window_options()).expect("a wgpu adapter");
    let info = headless.state.adapter.get_info();
    // Warm up (pipelines, font atlas).
    for _ in 0..5 {
        let _ = headless.timed_frame(SIZE, |ui| app.frame(ui));
    }
    let (mut cpu, mut total) = (Vec::new(), Vec::new());
    let mut t = 5.0;
    for _ in 0..FRAMES {
        t += 1.0 / 60.0;
        let _ = app.session.run_to(t, Duration::from_secs(10));
        let (c, f) = headless
            .timed_frame(SIZE, |ui| app.frame(ui))
            .expect("frame");
        cpu.push(c.as_secs_f64() * 1e3);
        total.push(f.as_secs_f64() * 1e3);
    }
    // Breakdown: the same frame without the plots, and without the map/readout.
    let mut breakdown = Vec::new();
    for (label, phase, traces, map) in [
        ("  without phase portraits and traces", false, false, true),
        ("  without map and readout", true, true, false),
    ] {
        let shown = &mut app.session.view_mut().panels;
        shown.phase = phase;
        shown.traces = traces;
        shown.map = map;
        shown.readout = map;
        let mut v = Vec::new();
        for _ in 0..20 {
            let (_, f) = headless
                .timed_frame(SIZE, |ui| app.frame(ui))
                .expect("frame");
            v.push(f.as_secs_f64() * 1e3);
        }
        breakdown.push((label, v));
    }
    drop(app);
    // Baseline: an egui frame with one empty panel (the adapter's fixed cost).
    // The adapter's floor: a clear alone, then one full-window egui panel
    // (on lavapipe the panel's fragment shading, not the UI, dominates).
    let mut clear = Vec::new();
    for _ in 0..20 {
        let (_, f) = headless.timed_frame(SIZE, |_ui| {}).expect("frame");
        clear.push(f.as_secs_f64() * 1e3);
    }
    let mut base = Vec::new();
    for _ in 0..20 {
        let (_, f) = headless
            .timed_frame(SIZE, |ui| {
                egui::CentralPanel::default().show(ui, |ui| ui.label("baseline"));
            })
            .expect("frame");
        base.push(f.as_secs_f64() * 1e3);
    }

    // The simulation thread alone at 1x real time, 5 s of wall time.
    let mut live = App::new(scene, "default", Drive::Live);
    let wall = Duration::from_secs(5);
    std::thread::sleep(Duration::from_millis(300));
    live.update();
    let cpu0 = thread_cpu("stickslip-sim");
    let t_start = live.session.live().map_or(0.0, |l| l.t);
    let start = Instant::now();
    while start.elapsed() < wall {
        std::thread::sleep(Duration::from_millis(16));
        live.update();
    }
    let elapsed = start.elapsed().as_secs_f64();
    let cpu1 = thread_cpu("stickslip-sim");
    let sim_advance = live.session.live().map_or(0.0, |l| l.t) - t_start;
    let meter = live.session.cost().cost();
    drop(live);

    println!(
        "adapter: {} ({:?}, {:?})",
        info.name, info.device_type, info.backend
    );
    println!(
        "{:<44} {:>9} {:>9} {:>9}",
        "measure (1280x800, default scene)", "mean", "median", "p95"
    );
    let (m, med, p95) = stats(total);
    println!(
        "{:<44} {:>7.2}ms {:>7.2}ms {:>7.2}ms",
        "full frame (UI + tessellate + GPU, waited)", m, med, p95
    );
    for (label, v) in breakdown {
        let (m, med, p95) = stats(v);
        println!("{label:<44} {m:>7.2}ms {med:>7.2}ms {p95:>7.2}ms");
    }
    let (m, med, p95) = stats(base);
    println!(
        "{:<44} {:>7.2}ms {:>7.2}ms {:>7.2}ms",
        "baseline: empty egui frame, same adapter", m, med, p95
    );
    let (m, med, p95) = stats(clear);
    println!(
        "{:<44} {:>7.2}ms {:>7.2}ms {:>7.2}ms",
        "floor: clear only, same adapter", m, med, p95
    );
    let (m, med, p95) = stats(cpu);
    println!(
        "{:<44} {:>7.2}ms {:>7.2}ms {:>7.2}ms",
        "egui CPU side (UI + tessellate)", m, med, p95
    );
    match (cpu0, cpu1) {
        (Some(a), Some(b)) => println!(
            "{:<44} {:>8.1}% of a core (thread CPU time over {elapsed:.1} s wall)",
            "simulation thread at 1x",
            100.0 * (b - a) / elapsed
        ),
        _ => println!("simulation thread at 1x: thread CPU time not readable on this OS"),
    }
    if let Some(c) = meter {
        println!(
            "{:<44} {:>8.1}% of a core stepping; real-time factor {:.2}; {:.0} steps, {:.0} RHS per sim s",
            "  (its own meter)",
            100.0 * c.cpu.unwrap_or(f64::NAN),
            c.real_time_factor.unwrap_or(f64::NAN),
            c.steps_per_s,
            c.rhs_per_s
        );
    }
    println!("simulated {sim_advance:.2} s in {elapsed:.2} s of wall time");
}
