//! The impacting orbits' bifurcation curves in a plane of two machine
//! parameters (a, b) — (v, mu) for the map, any pair for a design map:
//! fold, period doubling, Neimark-Sacker and the grazing where a new
//! impact is born.
//!
//! Seeds come from one-parameter branches ([`continue_impact_orbit`]):
//! along three lines a = const (in b) and one line b = const (in a)
//! through the window, each from the stable impacting orbit the machine
//! settles to on the line. Every special point of those kinds starts a
//! curve: the augmented system of [`super::impact_problems`] is corrected
//! at the seed with the line's fixed parameter held (so the first point is
//! the branch's special point, to the corrector's tolerance) and traced
//! both ways by the pseudo-arclength `trace` with the step control of the
//! GS and SS curves, while inside the window. A seed that lies on a curve
//! already traced (within twice [`CURVE_TOL`]) starts nothing.

use nalgebra::DVector;
use rayon::prelude::*;
use serde::Serialize;

use crate::model::{Machine, MachineParam, ParamName, Params, State};
use crate::sim::effects::ImpactLaw;

use super::graze_return::near_miss_section;
use super::problems::{pair_on_circle, Condition, ImpactCurveProblem};
use crate::analysis::continuation::curves::{clipped as clip, curve_steps, trace_both};
use crate::analysis::continuation::{ChordTol, Steps, CURVE_TOL};
use crate::analysis::curves::fig3::MU_MAX;
use crate::analysis::{
    continue_impact_orbit, find_impact_orbit, impact_regime, AnalysisError, AnalysisOptions,
    Branch, Curve, CurveKind, ImpactRegime, SpecialKind,
};

/// The (v, mu) rectangle the curves are seeded and traced in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurveWindow {
    pub v: (f64, f64),
    pub mu: (f64, f64),
}

impl CurveWindow {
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

/// A rectangle in the plane of two machine parameters: the first is the
/// horizontal axis (a, z[3]), the second the vertical (b, z[4]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvePlane {
    pub axes: [MachineParam; 2],
    pub ranges: [(f64, f64); 2],
    /// The polyline's chord tolerance on each axis: the map's
    /// [`CURVE_TOL`] in (v, mu); a design map's a quarter of a cell.
    pub chord: [f64; 2],
}

impl From<CurveWindow> for CurvePlane {
    fn from(w: CurveWindow) -> Self {
        CurvePlane {
            axes: [
                MachineParam::Physical(ParamName::V),
                MachineParam::Physical(ParamName::Mu),
            ],
            ranges: [w.v, w.mu],
            chord: CURVE_TOL,
        }
    }
}

impl CurvePlane {
    fn contains(&self, a: f64, b: f64) -> bool {
        (self.ranges[0].0..=self.ranges[0].1).contains(&a)
            && (self.ranges[1].0..=self.ranges[1].1).contains(&b)
    }

    fn validate(&self) -> Result<(), AnalysisError> {
        for (axis, (lo, hi)) in self.axes.iter().zip(self.ranges) {
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi) {
                return Err(AnalysisError::Setting {
                    name: axis.name(),
                    why: format!("the curves' window needs 0 < A < B, got {lo}:{hi}"),
                });
            }
        }
        if !self.chord.iter().all(|c| c.is_finite() && *c > 0.0) {
            return Err(AnalysisError::Setting {
                name: self.axes[0].name(),
                why: format!(
                    "the curves' chord tolerance must be positive, got {:?}",
                    self.chord
                ),
            });
        }
        if self.axes[0] == self.axes[1] {
            return Err(AnalysisError::Setting {
                name: self.axes[0].name(),
                why: "the curves' plane needs two different parameters".into(),
            });
        }
        Ok(())
    }

    /// Per axis, the pseudo-arclength scale of the parameter: v and mu
    /// keep the map's (0.1, 0.05 of its window); another parameter gets
    /// the same share of its range, 1/25.
    fn scales(&self) -> [f64; 2] {
        let mut w = [0.0; 2];
        for (i, (axis, (lo, hi))) in self.axes.iter().zip(self.ranges).enumerate() {
            w[i] = match axis {
                MachineParam::Physical(ParamName::V) => 0.1,
                MachineParam::Physical(ParamName::Mu) => 0.05,
                _ => 0.04 * (hi - lo),
            };
        }
        w
    }
}

