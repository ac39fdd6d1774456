//! What accuracy costs in time: a work-precision benchmark of the
//! event-driven Filippov simulator against the smoothed-friction
//! alternative, plus per-step cost against ode_solvers' Dop853 and the cost
//! of each effect. Prints tables, writes `target/bench/work_precision.csv`
//! (copied to `assets/figures/`) and `assets/figures/work_precision.png`.
//! With the feature `peers`, also the diffsol peers (peers.rs): smoothed
//! friction with diffsol's BDF and ESDIRK34, and the switched model with
//! diffsol's root finding as its event handling.
//!
//! Run: `cargo bench --no-default-features --bench work_precision`, or with
//! the peers `cargo bench --bench work_precision --features peers`; append
//! `-- impact` or `-- per-step` for one section alone.

#[path = "work_precision/event_driven.rs"]
mod event_driven;
#[path = "work_precision/extras.rs"]
mod extras;
#[path = "work_precision/impact.rs"]
mod impact;
#[cfg(feature = "peers")]
#[path = "work_precision/peers.rs"]
mod peers;
#[path = "work_precision/plot.rs"]
mod plot;
#[path = "work_precision/smooth.rs"]
mod smooth;
#[path = "work_precision/timing.rs"]
mod timing;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use plotters::style::RGBColor;
use stickslip::sim::Method;

use event_driven::{Measured, T_END};
use smooth::{SmoothMethod, T_MEASURE, T_SETTLE};

const TARGET_ERROR: f64 = 1e-8;
const EPS: [f64; 4] = [1e-2, 1e-3, 1e-4, 1e-5];
const SMOOTH_RTOLS: [f64; 5] = [1e-3, 1e-5, 1e-7, 1e-9, 1e-11];
/// Beyond the issue's range: where does smoothing reach 1e-8?
const EPS_EXTENDED: [f64; 3] = [1e-6, 1e-7, 1e-8];

/// One row of the work-precision table.
#[derive(Debug, Clone)]
struct Row {
    /// "event", "smoothed" (ours), "diffsol-tanh" or "diffsol-roots".
    family: &'static str,
    method: &'static str,
    eps: Option<f64>,
    rtol: f64,
    period_err: f64,
    stick_err: f64,
    event_err: f64,
    section_err: f64,
    /// Wall time per simulated second (s/s): median and fastest of the repeats.
    cost: f64,
    cost_cpu: f64,
    accepted: u64,
    rejected: u64,
    evals: u64,
    jacobians: u64,
    note: String,
}

impl Row {
    fn label(&self) -> String {
        match (self.family, self.eps) {
            ("diffsol-roots", _) => format!("diffsol roots {}", self.method),
            ("diffsol-tanh", Some(e)) => format!("diffsol tanh eps={e:.0e} {}", self.method),
            (_, None) => format!("event-driven {}", self.method),
            (_, Some(e)) => format!("tanh eps={e:.0e} {}", self.method),
        }
    }
}

fn main() {
    let started = Instant::now();
    if let Err(e) = run() {
        eprintln!("work_precision: {e}");
        std::process::exit(1);
    }
    println!(
        "\nwhole benchmark: {:.1} s",
        started.elapsed().as_secs_f64()
    );
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map_or_else(|_| "unknown".into(), |l| l.trim().to_string())
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "machine: {} logical cores, load average at start: {}",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        load()
    );
    // `cargo bench --bench work_precision -- impact`: the impact section alone.
    if std::env::args().any(|a| a == "impact") {
        impact::report();
        return Ok(());
    }
    // `cargo bench --bench work_precision -- per-step`: the per-step cost
    // tables (sections 4 and 5) alone, to compare two builds.
    if std::env::args().any(|a| a == "per-step") {
        print_dop853();
        print_effects();
        return Ok(());
    }
    let reference = event_driven::run(Method::Dp8, 1e-13)?;
    print_reference(&reference);

    let mut rows = event_driven_rows(&reference)?;
    print_event_table(&rows);

    let smooth_rows = smoothed_rows(&reference);
    print_smooth_table(&smooth_rows);
    rows.extend(smooth_rows);

    #[cfg(feature = "peers")]
    {
        let peer_rows = peer_rows(&reference);
        print_peer_table(&peer_rows);
        rows.extend(peer_rows);
    }

    let targets = print_targets(&rows);
    print_dop853();
    print_effects();
    impact::report();

    write_outputs(&rows)?;
    println!("\n== Summary ==");
    // The per-curve lines and the per-eps lines stay in section 3 only.
    for line in targets
        .lines()
        .skip(1)
        .filter(|l| !l.contains(" cost at period error 1e-8: ") && !l.starts_with("eps "))
    {
        println!("{line}");
    }
    println!("load average at end: {}", load());
    Ok(())
}

