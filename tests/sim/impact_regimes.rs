//! The impacting regimes in the classifier and the maps, and the
//! grazing-impact (GI) curve in (v, mu).

use crate::cli_common;
use stickslip::analysis::{
    attractor_orbit_for, classify, gi_curve, grazing_gap, impact_regime, AnalysisOptions,
    ImpactRegime, Regime,
};
use stickslip::model::Params;
use stickslip::sim::effects::ImpactEvent;
use stickslip::sim::effects::{ImpactLaw, Impacting};
use stickslip::sim::{EventLog, SimConfig, Simulator, Tolerance};

fn with_impacts(gap: f64, restitution: f64) -> AnalysisOptions {
    AnalysisOptions {
        impact: Some(ImpactLaw { gap, restitution }),
        ..AnalysisOptions::default()
    }
}

/// At the paper's point (v 1, mu 0.3, r 0.5) the classifier reads the
/// attractor with impacts: a 30 mm gap an impacting slip cycle (no stick,
/// y > 0 throughout, one impact per period), 56 mm an impacting stick-slip
/// cycle, a gap above the grazing gap (58.4 mm) the regime without impacts
/// (IV there: the stick-slip cycle crosses y = 0).
/// The figures are the impact shooting's, not the plain classifier's.
#[test]
fn classify_gives_the_impacting_regimes() {
    let p = Params::default();
    let slip = classify(&p, &with_impacts(0.03, 0.5)).unwrap();
    assert_eq!(slip.regime, Regime::Impact1, "{slip:?}");
    assert_eq!(slip.stick_fraction, 0.0);
    assert!(slip.min_y > 0.0, "{slip:?}");
    let t = slip.period.unwrap();
    assert!((t - 0.626).abs() < 5e-3, "period {t}");
    assert!(slip.multipliers.iter().all(|m| m.norm() < 1.0));

    let stick = classify(&p, &with_impacts(0.056, 0.5)).unwrap();
    assert_eq!(stick.regime, Regime::Impact1, "{stick:?}");
    assert!(stick.detail.contains("with stick"), "{}", stick.detail);
    assert!(stick.stick_fraction > 0.0 && stick.min_y <= 0.0);

    let plain = classify(&p, &AnalysisOptions::default()).unwrap();
    let wide = classify(&p, &with_impacts(0.07, 0.5)).unwrap();
    assert_eq!(wide.regime, plain.regime);
    assert!(!wide.regime.is_impacting());
    assert!(wide.detail.contains("no impacts"), "{}", wide.detail);
    assert_eq!(wide.period, plain.period);
}

/// Names round-trip through the CSV/JSON spelling, and only the new
/// classes count as impacting.
#[test]
fn regime_names_round_trip() {
    for r in Regime::ALL {
        assert_eq!(Regime::parse(r.as_str()), Some(r));
        let json = serde_json::to_string(&r).unwrap();
        assert_eq!(json, format!("\"{}\"", r.as_str()));
    }
    assert_eq!(
        Regime::ALL.iter().filter(|r| r.is_impacting()).count(),
        4,
        "impact-1, impact-2, impact-3+, chatter-contact"
    );
}

/// Points on the GI curve for a 30 mm gap: the grazing gap that the
/// single-point computation (simulation from rest, shooting, maxima of
/// x2 - x1) finds there equals the gap. Both solve to rtol 1e-10 with
/// Newton steps below 1e-8 (scaled), so 1e-6 relative is a wide margin;
/// a point off the curve by 0.002 in mu (the chord tolerance) would miss
/// by about 1e-3 (dg/dmu is of order 0.2 m).
#[test]
fn gi_curve_points_graze_the_gap() {
    let p = Params::default();
    let gap = 0.03;
    let opts = AnalysisOptions {
        curve_points: 8,
        ..with_impacts(gap, 0.5)
    };
    let curve = gi_curve(&p, gap, &opts).unwrap();
    assert!(curve.len() >= 3, "{curve:?}");
    // The end clipped at mu = 1.2 is a chord's crossing, not a solution.
    let solved: Vec<[f64; 2]> = curve.iter().copied().filter(|c| c[1] < 1.2).collect();
    let picks = [0, solved.len() / 2, solved.len() - 1];
    for &i in &picks {
        let [v, mu] = solved[i];
        let q = Params { v, mu, ..p };
        let g = grazing_gap(&q, &AnalysisOptions::default()).unwrap();
        assert!(
            (g / gap - 1.0).abs() < 1e-6,
            "at v {v}, mu {mu}: grazing gap {g} against {gap}"
        );
    }
    eprintln!("GI (30 mm): {curve:?}");
}

