//! Branches of impacting orbits: the period-1 orbit at v 1.5 m/s (gap
//! 30 mm, r 0.5) continued in mu, its Neimark-Sacker point and the
//! grazings where the family ends, each cross-checked independently.

use stickslip::analysis::{
    continue_impact_orbit, find_impact_orbit, impact_regime, AnalysisOptions, BranchEnd,
    ImpactBranch, ImpactOrbit, ImpactRegime, SpecialKind,
};
use stickslip::model::{Machine, MachineParam, ParamName, Params, State};
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{Event, Observer, Sample, SimConfig, Simulator, Tolerance};

fn law() -> ImpactLaw {
    ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    }
}

/// The period-1 orbit the machine settles to at mu 0.4, and its branch
/// in mu over [0.1, 0.7].
fn branch() -> (ImpactOrbit, ImpactBranch) {
    let p = Params::paper(1.5, 0.4);
    let opts = AnalysisOptions {
        impact: Some(law()),
        ..AnalysisOptions::default()
    };
    let ImpactRegime::Periodic { orbit } = impact_regime(&p, &law(), &opts).unwrap() else {
        panic!("the start is not a periodic impacting orbit");
    };
    assert_eq!(orbit.impacts, 1);
    let m = Machine::new(p, Some(law()));
    let mu = MachineParam::Physical(ParamName::Mu);
    let b = continue_impact_orbit(&m, &orbit, mu, (0.1, 0.7), 300, &opts).unwrap();
    (*orbit, b)
}

/// Shooting (Newton on the impact map, an independent code path) at one mu.
fn shoot(mu: f64, start: State) -> ImpactOrbit {
    let opts = AnalysisOptions::default();
    find_impact_orbit(&Params::paper(1.5, mu), &law(), start, 1, &opts).unwrap()
}

/// The least interior minimum of the gap between impacts over a run.
struct NearMiss {
    recent: [Option<f64>; 2],
    least: f64,
}

impl Observer for NearMiss {
    fn sample(&mut self, s: &Sample) {
        let g = law().gap - (s.x[2] - s.x[0]);
        if let [Some(a), Some(b)] = self.recent {
            if b < a && b < g {
                self.least = self.least.min(b);
            }
        }
        self.recent = [self.recent[1], Some(g)];
    }
    fn event(&mut self, e: &Event) {
        if e.kind.impact().is_some() {
            self.recent = [None; 2];
        }
    }
}

/// The near miss of the orbit at mu, by simulation from its state.
fn near_miss(mu: f64, x0: State) -> f64 {
    let p = Params::paper(1.5, mu);
    let cfg = SimConfig {
        tol: Tolerance::new(1e-11),
        output_dt: Some(p.fast_period() / 2000.0),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(p, law()), x0, cfg).unwrap();
    let mut seen = NearMiss {
        recent: [None; 2],
        least: f64::INFINITY,
    };
    sim.advance_to(3.0, &mut seen).unwrap();
    seen.least
}

/// Going down in mu the orbit loses stability where a complex pair of
/// multipliers leaves the unit circle (a Neimark-Sacker point near
/// mu 0.315): located to |m| = 1 within 1e-6, and shooting 0.005 either
/// side finds the orbit stable above and unstable below. Going up, the
/// family ends where its near miss grazes the gap (near mu 0.536); a
/// simulation's near misses 0.004 and 0.002 before it extrapolate
/// linearly to 0 within 1e-4 of the located value (the near miss is
/// smooth in mu; its curvature over 0.004 moves the line's zero by less).
#[test]
fn period_one_branch_in_mu_has_its_neimark_sacker_point_and_grazings() {
    let (orbit, b) = branch();
    let ns: Vec<_> = b
        .specials
        .iter()
        .filter(|s| s.kind == SpecialKind::NeimarkSacker)
        .collect();
    assert_eq!(ns.len(), 1, "{:#?}", b.specials);
    let pair = ns[0].multipliers.iter().find(|m| m.im > 0.0).unwrap();
    assert!((pair.norm() - 1.0).abs() < 1e-6, "|m| = {}", pair.norm());
    let mu_ns = ns[0].value;
    assert!((0.3..0.33).contains(&mu_ns), "{mu_ns}");
    let above = shoot(mu_ns + 0.005, orbit.x0);
    let below = shoot(mu_ns - 0.005, orbit.x0);
    assert!(above.stable && !below.stable, "{above:?} {below:?}");

    let up_end = b.ends[1].clone();
    let BranchEnd::Grazed { value: mu_g } = up_end else {
        panic!("the up leg ended so: {up_end:?}");
    };
    assert!(b
        .specials
        .iter()
        .any(|s| s.kind == SpecialKind::Grazing && s.value == mu_g));
    // Shooting walks up to each value from the branch's last point in
    // 0.0005 steps (a long jump lands on the other orbit, one impact
    // every 0.2 s).
    let last = b.points.last().unwrap();
    let before = |d: f64| {
        let mu = mu_g - d;
        let steps = ((mu - last.value) / 5e-4).ceil().max(1.0) as usize;
        let mut x = last.x0;
        for i in 1..=steps {
            x = shoot(last.value + (mu - last.value) * i as f64 / steps as f64, x).x0;
        }
        (mu, near_miss(mu, x))
    };
    let ((m1, g1), (m2, g2)) = (before(0.004), before(0.002));
    assert!(
        g1 > g2 && g2 > 0.0,
        "near misses {g1} at {m1}, {g2} at {m2}"
    );
    let zero = m2 + (m2 - m1) * g2 / (g1 - g2);
    assert!(
        (zero - mu_g).abs() < 1e-4,
        "graze {mu_g}, simulation's line {zero}"
    );
    for p in &b.points {
        assert!(p.near_miss > 0.0, "{p:?}");
        assert_eq!(p.impact_velocities.len(), 1);
    }
}
