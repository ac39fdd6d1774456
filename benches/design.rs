//! The cost of one optimisation (`stickslip optimize`): the delivered-power
//! optimum along the gap at v 1 m/s, mu 0.3, r 0.5 (a maximum at the kink
//! where the orbit starts to stick), and over (gap, gamma), with the
//! evaluations each took and the margins' branch continuations included.
//!
//! `cargo bench --bench design`.

use std::time::Instant;

use stickslip::analysis::{optimize_power, AnalysisOptions, SearchOptions};
use stickslip::model::{Machine, MachineParam, ParamName, Params};
use stickslip::sim::effects::ImpactLaw;

fn main() {
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let m = Machine::new(Params::paper(1.0, 0.3), Some(law));
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    println!("threads: {}", rayon::current_num_threads());
    println!("One optimisation each (v 1 m/s, mu 0.3, r 0.5, default search: scan 9, tol 1e-4)");
    let gamma = MachineParam::Physical(ParamName::Gamma);
    for vary in [
        vec![(MachineParam::Gap, 0.03, 0.07)],
        vec![(MachineParam::Gap, 0.03, 0.07), (gamma, 0.5, 1.0)],
    ] {
        let t0 = Instant::now();
        let o = optimize_power(&m, &vary, &SearchOptions::default(), 16, &opts).expect("optimum");
        let t = t0.elapsed().as_secs_f64();
        let names: Vec<String> = o
            .vary
            .iter()
            .zip(&o.at)
            .map(|(p, x)| format!("{p} {x:.6}"))
            .collect();
        println!(
            "{:>24} {t:>8.3} s  ({} evaluations, {:.3} W at {}, {:.2} ms per evaluation)",
            format!("vary {}", o.vary.join(",")),
            o.evaluations,
            o.merit.delivered_power,
            names.join(", "),
            1e3 * t / o.evaluations as f64
        );
    }
}