fn print_reference(r: &Measured) {
    println!("== Reference: event-driven DP8, rtol 1e-13, atol 1e-16, t in [0, {T_END}] s, from rest stuck to the belt ==");
    println!(
        "cycles measured in [{}, {T_END}] s (between section crossings x1' = 0 rising): {}",
        event_driven::WINDOW_START,
        r.sections.len().saturating_sub(1)
    );
    println!(
        "period T = {:.15} s   stick time per cycle S = {:.15} s   ({} steps, {} RHS evals)",
        r.period, r.stick, r.stats.accepted_steps, r.stats.rhs_evals
    );
}

fn event_driven_rows(reference: &Measured) -> Result<Vec<Row>, Box<dyn std::error::Error>> {
    let mut rows = Vec::new();
    for method in [Method::Dp5, Method::Dp8] {
        for k in 3..=12 {
            let rtol = 10f64.powi(-k);
            let m = event_driven::run(method, rtol)?;
            let e = event_driven::errors(&m, reference);
            let wall = event_driven::time_run(method, rtol);
            rows.push(Row {
                family: "event",
                method: method.name(),
                eps: None,
                rtol,
                period_err: e.period,
                stick_err: e.stick,
                event_err: e.events,
                section_err: e.section,
                cost: wall.median / T_END,
                cost_cpu: wall.cpu / T_END,
                accepted: m.stats.accepted_steps,
                rejected: m.stats.rejected_steps,
                evals: m.stats.rhs_evals,
                jacobians: 0,
                note: String::new(),
            });
        }
    }
    Ok(rows)
}

fn print_event_table(rows: &[Row]) {
    println!("\n== 1. Event-driven simulator: errors against the reference, cost over t in [0, {T_END}] s (median of repeats) ==");
    println!("   period/stick: relative error of the means over the cycles in [20, 40] s; events: max |dt| (s) over the first 20 switches;");
    println!("   section: max relative error of the state at the crossings of x1' = 0 (rising) in [20, 40] s");
    println!(
        "{:<6} {:>7} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9} {:>9} {:>8} {:>6} {:>9}",
        "method",
        "rtol",
        "period",
        "stick",
        "events(s)",
        "section",
        "wall/sim-s",
        "x RT med",
        "x RT cpu",
        "steps",
        "rej",
        "RHS"
    );
    for r in rows {
        println!(
            "{:<6} {:>7.0e} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e} {:>11.3e} {:>9.0} {:>9.0} {:>8} {:>6} {:>9}",
            r.method,
            r.rtol,
            r.period_err,
            r.stick_err,
            r.event_err,
            r.section_err,
            r.cost,
            1.0 / r.cost,
            1.0 / r.cost_cpu,
            r.accepted,
            r.rejected,
            r.evals
        );
    }
}

/// The smoothed runs: the issue's grid (every eps with every method), then
/// smaller eps with the stiff method (and DP8) to find where smoothing
/// itself gets down to a period error of 1e-8.
fn smoothed_grid() -> Vec<(f64, SmoothMethod, f64)> {
    let mut grid = Vec::new();
    for eps in EPS {
        for method in [SmoothMethod::Dp5, SmoothMethod::Dp8, SmoothMethod::Rodas4] {
            for rtol in SMOOTH_RTOLS {
                grid.push((eps, method, rtol));
            }
        }
    }
    for eps in EPS_EXTENDED {
        for rtol in [1e-7, 1e-9, 1e-11] {
            grid.push((eps, SmoothMethod::Rodas4, rtol));
        }
        if eps >= 1e-7 {
            for rtol in [1e-9, 1e-11] {
                grid.push((eps, SmoothMethod::Dp8, rtol));
            }
        }
    }
    grid
}

