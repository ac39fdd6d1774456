//! Lobes of the striker's phase portrait (Figs. 15, 16).
//!
//! Definition. Over one period of the steady motion (k returns to the
//! section x1' = 0 rising for a period-k motion; one return when the
//! motion is not periodic, said in the note) the portrait (x2, x2') is a
//! closed curve; the striker's own oscillation rides on it as lobes
//! (floor(gamma) of them, says the paper). A strong one makes turns: each
//! maximum of x2 (x2' crossing zero downwards) closes one clockwise turn,
//! and a turn in which x2' swings from above +h to below -h, h =
//! `threshold` times the largest |x2'|, is a lobe (the turns that barely
//! cross are the small loops near the abscissa that the paper leaves
//! out). A weaker one leaves a single turn with bumps on it, and then the
//! lobes are read off the envelope: the distance of the portrait from the centre of its extents,
//! both coordinates scaled by the extents, along the period. A lobe is a
//! local maximum of that envelope whose prominence (its height above the
//! higher of the two lowest points between it and a higher maximum on
//! either side, the period taken as cyclic) is at least `threshold` times
//! the envelope's range and at least [`LOBE_DEPTH`] of its mean. A maximum
//! shallower than that is a small loop, left out; an envelope without a
//! lobe (an oval) is one lobe. The bumps are what Figs. 15 and 16 show:
//! shallow lobes that never bring x2' back across zero, so that counting
//! turns alone found 1 where 10 and 3 are seen.
//! The portrait is symmetric when its mirror image in the abscissa,
//! (x2, -x2'), lies on the portrait: the mean distance from a mirrored
//! point to the nearest portrait point, in units of the portrait's
//! extents, is below `symmetry_tol`.

use serde::Serialize;

use crate::model::Params;

use super::super::AnalysisError;
use super::poincare::{periodicity, Periodicity};
use super::spectrum::motion_period;
use super::steady::{record_from_start, RunSpec};

/// Settings of the lobe counter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LobeOptions {
    pub run: RunSpec,
    /// Least prominence of a lobe, as a fraction of the envelope's range
    /// (see the module docs).
    pub threshold: f64,
    pub symmetry_tol: f64,
}

impl Default for LobeOptions {
    fn default() -> Self {
        Self {
            run: RunSpec::default(),
            threshold: 0.2,
            symmetry_tol: 0.02,
        }
    }
}

/// What the counter finds on one closed curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LobeCount {
    pub lobes: usize,
    /// Maxima of the envelope too shallow to be lobes.
    pub small_loops: usize,
    pub symmetric: bool,
    /// The mirror distance of the definition.
    pub asymmetry: f64,
}

/// The least depth of a lobe, as a fraction of the envelope's mean: a
/// bump shallower than 1% of the portrait's size is not seen.
pub const LOBE_DEPTH: f64 = 0.01;

/// The least depth of a small loop: below it a maximum is the noise of
/// the samples.
const LOOP_DEPTH: f64 = 1e-4;

/// Counts the lobes of a closed curve sampled over one period, `x` and
/// `xd` at `per_period` samples over [0, T) (further samples are ignored),
/// the samples taken as cyclic (see the module docs).
pub fn count_lobes(
    x: &[f64],
    xd: &[f64],
    per_period: usize,
    threshold: f64,
    symmetry_tol: f64,
) -> LobeCount {
    let n = per_period.min(x.len()).min(xd.len());
    if n == 0 {
        return LobeCount {
            lobes: 0,
            small_loops: 0,
            symmetric: false,
            asymmetry: f64::NAN,
        };
    }
    let (x, xd) = (&x[..n], &xd[..n]);
    let asymmetry = mirror_distance(x, xd);
    let symmetric = asymmetry < symmetry_tol;
    let (turns, crossings) = turns(xd, threshold);
    if turns >= 2 {
        return LobeCount {
            lobes: turns,
            small_loops: crossings.saturating_sub(turns),
            symmetric,
            asymmetry,
        };
    }
    let r = envelope(x, xd);
    let mean = r.iter().sum::<f64>() / n as f64;
    let (lo, hi) = extent(&r);
    let need = (threshold * (hi - lo)).max(LOBE_DEPTH * mean);
    let proms = prominences(&r);
    let lobes = proms.iter().filter(|&&p| p >= need).count();
    let small = proms
        .iter()
        .filter(|&&p| p < need && p >= LOOP_DEPTH * mean)
        .count();
    LobeCount {
        lobes: lobes.max(1),
        small_loops: small,
        symmetric,
        asymmetry,
    }
}

