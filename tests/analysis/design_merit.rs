//! The figure of merit of the impacting machine (`analysis::merit_at`):
//! its power is the blows' energy per second the simulator counts, its
//! blow energy the mean per impact, and a warm start on the same orbit
//! finds no second attractor.

use stickslip::analysis::{merit_at, AnalysisOptions, MeritClass, MeritStart};
use stickslip::model::{Machine, Params};
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{SimConfig, Simulator, Tolerance};

/// The gap study: v = 1 m/s, mu = 0.3, r = 0.5, gap 54 mm, just
/// below the best gap, on the stable period-1 impacting orbit (T = 0.63 s).
fn machine() -> Machine {
    let p = Params {
        v: 1.0,
        mu: 0.3,
        ..Params::default()
    };
    let law = ImpactLaw {
        gap: 0.054,
        restitution: 0.5,
    };
    Machine::new(p, Some(law))
}

/// The power of the periodic attractor equals the simulator's delivered
/// energy over 20 periods from the orbit's state, divided by their
/// time: to 1e-6, the integration's error (rtol 1e-10 along a stable
/// orbit, |rho| < 1, whose errors do not grow) plus the shooting's
/// residual, both orders below. The blow energy is the power per impact.
#[test]
fn power_is_the_simulated_blows_per_second() {
    let m = machine();
    let opts = AnalysisOptions {
        impact: m.impact,
        ..AnalysisOptions::default()
    };
    let merits = merit_at(&m, None, &opts).expect("merit");
    assert_eq!(merits.len(), 1);
    let c = &merits[0];
    assert_eq!(c.class, MeritClass::Periodic, "{}", c.label);
    assert_eq!(c.start, MeritStart::Rest);
    assert!(c.stable);
    let (t, x0) = (c.period.unwrap(), c.orbit_state.unwrap());
    let k = c.impacts_per_period.unwrap() as f64;
    assert!((c.impacts_per_second - k / t).abs() < 1e-12 * k / t);
    assert!(
        (c.blow_energy * c.impacts_per_second - c.delivered_power).abs()
            < 1e-12 * c.delivered_power
    );
    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(m.params, m.impact.unwrap()), x0, cfg).unwrap();
    // Up to just before the 21st period's first impact.
    let end = 20.0 * t - 1e-4 * t;
    sim.advance_to(end, &mut ()).unwrap();
    let tally = sim.flow().tally();
    assert_eq!(tally.impacts as f64, 20.0 * k);
    let power = tally.delivered / (20.0 * t);
    assert!(
        (power - c.delivered_power).abs() < 1e-6 * c.delivered_power,
        "simulated {power} W, merit {} W",
        c.delivered_power
    );
}

/// Warm-started on its own orbit, the point reports one attractor; a
/// start that is not finite is ignored, and without the impact law the
/// merit is refused, naming the flag.
#[test]
fn warm_start_on_the_same_orbit_adds_nothing() {
    let m = machine();
    let opts = AnalysisOptions {
        impact: m.impact,
        ..AnalysisOptions::default()
    };
    let cold = merit_at(&m, None, &opts).unwrap();
    let x = cold[0].orbit_state.unwrap();
    let warm = merit_at(&m, Some(&x), &opts).unwrap();
    assert_eq!(warm.len(), 1, "{warm:?}");
    assert!(warm[0].same_attractor(&cold[0]));
    let nan = [f64::NAN; 4];
    assert_eq!(merit_at(&m, Some(&nan), &opts).unwrap().len(), 1);
    let plain = Machine::new(m.params, None);
    let err = merit_at(&plain, None, &opts).unwrap_err().to_string();
    assert!(err.contains("impact-gap"), "{err}");
}

/// Along gap at v = 1.5 m/s, mu = 0.3, gamma = 0.55: from the stuck start
/// gap 80 mm settles on a 5-impact orbit, while the warm start from the
/// 4-impact orbit of gap 75 mm dies out to motion without impacts; the
/// design row reports both attractors in that cell, the stuck start's
/// first, and the tile of one row equals the row of the whole map.
#[test]
fn a_row_reports_coexisting_attractors() {
    use stickslip::analysis::{design_rows, DesignAxis};
    use stickslip::model::{MachineParam, ParamName};
    let mut p = Params {
        v: 1.5,
        mu: 0.3,
        ..Params::default()
    };
    p.set_ratios(p.beta(), 0.55);
    let law = ImpactLaw {
        gap: 0.075,
        restitution: 0.5,
    };
    let m = Machine::new(p, Some(law));
    let x = DesignAxis {
        param: MachineParam::Gap,
        start: 0.075,
        end: 0.08,
        count: 2,
    };
    let y = DesignAxis {
        param: MachineParam::Physical(ParamName::C2),
        start: p.c2,
        end: 2.0 * p.c2,
        count: 2,
    };
    let opts = AnalysisOptions {
        impact: m.impact,
        ..AnalysisOptions::default()
    };
    let cells = design_rows(&m, (&x, &y), 0..1, &opts).unwrap();
    assert_eq!(cells.len(), 2);
    assert!(!cells[0].coexisting(), "{:?}", cells[0].merits);
    let c = &cells[1];
    assert!(c.coexisting(), "{:?}", c.merits);
    assert_eq!(c.merits[0].start, MeritStart::Rest);
    assert_eq!(c.merits[0].impacts_per_period, Some(5));
    assert_eq!(c.merits[1].start, MeritStart::Neighbour);
    assert_eq!(c.merits[1].class, MeritClass::NoImpacts);
    assert_eq!(c.merits[1].delivered_power, 0.0);
    let both = design_rows(&m, (&x, &y), 0..2, &opts).unwrap();
    assert_eq!(both[..2], cells[..]);
}