fn smoothed_rows(reference: &Measured) -> Vec<Row> {
    let p = event_driven::params();
    // Start on the reference cycle (its first section crossing in the window).
    let x0 = reference
        .sections
        .first()
        .map_or([0.0, 0.0, 0.0, 0.0], |s| s.1);
    let span = T_SETTLE + T_MEASURE;
    let mut rows = Vec::new();
    for (eps, method, rtol) in smoothed_grid() {
        let (wall, result, note) = time_fallible(|| smooth::run(method, &p, eps, rtol, x0));
        let r = result.unwrap_or(smooth::SmoothRun {
            period: f64::NAN,
            accepted: 0,
            rejected: 0,
            evals: 0,
            jacobians: 0,
        });
        rows.push(Row {
            family: "smoothed",
            method: method.name(),
            eps: Some(eps),
            rtol,
            period_err: ((r.period - reference.period) / reference.period).abs(),
            stick_err: f64::NAN,
            event_err: f64::NAN,
            section_err: f64::NAN,
            cost: wall.0 / span,
            cost_cpu: wall.1 / span,
            accepted: r.accepted,
            rejected: r.rejected,
            evals: r.evals,
            jacobians: r.jacobians,
            note,
        });
    }
    rows
}

/// Times a run that may fail: once, and when that took under 0.1 s, the
/// median of repeats. Returns (wall, CPU) seconds, the result and a note.
fn time_fallible<R>(
    mut f: impl FnMut() -> Result<R, String>,
) -> ((f64, f64), Result<R, String>, String) {
    let (first, result) = timing::median_time(1, 1, 0.0, &mut f);
    let (wall, note) = match &result {
        Ok(_) if first.median < 0.1 => {
            let t = timing::median_time(3, 25, 0.5, || f().is_ok()).0;
            ((t.median, t.cpu), String::new())
        }
        Ok(_) => ((first.median, first.cpu), "single run".to_string()),
        Err(e) => ((f64::NAN, f64::NAN), e.clone()),
    };
    (wall, result, note)
}

/// The diffsol runs: smoothed friction with BDF and ESDIRK34 over RODAS4's
/// (eps, rtol) grid, and the switched model with diffsol's roots over the
/// event-driven simulator's rtol sweep.
#[cfg(feature = "peers")]
fn peer_rows(reference: &Measured) -> Vec<Row> {
    use peers::PeerMethod;
    let p = event_driven::params();
    let x0 = reference
        .sections
        .first()
        .map_or([0.0, 0.0, 0.0, 0.0], |s| s.1);
    let span = T_SETTLE + T_MEASURE;
    let mut grid: Vec<(Option<f64>, PeerMethod, f64)> = Vec::new();
    for method in [PeerMethod::Bdf, PeerMethod::Esdirk34] {
        for (eps, _, rtol) in smoothed_grid()
            .into_iter()
            .filter(|g| g.1 == SmoothMethod::Rodas4)
        {
            grid.push((Some(eps), method, rtol));
        }
    }
    for method in [PeerMethod::Bdf, PeerMethod::Esdirk34, PeerMethod::Tsit45] {
        for k in 3..=12 {
            grid.push((None, method, 10f64.powi(-k)));
        }
    }
    let mut rows = Vec::new();
    for (eps, method, rtol) in grid {
        let (wall, result, note) = time_fallible(|| match eps {
            Some(e) => peers::smoothed(method, &p, e, rtol, x0),
            None => peers::switched(method, &p, rtol, x0),
        });
        let r = result.unwrap_or(peers::PeerRun {
            period: f64::NAN,
            ..Default::default()
        });
        rows.push(Row {
            family: if eps.is_some() {
                "diffsol-tanh"
            } else {
                "diffsol-roots"
            },
            method: method.name(),
            eps,
            rtol,
            period_err: ((r.period - reference.period) / reference.period).abs(),
            stick_err: f64::NAN,
            event_err: f64::NAN,
            section_err: f64::NAN,
            cost: wall.0 / span,
            cost_cpu: wall.1 / span,
            accepted: r.steps,
            rejected: r.rejected,
            evals: r.evals,
            jacobians: r.jacobians,
            note: if eps.is_none() && note.is_empty() {
                format!("{} switches, {} unsticks", r.switches, r.crossings)
            } else if note.is_empty() {
                format!("{} crossings", r.crossings)
            } else {
                note
            },
        });
    }
    rows
}

