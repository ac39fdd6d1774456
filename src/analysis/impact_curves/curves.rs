//! The impacting orbits' bifurcation curves in (v, mu): fold, period
//! doubling, Neimark-Sacker and the grazing where a new impact is born.
//!
//! Seeds come from one-parameter branches ([`continue_impact_orbit`]):
//! along three lines v = const (in mu) and one line mu = const (in v)
//! through the window, each from the stable impacting orbit the machine
//! settles to on the line. Every special point of those kinds starts a
//! curve: the augmented system of [`super::impact_problems`] is corrected
//! at the seed with the line's fixed parameter held (so the first point is
//! the branch's special point, to the corrector's tolerance) and traced
//! both ways by the pseudo-arclength `trace` with the step control of the
//! GS and SS curves, while inside the window. A seed that lies on a curve
//! already traced (within twice [`CURVE_TOL`]) starts nothing.

use nalgebra::DVector;
use serde::Serialize;

use crate::model::{Machine, MachineParam, ParamName, Params, State};
use crate::sim::effects::ImpactLaw;

use super::graze_return::near_miss_section;
use super::problems::{pair_on_circle, Condition, ImpactCurveProblem};
use crate::analysis::curves::fig3::{curve_steps, trace_both, MU_MAX};
use crate::analysis::CURVE_TOL;
use crate::analysis::{
    continue_impact_orbit, impact_regime, AnalysisError, AnalysisOptions, Curve, CurveKind,
    ImpactBranch, ImpactRegime, SpecialKind,
};

/// The (v, mu) rectangle the curves are seeded and traced in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurveWindow {
    pub v: (f64, f64),
    pub mu: (f64, f64),
}

impl CurveWindow {
    fn contains(&self, v: f64, mu: f64) -> bool {
        (self.v.0..=self.v.1).contains(&v) && (self.mu.0..=self.mu.1).contains(&mu)
    }

    fn validate(&self) -> Result<(), AnalysisError> {
        for (name, (lo, hi)) in [("v", self.v), ("mu", self.mu)] {
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi) {
                return Err(AnalysisError::Setting {
                    name,
                    why: format!("the curves' window needs 0 < A < B, got {lo}:{hi}"),
                });
            }
        }
        Ok(())
    }
}

/// A traced curve of impacting orbits: its (v, mu) points and, at each,
/// the state just before the impact the system is shot from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactCurve {
    pub kind: CurveKind,
    /// Impacts per period of the orbit family.
    pub impacts: usize,
    pub points: Vec<[f64; 2]>,
    pub states: Vec<State>,
}

/// Where a curve starts: a branch's special point.
struct Seed {
    condition: Condition,
    k: usize,
    /// The grazing near miss's maximum of x2 - x1 after u's impact.
    nth: usize,
    u: [f64; 3],
    v: f64,
    mu: f64,
    /// Index of the parameter held on the branch's line (3: v, 4: mu).
    held: usize,
}

fn kind_of(c: Condition) -> CurveKind {
    match c {
        Condition::Fold => CurveKind::Fold,
        Condition::PeriodDoubling => CurveKind::PD,
        Condition::NeimarkSacker => CurveKind::NS,
        Condition::Grazing => CurveKind::GIN,
    }
}

/// The curve set: the curves of Fig. 3 ([`fig3_curves`](crate::analysis::fig3_curves))
/// and, with the impact effect on, the impacting orbits' curves over the
/// figure's window (none where no impacting orbit seeds them).
pub fn curve_set(p: &Params, opts: &AnalysisOptions) -> Result<Vec<Curve>, AnalysisError> {
    let mut curves = crate::analysis::fig3_curves(p, opts)?;
    if let Some(law) = &opts.impact {
        let window = CurveWindow {
            v: (0.02 * p.vcr, 0.99 * p.vcr),
            mu: (0.01, MU_MAX),
        };
        match impact_curves(p, law, window, opts) {
            Ok(c) => curves.extend(c),
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            // No impacting orbit to seed from: no such curves.
            Err(_) => {}
        }
    }
    Ok(curves)
}

/// The curves of the impacting orbits in `window`, as the curve set's
/// curves (see [`impact_curve_details`]).
pub fn impact_curves(
    p: &Params,
    law: &ImpactLaw,
    window: CurveWindow,
    opts: &AnalysisOptions,
) -> Result<Vec<Curve>, AnalysisError> {
    Ok(impact_curve_details(p, law, window, opts)?
        .into_iter()
        .map(|c| Curve {
            kind: c.kind,
            points: c.points,
        })
        .collect())
}

