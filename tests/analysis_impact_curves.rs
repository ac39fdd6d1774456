//! The impacting orbits' curves in (v, mu), checked by consistency with
//! the one-parameter branches: around v 1.5 m/s (gap 30 mm, r 0.5) the
//! period-1 orbit's Neimark-Sacker curve (near mu 0.315) and the curve
//! where a new impact grazes (near mu 0.536).

use std::sync::OnceLock;

use stickslip::analysis::{
    continue_impact_orbit, design_rows, find_impact_orbit, impact_curve_details, AnalysisOptions,
    CurveKind, CurveWindow, DesignAxis, ImpactCurve, Merit, MeritClass, SpecialKind, CURVE_TOL,
};
use stickslip::model::{Machine, MachineParam, ParamName, Params, State};
use stickslip::sim::effects::ImpactLaw;

fn law() -> ImpactLaw {
    ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    }
}

fn opts() -> AnalysisOptions {
    AnalysisOptions {
        impact: Some(law()),
        curve_points: 10,
        ..AnalysisOptions::default()
    }
}

/// The curves over a narrow window around v = 1.5 (computed once for
/// both tests).
fn curves() -> &'static [ImpactCurve] {
    static CURVES: OnceLock<Vec<ImpactCurve>> = OnceLock::new();
    CURVES.get_or_init(|| {
        let window = CurveWindow {
            v: (1.44, 1.56),
            mu: (0.27, 0.58),
        };
        impact_curve_details(&Params::paper(1.5, 0.4), &law(), window, &opts()).unwrap()
    })
}

/// The special point of `kind` nearest `at` on the branch through the
/// orbit shot from `x` at (v, mu), continued in `param` over at +- 0.03:
/// the branch is started on either side of the curve (a grazing family
/// exists on one side only), from the side whose branch has such a point
/// within 0.01.
fn branch_special(v: f64, mu: f64, x: State, k: usize, param: ParamName, kind: SpecialKind) -> f64 {
    let at = if param == ParamName::Mu { mu } else { v };
    let mut found = Vec::new();
    for d in [-0.004, 0.004] {
        let p = match param {
            ParamName::Mu => Params::paper(v, mu + d),
            _ => Params::paper(v + d, mu),
        };
        let Ok(orbit) = find_impact_orbit(&p, &law(), x, k, &opts()) else {
            continue;
        };
        let m = Machine::new(p, Some(law()));
        let range = (at - 0.03, at + 0.03);
        let Ok(b) = continue_impact_orbit(
            &m,
            &orbit,
            MachineParam::Physical(param),
            range,
            60,
            &opts(),
        ) else {
            continue;
        };
        found.extend(
            b.specials
                .iter()
                .filter(|s| s.kind == kind && (s.value - at).abs() < 0.01)
                .map(|s| s.value),
        );
    }
    found
        .into_iter()
        .min_by(|a, b| (a - at).abs().total_cmp(&(b - at).abs()))
        .unwrap_or_else(|| panic!("no {kind:?} near {param:?} = {at} (v {v}, mu {mu})"))
}

/// Each curve is one of the branch's special points moved in (v, mu):
/// at its first and last interior points and one between, the branch in
/// mu at that v and the branch in v at that mu locate the same special
/// point within 1e-6 (the curve's corrector and the branch's bisection
/// solve the same test function, each to ~1e-9; 1e-6 leaves room for the
/// grazing's extrapolation on the branch side).
#[test]
fn curve_points_are_the_branches_special_points() {
    let cs = curves();
    for (kind, special) in [
        (CurveKind::NS, SpecialKind::NeimarkSacker),
        (CurveKind::GIN, SpecialKind::Grazing),
    ] {
        let c = cs
            .iter()
            .find(|c| c.kind == kind)
            .unwrap_or_else(|| panic!("no {kind:?} curve: {cs:#?}"));
        assert!(c.points.len() >= 3, "{c:?}");
        let n = c.points.len();
        for i in [1, n / 2, n - 2] {
            let [v, mu] = c.points[i];
            let (x, k) = (c.states[i], c.impacts);
            let mu_b = branch_special(v, mu, x, k, ParamName::Mu, special);
            assert!(
                (mu_b - mu).abs() < 1e-6,
                "{kind:?} at v {v}: mu {mu} vs branch {mu_b}"
            );
            let v_b = branch_special(v, mu, x, k, ParamName::V, special);
            assert!(
                (v_b - v).abs() < 1e-6,
                "{kind:?} at mu {mu}: v {v} vs branch {v_b}"
            );
        }
    }
}