#[cfg(feature = "peers")]
fn print_peer_table(rows: &[Row]) {
    println!(
        "\n== 2b. diffsol 0.19 peers: period error against the event-driven reference ==\n   \
         same start and window as table 2; cost over all {} s; located by diffsol's root finder;\n   \
         tanh: smoothed friction, period from the crossings of x1' = 0;\n   \
         roots: the switched model, diffsol's root finding stops at y = 0 / |F_s| = mu m1 g and the field is switched; period from the unsticks;\n   \
         jac: Jacobian-vector calls / 4 (diffsol forms the dense Jacobian column by column)",
        T_SETTLE + T_MEASURE
    );
    print_cost_rows(rows, 14, "roots");
}

fn print_smooth_table(rows: &[Row]) {
    println!(
        "\n== 2. Smoothed friction tanh(y/eps): period error against the event-driven reference ==\n   \
         start on the reference cycle, {T_SETTLE} s settling, period = mean over the upward crossings of x1' = 0 in the next {T_MEASURE} s;\n   \
         cost over all {} s",
        T_SETTLE + T_MEASURE
    );
    print_cost_rows(rows, 7, "NaN");
}

/// The rows of the smoothed and the peer tables: eps (`no_eps` when the
/// run has none), method (`method_w` wide), rtol, period error, cost per
/// simulated second, real-time factors, steps, rejections, RHS and
/// Jacobian counts, note.
fn print_cost_rows(rows: &[Row], method_w: usize, no_eps: &str) {
    println!(
        "{:>7} {:<method_w$} {:>7} {:>10} {:>11} {:>9} {:>9} {:>9} {:>7} {:>10} {:>8}  note",
        "eps",
        "method",
        "rtol",
        "period",
        "wall/sim-s",
        "x RT med",
        "x RT cpu",
        "steps",
        "rej",
        "RHS",
        "jac"
    );
    for r in rows {
        println!(
            "{:>7} {:<method_w$} {:>7.0e} {:>10.2e} {:>11.3e} {:>9.0} {:>9.0} {:>9} {:>7} {:>10} {:>8}  {}",
            r.eps.map_or(no_eps.to_string(), |e| format!("{e:.0e}")),
            r.method,
            r.rtol,
            r.period_err,
            r.cost,
            1.0 / r.cost,
            1.0 / r.cost_cpu,
            r.accepted,
            r.rejected,
            r.evals,
            r.jacobians,
            r.note
        );
    }
}

/// Cost to reach `target` along a work-precision curve: the cheapest run
/// with error <= target, interpolated in log-log with the next cheaper run
/// (whose error is above it). None if no run reaches the target.
fn cost_at(points: &[(f64, f64)], target: f64) -> Option<f64> {
    let mut pts: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let i = pts.iter().position(|p| p.1 <= target)?;
    if i == 0 {
        return Some(pts[0].0);
    }
    let ((c0, e0), (c1, e1)) = (pts[i - 1], pts[i]);
    let e1 = e1.max(1e-300);
    let s = (target.ln() - e0.ln()) / (e1.ln() - e0.ln());
    Some((c0.ln() + s * (c1.ln() - c0.ln())).exp())
}

fn curves(rows: &[Row], cost: impl Fn(&Row) -> f64) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut out: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for r in rows {
        let label = r.label();
        let point = (cost(r), r.period_err);
        match out.iter_mut().find(|c| c.0 == label) {
            Some(c) => c.1.push(point),
            None => out.push((label, vec![point])),
        }
    }
    out
}