/// Every fold, period-doubling, Neimark-Sacker and new-impact grazing
/// curve that the branches through `window` reach, traced across it.
pub fn impact_curve_details(
    p: &Params,
    law: &ImpactLaw,
    window: CurveWindow,
    opts: &AnalysisOptions,
) -> Result<Vec<ImpactCurve>, AnalysisError> {
    p.validate()?;
    law.validate()?;
    window.validate()?;
    let mut out: Vec<ImpactCurve> = Vec::new();
    for seed in seeds(p, law, &window, opts)? {
        opts.cancel.check()?;
        let kind = kind_of(seed.condition);
        if out
            .iter()
            .any(|c| c.kind == kind && c.impacts == seed.k && passes_near(c, seed.v, seed.mu))
        {
            continue;
        }
        if let Some(c) = trace_seed(p, law, &window, &seed, opts)? {
            out.push(c);
        }
    }
    Ok(out)
}

/// The lines scanned: (the parameter varied, the value of the other).
fn lines(window: &CurveWindow) -> Vec<(ParamName, f64)> {
    let at = |(lo, hi): (f64, f64), f: f64| lo + f * (hi - lo);
    let mut out: Vec<(ParamName, f64)> = [0.25, 0.5, 0.75]
        .into_iter()
        .map(|f| (ParamName::Mu, at(window.v, f)))
        .collect();
    out.push((ParamName::V, at(window.mu, 0.5)));
    out
}

/// The special points of the branches along [`lines`].
fn seeds(
    p: &Params,
    law: &ImpactLaw,
    window: &CurveWindow,
    opts: &AnalysisOptions,
) -> Result<Vec<Seed>, AnalysisError> {
    let mut out = Vec::new();
    for (varied, other) in lines(window) {
        opts.cancel.check()?;
        let (range, held) = match varied {
            ParamName::Mu => (window.mu, 3),
            _ => (window.v, 4),
        };
        let point = |x: f64| match varied {
            ParamName::Mu => Params {
                v: other,
                mu: x,
                ..*p
            },
            _ => Params {
                v: x,
                mu: other,
                ..*p
            },
        };
        let Some(branch) = line_branch(law, range, varied, point, opts)? else {
            continue;
        };
        for s in &branch.specials {
            let condition = match s.kind {
                SpecialKind::Fold => Condition::Fold,
                SpecialKind::PeriodDoubling => Condition::PeriodDoubling,
                SpecialKind::NeimarkSacker => Condition::NeimarkSacker,
                SpecialKind::Grazing => Condition::Grazing,
                SpecialKind::StickOnset => continue,
            };
            let (a, b) = s.between;
            let near = [a, b]
                .into_iter()
                .filter_map(|i| branch.points.get(i))
                .min_by(|x, y| {
                    (x.value - s.value)
                        .abs()
                        .total_cmp(&(y.value - s.value).abs())
                });
            let Some(bp) = near else { continue };
            let q = point(s.value);
            let (x0, nth) = if condition == Condition::Grazing {
                // Shot from the impact before the near miss that grazes.
                match near_miss_section(&point(bp.value), law, bp.x0, bp.impacts, opts.rtol) {
                    Some(x) => x,
                    None => continue,
                }
            } else {
                (bp.x0, 0)
            };
            out.push(Seed {
                condition,
                k: bp.impacts,
                nth,
                u: [x0[0], x0[1], x0[3]],
                v: q.v,
                mu: q.mu,
                held,
            });
        }
    }
    Ok(out)
}

/// The branch along one line, from the stable impacting orbit the machine
/// settles to at the line's middle (or, failing that, a quarter from
/// either end); None where there is none.
fn line_branch(
    law: &ImpactLaw,
    (lo, hi): (f64, f64),
    varied: ParamName,
    point: impl Fn(f64) -> Params,
    opts: &AnalysisOptions,
) -> Result<Option<ImpactBranch>, AnalysisError> {
    for f in [0.5, 0.25, 0.75] {
        let q = point(lo + f * (hi - lo));
        let orbit = match impact_regime(&q, law, opts) {
            Ok(ImpactRegime::Periodic { orbit }) if orbit.stable => orbit,
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            _ => continue,
        };
        let machine = Machine::new(q, Some(*law));
        let param = MachineParam::Physical(varied);
        let steps = 4 * opts.curve_points.max(2);
        match continue_impact_orbit(&machine, &orbit, param, (lo, hi), steps, opts) {
            Ok(b) => return Ok(Some(b)),
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            Err(_) => continue,
        }
    }
    Ok(None)
}

