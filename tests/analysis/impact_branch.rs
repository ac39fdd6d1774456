//! Branches of orbits: the period-1 impacting orbit at v 1.5 m/s (gap
//! 30 mm, r 0.5) continued in mu, its Neimark-Sacker point and the
//! grazings where the family ends; the 4-impact orbit's period doubling
//! (gap 3 mm, r 0.9) and the doubled branch switched to there; the cycle
//! without impacts continued to its stick onset and its period doubling;
//! each cross-checked independently.

use stickslip::analysis::{
    attractor_orbit_for, continue_impact_orbit, continue_slip_cycle, find_impact_orbit,
    impact_regime, slip_cycle, switch_at_doublings, AnalysisOptions, Branch, BranchEnd,
    BranchPoint, ImpactOrbit, ImpactRegime, SpecialKind, SpecialPoint,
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

const MU: MachineParam = MachineParam::Physical(ParamName::Mu);

/// The orbit of `k` impacts the machine settles to at v 1.5, mu 0.4 with
/// `law`, and its branch in mu over `range`; the machine and options too.
fn impact_branch(
    law: ImpactLaw,
    k: usize,
    range: (f64, f64),
    steps: usize,
) -> (ImpactOrbit, Branch, Machine, AnalysisOptions) {
    let p = Params::paper(1.5, 0.4);
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    let ImpactRegime::Periodic { orbit, .. } = impact_regime(&p, &law, &opts).unwrap() else {
        panic!("the start is not a periodic impacting orbit");
    };
    assert_eq!(orbit.impacts, k);
    let m = Machine::new(p, Some(law));
    let b = continue_impact_orbit(&m, &orbit, MU, range, steps, &opts).unwrap();
    (*orbit, b, m, opts)
}

/// The period-1 orbit the machine settles to at mu 0.4, and its branch
/// in mu over [0.1, 0.7].
fn branch() -> (ImpactOrbit, Branch) {
    let (orbit, b, _, _) = impact_branch(law(), 1, (0.1, 0.7), 300);
    (orbit, b)
}

/// The cycle without impacts the machine `p` settles to, continued in mu.
fn smooth_branch(p: Params, range: (f64, f64), steps: usize) -> Branch {
    let orbit = attractor_orbit_for(&p, &AnalysisOptions::default()).unwrap();
    let m = Machine::new(p, None);
    continue_slip_cycle(&m, &orbit, MU, range, steps, &AnalysisOptions::default()).unwrap()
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

/// The special points of `kind` on the branch: exactly one.
fn the_one(b: &Branch, kind: SpecialKind) -> Vec<&SpecialPoint> {
    let found: Vec<_> = b.specials.iter().filter(|s| s.kind == kind).collect();
    assert_eq!(found.len(), 1, "{:#?}", b.specials);
    found
}

/// The distance of the nearest multiplier from -1.
fn off_minus_one(s: &SpecialPoint) -> f64 {
    s.multipliers
        .iter()
        .map(|m| (m.re + 1.0).hypot(m.im))
        .fold(f64::INFINITY, f64::min)
}

/// The most negative real multiplier of a point.
fn most_negative(p: &BranchPoint) -> f64 {
    p.multipliers
        .iter()
        .filter(|m| m.im.abs() < 1e-9)
        .map(|m| m.re)
        .fold(f64::INFINITY, f64::min)
}

/// `f` at `x` on the line through the points (x0, f0), (x1, f1).
fn line(x: f64, (x0, f0): (f64, f64), (x1, f1): (f64, f64)) -> f64 {
    f0 + (f1 - f0) * (x - x0) / (x1 - x0)
}

/// Gap 3 mm, r 0.9, v 1.5 m/s, mu 0.4: the machine settles to an orbit of
/// 4 impacts per period (T 1.63 s); continued up in mu, a real multiplier
/// passes -1 near mu 0.4295 (located to 1e-6, the neighbours either side
/// of -1). `switch_at_doublings` then follows the orbit of 8 impacts born
/// there. Both branches are smooth in mu through the doubling, and the
/// doubled one's period is linear in mu at the pitchfork (both the
/// parameter and the period move with the square of its amplitude), so
/// its first two points, extrapolated over the 3e-4 to the doubling, must
/// give twice the 4-impact period there within 1e-4 (relative; the
/// curvature over that distance moves it by about 1e-5). The doubled orbit
/// is stable where the 4-impact orbit is not: a supercritical doubling;
/// it ends at a grazing a few 1e-4 further up.
#[test]
fn period_doubling_of_the_four_impact_orbit_switches_to_the_doubled_branch() {
    let law = ImpactLaw {
        gap: 0.003,
        restitution: 0.9,
    };
    let (_, b, m, opts) = impact_branch(law, 4, (0.395, 0.45), 60);
    let pds = the_one(&b, SpecialKind::PeriodDoubling);
    let pd = pds[0];
    assert!((0.42..0.44).contains(&pd.value), "{}", pd.value);
    let m_pd = pd.multipliers.iter().map(|m| (m.re + 1.0).hypot(m.im));
    assert!(
        m_pd.fold(f64::INFINITY, f64::min) < 1e-6,
        "{:?}",
        pd.multipliers
    );
    let (before, after) = (&b.points[pd.between.0], &b.points[pd.between.1]);
    assert!(most_negative(before) > -1.0 && most_negative(after) < -1.0);
    assert!(!after.stable);

    let (switched, notes) = switch_at_doublings(&m, &b, MU, (0.395, 0.45), 20, &opts).unwrap();
    assert!(notes.is_empty(), "{notes:?}");
    assert_eq!(switched.len(), 1);
    let d = &switched[0];
    // Bisected again from the same bracket: the same point to 1e-9.
    assert!((d.from - pd.value).abs() < 1e-9, "{} {}", d.from, pd.value);
    assert!(d.label.contains("8 impacts"), "{}", d.label);
    let pts = &d.branch.points;
    assert!(pts.len() >= 2, "{:?}", d.branch.ends);
    assert!(pts
        .iter()
        .all(|q| q.impacts == 8 && q.impact_velocities.len() == 8));
    assert!((pts[0].value - pd.value).abs() < 1e-3, "{}", pts[0].value);
    assert!(pts[0].stable, "{:?}", pts[0].multipliers);
    let t_pd = line(
        pd.value,
        (before.value, before.period),
        (after.value, after.period),
    );
    let t2 = line(
        pd.value,
        (pts[0].value, pts[0].period),
        (pts[1].value, pts[1].period),
    );
    assert!(
        (t2 - 2.0 * t_pd).abs() < 1e-4 * 2.0 * t_pd,
        "doubled {t2}, twice {t_pd}"
    );
    // The 8-impact orbit ends where a near miss runs into the gap: a
    // grazing, not a failure (its last point misses by under 1e-6 m).
    let last = pts.last().unwrap();
    assert!(
        matches!(d.branch.ends[..], [BranchEnd::Grazed { value }] if value >= last.value),
        "{:?}",
        d.branch.ends
    );
    assert!(last.near_miss < 1e-6, "{}", last.near_miss);
    // Shooting on the 8-impact map (another code path) from the doubled
    // branch's point finds the same orbit.
    let shot =
        find_impact_orbit(&Params::paper(1.5, pts[0].value), &law, pts[0].x0, 8, &opts).unwrap();
    assert!((shot.period - pts[0].period).abs() < 1e-7 * shot.period);
}

/// Without impacts (v 1 m/s, just past the Hopf point mu 0.1528): the
/// stick-slip cycle at mu 0.17 continued down becomes a pure slip cycle
/// where its least y leaves 0 (grazing-sliding). The slip cycle of the
/// smooth slip+ field (an independent shooting code) has its least y
/// through 0 there: its secant over +-1e-4 in mu (the least y falls about
/// 280 m/s per unit mu, its curvature moves the secant's zero by under
/// 1e-6) agrees with the located point within 1e-5. Every point has no
/// impacts and no power.
#[test]
fn the_cycle_without_impacts_is_continued_to_its_stick_onset() {
    let opts = AnalysisOptions::default();
    let b = smooth_branch(Params::paper(1.0, 0.17), (0.153, 0.2), 60);
    assert!(b
        .points
        .iter()
        .all(|q| q.impacts == 0 && q.delivered_power == 0.0));
    let s = the_one(&b, SpecialKind::StickOnset);
    let slip = &b.points[s[0].between.0];
    assert!(slip.min_y > 0.0, "{slip:?}");
    let min_y = |mu: f64| {
        slip_cycle(&Params::paper(1.0, mu), slip.x0, slip.period, &opts)
            .unwrap()
            .min_y
    };
    let (a, c) = (s[0].value - 1e-4, s[0].value + 1e-4);
    let (ya, yc) = (min_y(a), min_y(c));
    assert!(ya > 0.0 && yc < 0.0, "{ya} {yc}");
    let zero = a + (c - a) * ya / (ya - yc);
    assert!((zero - s[0].value).abs() < 1e-5, "{zero} {}", s[0].value);
}

/// Fig. 14's machine (beta 0.4, gamma 1.2) at v 0.45 m/s: the stick-slip
/// cycle from mu 0.8 has a multiplier through -1 between mu 0.934 and
/// 1.008 (`study spectrum --continue`, the same return map by another
/// detector); the branch locates it inside, to |m + 1| < 1e-6.
#[test]
fn the_cycle_without_impacts_has_the_period_doubling_of_fig_14() {
    let p = Params::paper(0.45, 0.8).with_ratios(0.4, 1.2);
    let b = smooth_branch(p, (0.75, 1.05), 80);
    let pds = the_one(&b, SpecialKind::PeriodDoubling);
    assert!((0.934..1.008).contains(&pds[0].value), "{}", pds[0].value);
    assert!(off_minus_one(pds[0]) < 1e-6, "{:?}", pds[0].multipliers);
}