/// The cheapest curve of a family that reaches `err`, and its cost there.
fn cheapest_at(curves: &[&(String, Vec<(f64, f64)>)], err: f64) -> Option<(f64, String)> {
    curves
        .iter()
        .filter_map(|c| cost_at(&c.1, err).map(|v| (v, c.0.clone())))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// Slope of log(period error) over log(eps) at the tightest tolerance of
/// RODAS4 (the smoothing error floor, where the integration error is gone).
fn floor_exponent(rows: &[Row]) -> f64 {
    let tight = SMOOTH_RTOLS[SMOOTH_RTOLS.len() - 1];
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.method == "rodas4" && r.rtol == tight && r.period_err > 0.0)
        .filter_map(|r| r.eps.map(|e| (e.log10(), r.period_err.log10())))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// The equal-error comparison for one timing basis (median or fastest).
fn compare(rows: &[Row], basis: &str, cost: impl Fn(&Row) -> f64, s: &mut String) {
    let all = curves(rows, cost);
    let event: Vec<_> = all.iter().filter(|c| c.0.starts_with("event")).collect();
    let smoothed: Vec<_> = all.iter().filter(|c| c.0.starts_with("tanh")).collect();
    let diffsol: Vec<_> = all.iter().filter(|c| c.0.starts_with("diffsol")).collect();
    let _ = writeln!(s, "-- timing basis: {basis} --");
    for c in event.iter().chain(&smoothed).chain(&diffsol) {
        let at = cost_at(&c.1, TARGET_ERROR);
        let min =
            c.1.iter()
                .filter(|p| p.0.is_finite())
                .fold((f64::INFINITY, f64::NAN), |m, p| {
                    if p.1 < m.0 {
                        (p.1, p.0)
                    } else {
                        m
                    }
                });
        let _ = writeln!(
            s,
            "{:<26} cost at period error 1e-8: {:<13} best error {:.2e} (at {:.3e} s/s)",
            c.0,
            at.map_or("not reached".into(), |v| format!("{v:.3e} s/s")),
            min.0,
            min.1
        );
    }
    let in_range = |c: &&&(String, Vec<(f64, f64)>)| {
        rows.iter()
            .any(|r| r.label() == c.0 && r.eps.is_some_and(|e| EPS.contains(&e)))
    };
    let issue: Vec<_> = smoothed.iter().filter(in_range).copied().collect();
    let Some((ce, ne)) = cheapest_at(&event, TARGET_ERROR) else {
        let _ = writeln!(
            s,
            "the event-driven simulator does not reach 1e-8 on this run: see the table"
        );
        return;
    };
    match cheapest_at(&issue, TARGET_ERROR) {
        Some((cs, ns)) => {
            let _ = writeln!(
                s,
                "at period error 1e-8: best smoothed ({ns}) costs {:.0}x the best event-driven ({ne}) (target >= 50x)",
                cs / ce
            );
        }
        None => {
            let best = issue
                .iter()
                .flat_map(|c| c.1.iter().map(move |p| (p.1, p.0, c.0.clone())))
                .filter(|p| p.1.is_finite())
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let _ = writeln!(
                s,
                "no smoothed variant with eps in 1e-2..1e-5 reaches a period error of 1e-8 (error floor ~ eps^{:.2}, fitted).",
                floor_exponent(rows)
            );
            if let Some((err, cost, name)) = best {
                if let Some((ce2, ne2)) = cheapest_at(&event, err) {
                    let _ = writeln!(
                        s,
                        "at the best error they reach, {err:.2e} ({name}, {cost:.3e} s/s), the event-driven simulator \
                         ({ne2}) needs {ce2:.3e} s/s: ratio {:.1}x; at 1e-8 the event-driven cost is {ce:.3e} s/s ({ne})",
                        cost / ce2
                    );
                }
            }
        }
    }
    let ext: Vec<_> = smoothed.iter().filter(|c| !in_range(c)).copied().collect();
    match cheapest_at(&ext, TARGET_ERROR) {
        Some((cs, ns)) => {
            let _ = writeln!(
                s,
                "beyond the issue's range: {ns} reaches 1e-8 at {cs:.3e} s/s = {:.1}x the event-driven cost",
                cs / ce
            );
        }
        None => {
            let _ = writeln!(
                s,
                "beyond the issue's range (eps 1e-6..1e-8): no run reaches 1e-8 either"
            );
        }
    }
    if !diffsol.is_empty() {
        compare_peers(rows, &event, &diffsol, &all, (ce, &ne), s);
    }
}

/// The diffsol peers against the event-driven simulator (at 1e-8, or at
/// the best error a peer reaches) and, per eps, against our RODAS4 on the
/// same smoothed model: its error floor and what reaching it costs.
fn compare_peers(
    rows: &[Row],
    event: &[&(String, Vec<(f64, f64)>)],
    diffsol: &[&(String, Vec<(f64, f64)>)],
    all: &[(String, Vec<(f64, f64)>)],
    (ce, ne): (f64, &str),
    s: &mut String,
) {
    let best = |c: &(String, Vec<(f64, f64)>)| {
        c.1.iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .copied()
    };
    let roots: Vec<_> = diffsol
        .iter()
        .filter(|c| c.0.starts_with("diffsol roots"))
        .copied()
        .collect();
    for c in &roots {
        match cost_at(&c.1, TARGET_ERROR) {
            Some(v) => {
                let _ = writeln!(
                    s,
                    "{}: period error 1e-8 at {v:.3e} s/s = {:.1}x the best event-driven ({ne})",
                    c.0,
                    v / ce
                );
            }
            None => {
                if let Some((cost, err)) = best(c) {
                    let there = cheapest_at(event, err)
                        .map_or("-".into(), |(e, n)| format!("{:.1}x {n}", cost / e));
                    let _ = writeln!(
                        s,
                        "{}: never reaches 1e-8; best {err:.2e} at {cost:.3e} s/s = {there} at that error",
                        c.0
                    );
                }
            }
        }
    }
    let tanh: Vec<_> = diffsol
        .iter()
        .filter(|c| c.0.starts_with("diffsol tanh"))
        .copied()
        .collect();
    match cheapest_at(&tanh, TARGET_ERROR) {
        Some((v, n)) => {
            let _ = writeln!(
                s,
                "diffsol smoothed: cheapest at 1e-8 is {n}, {v:.3e} s/s = {:.1}x the best event-driven",
                v / ce
            );
        }
        None => {
            let _ = writeln!(s, "diffsol smoothed: no run reaches 1e-8");
        }
    }
    // Per eps: each method's error floor (its error at the tightest rtol,
    // the smoothing error) and the cost to get within 1.5x of RODAS4's.
    let mut eps_list: Vec<f64> = rows.iter().filter_map(|r| r.eps).collect();
    eps_list.sort_by(|a, b| b.total_cmp(a));
    eps_list.dedup();
    for eps in eps_list {
        let curve = |m: &str| {
            all.iter().find(|c| {
                c.0 == format!("tanh eps={eps:.0e} {m}")
                    || c.0 == format!("diffsol tanh eps={eps:.0e} {m}")
            })
        };
        let tightest = |c: &(String, Vec<(f64, f64)>)| c.1.last().map_or(f64::NAN, |p| p.1);
        let Some(rodas) = curve("rodas4").map(tightest) else {
            continue;
        };
        let target = 1.5 * rodas;
        let mut line = format!(
            "eps {eps:.0e}: floor (error at the tightest rtol) / cost to reach 1.5x RODAS4's floor {rodas:.2e}:"
        );
        for m in ["rodas4", "bdf", "esdirk34"] {
            let Some(c) = curve(m) else { continue };
            let floor = tightest(c);
            let at = cost_at(&c.1, target).map_or("not reached".into(), |v| format!("{v:.3e} s/s"));
            let _ = write!(line, "  {m} {floor:.2e} / {at}");
        }
        let _ = writeln!(s, "{line}");
    }
}

fn print_targets(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "== 3. Targets ==");
    for r in rows
        .iter()
        .filter(|r| r.family == "event" && (r.rtol / 1e-9 - 1.0).abs() < 1e-6)
    {
        let _ = writeln!(
            s,
            "real-time factor at rtol 1e-9, {}: wall median {:.0}x, CPU-time median {:.0}x  (target >= 10,000x on one core)",
            r.method,
            1.0 / r.cost,
            1.0 / r.cost_cpu
        );
    }
    compare(rows, "median wall time", |r| r.cost, &mut s);
    compare(rows, "median thread CPU time", |r| r.cost_cpu, &mut s);
    print!("\n{s}");
    s
}