/// An impacting orbit known at a point of the plane (a design map's
/// stable periodic cell): the lines through it are scanned too, so a
/// family the window's fixed lines miss still seeds its curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneStart {
    pub at: [f64; 2],
    /// The state just before the orbit's first impact.
    pub x0: State,
    pub impacts: usize,
}

/// A traced curve of impacting orbits: its points in the plane (v, mu for the map) and, at each,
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
    /// The point in the plane.
    a: f64,
    b: f64,
    /// Index of the parameter held on the branch's line (3: a, 4: b).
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
    plane_impact_curves(&Machine::new(*p, Some(*law)), window.into(), &[], opts)
}

/// The same curves in any plane of two machine parameters, the others
/// as in `base` (impacts on): a design map's curves, seeded from the
/// lines through each of `starts` where given. Given starts, only the special
/// points where the branch's orbit is stable on one side seed a curve
/// (the bounds of the attractors a design map shows, not the
/// bifurcations of orbits that never attract).
pub fn plane_impact_curves(
    base: &Machine,
    plane: CurvePlane,
    starts: &[PlaneStart],
    opts: &AnalysisOptions,
) -> Result<Vec<ImpactCurve>, AnalysisError> {
    base.validate()?;
    plane.validate()?;
    if base.impact.is_none() {
        return Err(AnalysisError::Setting {
            name: "impact-gap",
            why: "the impacting orbits' curves need impacts on".into(),
        });
    }
    let tol = plane.chord;
    let mut out: Vec<ImpactCurve> = Vec::new();
    for seed in seeds(base, &plane, starts, opts)? {
        opts.cancel.check()?;
        let kind = kind_of(seed.condition);
        if out
            .iter()
            .any(|c| c.kind == kind && c.impacts == seed.k && passes_near(c, seed.a, seed.b, tol))
        {
            continue;
        }
        if let Some(c) = trace_seed(base, &plane, &seed, opts)? {
            out.push(c);
        }
    }
    Ok(out)
}

/// The lines scanned: (the axis varied, 0 or 1, and the other's value).
fn lines(plane: &CurvePlane) -> Vec<(usize, f64)> {
    let at = |(lo, hi): (f64, f64), f: f64| lo + f * (hi - lo);
    let mut out: Vec<(usize, f64)> = [0.25, 0.5, 0.75]
        .into_iter()
        .map(|f| (1, at(plane.ranges[0], f)))
        .collect();
    out.push((0, at(plane.ranges[1], 0.5)));
    out
}

