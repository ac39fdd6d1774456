//! The impacting orbits' curves in (v, mu), checked by consistency with
//! the one-parameter branches: around v 1.5 m/s (gap 30 mm, r 0.5) the
//! period-1 orbit's Neimark-Sacker curve (near mu 0.315) and the curve
//! where a new impact grazes (near mu 0.536); and, over the whole map
//! window, the fold and period-doubling curves near v 0.43-0.52 m/s.

use crate::cli_common;
use std::sync::OnceLock;

use stickslip::analysis::{
    continue_impact_orbit, design_rows, find_impact_orbit, impact_curve_details, AnalysisOptions,
    BranchEnd, CurveKind, CurveWindow, DesignAxis, ImpactCurve, Merit, MeritClass, SpecialKind,
    CURVE_TOL,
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

/// The curves over the map's whole window (as `curves --impact-gap 0.03`
/// draws them): the fold and PD curves lie near v 0.43-0.52 m/s only.
fn map_window_curves() -> &'static [ImpactCurve] {
    static CURVES: OnceLock<Vec<ImpactCurve>> = OnceLock::new();
    CURVES.get_or_init(|| {
        let p = Params::paper(1.5, 0.4);
        let window = CurveWindow {
            v: (0.02 * p.vcr, 0.99 * p.vcr),
            mu: (0.01, 1.2),
        };
        impact_curve_details(&p, &law(), window, &opts()).unwrap()
    })
}

/// Where the branch through the orbit shot from `x` at (v, mu), continued
/// in `param` over at +- 0.03, has its special point of `kind` nearest
/// `at`. The branch is started on either side of the curve (a grazing
/// family exists on one side only), 0.004 away, and nearer (0.001,
/// 0.0002, 0) where neither side's orbit converges. Each special point
/// within 0.01 counts. Where none is found and `ends` is set, the nearest
/// end of a branch that vanished (its corrector failed) within 0.01
/// counts instead, marked as such.
fn branch_special(
    (v, mu): (f64, f64),
    (x, k): (State, usize),
    param: ParamName,
    kind: SpecialKind,
    ends: bool,
) -> Option<(f64, bool)> {
    let at = if param == ParamName::Mu { mu } else { v };
    let near = |value: f64| (value - at).abs() < 0.01;
    let (mut found, mut vanished) = (Vec::new(), Vec::new());
    for pair in [
        [-0.004, 0.004],
        [-0.001, 0.001],
        [-0.0002, 0.0002],
        [0.0, 0.0],
    ] {
        for d in pair {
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
                    .filter(|s| s.kind == kind && near(s.value))
                    .map(|s| s.value),
            );
            vanished.extend(b.ends.iter().filter_map(|e| match e {
                BranchEnd::Vanished { value, .. } if near(*value) => Some(*value),
                _ => None,
            }));
        }
        if !found.is_empty() {
            break;
        }
    }
    let nearest = |xs: Vec<f64>| {
        xs.into_iter()
            .min_by(|a, b| (a - at).abs().total_cmp(&(b - at).abs()))
    };
    match nearest(found) {
        Some(value) => Some((value, false)),
        None if ends => nearest(vanished).map(|value| (value, true)),
        None => None,
    }
}

/// Each curve is one of the branch's special points moved in (v, mu):
/// at its first and last interior points and one between, the branch in
/// mu at that v and the branch in v at that mu locate the same special
/// point within 1e-6 of the curve (the curve's corrector and the branch's bisection
/// solve the same test function, each to ~1e-9; 1e-6 leaves room for the
/// grazing's extrapolation on the branch side).
#[test]
fn curve_points_are_the_branches_special_points() {
    check_against_branches(
        curves(),
        &[
            (CurveKind::NS, SpecialKind::NeimarkSacker),
            (CurveKind::GIN, SpecialKind::Grazing),
        ],
        false,
    );
}

/// The same consistency for the period-doubling and fold curves, which
/// lie near v 0.43-0.52 m/s over mu 0.18-1.2: every PD and fold curve
/// of the map's window, at three points each.
#[test]
fn pd_and_fold_curve_points_are_the_branches_special_points() {
    let cs = map_window_curves();
    let kinds: Vec<CurveKind> = cs.iter().map(|c| c.kind).collect();
    assert!(
        kinds.contains(&CurveKind::PD) && kinds.contains(&CurveKind::Fold),
        "{kinds:?}"
    );
    check_against_branches(
        cs,
        &[
            (CurveKind::PD, SpecialKind::PeriodDoubling),
            (CurveKind::Fold, SpecialKind::Fold),
        ],
        true,
    );
}

fn check_against_branches(cs: &[ImpactCurve], kinds: &[(CurveKind, SpecialKind)], every: bool) {
    for &(kind, special) in kinds {
        let mine: Vec<&ImpactCurve> = cs.iter().filter(|c| c.kind == kind).collect();
        assert!(!mine.is_empty(), "no {kind:?} curve: {cs:#?}");
        for c in mine {
            assert!(c.points.len() >= 3, "{c:?}");
            let n = c.points.len();
            // The end points are cut at the window's edge by linear
            // interpolation along a chord (within CURVE_TOL, not on the
            // curve); every corrected point lies between them.
            let interior: Vec<usize> = if every {
                (1..n - 1).collect()
            } else {
                vec![1, n / 2, n - 2]
            };
            let mut ended = 0;
            for i in interior {
                let [v, mu] = c.points[i];
                let (x, k) = (c.states[i], c.impacts);
                // The curve's unit tangent from its neighbours: where the
                // curve runs nearly along a line (sin of the angle between
                // them small) the line meets it at a near-double root, and
                // a distance d from the curve moves the crossing by
                // d / sin along the line. So the claim is the distance,
                // |difference| x sin < 1e-6; on the more transverse line
                // sin >= 0.707, so there the parameter agrees within 1.5e-6.
                let (a, b) = (c.points[i - 1], c.points[i + 1]);
                let (tv, tm) = (b[0] - a[0], b[1] - a[1]);
                let len = tv.hypot(tm);
                for (param, at, sin) in [
                    (ParamName::Mu, mu, tv.abs() / len),
                    (ParamName::V, v, tm.abs() / len),
                ] {
                    let (value, end) = branch_special((v, mu), (x, k), param, special, every)
                        .unwrap_or_else(|| {
                            panic!("no {special:?} near {param:?} = {at} (v {v}, mu {mu})")
                        });
                    ended += usize::from(end);
                    assert!(
                        (value - at).abs() * sin < 1e-6,
                        "{kind:?} point {i} (v {v}, mu {mu}): {param:?} {at} vs branch {value} \
                         (sin {sin}, a vanished end: {end})"
                    );
                }
            }
            // A branch ends at the curve instead of passing its special
            // point only at the curve's corner with the stick onset (the
            // fold's first few points at v 0.5166, mu 0.1835): at most 4
            // of a curve's points.
            assert!(ended <= 4, "{kind:?}: {ended} branches ended at the curve");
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
    let row = design_rows(&m, (&x, &y), 0..1, &opts()).unwrap();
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
    let out = cli_common::command()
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