fn print_dop853() {
    let p = event_driven::params();
    let ours = extras::ours(&p);
    let theirs = extras::theirs(&p);
    println!(
        "\n== 4. Per-step cost on a smooth segment: {} s of the slip+ field of Eq. (1), rtol {:.0e}, atol {:.0e} (median of repeats) ==",
        extras::SEGMENT,
        extras::SEGMENT_RTOL,
        extras::SEGMENT_RTOL * 1e-3
    );
    println!(
        "{:<20} {:>6} {:>6} {:>10} {:>9} {:>9} {:>10} {:>9}  end state x1, x2",
        "integrator", "steps", "RHS", "wall (us)", "ns/step", "ns/RHS", "cpu ns/st", "cpu ns/f"
    );
    for (name, c) in [("stickslip rk::Dp8", ours), ("ode_solvers Dop853", theirs)] {
        println!(
            "{:<20} {:>6} {:>6} {:>10.2} {:>9.1} {:>9.1} {:>10.1} {:>9.1}  {:.10}, {:.10}",
            name,
            c.steps,
            c.evals,
            c.wall * 1e6,
            c.wall * 1e9 / c.steps.max(1) as f64,
            c.wall * 1e9 / c.evals.max(1) as f64,
            c.cpu * 1e9 / c.steps.max(1) as f64,
            c.cpu * 1e9 / c.evals.max(1) as f64,
            c.end[0],
            c.end[2]
        );
    }
    let per = |w: f64, n: u64| w / n.max(1) as f64;
    println!(
        "ratio Dop853 / ours: {:.2}x per step, {:.2}x per RHS evaluation (wall median); {:.2}x, {:.2}x (CPU time)",
        per(theirs.wall, theirs.steps) / per(ours.wall, ours.steps),
        per(theirs.wall, theirs.evals) / per(ours.wall, ours.evals),
        per(theirs.cpu, theirs.steps) / per(ours.cpu, ours.steps),
        per(theirs.cpu, theirs.evals) / per(ours.cpu, ours.evals)
    );
}

