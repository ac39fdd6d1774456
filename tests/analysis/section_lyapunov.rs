//! lambda1 from the section's return map (`section_lyapunov`), checked
//! against the two things it must agree with: the flow's variational
//! estimate at a chaotic point, and ln|rho_max| / T of a periodic orbit's
//! Floquet multipliers (shooting, an independent code path).

use stickslip::analysis::{
    find_impact_orbit, find_orbit, lyapunov_spectrum, section_lyapunov, AnalysisOptions,
    LyapunovSettings, SectionName,
};
use stickslip::model::Params;
use stickslip::sim::effects::{BodyStriker, ImpactLaw, Impacting};
use stickslip::sim::{default_initial_state, EventLog, Section, SimConfig, Simulator, Tolerance};

/// Gap 30 mm, r 0.5: the impact law of the maps.
fn impacts() -> (ImpactLaw, AnalysisOptions) {
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    (law, opts)
}

fn counted(time: f64) -> LyapunovSettings {
    LyapunovSettings {
        transient: 60.0,
        time,
        ..LyapunovSettings::default()
    }
}

/// ln|rho_max| / T of the period-1 impacting orbit at `p`, shot from the
/// state just before the last impact of a 60 s run.
fn impact_floquet(p: &Params, law: &ImpactLaw, opts: &AnalysisOptions) -> f64 {
    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        ..SimConfig::default()
    };
    let mut sim =
        Simulator::new(Impacting::new(*p, *law), default_initial_state(p.v), cfg).unwrap();
    let mut log = EventLog::default();
    sim.advance_to(60.0, &mut log).unwrap();
    let last = log
        .events
        .iter()
        .rev()
        .find(|e| e.kind.impact().is_some())
        .unwrap();
    let [u1, u2] = last.kind.impact().unwrap();
    let before = [last.x[0], u1, last.x[2], u2];
    let orbit = find_impact_orbit(p, law, before, 1, opts).unwrap();
    assert!(orbit.stable, "{orbit:?}");
    orbit.multipliers[0].norm().ln() / orbit.period
}

/// At the period-1 impacting orbit of v 1.5, mu 0.4 (multipliers
/// -0.20 +- 0.87i, |rho| = 0.893 per 0.624 s) the section estimate is
/// ln|rho_max| / T = -0.181 /s, within its own spread at both windows, and
/// the spread shrinks as the window grows (the running estimate of a
/// complex pair swings by the pair's eigenvector skew over the count, so
/// it converges like 1/T: 1000 s left 4.8e-4 /s within a spread of 1.2e-3,
/// 4000 s 8e-6 within 2.9e-4).
#[test]
fn section_estimate_is_ln_rho_over_t_at_a_periodic_impacting_orbit() {
    let p = Params::paper(1.5, 0.4);
    let (law, opts) = impacts();
    let want = impact_floquet(&p, &law, &opts);
    let mut spreads = Vec::new();
    for time in [1000.0, 4000.0] {
        let s = section_lyapunov(&p, &counted(time), &opts).unwrap();
        assert_eq!(s.section, SectionName::Impact);
        assert!(
            (s.largest - want).abs() <= s.spread,
            "{time} s: section {} (spread {}) vs ln|rho|/T {want}",
            s.largest,
            s.spread
        );
        assert!(s.time >= time && s.returns > 1000, "{s:?}");
        spreads.push(s.spread);
    }
    assert!(spreads[1] < spreads[0], "{spreads:?}");
}

/// Without impacts the section is x1' = 0 rising. At the stick-slip cycle
/// of v 1, mu 0.3 the estimate is ln|rho_max| / T of the cycle's largest
/// nontrivial multiplier (shooting on the same section, Newton on the
/// return map with saltation matrices), within its spread over 1000 s.
#[test]
fn section_estimate_is_ln_rho_over_t_at_a_stick_slip_cycle() {
    let p = Params::paper(1.0, 0.3);
    let opts = AnalysisOptions::default();
    let mut sim = Simulator::new(
        BodyStriker::new(p),
        default_initial_state(p.v),
        SimConfig {
            tol: Tolerance::new(1e-10),
            section: Some(Section::body_velocity_rising()),
            ..SimConfig::default()
        },
    )
    .unwrap();
    let mut log = EventLog::default();
    sim.advance_to(60.0, &mut log).unwrap();
    let last = log
        .events
        .iter()
        .rev()
        .find(|e| e.kind == stickslip::sim::EventKind::Section)
        .unwrap();
    let orbit = find_orbit(&p, last.x, 0.2, &opts).unwrap();
    let want = orbit
        .map_multipliers
        .iter()
        .map(|m| m.norm().ln() / orbit.period)
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let s = section_lyapunov(&p, &counted(1000.0), &opts).unwrap();
    assert_eq!(s.section, SectionName::BodyVelocity);
    assert!(
        (s.largest - want).abs() <= s.spread,
        "section {} (spread {}) vs ln|rho|/T {want}",
        s.largest,
        s.spread
    );
}

/// At two chaotic impacting points (cells of `map --v 0.2:2.8:16 --mu
/// 0.05:0.95:16 --impact-gap 0.03 --restitution 0.5 --adaptive` that it
/// calls chaotic) the flow's variational lambda1 and the section's
/// two-trajectory lambda1 agree within the sum of their spreads, and both
/// are positive by more than three spreads. The two runs follow different
/// trajectories of the attractor after a few e-folds, so they agree only
/// as finite-time averages do. A 60 s transient leaves both estimates
/// still rising over the first thousand seconds, so 300 s are run first,
/// then 3000 s counted (flow 0.5445 +- 0.0081 and section 0.5316 +- 0.0175
/// /s at the first point; 0.2924 +- 0.0063 and 0.2925 +- 0.0055 at the
/// second).
#[test]
fn section_and_flow_agree_at_chaotic_impacting_points() {
    let (_, opts) = impacts();
    let settings = LyapunovSettings {
        transient: 300.0,
        time: 3000.0,
        ..LyapunovSettings::default()
    };
    for (v, mu) in [(1.24, 0.23), (1.413333333333333, 0.29)] {
        let p = Params::paper(v, mu);
        let flow = lyapunov_spectrum(&p, &settings, &opts).unwrap();
        let section = section_lyapunov(&p, &settings, &opts).unwrap();
        let (a, sa) = (flow.largest(), flow.spread[0]);
        let (b, sb) = (section.largest, section.spread);
        assert!(
            a > 3.0 * sa && b > 3.0 * sb,
            "({v}, {mu}): {a} +- {sa}, {b} +- {sb}"
        );
        assert!(
            (a - b).abs() <= sa + sb,
            "({v}, {mu}): flow {a} +- {sa} vs section {b} +- {sb}"
        );
    }
}
