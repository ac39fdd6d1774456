//! Analysis costs: the Fig. 3 curve set, brute-force against warm-started
//! and adaptive regime maps (ratios measured in this run).
//!
//! Also the first coarse picture after a parameter change, as the app's
//! map panel gets it: from the analysis (time to the quadtree's first
//! level) and, with the `app` feature, from the map worker (request to
//! picture in hand).
//!
//! First of all the attractor analyses with impacts (gap 30 mm, r 0.5):
//! one Lyapunov spectrum over 200 impacts, a 200-value diagram following
//! and not, basins of 64 starts, and a 64 x 64 impacting map with and
//! without lambda1 (the ratio measured in this run).
//!
//! `cargo bench --no-default-features --bench analysis`. ANALYSIS_BENCH_MAX
//! caps the brute/warm map side (default 200), ANALYSIS_BENCH_ADAPTIVE the
//! adaptive map side (default 1024); ANALYSIS_BENCH_ONLY=attractors stops
//! after the attractor analyses, ANALYSIS_BENCH_ATTRACTOR_MAP the impacting
//! map's side (default 64). ANALYSIS_BENCH_ONLY=branch runs only the
//! continuation of a branch (`orbit --continue`'s); ANALYSIS_BENCH_ONLY=design
//! only the design map (`stickslip design` over gap and gamma at v 1.5 m/s,
//! mu 0.3, r 0.5, warm-started rows), ANALYSIS_BENCH_DESIGN its side (default 64);
//! ANALYSIS_BENCH_ONLY=named only the fully named impacting map against the
//! plain one (CPU seconds, ratio in this run), ANALYSIS_BENCH_NAMED_MAP its
//! side (default 64).

use std::time::Instant;

use stickslip::analysis::{
    fig3_curves, refined_map, refined_map_levels, regime_map, AnalysisOptions, MapCell, MapExtent,
    MapResult, MapStrategy,
};
use stickslip::model::Params;

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// The paper's (v, mu) range at n x n.
fn grid(n: usize) -> MapExtent {
    MapExtent {
        v: (0.05, 2.75, n),
        mu: (0.02, 1.2, n),
    }
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let c = cpu_seconds();
    let r = f();
    let wall = t.elapsed().as_secs_f64();
    if let (Some(a), Some(b)) = (c, cpu_seconds()) {
        // On a loaded machine the wall time says little; the CPU time
        // over the cores used is what two idle cores would take.
        let cores = rayon::current_num_threads() as f64;
        println!(
            "    (wall {wall:.2} s, CPU {:.2} s; / {cores} threads = {:.2} s if parallel)",
            b - a,
            (b - a) / cores
        );
    }
    (r, wall)
}

/// CPU seconds (user + system) of this process so far, from /proc (Linux).
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are the
    // 14th and 15th fields, in clock ticks (100 per second on Linux).
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn brute(p: &Params, n: usize) -> (Vec<MapCell>, f64) {
    timed(|| regime_map(p, &grid(n), &AnalysisOptions::default()).unwrap())
}

fn refined(p: &Params, n: usize, adaptive: bool) -> (MapResult, f64) {
    let s = MapStrategy {
        adaptive,
        warm: true,
    };
    timed(|| refined_map(p, &grid(n), 0..n, &AnalysisOptions::default(), s).unwrap())
}

fn classified(m: &MapResult) -> usize {
    m.computed.iter().filter(|c| **c).count()
}

/// The map panel's grid at the default window (264 x 223 plot pixels).
fn panel_grid() -> MapExtent {
    MapExtent {
        v: (0.105, 2.895, 264),
        mu: (0.0022, 0.9978, 223),
    }
}

/// Seconds to the first (coarse) picture and to the whole refinement.
fn first_picture(p: &Params) -> (f64, f64) {
    let g = panel_grid();
    let t = Instant::now();
    let mut first = None;
    let s = MapStrategy {
        adaptive: true,
        warm: true,
    };
    let opts = AnalysisOptions::default();
    refined_map_levels(p, &g, 0..g.mu.2, &opts, s, &mut |_| {
        first.get_or_insert(t.elapsed().as_secs_f64());
    })
    .unwrap();
    (first.unwrap_or(f64::NAN), t.elapsed().as_secs_f64())
}

