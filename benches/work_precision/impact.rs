//! The impact effect in the work-precision report: event-time error of the
//! impacts and cost against rtol, and the real-time factor of impact scenes
//! at rtol 1e-9 on one core.

use stickslip::model::Params;
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{
    default_initial_state, EventLog, Method, SimConfig, Simulator, Stats, Tolerance,
};

use super::timing::median_time;

/// Simulated time of each measured run (s).
pub const T_IMPACT: f64 = 20.0;
/// Impacts compared against the reference (the first ones, before the
/// chaos of a long run could separate trajectories).
const COMPARED: usize = 40;

/// The impact scenes: (name, params, law); "slip": the impacting cycle
/// never sticks, "stick": an impacting stick-slip cycle.
fn scenes() -> Vec<(&'static str, Params, ImpactLaw)> {
    vec![
        (
            "v 1 mu 0.3, gap 1.5 mm, r 0.5 (slip)",
            Params::paper(1.0, 0.3),
            ImpactLaw {
                gap: 1.5e-3,
                restitution: 0.5,
            },
        ),
        (
            "v 1 mu 0.3, gap 56 mm, r 0.5 (stick)",
            Params::paper(1.0, 0.3),
            ImpactLaw {
                gap: 0.056,
                restitution: 0.5,
            },
        ),
        (
            "v 1 mu 0.3, gap 1.5 mm, r 0.8 (slip)",
            Params::paper(1.0, 0.3),
            ImpactLaw {
                gap: 1.5e-3,
                restitution: 0.8,
            },
        ),
        (
            "v 0.6 mu 0.6, gap 1.5 mm, r 0.5",
            Params::paper(0.6, 0.6),
            ImpactLaw {
                gap: 1.5e-3,
                restitution: 0.5,
            },
        ),
    ]
}

fn config(method: Method, rtol: f64) -> SimConfig {
    SimConfig {
        tol: Tolerance::new(rtol),
        method,
        ..SimConfig::default()
    }
}

/// Impact times and counters of one run.
fn run(p: Params, law: ImpactLaw, method: Method, rtol: f64) -> Option<(Vec<f64>, Stats)> {
    let mut sim = Simulator::new(
        Impacting::new(p, law),
        default_initial_state(p.v),
        config(method, rtol),
    )
    .ok()?;
    let mut log = EventLog::default();
    sim.advance_to(T_IMPACT, &mut log).ok()?;
    let times = log
        .events
        .iter()
        .filter(|e| e.kind.impact().is_some())
        .map(|e| e.t)
        .collect();
    Some((times, sim.stats()))
}

/// Prints the impact section of the report; returns its text for the README.
pub fn report() -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n== 6. Impacts: event-time error of the first {COMPARED} impacts against rtol 1e-13, cost over t in [0, {T_IMPACT}] s (median of repeats) =="
    );
    let _ = writeln!(
        s,
        "{:<38} {:<5} {:>7} {:>9} {:>10} {:>12} {:>10} {:>10} {:>8}",
        "scene",
        "pair",
        "rtol",
        "impacts",
        "max |dt|",
        "wall/sim-s",
        "x RT med",
        "x RT cpu",
        "steps"
    );
    for (name, p, law) in scenes() {
        let Some((reference, _)) = run(p, law, Method::Dp8, 1e-13) else {
            let _ = writeln!(s, "{name}: reference run failed");
            continue;
        };
        for method in [Method::Dp5, Method::Dp8] {
            for k in [3, 5, 7, 9, 11] {
                let rtol = 10f64.powi(-k);
                let Some((times, stats)) = run(p, law, method, rtol) else {
                    let _ = writeln!(s, "{name} {} {rtol:.0e}: run failed", method.name());
                    continue;
                };
                let n = COMPARED.min(times.len()).min(reference.len());
                let err = if times.len() < n || reference.len() < n {
                    f64::NAN
                } else {
                    times[..n]
                        .iter()
                        .zip(&reference[..n])
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max)
                };
                let (timing, _) = median_time(3, 15, 0.5, || run(p, law, method, rtol));
                let _ = writeln!(
                    s,
                    "{:<38} {:<5} {:>7.0e} {:>9} {:>10.2e} {:>12.3e} {:>10.0} {:>10.0} {:>8}",
                    name,
                    method.name(),
                    rtol,
                    times.len(),
                    err,
                    timing.median / T_IMPACT,
                    T_IMPACT / timing.median,
                    T_IMPACT / timing.cpu,
                    stats.accepted_steps
                );
            }
        }
    }
    print!("{s}");
    s
}
