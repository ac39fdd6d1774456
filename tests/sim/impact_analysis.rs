//! Analysis of impacting orbits: shooting on the impact section, the return
//! map's Jacobian against finite differences, regimes and the grazing gap.

use stickslip::analysis::{
    find_impact_orbit, grazing_gap, impact_regime, AnalysisError, AnalysisOptions, ImpactRegime,
};
use stickslip::model::{Params, State};
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{default_initial_state, EventLog, SimConfig, Simulator, Tolerance};

fn law(gap: f64) -> ImpactLaw {
    ImpactLaw {
        gap,
        restitution: 0.5,
    }
}

fn sim(p: Params, l: ImpactLaw, x0: State, rtol: f64) -> Simulator<Impacting, 4> {
    let cfg = SimConfig {
        tol: Tolerance::new(rtol),
        ..SimConfig::default()
    };
    Simulator::new(Impacting::new(p, l), x0, cfg).unwrap()
}

/// The pre-impact state of the last impact before t on the attractor.
fn attractor_impact(p: Params, l: ImpactLaw, t: f64) -> State {
    let mut s = sim(p, l, default_initial_state(p.v), 1e-10);
    let mut log = EventLog::default();
    s.advance_to(t, &mut log).unwrap();
    let e = log
        .events
        .iter()
        .rev()
        .find(|e| e.kind.impact().is_some())
        .unwrap();
    let [u1, u2] = e.kind.impact().unwrap();
    [e.x[0], u1, e.x[2], u2]
}

/// The return map P(u) on the impact section from plain simulations (no
/// variational equations): the state just before the k-th following impact.
fn return_map(p: Params, l: ImpactLaw, u: [f64; 3], k: usize) -> [f64; 3] {
    let x = [u[0], u[1], u[0] + l.gap, u[2]];
    let mut s = sim(p, l, x, 1e-12);
    let mut log = EventLog::default();
    s.advance_to(5.0, &mut log).unwrap();
    let e = log
        .events
        .iter()
        .filter(|e| e.kind.impact().is_some())
        .nth(k)
        .unwrap();
    let [u1, u2] = e.kind.impact().unwrap();
    [e.x[0], u1, u2]
}

/// Impacting cycles of the paper's machine (v = 1, mu = 0.3): with a 30 mm
/// gap a slip cycle with one impact per period, with 56 mm a stick-slip
/// cycle with one impact. Shooting closes them, the return map's Jacobian
/// (impact saltation inside) equals central differences of plain runs, and
/// both attractors come out stable.
#[test]
fn impacting_cycles_by_shooting() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    for (gap, sticks) in [(0.03, false), (0.056, true)] {
        let l = law(gap);
        let start = attractor_impact(p, l, 25.0);
        let o = find_impact_orbit(&p, &l, start, 1, &opts).unwrap();
        assert_eq!(o.sticks, sticks, "gap {gap}");
        assert!(o.stable, "gap {gap}: {:?}", o.multipliers);
        assert!((o.period - 0.626).abs() < 0.01, "period {}", o.period);
        let u = [o.x0[0], o.x0[1], o.x0[3]];
        let back = return_map(p, l, u, 1);
        for i in 0..3 {
            assert!(
                (back[i] - u[i]).abs() < 1e-9 * (1.0 + u[i].abs()),
                "gap {gap}: not closed {back:?} vs {u:?}"
            );
        }
        for c in 0..3 {
            let h = 1e-6 * u[c].abs().max(1e-2);
            let (mut a, mut b) = (u, u);
            a[c] += h;
            b[c] -= h;
            let (fa, fb) = (return_map(p, l, a, 1), return_map(p, l, b, 1));
            for r in 0..3 {
                let fd = (fa[r] - fb[r]) / (2.0 * h);
                let m = o.map_jacobian[r][c];
                assert!(
                    (fd - m).abs() < 1e-5 * (1.0 + m.abs()),
                    "gap {gap} [{r}][{c}] fd {fd} vs {m}"
                );
            }
        }
        // The impact velocity and the delivered power are the orbit's.
        let w = o.impact_velocities[0];
        assert!((w - (o.x0[3] - o.x0[1])).abs() < 1e-12);
        let mu = p.m1 * p.m2 / (p.m1 + p.m2);
        assert!((o.delivered_power - 0.5 * mu * w * w / o.period).abs() < 1e-9);
    }
}