/// The special points of the branches along [`lines`], or along the two
/// lines through each start.
fn seeds(
    base: &Machine,
    plane: &CurvePlane,
    starts: &[PlaneStart],
    opts: &AnalysisOptions,
) -> Result<Vec<Seed>, AnalysisError> {
    // The window's fixed lines, each from the attractor at its middle;
    // given starts (a design map's cells, which know the attractors
    // already), the two lines through each start instead. Each line's
    // branch is independent: they run in parallel.
    let jobs: Vec<(usize, f64, Option<&PlaneStart>)> = if starts.is_empty() {
        lines(plane)
            .into_iter()
            .map(|(v, o)| (v, o, None))
            .collect()
    } else {
        starts
            .iter()
            .flat_map(|s| [1, 0].map(|v| (v, s.at[1 - v], Some(s))))
            .collect()
    };
    let found: Vec<Result<Option<_>, AnalysisError>> = jobs
        .par_iter()
        .map(|&(varied, other, start)| {
            opts.cancel.check()?;
            let Ok(on_line) = plane.axes[1 - varied].with(base, other) else {
                return Ok(None);
            };
            let branch = match start {
                None => line_branch(&on_line, plane.axes[varied], plane.ranges[varied], opts)?,
                Some(s) => start_branch(&on_line, plane, varied, s, opts)?,
            };
            Ok(branch.map(|b| (varied, other, on_line, b)))
        })
        .collect();
    let mut branches = Vec::new();
    for f in found {
        branches.extend(f?);
    }
    let mut out = Vec::new();
    for (varied, other, on_line, branch) in branches {
        // Varying the second axis holds the first (z[3]), and back.
        let held = if varied == 1 { 3 } else { 4 };
        let param = plane.axes[varied];
        for s in &branch.specials {
            let condition = match s.kind {
                SpecialKind::Fold => Condition::Fold,
                SpecialKind::PeriodDoubling => Condition::PeriodDoubling,
                SpecialKind::NeimarkSacker => Condition::NeimarkSacker,
                SpecialKind::Grazing => Condition::Grazing,
                SpecialKind::StickOnset => continue,
            };
            let (ia, ib) = s.between;
            // From a design map's starts, only the bounds of attractors:
            // the orbit is stable on one side of the special point.
            let attracting = [ia, ib]
                .into_iter()
                .filter_map(|i| branch.points.get(i))
                .any(|p| p.stable);
            if !starts.is_empty() && !attracting {
                continue;
            }
            let near = [ia, ib]
                .into_iter()
                .filter_map(|i| branch.points.get(i))
                .min_by(|x, y| {
                    (x.value - s.value)
                        .abs()
                        .total_cmp(&(y.value - s.value).abs())
                });
            let Some(bp) = near else { continue };
            let (x0, nth) = if condition == Condition::Grazing {
                // Shot from the impact before the near miss that grazes.
                let Ok(m) = param.with(&on_line, bp.value) else {
                    continue;
                };
                let Some(law) = m.impact else { continue };
                match near_miss_section(&m.params, &law, bp.x0, bp.impacts, opts.rtol) {
                    Some(x) => x,
                    None => continue,
                }
            } else {
                (bp.x0, 0)
            };
            let (a, b) = if varied == 1 {
                (other, s.value)
            } else {
                (s.value, other)
            };
            out.push(Seed {
                condition,
                k: bp.impacts,
                nth,
                u: [x0[0], x0[1], x0[3]],
                a,
                b,
                held,
            });
        }
    }
    Ok(out)
}

/// The branch in `param` along one line, from the stable impacting orbit
/// the machine settles to at the line's middle (or, failing that, a
/// quarter from either end); None where there is none.
fn line_branch(
    on_line: &Machine,
    param: MachineParam,
    (lo, hi): (f64, f64),
    opts: &AnalysisOptions,
) -> Result<Option<Branch>, AnalysisError> {
    for f in [0.5, 0.25, 0.75] {
        let Ok(machine) = param.with(on_line, lo + f * (hi - lo)) else {
            continue;
        };
        let Some(law) = machine.impact else {
            return Ok(None);
        };
        let orbit = match impact_regime(&machine.params, &law, opts) {
            Ok(ImpactRegime::Periodic { orbit, .. }) if orbit.stable => orbit,
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            _ => continue,
        };
        let steps = 4 * opts.curve_points.max(2);
        match continue_impact_orbit(&machine, &orbit, param, (lo, hi), steps, opts) {
            Ok(b) => return Ok(Some(b)),
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            Err(_) => continue,
        }
    }
    Ok(None)
}

