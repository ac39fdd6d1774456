//! Lobes of the striker's phase portrait (Figs. 15, 16).
//!
//! Definition. Over one period of the steady motion (k returns to the
//! section x1' = 0 rising for a period-k motion; one return when the
//! motion is not periodic, said in the note), each maximum of x2 (x2'
//! crossing zero downwards) closes one clockwise turn of the portrait
//! (x2, x2'); a loop of the portrait must cross the abscissa (while
//! x2' > 0 the curve is a graph over x2). A turn is a lobe when x2' swings
//! from above +h to below -h, h = `threshold` times the largest |x2'| of
//! the period; the turns whose x2' barely changes sign are the small
//! loops near the abscissa that the paper leaves out.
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
    /// Smallest lobe, as a fraction of the largest turn's x2' extent.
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
    /// Turns left out as small loops.
    pub small_loops: usize,
    pub symmetric: bool,
    /// The mirror distance of the definition.
    pub asymmetry: f64,
}

/// Counts the lobes of a closed curve sampled over one period, `x` and
/// `xd` at `per_period` samples over [0, T) (further samples are ignored),
/// the samples taken as cyclic.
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
    let xd = &xd[..n];
    let h = threshold * xd.iter().map(|v| v.abs()).fold(0.0, f64::max);
    // Every sign change of x2' from + to -, however small.
    let raw = (0..n)
        .filter(|&i| xd[(i + n - 1) % n] > 0.0 && xd[i] <= 0.0)
        .count();
    // Swings from above +h to below -h (a Schmitt trigger, cyclic: its
    // state at the start is the last one the period leaves it in).
    let mut high = xd.iter().rev().find(|v| v.abs() > h).map(|v| *v > 0.0);
    let mut lobes = 0;
    if h > 0.0 {
        for &v in xd {
            if v > h {
                high = Some(true);
            } else if v < -h {
                if high == Some(true) {
                    lobes += 1;
                }
                high = Some(false);
            }
        }
    }
    let asymmetry = mirror_distance(&x[..n], xd);
    LobeCount {
        lobes,
        small_loops: raw.saturating_sub(lobes),
        symmetric: asymmetry < symmetry_tol,
        asymmetry,
    }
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
