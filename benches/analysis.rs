//! Analysis costs: the Fig. 3 curve set and regime maps of growing size.
//!
//! `cargo bench --no-default-features --bench analysis` prints two tables.
//! Set ANALYSIS_BENCH_MAX to cap the largest map side (default 200).

use std::time::Instant;

use stickslip::analysis::{fig3_curves, regime_map, AnalysisOptions, MapGrid, Progress};
use stickslip::model::Params;

fn main() {
    let p = Params::default();
    let opts = AnalysisOptions::default();
    println!("threads: {}", rayon::current_num_threads());
    println!("\nFig. 3 curve set (H, GS, SS), default options");
    println!(
        "{:>6} {:>10} {:>8} {:>8} {:>8}",
        "run", "seconds", "H pts", "GS pts", "SS pts"
    );
    for run in 1..=3 {
        let t = Instant::now();
        let curves = fig3_curves(&p, &opts).expect("curves");
        let s = t.elapsed().as_secs_f64();
        let n: Vec<usize> = curves.iter().map(|c| c.points.len()).collect();
        println!("{run:>6} {s:>10.3} {:>8} {:>8} {:>8}", n[0], n[1], n[2]);
    }
    let max: usize = std::env::var("ANALYSIS_BENCH_MAX")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    println!("\nRegime map v in [0.05, 2.75], mu in [0.02, 1.2]");
    println!(
        "{:>8} {:>8} {:>10} {:>12}",
        "grid", "cells", "seconds", "ms/cell"
    );
    for n in [25usize, 50, 100, 200].into_iter().filter(|n| *n <= max) {
        let grid = MapGrid {
            v: (0.05, 2.75, n),
            mu: (0.02, 1.2, n),
        };
        let t = Instant::now();
        let cells = regime_map(&p, &grid, &opts, &Progress::default()).expect("map");
        let s = t.elapsed().as_secs_f64();
        println!(
            "{:>8} {:>8} {s:>10.3} {:>12.3}",
            format!("{n}x{n}"),
            cells.len(),
            1e3 * s / cells.len() as f64
        );
    }
}
