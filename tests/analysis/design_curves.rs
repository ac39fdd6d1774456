//! The impacting orbits' curves in a design map's plane (gap, gamma) at
//! v 1.5 m/s, mu 0.3, r 0.5: the period-1 orbit of T ~ 0.214 s is stable
//! between a period doubling (gamma ~ 0.608) and a Neimark-Sacker point
//! (gamma ~ 0.694) along gamma at gap 50 mm. The curves seeded from that
//! orbit are checked against the one-parameter branches through their
//! points, in gamma and in gap, as the map's curves are.

use std::sync::OnceLock;

use stickslip::analysis::{
    continue_impact_orbit, find_impact_orbit, impact_regime, plane_impact_curves, AnalysisOptions,
    CurveKind, CurvePlane, ImpactCurve, ImpactRegime, PlaneStart, SpecialKind,
};
use stickslip::model::{Machine, MachineParam, ParamName, Params};
use stickslip::sim::effects::ImpactLaw;

const GAMMA: MachineParam = MachineParam::Physical(ParamName::Gamma);

fn base() -> Machine {
    let law = ImpactLaw {
        gap: 0.05,
        restitution: 0.5,
    };
    let m = Machine::new(Params::paper(1.5, 0.3), Some(law));
    GAMMA.with(&m, 0.65).unwrap()
}

fn opts() -> AnalysisOptions {
    AnalysisOptions {
        impact: base().impact,
        curve_points: 10,
        ..AnalysisOptions::default()
    }
}

fn plane() -> CurvePlane {
    CurvePlane {
        axes: [MachineParam::Gap, GAMMA],
        ranges: [(0.04, 0.07), (0.55, 0.75)],
        chord: [0.001, 0.005],
    }
}

/// The curves seeded from the stable period-1 orbit at (50 mm, 0.65).
fn curves() -> &'static [ImpactCurve] {
    static CURVES: OnceLock<Vec<ImpactCurve>> = OnceLock::new();
    CURVES.get_or_init(|| {
        let m = base();
        let law = m.impact.unwrap();
        let Ok(ImpactRegime::Periodic { orbit, .. }) = impact_regime(&m.params, &law, &opts())
        else {
            panic!("no periodic attractor at gap 50 mm, gamma 0.65");
        };
        assert_eq!(orbit.impacts, 1);
        assert!(
            orbit.stable && (0.2..0.23).contains(&orbit.period),
            "{orbit:?}"
        );
        let start = PlaneStart {
            at: [0.05, 0.65],
            x0: orbit.x0,
            impacts: 1,
        };
        plane_impact_curves(&m, plane(), &[start], &opts()).unwrap()
    })
}

/// The special point of `kind` nearest `at` on the branch in `axis`
/// (0: gap, 1: gamma) through the curve's point `i`, started 1 % of the
/// range either side of it.
fn branch_special(c: &ImpactCurve, i: usize, axis: usize, kind: SpecialKind) -> f64 {
    let pl = plane();
    let [a, b] = c.points[i];
    let at = [a, b][axis];
    let (lo, hi) = pl.ranges[axis];
    let mut found = Vec::new();
    for d in [-0.01, 0.01, -0.002, 0.002] {
        let mut point = [a, b];
        point[axis] += d * (hi - lo);
        let m = pl.axes[1]
            .with(&pl.axes[0].with(&base(), point[0]).unwrap(), point[1])
            .unwrap();
        let law = m.impact.unwrap();
        let Ok(orbit) = find_impact_orbit(&m.params, &law, c.states[i], c.impacts, &opts()) else {
            continue;
        };
        let range = (at - 0.1 * (hi - lo), at + 0.1 * (hi - lo));
        let Ok(br) = continue_impact_orbit(&m, &orbit, pl.axes[axis], range, 60, &opts()) else {
            continue;
        };
        found.extend(
            br.specials
                .iter()
                .filter(|s| s.kind == kind && (s.value - at).abs() < 0.05 * (hi - lo))
                .map(|s| s.value),
        );
        if !found.is_empty() {
            break;
        }
    }
    found
        .into_iter()
        .min_by(|x, y| (x - at).abs().total_cmp(&(y - at).abs()))
        .unwrap_or_else(|| panic!("no {kind:?} near {:?} = {at} ({a}, {b})", pl.axes[axis]))
}

/// The PD and NS curves bound the period-1 orbit's stable band: each of
/// their interior points is the branch's special point in gamma and in
/// gap, within 1e-6 of the curve (in units of each axis' range: the
/// distance along the line times the sine of its angle with the curve,
/// as for the map's curves).
#[test]
fn design_plane_curves_are_the_branches_special_points() {
    let cs = curves();
    let kinds: Vec<CurveKind> = cs.iter().map(|c| c.kind).collect();
    let pl = plane();
    let width = |axis: usize| pl.ranges[axis].1 - pl.ranges[axis].0;
    for (kind, special) in [
        (CurveKind::PD, SpecialKind::PeriodDoubling),
        (CurveKind::NS, SpecialKind::NeimarkSacker),
    ] {
        let c = cs
            .iter()
            .find(|c| c.kind == kind && c.impacts == 1)
            .unwrap_or_else(|| panic!("no period-1 {kind:?} curve: {kinds:?}"));
        let n = c.points.len();
        assert!(n >= 3, "{c:?}");
        // Both curves cross the plane's gap range near the branch's values
        // at gap 50 mm (PD 0.6084, NS 0.6943 from `orbit --continue gamma`).
        for i in [1, n / 2, n - 2] {
            let (p, q) = (c.points[i - 1], c.points[i + 1]);
            // The tangent in units of each axis' range.
            let (tx, ty) = ((q[0] - p[0]) / width(0), (q[1] - p[1]) / width(1));
            let len = tx.hypot(ty);
            for (axis, sin) in [(1, tx.abs() / len), (0, ty.abs() / len)] {
                let at = c.points[i][axis];
                let value = branch_special(c, i, axis, special);
                let d = (value - at).abs() / width(axis) * sin;
                assert!(
                    d < 1e-6,
                    "{kind:?} point {i} {:?}: {:?} {at} vs branch {value} (sin {sin})",
                    c.points[i],
                    pl.axes[axis]
                );
            }
        }
        let gamma_at_50mm = c
            .points
            .windows(2)
            .find_map(|w| {
                let ([a0, b0], [a1, b1]) = (w[0], w[1]);
                ((a0 - 0.05) * (a1 - 0.05) <= 0.0 && a0 != a1)
                    .then(|| b0 + (b1 - b0) * (0.05 - a0) / (a1 - a0))
            })
            .expect("the curve crosses gap 50 mm");
        let expected = if kind == CurveKind::PD {
            0.6084
        } else {
            0.6943
        };
        assert!(
            (gamma_at_50mm - expected).abs() < pl.chord[1],
            "{kind:?} at gap 50 mm: gamma {gamma_at_50mm} vs {expected}"
        );
    }
}