fn print_effects() {
    let rows = extras::effects();
    let (scene, direct) = extras::scene_vs_direct();
    println!(
        "\n== 5. What each effect costs: event-driven DP8, rtol 1e-9, t in [0, {T_END}] s, same scene (median of repeats) =="
    );
    println!(
        "{:<26} {:>3} {:>8} {:>6} {:>9} {:>11} {:>8} {:>12} {:>12}",
        "composition", "N", "steps", "rej", "RHS", "components", "switches", "ns/sim-s", "cpu ns/s"
    );
    for c in rows.iter().chain([&scene, &direct]) {
        println!(
            "{:<26} {:>3} {:>8} {:>6} {:>9} {:>11} {:>8} {:>12.0} {:>12.0}",
            c.name,
            c.dim,
            c.stats.accepted_steps,
            c.stats.rejected_steps,
            c.stats.rhs_evals,
            c.stats.component_evals,
            c.stats.switches,
            c.wall * 1e9 / T_END,
            c.cpu * 1e9 / T_END
        );
    }
    println!(
        "SceneSimulator vs direct Simulator<BodyStriker,4>: counters {}; time ratio {:.3} wall, {:.3} CPU (medians of interleaved runs)",
        if scene.stats == direct.stats { "identical" } else { "DIFFER" },
        scene.wall / direct.wall,
        scene.cpu / direct.cpu
    );
}