/// The grazing gap is the largest x2 - x1 on the non-impacting cycle:
/// a gap a little above it leaves the machine without impacts, a little
/// below it impacts, and the regimes read as the simulations show.
#[test]
fn grazing_gap_and_regimes() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    let dg = grazing_gap(&p, &opts).unwrap();
    assert!((0.05..0.07).contains(&dg), "grazing gap {dg}");
    let above = impact_regime(&p, &law(dg * 1.01), &opts).unwrap();
    assert_eq!(above, ImpactRegime::NoImpacts);
    let below = impact_regime(&p, &law(dg * 0.96), &opts).unwrap();
    assert!(
        matches!(&below, ImpactRegime::Periodic { orbit, .. } if orbit.impacts >= 1 && orbit.sticks),
        "{}",
        below.label()
    );
    let slip = impact_regime(&p, &law(0.03), &opts).unwrap();
    assert_eq!(slip.label(), "periodic impacting, 1 impact per period");
}

/// Where the attractor without impacts is the slipping equilibrium (area
/// I, and at gamma 1.5 above the Hopf curve's stable side), there is no
/// cycle and so no grazing gap: an error, not the rounding-level "gap"
/// (1e-18 to 1e-13 m) that shooting onto the equilibrium gave before.
#[test]
fn no_grazing_gap_at_the_equilibrium() {
    let opts = AnalysisOptions::default();
    for p in [
        Params::paper(1.0, 0.1),
        Params::paper(2.45, 0.2),
        Params::paper(2.0, 0.05),
        Params::paper(1.0, 0.3).with_ratios(0.4, 1.5),
    ] {
        match grazing_gap(&p, &opts) {
            Err(AnalysisError::NotFound(_)) => {}
            other => panic!("v {} mu {}: {other:?}", p.v, p.mu),
        }
    }
}

/// The gap study over three gaps: an impacting slip cycle, an impacting
/// stick-slip cycle and no impacts above the grazing gap; rates and power
/// follow from each orbit.
#[test]
fn gap_sweep_reads_the_regimes() {
    use stickslip::analysis::gap_sweep;
    let p = Params::paper(1.0, 0.3);
    let s = gap_sweep(&p, 0.5, &[0.03, 0.056, 0.07], &AnalysisOptions::default()).unwrap();
    let dg = s.grazing_gap.unwrap();
    assert!(dg > 0.056 && dg < 0.07, "{dg}");
    let labels: Vec<&str> = s.points.iter().map(|q| q.regime.as_str()).collect();
    assert_eq!(
        labels,
        [
            "periodic impacting, 1 impact per period",
            "periodic impacting, 1 impact per period, with stick",
            "no impacts"
        ]
    );
    for q in &s.points[..2] {
        let t = q.period.unwrap();
        assert!((q.impacts_per_second - 1.0 / t).abs() < 1e-12);
        let mu = p.m1 * p.m2 / (p.m1 + p.m2);
        let w = q.impact_velocity;
        assert!((q.delivered_power - 0.5 * mu * w * w / t).abs() < 1e-9);
        assert!(q.multipliers[0].norm() < 1.0);
    }
    assert_eq!(s.points[2].delivered_power, 0.0);
    assert!(gap_sweep(&p, 1.5, &[0.01], &AnalysisOptions::default()).is_err());
    assert!(gap_sweep(&p, 0.5, &[-0.01], &AnalysisOptions::default()).is_err());
}
