//! Two-parameter curve tracing: a curve traced both ways from a seed
//! with the curves' step control, and its polyline clipped at the
//! window's edge.

use nalgebra::DVector;

use super::engine::{trace, ChordTol, Problem, Steps};
use crate::analysis::AnalysisOptions;

/// Largest distance (v in m/s, mu) of a curve's polyline from the curve.
pub const CURVE_TOL: [f64; 2] = [0.005, 0.002];

/// Step control of the two-parameter curves (z[3], z[4] the parameters):
/// chords within [`CURVE_TOL`] (in v or in mu) of the curve, at most
/// 10 x curve_points.
pub(crate) fn curve_steps(opts: &AnalysisOptions) -> Steps {
    Steps {
        ds0: 0.5,
        ds_max: 2.0,
        points: 10 * opts.curve_points.max(2),
        chord: Some(ChordTol {
            idx: [3, 4],
            tol: CURVE_TOL,
        }),
    }
}

/// Traces a two-parameter curve from z0 both ways with `trace`: the start
/// corrected with z[held] fixed, then the leg along +z[held] and the leg
/// along -z[held], each while `inside` holds.
pub(crate) fn trace_both(
    prob: &dyn Problem,
    z0: DVector<f64>,
    w: &DVector<f64>,
    held: usize,
    steps: Steps,
    inside: &mut dyn FnMut(&DVector<f64>) -> bool,
) -> (Vec<DVector<f64>>, Vec<DVector<f64>>) {
    let mut fix = DVector::zeros(z0.len());
    fix[held] = 1.0;
    let up = trace(prob, z0.clone(), fix.clone(), fix.clone(), w, steps, inside);
    let down = trace(prob, z0, fix.clone(), -fix, w, steps, inside);
    (up, down)
}

/// The points of a traced curve inside the window, each point outside
/// with an inside neighbour (the one before it first) replaced by
/// `cut(inside neighbour, outside point)`, the chord cut at the window's
/// edge, where that gives one.
pub(crate) fn clipped(
    zs: &[DVector<f64>],
    inside: impl Fn(&DVector<f64>) -> bool,
    cut: impl Fn(&DVector<f64>, &DVector<f64>) -> Option<DVector<f64>>,
) -> Vec<DVector<f64>> {
    let mut kept = Vec::new();
    for (k, z) in zs.iter().enumerate() {
        if inside(z) {
            kept.push(z.clone());
            continue;
        }
        let neighbour = [k.checked_sub(1), Some(k + 1)]
            .into_iter()
            .flatten()
            .filter_map(|i| zs.get(i))
            .find(|n| inside(n));
        kept.extend(neighbour.and_then(|a| cut(a, z)));
    }
    kept
}