/// The branch in axis `varied` along the line through `start`, from its
/// orbit shot again there; None where the shooting or the continuation
/// fails.
fn start_branch(
    on_line: &Machine,
    plane: &CurvePlane,
    varied: usize,
    start: &PlaneStart,
    opts: &AnalysisOptions,
) -> Result<Option<Branch>, AnalysisError> {
    let param = plane.axes[varied];
    let Ok(machine) = param.with(on_line, start.at[varied]) else {
        return Ok(None);
    };
    let Some(law) = machine.impact else {
        return Ok(None);
    };
    let Ok(orbit) = find_impact_orbit(&machine.params, &law, start.x0, start.impacts, opts) else {
        return Ok(None);
    };
    let steps = 4 * opts.curve_points.max(2);
    match continue_impact_orbit(&machine, &orbit, param, plane.ranges[varied], steps, opts) {
        Ok(b) => Ok(Some(b)),
        Err(AnalysisError::Cancelled) => Err(AnalysisError::Cancelled),
        Err(_) => Ok(None),
    }
}

/// Whether (a, b) lies within twice the chord tolerance of the curve's
/// polyline.
fn passes_near(c: &ImpactCurve, a: f64, b: f64, tol: [f64; 2]) -> bool {
    let s = |q: [f64; 2]| [(q[0] - a) / tol[0], (q[1] - b) / tol[1]];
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
    base: &Machine,
    plane: &CurvePlane,
    seed: &Seed,
    opts: &AnalysisOptions,
) -> Result<Option<ImpactCurve>, AnalysisError> {
    let prob = ImpactCurveProblem {
        base: *base,
        axes: plane.axes,
        k: seed.k,
        nth: seed.nth,
        rtol: opts.rtol,
        condition: seed.condition,
    };
    let u = seed.u;
    let (scale, tol) = (plane.scales(), plane.chord);
    let z0 = DVector::from_vec(vec![u[0], u[1], u[2], seed.a, seed.b]);
    let w = DVector::from_vec(vec![
        u[0].abs().max(1e-3),
        u[1].abs().max(1e-2),
        u[2].abs().max(1e-2),
        scale[0],
        scale[1],
    ]);
    let steps = Steps {
        chord: Some(ChordTol { idx: [3, 4], tol }),
        ..curve_steps(opts)
    };
    let mut cancelled = false;
    let (up, down) = trace_both(&prob, z0, &w, seed.held, steps, &mut |z| {
        cancelled |= opts.cancel.check().is_err();
        !cancelled && plane.contains(z[3], z[4])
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
    let (points, states) = clipped(plane, &prob, &zs);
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
    plane: &CurvePlane,
    prob: &ImpactCurveProblem,
    zs: &[DVector<f64>],
) -> (Vec<[f64; 2]>, Vec<State>) {
    let inside = |z: &DVector<f64>| plane.contains(z[3], z[4]);
    // The chord from the inside neighbour out to z, cut at the edge.
    let edge = |a: &DVector<f64>, z: &DVector<f64>| {
        let t = [(3, plane.ranges[0]), (4, plane.ranges[1])]
            .into_iter()
            .flat_map(|(i, (lo, hi))| [(i, lo), (i, hi)])
            .filter_map(|(i, edge)| {
                let t = (edge - a[i]) / (z[i] - a[i]);
                (t.is_finite() && (0.0..=1.0).contains(&t)).then_some(t)
            })
            .fold(1.0_f64, f64::min);
        Some(a + (z - a) * t)
    };
    let kept = clip(zs, inside, edge);
    // The section's x2 = x1 + delta at each point's own gap (it moves
    // when the gap is an axis); a clipped end keeps its inside neighbour's.
    let mut points = Vec::new();
    let mut states = Vec::new();
    let Some(mut law) = prob.base.impact else {
        return (points, states);
    };
    for z in &kept {
        if let Ok((_, at)) = prob.machine(z) {
            law = at;
        }
        points.push([z[3], z[4]]);
        states.push(crate::analysis::impact::orbit::on_section(
            &law,
            [z[0], z[1], z[2]],
        ));
    }
    (points, states)
}