/// mu where a curve's polyline crosses v = 1.5.
fn mu_at_v15(c: &ImpactCurve) -> f64 {
    c.points
        .windows(2)
        .find_map(|w| {
            let ([v0, m0], [v1, m1]) = (w[0], w[1]);
            ((v0 - 1.5) * (v1 - 1.5) <= 0.0 && v0 != v1)
                .then(|| m0 + (m1 - m0) * (1.5 - v0) / (v1 - v0))
        })
        .expect("the curve crosses v = 1.5")
}

/// The curves cross v = 1.5 where the branch in mu has its special
/// points (NS 0.31520, the new impact's graze 0.53571), within the
/// polyline's CURVE_TOL of the curve.
#[test]
fn curves_cross_v_1_5_at_the_known_points() {
    let cs = curves();
    for (kind, mu) in [(CurveKind::NS, 0.31520), (CurveKind::GIN, 0.53571)] {
        let c = cs.iter().find(|c| c.kind == kind).unwrap();
        let m = mu_at_v15(c);
        assert!((m - mu).abs() < CURVE_TOL[1], "{kind:?}: {m} vs {mu}");
    }
}

/// The map's class changes across the GI+ curve where its cells follow
/// the period-1 branch: a row of the design map along mu at v = 1.5, each
/// cell warm-started from the one before (as a map row follows a branch),
/// starts on the period-1 orbit from rest at mu 0.44. Every cell below the
/// curve holds that orbit (one impact per period, T near 0.62 s); every
/// cell above it, warm-started from the last one below, holds another
/// attractor: the orbit of one impact ends at the curve.
#[test]
fn the_map_class_changes_across_the_grazing_curve() {
    let gi = curves().iter().find(|c| c.kind == CurveKind::GIN).unwrap();
    let mu_c = mu_at_v15(gi);
    let period_1 = |m: &Merit| {
        m.class == MeritClass::Periodic
            && m.impacts_per_period == Some(1)
            && m.period.is_some_and(|t| (0.55..0.7).contains(&t))
    };
    let x = DesignAxis {
        param: MachineParam::Physical(ParamName::Mu),
        start: 0.44,
        end: 0.56,
        count: 25,
    };
    let y = DesignAxis {
        param: MachineParam::Physical(ParamName::V),
        start: 1.5,
        end: 1.6,
        count: 1,
    };
    let m = Machine::new(Params::paper(1.5, 0.44), Some(law()));
    let done = std::sync::atomic::AtomicUsize::new(0);
    let row = design_rows(&m, (&x, &y), 0..1, &opts(), &done).unwrap();
    assert_eq!(row.len(), 25);
    // Leave the curve's polyline tolerance either side.
    let (below, above): (Vec<_>, Vec<_>) = row
        .iter()
        .filter(|c| (c.x - mu_c).abs() > CURVE_TOL[1])
        .partition(|c| c.x < mu_c);
    assert!(below.len() >= 15 && above.len() >= 3, "mu_c {mu_c}");
    for c in &below {
        assert!(
            c.merits.iter().any(period_1),
            "mu {} below the curve (mu {mu_c}) left the period-1 branch: {:?}",
            c.x,
            c.merits
        );
    }
    for c in &above {
        assert!(
            !c.merits.iter().any(period_1),
            "mu {} above the curve (mu {mu_c}) still on the period-1 orbit: {:?}",
            c.x,
            c.merits
        );
    }
}

/// `curves --impact-gap` adds the impacting kinds to the curve set: the
/// CSV rows name them (GI+, NS among them at gap 30 mm, r 0.5), and
/// `--json` gives the same curves with their kinds and points.
#[test]
fn curves_cli_lists_the_impacting_kinds() {
    let dir = std::env::temp_dir().join(format!("stickslip-curves-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv_path = dir.join("curves.csv");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_stickslip"))
        .args([
            "curves",
            "--impact-gap",
            "0.03",
            "--restitution",
            "0.5",
            "--json",
            "--out",
        ])
        .arg(&csv_path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let kinds: Vec<&str> = json
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    for k in ["H", "GS", "SS", "GI", "GI+", "NS"] {
        assert!(kinds.contains(&k), "{kinds:?}");
    }
    let csv = std::fs::read_to_string(&csv_path).unwrap();
    assert!(csv.starts_with("curve,v,mu\n"), "{csv}");
    for k in ["GI+", "NS"] {
        let rows = csv
            .lines()
            .filter(|l| l.starts_with(&format!("{k},")))
            .count();
        assert!(rows >= 2, "{k}: {rows} rows");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
