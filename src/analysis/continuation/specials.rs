//! The special points of a branch: the multiplier crossings (the test
//! functions of [`super::multipliers`]) located by bisection along the
//! arc, the stick onset and where a family grazes.

use nalgebra::DVector;

use super::branch::{BranchPoint, SpecialKind, SpecialPoint};
use super::driver::BranchProblem;
use super::engine::{trace, Steps};
use super::multipliers::{pair_on_circle, tests, KINDS};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// The least y (m/s) at or below which the orbit sticks.
const STUCK: f64 = 1e-12;

/// Every special point between consecutive branch points.
pub(crate) fn locate_specials<P: BranchProblem>(
    prob: &P,
    arc: &[DVector<f64>],
    points: &[BranchPoint],
    w: &DVector<f64>,
    opts: &AnalysisOptions,
) -> Result<Vec<SpecialPoint>, AnalysisError> {
    let mut out = Vec::new();
    for i in 1..points.len() {
        let (a, b) = (&points[i - 1], &points[i]);
        let (ta, tb) = (tests(&a.multipliers), tests(&b.multipliers));
        for (n, kind) in KINDS.into_iter().enumerate() {
            if ta[n].signum() != tb[n].signum() && ta[n] != 0.0 {
                opts.cancel.check()?;
                let f = |p: &BranchPoint| tests(&p.multipliers)[n];
                let (value, multipliers) = bisect(prob, &arc[i - 1], &arc[i], &f, w)
                    .map(|(_, p)| (p.value, p.multipliers))
                    .unwrap_or_else(|| (0.5 * (a.value + b.value), b.multipliers.clone()));
                if kind == SpecialKind::NeimarkSacker && !pair_on_circle(&multipliers, 1e-9, 1e-4) {
                    continue;
                }
                out.push(SpecialPoint {
                    kind,
                    value,
                    between: (i - 1, i),
                    multipliers,
                });
            }
        }
        // The body starts (or, along the arc, stops) to stick: the least y
        // reaches 0 (a stick event sets it to 0 exactly). Bisection on
        // whether the orbit sticks.
        let sticks = |p: &BranchPoint| if p.min_y > STUCK { 1.0 } else { -1.0 };
        if sticks(a) != sticks(b) {
            opts.cancel.check()?;
            let (value, multipliers) = bisect(prob, &arc[i - 1], &arc[i], &sticks, w)
                .map(|(_, p)| (p.value, p.multipliers))
                .unwrap_or_else(|| (0.5 * (a.value + b.value), a.multipliers.clone()));
            out.push(SpecialPoint {
                kind: SpecialKind::StickOnset,
                value,
                between: (i - 1, i),
                multipliers,
            });
        }
    }
    Ok(out)
}

/// Where the near miss of the leg's last two points, falling, reaches 0
/// if that lies within one more such step: the corrector gave up at a
/// graze (the map is not smooth there) rather than stepping over it.
pub(crate) fn graze_ahead(leg: &[(DVector<f64>, BranchPoint)]) -> Option<f64> {
    let [.., (_, a), (_, b)] = leg else {
        return None;
    };
    let (ga, gb) = (a.near_miss, b.near_miss);
    if !(ga.is_finite() && gb.is_finite() && ga > gb && gb >= 0.0) {
        return None;
    }
    let ahead = gb / (ga - gb);
    (ahead <= 1.0).then_some(b.value + (b.value - a.value) * ahead)
}

/// Whether `b` continues `a`'s orbit: the period moves by less than a
/// fifth and a near miss does not vanish (it became an impact).
pub(crate) fn same_family(a: &BranchPoint, b: &BranchPoint) -> bool {
    (b.period - a.period).abs() < 0.2 * a.period
        && (a.near_miss.is_infinite() || b.near_miss.is_finite())
}

/// Where the leg's family ends, between its last point and `zb` (another
/// orbit). Steps from the last point of the family towards `zb`, halving
/// the step after each one that lands off the family (Newton near a graze
/// may land on the other orbit even before it, so a miss only shortens
/// the step), down to 1e-9 of the scaled arc; then the near miss of the
/// last two points of the family, extrapolated linearly to 0.
pub(crate) fn graze<P: BranchProblem>(
    prob: &P,
    leg: &[(DVector<f64>, BranchPoint)],
    zb: &DVector<f64>,
    w: &DVector<f64>,
) -> f64 {
    let n = leg.len() - 1;
    let (mut a, mut pa) = leg[n].clone();
    let mut prev = (n > 0).then(|| leg[n - 1].1.clone());
    let dir = zb - &a;
    let mut ds = dir.component_div(w).norm() / 2.0;
    // At most 40 trials: each miss halves the step, so 40 reach 1e-12 of it.
    for _ in 0..40 {
        if ds < 1e-9 {
            break;
        }
        let steps = Steps {
            ds0: ds,
            ds_max: ds,
            points: 2,
            chord: None,
        };
        let zs = trace(
            prob,
            a.clone(),
            dir.clone(),
            dir.clone(),
            w,
            steps,
            &mut |_| true,
        );
        let next = zs
            .get(1)
            .and_then(|z| prob.point(z).ok().map(|p| (z.clone(), p)));
        match next {
            Some((z, p)) if same_family(&pa, &p) && p.near_miss < pa.near_miss => {
                prev = Some(std::mem::replace(&mut pa, p));
                a = z;
            }
            _ => ds /= 2.0,
        }
    }
    match prev {
        Some(q) if q.near_miss > pa.near_miss && pa.near_miss.is_finite() => {
            pa.value + (pa.value - q.value) * pa.near_miss / (q.near_miss - pa.near_miss)
        }
        _ => pa.value,
    }
}

/// Bisection along the arc between `za` and `zb` on the sign of `f`,
/// each trial point corrected onto the branch by one continuation step:
/// the last trial point reached and its record (None only when the first
/// trial fails).
pub(crate) fn bisect<P: BranchProblem>(
    prob: &P,
    za: &DVector<f64>,
    zb: &DVector<f64>,
    f: &dyn Fn(&BranchPoint) -> f64,
    w: &DVector<f64>,
) -> Option<(DVector<f64>, BranchPoint)> {
    let (mut a, mut b) = (za.clone(), zb.clone());
    let mut ta = f(&prob.point(&a).ok()?);
    let mut last = None;
    for _ in 0..60 {
        let ds = (&b - &a).component_div(w).norm() / 2.0;
        if ds < 1e-10 {
            break;
        }
        let dir = &b - &a;
        let steps = Steps {
            ds0: ds,
            ds_max: ds,
            points: 2,
            chord: None,
        };
        let zs = trace(prob, a.clone(), dir.clone(), dir, w, steps, &mut |_| true);
        // A trial the corrector cannot reach (a step of a few 1e-9 can
        // fail where the finite-difference Jacobian is coarser) ends the
        // bisection at the last trial that it reached, not at nothing.
        let Some(mid) = zs.get(1).cloned() else {
            return last;
        };
        let Ok(p) = prob.point(&mid) else {
            return last;
        };
        let tm = f(&p);
        if tm.signum() == ta.signum() {
            a = mid.clone();
            ta = tm;
        } else {
            b = mid.clone();
        }
        last = Some((mid, p));
    }
    last
}