/// Whether (v, mu) lies within twice [`CURVE_TOL`] of the curve's polyline.
fn passes_near(c: &ImpactCurve, v: f64, mu: f64) -> bool {
    let s = |q: [f64; 2]| [(q[0] - v) / CURVE_TOL[0], (q[1] - mu) / CURVE_TOL[1]];
    c.points.windows(2).any(|w| {
        let (a, b) = (s(w[0]), s(w[1]));
        let d = [b[0] - a[0], b[1] - a[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        let t = if len2 > 0.0 {
            (-(a[0] * d[0] + a[1] * d[1]) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a[0] + t * d[0]).hypot(a[1] + t * d[1]) < 2.0
    })
}

/// Traces the curve through one seed both ways across the window.
fn trace_seed(
    p: &Params,
    law: &ImpactLaw,
    window: &CurveWindow,
    seed: &Seed,
    opts: &AnalysisOptions,
) -> Result<Option<ImpactCurve>, AnalysisError> {
    let prob = ImpactCurveProblem {
        p: *p,
        law: *law,
        k: seed.k,
        nth: seed.nth,
        rtol: opts.rtol,
        condition: seed.condition,
    };
    let u = seed.u;
    let z0 = DVector::from_vec(vec![u[0], u[1], u[2], seed.v, seed.mu]);
    let w = DVector::from_vec(vec![
        u[0].abs().max(1e-3),
        u[1].abs().max(1e-2),
        u[2].abs().max(1e-2),
        0.1,
        0.05,
    ]);
    let mut cancelled = false;
    let (up, down) = trace_both(&prob, z0, &w, seed.held, curve_steps(opts), &mut |z| {
        cancelled |= opts.cancel.check().is_err();
        !cancelled && window.contains(z[3], z[4])
    });
    opts.cancel.check()?;
    let (up, down) = if seed.condition == Condition::NeimarkSacker {
        (ns_part(&prob, up), ns_part(&prob, down))
    } else {
        (up, down)
    };
    let zs: Vec<DVector<f64>> = down
        .into_iter()
        .rev()
        .chain(up.into_iter().skip(1))
        .collect();
    let (points, states) = clipped(window, law, &zs);
    Ok((points.len() >= 2).then(|| ImpactCurve {
        kind: kind_of(seed.condition),
        impacts: seed.k,
        points,
        states,
    }))
}

/// A leg of the NS test's zero set up to where it stops being a
/// Neimark-Sacker curve: the pair on the circle turns real (a neutral
/// saddle, or a strong resonance at +-1 on the way there).
fn ns_part(prob: &ImpactCurveProblem, leg: Vec<DVector<f64>>) -> Vec<DVector<f64>> {
    let end = leg
        .iter()
        .position(|z| !prob.f(z).is_ok_and(|(_, dp)| pair_on_circle(&dp)))
        .unwrap_or(leg.len());
    leg.into_iter().take(end).collect()
}

/// The points of a traced curve inside the window, each end that left
/// it cut at the window's edge (z interpolated linearly along the chord).
fn clipped(
    window: &CurveWindow,
    law: &ImpactLaw,
    zs: &[DVector<f64>],
) -> (Vec<[f64; 2]>, Vec<State>) {
    let inside = |z: &DVector<f64>| window.contains(z[3], z[4]);
    let mut kept: Vec<DVector<f64>> = Vec::new();
    for (k, z) in zs.iter().enumerate() {
        if inside(z) {
            kept.push(z.clone());
            continue;
        }
        // The chord from the inside neighbour out to z, cut at the edge.
        let neighbour = [k.checked_sub(1), Some(k + 1)]
            .into_iter()
            .flatten()
            .filter_map(|i| zs.get(i))
            .find(|n| inside(n));
        let Some(a) = neighbour else { continue };
        let t = [(3, window.v), (4, window.mu)]
            .into_iter()
            .flat_map(|(i, (lo, hi))| [(i, lo), (i, hi)])
            .filter_map(|(i, edge)| {
                let t = (edge - a[i]) / (z[i] - a[i]);
                (t.is_finite() && (0.0..=1.0).contains(&t)).then_some(t)
            })
            .fold(1.0_f64, f64::min);
        kept.push(a + (z - a) * t);
    }
    let points = kept.iter().map(|z| [z[3], z[4]]).collect();
    let states = kept
        .iter()
        .map(|z| crate::analysis::impact::orbit::on_section(law, [z[0], z[1], z[2]]))
        .collect();
    (points, states)
}