fn write_outputs(rows: &[Row]) -> Result<(), Box<dyn std::error::Error>> {
    let mut csv = String::from(
        "family,method,eps,rtol,period_err,stick_err,event_err,section_err,wall_per_sim_s,cpu_per_sim_s,realtime_factor,accepted,rejected,rhs_evals,jacobians,note\n",
    );
    let num = |v: f64| {
        if v.is_nan() {
            String::new()
        } else {
            format!("{v:.6e}")
        }
    };
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{:.0e},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.family,
            r.method,
            r.eps.map_or(String::new(), |e| format!("{e:.0e}")),
            r.rtol,
            num(r.period_err),
            num(r.stick_err),
            num(r.event_err),
            num(r.section_err),
            num(r.cost),
            num(r.cost_cpu),
            num(1.0 / r.cost),
            r.accepted,
            r.rejected,
            r.evals,
            r.jacobians,
            r.note.replace(',', ";")
        );
    }
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| manifest.join("target"), PathBuf::from);
    let bench_dir = target.join("bench");
    std::fs::create_dir_all(&bench_dir)?;
    let figures = manifest.join("assets").join("figures");
    std::fs::create_dir_all(&figures)?;
    std::fs::write(bench_dir.join("work_precision.csv"), &csv)?;
    std::fs::write(figures.join("work_precision.csv"), &csv)?;

    // One colour per eps (log10 eps = -2 ... -8), black/grey for event-driven.
    let palette = |eps: Option<f64>| match eps.map(|e| (-e.log10()).round() as i32) {
        None => RGBColor(0, 0, 0),
        Some(2) => RGBColor(230, 120, 0),
        Some(3) => RGBColor(0, 150, 60),
        Some(4) => RGBColor(30, 90, 220),
        Some(5) => RGBColor(200, 0, 120),
        Some(6) => RGBColor(140, 80, 20),
        Some(7) => RGBColor(0, 170, 190),
        _ => RGBColor(220, 30, 30),
    };
    // With the diffsol peers, our RODAS4 leaves the figure: diffsol's BDF
    // reaches the same smoothing floors at a similar cost (README); its rows
    // stay in the tables and the CSV as the evidence.
    let drawn: Vec<Row> = rows
        .iter()
        .filter(|r| !(cfg!(feature = "peers") && r.method == "rodas4"))
        .cloned()
        .collect();
    let plot_curves: Vec<plot::Curve> = curves(&drawn, |r| r.cost_cpu)
        .into_iter()
        .map(|(label, points)| {
            let row = rows.iter().find(|r| r.label() == label);
            let eps = row.and_then(|r| r.eps);
            let method = row.map_or("", |r| r.method);
            let family = row.map_or("", |r| r.family);
            let marker = match (family, eps, method) {
                ("diffsol-roots", _, _) => 6,
                ("diffsol-tanh", _, "bdf") => 4,
                ("diffsol-tanh", _, _) => 5,
                (_, None, _) => 0,
                (_, _, "dp5") => 1,
                (_, _, "dp8") => 2,
                _ => 3,
            };
            // The diffsol switched runs: dark colours no eps uses.
            let color = match (family, eps, method) {
                ("diffsol-roots", _, "bdf") => RGBColor(120, 0, 160),
                ("diffsol-roots", _, "esdirk34") => RGBColor(0, 110, 110),
                ("diffsol-roots", _, _) => RGBColor(150, 130, 0),
                (_, None, "dp5") => RGBColor(120, 120, 120),
                _ => palette(eps),
            };
            plot::Curve {
                label,
                color,
                marker,
                width: if eps.is_none() { 3 } else { 1 },
                points,
            }
        })
        .collect();
    let png = figures.join("work_precision.png");
    plot::draw(&png, &plot_curves, TARGET_ERROR)?;
    println!(
        "\nwrote {}, {} and {}",
        bench_dir.join("work_precision.csv").display(),
        figures.join("work_precision.csv").display(),
        png.display()
    );
    Ok(())
}