/// Across the GI curve at fixed mu the impacts switch on. Started on the
/// non-impacting cycle (shooting at that v), a run with impacts hits the
/// body within two periods exactly when v is above the curve: bisecting
/// that switch (20 halvings of 0.04 m/s) lands on the curve's v within
/// 2e-6 m/s (1.2e-7 m of gap at 0.06 m per m/s: the event locator's reach
/// into a shallow dip at rtol 1e-10; the curve itself is solved to 1e-9).
/// From the stuck start the impacting attractor also exists a little below
/// the curve (it coexists with the non-impacting cycle there), so the
/// from-rest switch can only lie at or below the curve, never above it.
#[test]
fn gi_curve_separates_impacts_from_none() {
    let p = Params::default();
    let gap = 0.03;
    let opts = AnalysisOptions {
        curve_points: 8,
        ..with_impacts(gap, 0.5)
    };
    let curve = gi_curve(&p, gap, &opts).unwrap();
    let [v_c, mu] = curve[curve.len() / 2];
    let law = ImpactLaw {
        gap,
        restitution: 0.5,
    };
    let plain = AnalysisOptions::default();
    let from_cycle = |v: f64| {
        let q = Params { v, mu, ..p };
        let o = attractor_orbit_for(&q, &plain).unwrap();
        if o.x0[2] - o.x0[0] >= gap {
            return true; // the cycle is across the gap at its section point already
        }
        let cfg = SimConfig {
            tol: Tolerance::new(1e-10),
            ..SimConfig::default()
        };
        let mut sim = Simulator::new(Impacting::new(q, law), o.x0, cfg).unwrap();
        let mut log = EventLog::default();
        sim.advance_to(2.0 * o.period, &mut log).unwrap();
        log.events.iter().any(|e| {
            matches!(
                e.kind.impact_event(),
                Some(ImpactEvent::Impact { .. } | ImpactEvent::Graze)
            )
        })
    };
    let (mut lo, mut hi) = (v_c - 0.02, v_c + 0.02);
    assert!(!from_cycle(lo) && from_cycle(hi), "no switch at mu {mu}");
    for _ in 0..20 {
        let mid = 0.5 * (lo + hi);
        if from_cycle(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let v_b = 0.5 * (lo + hi);
    assert!(
        (v_b - v_c).abs() < 2e-6,
        "bisected {v_b} against the curve's {v_c} at mu {mu}"
    );
    let from_rest = |v: f64| {
        let r = impact_regime(&Params { v, mu, ..p }, &law, &plain).unwrap();
        !matches!(r, ImpactRegime::NoImpacts)
    };
    assert!(
        from_rest(v_c + 1e-4),
        "no impacts from rest above the curve"
    );
    assert!(
        !from_rest(v_c - 0.02),
        "impacts from rest well below the curve"
    );
    eprintln!("GI at mu {mu}: curve v {v_c}, bisected from the cycle {v_b}");
}

/// `map --impact-gap` writes the impacting regimes; bad impact flags are
/// usage errors (exit 2).
#[test]
fn map_cli_with_impacts() {
    let dir = std::env::temp_dir().join(format!("stickslip-impact-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("map.csv");
    let out_s = out.to_str().unwrap();
    let (code, _, err) = cli_common::run(&[
        "map",
        "--v",
        "0.9:1.0:2",
        "--mu",
        "0.3:0.3:1",
        "--impact-gap",
        "0.03",
        "--restitution",
        "0.5",
        "--out",
        out_s,
    ]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|r| r.contains(",impact-1,")), "{csv}");
    for bad in [
        vec!["--impact-gap", "0.03", "--restitution", "2"],
        vec!["--impact-gap", "-1"],
        vec!["--impact-gap", "nan"],
        vec!["--restitution", "0.5"],
    ] {
        let mut args = vec!["map", "--v", "1:1:1", "--mu", "0.3:0.3:1", "--out", out_s];
        args.extend(bad.iter().copied());
        let (code, _, err) = cli_common::run(&args);
        assert_eq!(code, 2, "{bad:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