/// The app's map worker: a finished map, then a parameter change; seconds
/// from the new request to its first picture and to the finished map.
#[cfg(feature = "app")]
fn worker_first_picture(p: &Params, q: &Params) -> (f64, f64) {
    use std::time::Duration;
    use stickslip::app::background::Analysis;
    let g = panel_grid();
    let mut a = Analysis::new();
    a.request(p, &g, true, false).unwrap();
    assert!(a.wait_map(Duration::from_secs(600)));
    let t = Instant::now();
    a.request(q, &g, true, false).unwrap();
    let mut first = None;
    loop {
        a.poll();
        if let Some(Ok(m)) = a.map() {
            if a.map_is_current() {
                first.get_or_insert(t.elapsed().as_secs_f64());
                if m.complete {
                    break;
                }
            }
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    (first.unwrap_or(f64::NAN), t.elapsed().as_secs_f64())
}

/// How the app's map worker did on one map.
#[cfg(feature = "app")]
struct MapTiming {
    /// Seconds from the request to the first picture.
    first_s: f64,
    /// Seconds from the request to the finished map.
    whole_s: f64,
    /// Cells classified, of `cells`.
    classified: usize,
    cells: usize,
}

/// The app's map worker with impacts on (the panel grid capped at
/// `IMPACT_MAP_SIDE`): seconds from the request to the first picture and
/// to the finished map, and the cells classified.
#[cfg(feature = "app")]
fn impact_map(p: &Params, law: stickslip::sim::effects::ImpactLaw) -> MapTiming {
    use std::time::Duration;
    use stickslip::app::background::{map_extent, Analysis};
    let g = map_extent(panel_grid(), true);
    let mut a = Analysis::new();
    let t = Instant::now();
    a.request_with(p, Some(law), &g, true, false).unwrap();
    let mut first = None;
    loop {
        a.poll();
        if let Some(Ok(m)) = a.map() {
            first.get_or_insert(t.elapsed().as_secs_f64());
            if m.complete {
                return MapTiming {
                    first_s: first.unwrap_or(f64::NAN),
                    whole_s: t.elapsed().as_secs_f64(),
                    classified: m.computed.iter().filter(|c| **c).count(),
                    cells: m.cells.len(),
                };
            }
        }
        std::thread::sleep(Duration::from_micros(200));
    }
}

/// The attractor analyses at v 1.5 m/s with impacts (see the module docs).
fn attractors() {
    use stickslip::analysis::{
        basins, diagram, lyapunov_spectrum, map_lambda1, BasinSpec, DiagramSpec, LyapunovSettings,
        SectionKind, SettleBudget,
    };
    use stickslip::model::{Machine, MachineParam};
    use stickslip::sim::effects::ImpactLaw;
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    let p = Params::paper(1.5, 0.55);
    let m = Machine::new(p, Some(law));
    println!("\nAttractor analyses with impacts (gap 30 mm, r 0.5), one run each");
    let settings = LyapunovSettings {
        impacts: Some(200),
        time: 1000.0,
        ..LyapunovSettings::default()
    };
    let (s, t) = timed(|| lyapunov_spectrum(&p, &settings, &opts).expect("spectrum"));
    println!(
        "{:>44} {t:>8.3} s  ({} impacts in {:.1} s after a 60 s transient, lambda1 {:+.4} /s)",
        "Lyapunov spectrum, 200 impacts, v 1.5 mu 0.55",
        s.impacts,
        s.time,
        s.largest()
    );
    for follow in [false, true] {
        let spec = DiagramSpec {
            param: MachineParam::ALL[1],
            values: (0..200).map(|i| 0.3 + 0.4 * i as f64 / 199.0).collect(),
            section: SectionKind::Impact,
            transient: 60.0,
            points: 64,
            follow,
            both_ways: false,
        };
        let (cols, t) = timed(|| diagram(&m, &spec, &opts).expect("diagram"));
        let short = cols.iter().filter(|c| c.note.is_some()).count();
        println!(
            "{:>44} {t:>8.3} s  ({short} values short of 64 impacts, run to their time limit)",
            format!(
                "diagram mu 0.3..0.7 x 200, {}",
                if follow { "following" } else { "not following" }
            )
        );
    }
    let spec = BasinSpec {
        starts: 64,
        seed: 1,
        half: [0.03, 1.0, 0.03, 1.0],
        section: SectionKind::Impact,
        budget: SettleBudget {
            transient: 100.0,
            time: 600.0,
            points: 20_000,
        },
        lyapunov_time: 100.0,
    };
    let ((report, outcomes), t) = timed(|| basins(&m, &spec, &opts).expect("basins"));
    let longest = outcomes.iter().map(|o| o.t).fold(0.0, f64::max);
    let mean = outcomes.iter().map(|o| o.t).sum::<f64>() / outcomes.len() as f64;
    println!(
        "{:>44} {t:>8.3} s  ({} attractors; decided after {mean:.0} s on average, the longest {longest:.0} s)",
        "basins, 64 starts, v 1.5 mu 0.55",
        report.attractors.len()
    );
    let n = env("ANALYSIS_BENCH_ATTRACTOR_MAP", 64);
    let g = MapExtent {
        v: (0.2, 2.8, n),
        mu: (0.05, 0.95, n),
    };
    let (cells, tm) = timed(|| regime_map(&Params::default(), &g, &opts).unwrap());
    let (l, tl) = timed(|| map_lambda1(&Params::default(), &cells, &opts).unwrap());
    let with = l.iter().filter(|x| x.is_some()).count();
    println!(
        "{:>44} {tm:>8.3} s without lambda1, {:.3} s with ({:.2}x; lambda1 in {with} of {} cells)",
        format!("impacting map {n}x{n}"),
        tm + tl,
        (tm + tl) / tm,
        cells.len()
    );
}

/// The continuation of a branch over a parameter range: the period-1
/// impacting orbit at v 1.5 m/s (gap 30 mm, r 0.5) from mu 0.4 over
/// mu 0.30..0.55 both ways, its Neimark-Sacker point and grazing located.
fn branch() {
    use stickslip::analysis::{continue_impact_orbit, impact_regime, ImpactRegime};
    use stickslip::model::{Machine, MachineParam, ParamName};
    use stickslip::sim::effects::ImpactLaw;
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let p = Params::paper(1.5, 0.4);
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    let Ok(ImpactRegime::Periodic { orbit, .. }) = impact_regime(&p, &law, &opts) else {
        panic!("no periodic impacting orbit at the start");
    };
    let m = Machine::new(p, Some(law));
    let mu = MachineParam::Physical(ParamName::Mu);
    println!(
        "\nBranch continuation: period-1 impacting orbit, v 1.5, gap 30 mm, r 0.5, mu 0.30..0.55"
    );
    println!(
        "{:>6} {:>10} {:>8} {:>9}",
        "run", "seconds", "points", "specials"
    );
    for run in 1..=3 {
        let (b, s) = timed(|| {
            continue_impact_orbit(&m, &orbit, mu, (0.30, 0.55), 200, &opts).expect("branch")
        });
        println!(
            "{run:>6} {s:>10.3} {:>8} {:>9}",
            b.points.len(),
            b.specials.len()
        );
    }
}

/// A side x side design map over gap 5..120 mm and gamma 0.3..1.2 at
/// v = 1.5 m/s, mu = 0.3, r = 0.5 (the README's gamma study).
fn design_map() {
    use stickslip::analysis::{design_rows, DesignAxis};
    use stickslip::model::{Machine, MachineParam, ParamName};
    let side = env("ANALYSIS_BENCH_DESIGN", 64);
    let law = stickslip::sim::effects::ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let p = Params {
        v: 1.5,
        mu: 0.3,
        ..Params::default()
    };
    let m = Machine::new(p, Some(law));
    let axis = |param, start, end| DesignAxis {
        param,
        start,
        end,
        count: side,
    };
    let x = axis(MachineParam::Gap, 0.005, 0.12);
    let y = axis(MachineParam::Physical(ParamName::Gamma), 0.3, 1.2);
    let opts = AnalysisOptions {
        impact: m.impact,
        ..AnalysisOptions::default()
    };
    let (cells, s) = timed(|| design_rows(&m, (&x, &y), 0..side, &opts));
    let cells = cells.expect("the design map");
    let coexisting = cells.iter().filter(|c| c.coexisting()).count();
    println!(
        "\nDesign map {side} x {side} (gap, gamma), warm rows: {s:.2} s, {:.1} ms a cell, {coexisting} coexisting",
        1e3 * s / cells.len().max(1) as f64
    );
}

/// The fully named impacting map against the plain one, in this run: the
/// issue-24 map (`map --v 0.2:2.8:N --mu 0.05:0.95:N --impact-gap 0.03
/// --restitution 0.5 --adaptive`) alone, and with `--starts 8
/// --lyapunov` (every cell's coexisting attractors and lambda1), as the
/// CLI runs them. Goal: the named map at most 2x the plain one.
fn named_map() {
    use stickslip::analysis::{coexisting_cells, map_lambda1};
    use stickslip::sim::effects::ImpactLaw;
    let n = env("ANALYSIS_BENCH_NAMED_MAP", 64);
    let opts = AnalysisOptions {
        impact: Some(ImpactLaw {
            gap: 0.03,
            restitution: 0.5,
        }),
        ..AnalysisOptions::default()
    };
    let g = MapExtent {
        v: (0.2, 2.8, n),
        mu: (0.05, 0.95, n),
    };
    let p = Params::default();
    let strategy = MapStrategy {
        adaptive: true,
        warm: true,
    };
    println!(
        "\nFully named impacting map {n}x{n} (adaptive, gap 30 mm, r 0.5) against the plain one"
    );
    let (plain, cpu_plain) = cpu_timed(|| refined_map(&p, &g, 0..n, &opts, strategy).unwrap());
    let ((cells, lambda), cpu_named) = cpu_timed(|| {
        let m = refined_map(&p, &g, 0..n, &opts, strategy).unwrap();
        let cells = coexisting_cells(&p, m.cells, Some(&m.source), 8, &opts).unwrap();
        let l = map_lambda1(&p, &cells, &opts).unwrap();
        (cells, l)
    });
    let coexisting = cells
        .iter()
        .filter(|c| c.detail.starts_with("coexisting"))
        .count();
    println!(
        "{:>44} {cpu_plain:>8.2} s CPU plain, {cpu_named:.2} s CPU named ({:.2}x; {coexisting} coexisting, lambda1 in {} of {} cells; {} classified)",
        "named map, --starts 8 --lyapunov",
        cpu_named / cpu_plain.max(1e-9),
        lambda.iter().filter(|x| x.is_some()).count(),
        cells.len(),
        plain.computed.iter().filter(|c| **c).count()
    );
}

/// `f`'s result and the CPU seconds it took (wall where /proc is missing):
/// on a loaded machine a ratio of CPU times is what two idle cores show.
fn cpu_timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let c = cpu_seconds();
    let r = f();
    let used = match (c, cpu_seconds()) {
        (Some(a), Some(b)) => b - a,
        _ => t.elapsed().as_secs_f64(),
    };
    println!("    (wall {:.2} s)", t.elapsed().as_secs_f64());
    (r, used)
}

fn main() {
    let p = Params::default();
    let opts = AnalysisOptions::default();
    println!("threads: {}", rayon::current_num_threads());
    if std::env::var("ANALYSIS_BENCH_ONLY").is_ok_and(|s| s == "branch") {
        branch();
        return;
    }
    if std::env::var("ANALYSIS_BENCH_ONLY").is_ok_and(|s| s == "design") {
        design_map();
        return;
    }
    if std::env::var("ANALYSIS_BENCH_ONLY").is_ok_and(|s| s == "named") {
        named_map();
        return;
    }
    attractors();
    if std::env::var("ANALYSIS_BENCH_ONLY").is_ok_and(|s| s == "attractors") {
        return;
    }
    branch();
    design_map();
    named_map();
    #[cfg(feature = "app")]
    {
        use stickslip::sim::effects::ImpactLaw;
        println!("\nImpact map in the app (panel grid 264x223 capped at IMPACT_MAP_SIDE a side; target: first picture < 1 s)");
        println!(
            "{:>28} {:>10} {:>10} {:>12}",
            "scene", "first s", "whole s", "classified"
        );
        for (name, q, gap, r) in [
            ("paper, gap 30 mm, r 0.5", p, 0.03, 0.5),
            ("paper, gap 3 mm, r 0.5", p, 0.003, 0.5),
            (
                "gamma 1.5, gap 3 mm, r 0.2",
                p.with_ratios(p.beta(), 1.5),
                0.003,
                0.2,
            ),
        ] {
            let law = ImpactLaw {
                gap,
                restitution: r,
            };
            let m = impact_map(&q, law);
            println!(
                "{name:>28} {:>10.3} {:>10.3} {:>6}/{}",
                m.first_s, m.whole_s, m.classified, m.cells
            );
        }
    }
    println!("\nFirst coarse picture after a parameter change, panel grid 264x223 (target < 1 s)");
    println!("{:>24} {:>10} {:>10}", "change", "first s", "whole s");
    for (name, q) in [
        ("beta 0.4 -> 0.5", p.with_ratios(0.5, p.gamma())),
        ("gamma 0.75 -> 1.0", p.with_ratios(p.beta(), 1.0)),
        (
            "c2 x 2",
            Params {
                c2: 2.0 * p.c2,
                ..p
            },
        ),
    ] {
        let (f, w) = first_picture(&q);
        println!("{:>24} {f:>10.3} {w:>10.3}  (analysis)", name);
        #[cfg(feature = "app")]
        {
            let (f, w) = worker_first_picture(&p, &q);
            println!("{:>24} {f:>10.3} {w:>10.3}  (app map worker)", name);
        }
    }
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
