//! Analysis costs: the Fig. 3 curve set, brute-force against warm-started
//! and adaptive regime maps (ratios measured in this run).
//!
//! `cargo bench --no-default-features --bench analysis`. ANALYSIS_BENCH_MAX
//! caps the brute/warm map side (default 200), ANALYSIS_BENCH_ADAPTIVE the
//! adaptive map side (default 1024).

use std::time::Instant;

use stickslip::analysis::{
    fig3_curves, refined_map, regime_map, AnalysisOptions, MapCell, MapGrid, MapResult,
    MapStrategy, Progress,
};
use stickslip::model::Params;

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// The paper's (v, mu) range at n x n.
fn grid(n: usize) -> MapGrid {
    MapGrid {
        v: (0.05, 2.75, n),
        mu: (0.02, 1.2, n),
    }
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let r = f();
    (r, t.elapsed().as_secs_f64())
}

fn brute(p: &Params, n: usize) -> (Vec<MapCell>, f64) {
    timed(|| {
        regime_map(
            p,
            &grid(n),
            &AnalysisOptions::default(),
            &Progress::default(),
        )
        .unwrap()
    })
}

fn refined(p: &Params, n: usize, adaptive: bool) -> (MapResult, f64) {
    let s = MapStrategy {
        adaptive,
        warm: true,
    };
    timed(|| {
        refined_map(
            p,
            &grid(n),
            0..n,
            &AnalysisOptions::default(),
            s,
            &Progress::default(),
        )
        .unwrap()
    })
}

fn classified(m: &MapResult) -> usize {
    m.computed.iter().filter(|c| **c).count()
}

fn main() {
    let p = Params::default();
    let opts = AnalysisOptions::default();
    println!("threads: {}", rayon::current_num_threads());
    println!("\nFig. 3 curve set (H, GS, SS) with step control, default options");
    println!(
        "{:>6} {:>10} {:>8} {:>8} {:>8}",
        "run", "seconds", "H pts", "GS pts", "SS pts"
    );
    for run in 1..=3 {
        let (curves, s) = timed(|| fig3_curves(&p, &opts).expect("curves"));
        let n: Vec<usize> = curves.iter().map(|c| c.points.len()).collect();
        println!("{run:>6} {s:>10.3} {:>8} {:>8} {:>8}", n[0], n[1], n[2]);
    }

    let max = env("ANALYSIS_BENCH_MAX", 200);
    println!("\nRegime maps, v in [0.05, 2.75], mu in [0.02, 1.2]: brute force vs warm starts vs adaptive (warm)");
    println!(
        "{:>8} {:>9} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9} {:>10}",
        "grid",
        "brute s",
        "warm s",
        "adapt s",
        "warm x",
        "adapt x",
        "warm agr",
        "adapt agr",
        "adapt cls"
    );
    let mut last_brute = None;
    for n in [50usize, 100, 200].into_iter().filter(|n| *n <= max) {
        let (b, tb) = brute(&p, n);
        let (w, tw) = refined(&p, n, false);
        let (a, ta) = refined(&p, n, true);
        println!(
            "{:>8} {tb:>9.3} {tw:>9.3} {ta:>9.3} {:>8.2} {:>8.2} {:>9.4} {:>9.4} {:>9.1}%",
            format!("{n}x{n}"),
            tb / tw,
            tb / ta,
            w.agreement(&b),
            a.agreement(&b),
            100.0 * classified(&a) as f64 / a.cells.len() as f64
        );
        last_brute = Some((n, tb));
    }

    let na = env("ANALYSIS_BENCH_ADAPTIVE", 1024);
    if na > 0 {
        let (a, ta) = refined(&p, na, true);
        let k = classified(&a);
        println!(
            "\nAdaptive {na}x{na}: {ta:.2} s, classified {k} of {} cells ({:.2}%)",
            a.cells.len(),
            100.0 * k as f64 / a.cells.len() as f64
        );
        if let Some((n, tb)) = last_brute {
            let scale = (na * na) as f64 / (n * n) as f64;
            println!(
                "brute force {na}x{na} extrapolated from {n}x{n} ({tb:.2} s x {scale:.1}): {:.0} s, {:.0}x the adaptive map",
                tb * scale,
                tb * scale / ta
            );
        }
    }
}
