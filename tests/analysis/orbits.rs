//! Periodic orbits: monodromy, multipliers, periods (paper's Section 4 methods).

use stickslip::analysis::*;
use stickslip::model::{ParamName, Params, State};
use stickslip::sim::effects::BodyStriker;
use stickslip::sim::{EventKind, EventLog, Section, SimConfig, Simulator, Tolerance};

fn opts() -> AnalysisOptions {
    AnalysisOptions::default()
}

/// Flow map x0 -> x(T) at fixed T with the Filippov simulator (no variational equations).
fn flow(p: &Params, x0: State, t: f64) -> State {
    let cfg = SimConfig {
        tol: Tolerance::new(1e-12),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(BodyStriker::new(*p), x0, cfg).unwrap();
    sim.advance_to(t, &mut ()).unwrap();
    sim.state()
}

/// The saltation-corrected monodromy equals central differences of the flow map (stick-slip and slip cycles).
#[test]
fn monodromy_matches_finite_differences() {
    for (v, mu) in [(2.0, 0.3), (0.3, 0.5), (1.2, 0.5)] {
        let p = Params::paper(v, mu);
        let o = attractor_orbit_for(&p, &opts()).unwrap();
        let t = o.period;
        for c in [0usize, 2, 3] {
            // h large enough that the 1e-12 event/step noise (~1e-15 / h)
            // stays below 1e-6, small enough that O(h^2) truncation does too.
            let h = 1e-5 * o.x0[c].abs().max(1e-3);
            let (mut a, mut b) = (o.x0, o.x0);
            a[c] += h;
            b[c] -= h;
            let (fa, fb) = (flow(&p, a, t), flow(&p, b, t));
            for r in 0..4 {
                let fd = (fa[r] - fb[r]) / (2.0 * h);
                let m = o.monodromy[(r, c)];
                assert!(
                    (fd - m).abs() < 1e-6 * (1.0 + m.abs()),
                    "({v},{mu}) [{r}][{c}] fd {fd} vs {m}"
                );
            }
        }
    }
}

/// A slip cycle's monodromy has the trivial multiplier 1 (time shifts along the orbit).
#[test]
fn slip_cycle_has_trivial_multiplier() {
    let p = Params::paper(2.0, 0.3);
    let o = attractor_orbit_for(&p, &opts()).unwrap();
    assert_eq!(o.segments.len(), 1);
    let d = o
        .multipliers
        .iter()
        .map(|m| (m - 1.0).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(
        d < 1e-7,
        "closest multiplier to 1 is {d} away: {:?}",
        o.multipliers
    );
}

/// A stick phase slaves x1 and x1': the monodromy keeps the multiplier 1 and gains an exact zero.
#[test]
fn stick_phase_gives_zero_multiplier() {
    for (v, mu) in [(0.3, 0.5), (1.2, 0.5)] {
        let p = Params::paper(v, mu);
        let o = attractor_orbit_for(&p, &opts()).unwrap();
        assert!(o.stick_fraction > 0.0);
        let one = o
            .multipliers
            .iter()
            .map(|m| (m - 1.0).norm())
            .fold(f64::INFINITY, f64::min);
        let zero = o
            .multipliers
            .iter()
            .map(|m| m.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(one < 1e-7 && zero < 1e-10, "({v},{mu}) {:?}", o.multipliers);
        let zmap = o
            .map_multipliers
            .iter()
            .map(|m| m.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(zmap < 1e-10);
    }
}

/// The shooting period agrees with the mean section-to-section time of a long simulation to ~1e-9.
#[test]
fn period_matches_long_simulation() {
    for (v, mu) in [(2.0, 0.3), (0.3, 0.5)] {
        let p = Params::paper(v, mu);
        let o = attractor_orbit_for(&p, &opts()).unwrap();
        let cfg = SimConfig {
            tol: Tolerance::new(1e-12),
            section: Some(Section::body_velocity_rising()),
            ..SimConfig::default()
        };
        let mut sim = Simulator::new(BodyStriker::new(p), o.x0, cfg).unwrap();
        let mut log = EventLog::default();
        sim.advance_to(50.0 * o.period + 0.5 * o.period, &mut log)
            .unwrap();
        let ts: Vec<f64> = log
            .events
            .iter()
            .filter(|e| e.kind == EventKind::Section && e.t > 0.1 * o.period)
            .map(|e| e.t)
            .collect();
        let n = ts.len() - 1;
        let mean = (ts[n] - ts[0]) / n as f64;
        assert!(
            (mean - o.period).abs() < 1e-9,
            "({v},{mu}) {mean} vs {}",
            o.period
        );
    }
}

/// One-parameter continuation in mu from a slip cycle passes grazing-sliding: the segment change is detected.
#[test]
fn continuation_detects_sliding_bifurcation() {
    let p = Params::paper(2.0, 0.3);
    let scan =
        stickslip::analysis::studies::spectrum::doubling_scan(&p, ParamName::Mu, 1.0, 20, &opts())
            .unwrap();
    let branch = &scan.branch;
    assert!(branch.len() > 3);
    let gs = gs_curve(&p, &opts()).unwrap();
    let mu_gs = gs_mu(&gs, 2.0).unwrap();
    let lams: Vec<(f64, usize)> = branch
        .iter()
        .map(|b| (b.lambda, b.segments.len()))
        .collect();
    let [lo, hi] = *scan
        .sliding
        .first()
        .unwrap_or_else(|| panic!("no segment change along the branch {lams:?}"));
    assert!(
        lo.min(hi) <= mu_gs * 1.001 && lo.max(hi) >= mu_gs * 0.999,
        "GS {mu_gs} not in [{lo}, {hi}]"
    );
}

/// Supercritical Hopf checked without l1: just past mu_H a small stable
/// cycle exists whose squared amplitude grows linearly in mu - mu_H.
#[test]
fn amplitude_squared_grows_linearly() {
    let p = Params::default();
    let v = 1.5;
    let h = hopf_point(&p, v).unwrap();
    assert_eq!(h.criticality, Criticality::Supercritical);
    let amp = |eps: f64| {
        let q = Params {
            v,
            mu: h.mu * (1.0 + eps),
            ..p
        };
        let o = attractor_orbit_for(&q, &AnalysisOptions::default()).unwrap();
        let c = slip_cycle(&q, o.x0, o.period, &AnalysisOptions::default()).unwrap();
        // Both shooting engines (Filippov and smooth slip+) find the same cycle.
        assert!((c.period - o.period).abs() < 1e-9 * o.period);
        assert!(
            c.map_multipliers.iter().all(|m| m.norm() < 1.0),
            "{:?}",
            c.map_multipliers
        );
        q.v - c.min_y
    };
    let (a1, a2) = (amp(0.002), amp(0.004));
    let ratio = (a2 / a1).powi(2);
    assert!((ratio - 2.0).abs() < 0.1, "amplitude^2 ratio {ratio}");
}

/// Where the equilibrium is stable (v = 2.5 with mu = 0.2 or 0) the attractor
/// is the equilibrium: no "slip cycle" of zero size, and the spectrum's
/// continuation refuses too (issue 18).
#[test]
fn stable_equilibrium_is_not_a_cycle() {
    for mu in [0.2, 0.0] {
        let p = Params::paper(2.5, mu);
        let e = attractor_orbit_for(&p, &opts()).expect_err("the equilibrium is no cycle");
        assert!(
            e.to_string().contains("stable equilibrium"),
            "mu = {mu}: {e}"
        );
        let scan = stickslip::analysis::studies::spectrum::doubling_scan(
            &p,
            ParamName::Mu,
            1.0,
            5,
            &opts(),
        );
        let e = scan.expect_err("no cycle to continue");
        assert!(
            e.to_string().contains("stable equilibrium"),
            "mu = {mu}: {e}"
        );
    }
    // Shooting started near the equilibrium refuses as well.
    let p = Params::paper(2.5, 0.2);
    let mut x = equilibrium(&p).unwrap().x;
    x[0] *= 1.01;
    let e = find_orbit(&p, x, 0.1, &opts()).expect_err("a zero-size cycle");
    assert!(e.to_string().contains("equilibrium"), "{e}");
}