/// The turns of the portrait in which x2' swings from above +h to below
/// -h (a Schmitt trigger, cyclic: its state at the start is the last one
/// the period leaves it in), and every sign change of x2' from + to -,
/// however small.
fn turns(xd: &[f64], threshold: f64) -> (usize, usize) {
    let n = xd.len();
    let h = threshold * xd.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let crossings = (0..n)
        .filter(|&i| xd[(i + n - 1) % n] > 0.0 && xd[i] <= 0.0)
        .count();
    let mut high = xd.iter().rev().find(|v| v.abs() > h).map(|v| *v > 0.0);
    let mut turns = 0;
    if h > 0.0 {
        for &v in xd {
            if v > h {
                high = Some(true);
            } else if v < -h {
                if high == Some(true) {
                    turns += 1;
                }
                high = Some(false);
            }
        }
    }
    (turns, crossings)
}

/// The smallest and largest of `v`.
fn extent(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

/// The distance of each point from the centre of the extents, both
/// coordinates scaled by their extents.
fn envelope(x: &[f64], xd: &[f64]) -> Vec<f64> {
    let scale = |v: &[f64]| {
        let (lo, hi) = extent(v);
        (0.5 * (lo + hi), (hi - lo).max(1e-300))
    };
    let ((cx, sx), (cy, sy)) = (scale(x), scale(xd));
    x.iter()
        .zip(xd)
        .map(|(a, b)| ((a - cx) / sx).hypot((b - cy) / sy))
        .collect()
}

/// The prominence of every local maximum of the cyclic sequence `r`:
/// its height above the higher of the lowest points between it and the
/// nearest higher value on each side (the global maximum: above the
/// global minimum).
pub fn prominences(r: &[f64]) -> Vec<f64> {
    let n = r.len();
    if n < 3 {
        return vec![];
    }
    // From the global minimum round to it again, so that no maximum
    // straddles the ends.
    let k = (0..n).min_by(|&a, &b| r[a].total_cmp(&r[b])).unwrap_or(0);
    let s: Vec<f64> = (0..=n).map(|i| r[(k + i) % n]).collect();
    let mut out = Vec::new();
    for p in 1..n {
        if !(s[p] > s[p - 1] && s[p] >= s[p + 1]) {
            continue;
        }
        let base = |step: &dyn Fn(usize) -> Option<usize>| {
            let (mut i, mut low) = (p, s[p]);
            while let Some(j) = step(i) {
                if s[j] > s[p] {
                    break;
                }
                low = low.min(s[j]);
                i = j;
            }
            low
        };
        let left = base(&|i| i.checked_sub(1));
        let right = base(&|i| (i < n).then_some(i + 1));
        out.push(s[p] - left.max(right));
    }
    out
}

/// Mean distance from the mirrored points (x, -xd) to the curve (x, xd),
/// both coordinates scaled by their extents; at most 1500 points used.
fn mirror_distance(x: &[f64], xd: &[f64]) -> f64 {
    let ext = |v: &[f64]| {
        let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
        (hi - lo).max(1e-300)
    };
    let (sx, sy) = (ext(x), ext(xd));
    let stride = (x.len() / 1500).max(1);
    let pts: Vec<(f64, f64)> = x
        .iter()
        .zip(xd)
        .step_by(stride)
        .map(|(a, b)| (a / sx, b / sy))
        .collect();
    if pts.is_empty() {
        return f64::NAN;
    }
    // The curve as segments, so that the sampling does not count as asymmetry.
    let seg_dist = |p: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 {
            (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
    };
    let sum: f64 = pts
        .iter()
        .map(|&(a, b)| {
            let m = (a, -b);
            (0..pts.len())
                .map(|i| seg_dist(m, pts[i], pts[(i + 1) % pts.len()]))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    sum / pts.len() as f64
}

/// The study's answer at one parameter point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LobesResult {
    pub v: f64,
    pub mu: f64,
    pub beta: f64,
    pub gamma: f64,
    pub lobes: Option<usize>,
    pub symmetric: Option<bool>,
    pub asymmetry: Option<f64>,
    pub small_loops: Option<usize>,
    /// The paper's claim, floor(gamma) lobes.
    pub floor_gamma: u64,
    /// "period-k" or "not periodic".
    pub period: String,
    pub threshold: f64,
    pub note: String,
    /// The counted period of (x2, x2').
    #[serde(skip)]
    pub portrait: Vec<(f64, f64)>,
    #[serde(skip)]
    pub body: Vec<(f64, f64)>,
}

impl LobesResult {
    /// The row of a point without an answer: the parameters, the
    /// threshold asked for and why.
    pub fn unanswered(p: &Params, threshold: f64, why: String) -> Self {
        Self {
            v: p.v,
            mu: p.mu,
            beta: p.beta(),
            gamma: p.gamma(),
            lobes: None,
            symmetric: None,
            asymmetry: None,
            small_loops: None,
            floor_gamma: p.gamma().floor().max(0.0) as u64,
            period: String::new(),
            threshold,
            note: why,
            portrait: vec![],
            body: vec![],
        }
    }
}

/// The lobes study at `p`, from the machine's start, with the impacts of
/// `o.run` if any.
pub fn lobes(p: &Params, o: &LobeOptions) -> Result<LobesResult, AnalysisError> {
    if !(o.threshold > 0.0 && o.threshold < 1.0) {
        return Err(AnalysisError::Setting {
            name: "threshold",
            why: "must lie in (0, 1)".into(),
        });
    }
    let trace = record_from_start(p, &o.run)?;
    let mut r = LobesResult::unanswered(p, o.threshold, String::new());
    let secs = &trace.sections;
    let size = trace
        .x
        .iter()
        .map(|x| x[0])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let pts: Vec<[f64; 3]> = secs
        .iter()
        .map(|(_, x)| [x[0], x[2], x[3] / p.omega1()])
        .collect();
    let per = periodicity(&pts, 1e-3 * (size.1 - size.0).max(1e-9), 16);
    let times: Vec<f64> = secs.iter().map(|(t, _)| *t).collect();
    r.period = match per {
        // Named as the spectrum study names it (stick-slip cycles, or one
        // impacting orbit however many crossings its blows add).
        Periodicity::Period(k) => motion_period(&times, k, &trace.stick_times, &trace.impact_times)
            .map_or_else(|| per.to_string(), |m| format!("period-{}", m.cycles)),
        Periodicity::NotPeriodic => per.to_string(),
    };
    let k = match per {
        Periodicity::Period(k) => k,
        Periodicity::NotPeriodic => {
            r.note = "not periodic: lobes counted over one cycle of the body".into();
            1
        }
    };
    // The last 2 k returns: one period counted, one to close the last turn.
    if secs.len() < 2 * k + 1 {
        r.note = "no oscillation at steady state (too few section crossings)".into();
        return Ok(r);
    }
    let (t_a, t_b, t_c) = (
        secs[secs.len() - 1 - 2 * k].0,
        secs[secs.len() - 1 - k].0,
        secs[secs.len() - 1].0,
    );
    let window = |t0: f64, t1: f64| -> Vec<usize> {
        (0..trace.t.len())
            .filter(|&i| trace.t[i] >= t0 && trace.t[i] < t1)
            .collect()
    };
    let idx = window(t_a, t_c);
    let per_period = window(t_a, t_b).len();
    let x: Vec<f64> = idx.iter().map(|&i| trace.x[i][2]).collect();
    let xd: Vec<f64> = idx.iter().map(|&i| trace.x[i][3]).collect();
    let c = count_lobes(&x, &xd, per_period, o.threshold, o.symmetry_tol);
    r.lobes = Some(c.lobes);
    r.symmetric = Some(c.symmetric);
    r.asymmetry = Some(c.asymmetry);
    r.small_loops = Some(c.small_loops);
    r.portrait = x[..per_period]
        .iter()
        .zip(&xd[..per_period])
        .map(|(a, b)| (*a, *b))
        .collect();
    r.body = idx[..per_period]
        .iter()
        .map(|&i| (trace.x[i][0], trace.x[i][1]))
        .collect();
    Ok(r)
}
