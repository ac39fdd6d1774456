//! Costs of the Section 6 studies: each study once at its scene, a
//! 50-point gamma sweep of each (in parallel, as the command line runs
//! it), and the whole `figures` command.
//!
//! `cargo bench --no-default-features --bench studies`. Set
//! STUDIES_BENCH_FIGURES=0 to skip the figures run.

use std::time::Instant;

use rayon::prelude::*;
use stickslip::analysis::studies::{lobes, modes, modulation, settle, spectrum};
use stickslip::model::Params;
use stickslip::scene::Scene;

fn scene(name: &str) -> Params {
    Scene::load(name).expect("shipped scene").params
}

fn time<R>(f: impl FnOnce() -> R) -> (f64, R) {
    let t = Instant::now();
    let r = f();
    (t.elapsed().as_secs_f64(), r)
}

type Study = Box<dyn Fn(&Params) -> bool + Sync>;

fn main() {
    println!("threads: {}", rayon::current_num_threads());
    let studies: Vec<(&str, Params, Study)> = vec![
        (
            "settle",
            Params::paper(1.5, 0.3).with_ratios(0.4, 0.8),
            Box::new(|p| settle::settle(p, &Default::default()).is_ok()),
        ),
        (
            "modes",
            scene("beta0.3-gamma1.0"),
            Box::new(|p| modes::modes(p, &Default::default()).is_ok()),
        ),
        (
            "spectrum",
            scene("beta0.4-gamma1.2"),
            Box::new(|p| spectrum::spectrum(p, &Default::default()).is_ok()),
        ),
        (
            "lobes",
            scene("gamma3"),
            Box::new(|p| lobes::lobes(p, &Default::default()).is_ok()),
        ),
        (
            "modulation",
            scene("gamma6"),
            Box::new(|p| modulation::modulation(p, &Default::default()).is_ok()),
        ),
    ];
    println!("\none point at its scene (default options)");
    println!("{:>12} {:>10}", "study", "seconds");
    for (name, p, f) in &studies {
        let (s, ok) = time(|| f(p));
        println!("{name:>12} {s:>10.3}{}", if ok { "" } else { "  (error)" });
    }
    println!("\n50-point gamma sweep at the same (v, mu, beta), parallel");
    println!(
        "{:>12} {:>14} {:>10} {:>12}",
        "study", "gamma", "seconds", "s/point"
    );
    for (name, p, f) in &studies {
        let (lo, hi) = if *name == "lobes" || *name == "modulation" {
            (2.0, 10.0)
        } else {
            (0.1, 1.5)
        };
        let gs: Vec<f64> = (0..50).map(|i| lo + (hi - lo) * i as f64 / 49.0).collect();
        let (s, n) = time(|| {
            gs.par_iter()
                .filter(|g| f(&p.with_ratios(p.beta(), **g)))
                .count()
        });
        println!(
            "{name:>12} {:>14} {s:>10.3} {:>12.3}{}",
            format!("{lo}:{hi}:50"),
            s / 50.0,
            if n == 50 {
                String::new()
            } else {
                format!("  ({} errors)", 50 - n)
            }
        );
    }
    if std::env::var("STUDIES_BENCH_FIGURES").as_deref() != Ok("0") {
        let dir =
            std::env::temp_dir().join(format!("stickslip-bench-figures-{}", std::process::id()));
        let bin = env!("CARGO_MANIFEST_DIR").to_string() + "/target/release/stickslip";
        let (s, status) = time(|| {
            std::process::Command::new(&bin)
                .args(["figures", "--out"])
                .arg(&dir)
                .status()
        });
        match status {
            Ok(st) if st.success() => println!("\nfigures (fig3..fig17): {s:.1} s"),
            Ok(st) => println!("\nfigures failed: {st}"),
            Err(e) => {
                println!("\nfigures: cannot run {bin} ({e}); build it with cargo build --release")
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
