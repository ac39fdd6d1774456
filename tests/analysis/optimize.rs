//! `optimize`: the delivered-power optimum along the gap at v 1 m/s,
//! mu 0.3, r 0.5, where the power rises to the onset of sticking and then
//! falls (a maximum at a kink), checked against an independent fine sweep;
//! its margin to the stick onset read off the orbit's branch.

use stickslip::analysis::{
    merit_at, optimize_power, AnalysisOptions, Limit, SearchOptions, SpecialKind,
};
use stickslip::model::{Machine, MachineParam, Params};
use stickslip::sim::effects::ImpactLaw;

fn machine(gap: f64) -> Machine {
    let p = Params {
        v: 1.0,
        mu: 0.3,
        ..Params::default()
    };
    Machine::new(
        p,
        Some(ImpactLaw {
            gap,
            restitution: 0.5,
        }),
    )
}

fn opts(m: &Machine) -> AnalysisOptions {
    AnalysisOptions {
        impact: m.impact,
        ..AnalysisOptions::default()
    }
}

/// The power of the stable attractor from rest at `gap` (None if unstable).
fn power(gap: f64) -> Option<f64> {
    let m = machine(gap);
    merit_at(&m, None, &opts(&m))
        .unwrap()
        .into_iter()
        .filter(|x| x.stable)
        .map(|x| x.delivered_power)
        .reduce(f64::max)
}

#[test]
fn the_gap_optimum_sits_on_the_kink_at_the_stick_onset() {
    let m = machine(0.03);
    let vary = [(MachineParam::Gap, 0.03, 0.07)];
    let o = optimize_power(&m, &vary, &SearchOptions::default(), 0, &opts(&m)).unwrap();
    assert!(o.converged, "{o:?}");
    let (g, p) = (o.at[0], o.merit.delivered_power);
    // The sweep in 0.05 mm steps puts it near 0.0545 m, about 32 W.
    assert!((0.0535..0.0555).contains(&g), "gap {g}");
    assert!((30.0..34.0).contains(&p), "power {p}");
    // An independent fine sweep, 0.025 mm apart around it: no sample beats
    // the optimum by more than the power's slope (under 2.5 W/mm on either
    // side of the kink, from the sweep) times the search's last step.
    let slack = 2.5e3 * o.last_step[0] + 1e-9;
    for i in 0..=40 {
        let gi = g - 0.5e-3 + 0.025e-3 * i as f64;
        if let Some(pi) = power(gi) {
            assert!(
                pi <= p + slack,
                "gap {gi}: {pi} W beats the optimum {p} W at {g}"
            );
        }
    }
    // The kink is the onset of sticking: the orbit's branch places it at
    // the optimum, within the search's step and the branch's location error.
    let margin = &o.margins[0];
    let onset = [&margin.below, &margin.above]
        .into_iter()
        .find_map(|l| match l {
            Limit::Special {
                special: SpecialKind::StickOnset,
                value,
            } => Some(*value),
            _ => None,
        });
    let onset = onset.unwrap_or_else(|| panic!("no stick onset next to the optimum: {margin:?}"));
    assert!((onset - g).abs() < 2e-5, "onset {onset} vs optimum {g}");
    assert!(o.evaluations < 200, "{} evaluations", o.evaluations);
}
