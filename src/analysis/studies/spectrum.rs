//! Period doubling and spectrum (Fig. 14): the amplitude spectrum of the
//! steady body velocity x1' (Hann window, stated resolution), its peaks,
//! the period of the motion from the Poincare section x1' = 0 rising (in
//! section returns, seconds and stick-slip cycles), and a continuation of
//! the period-1 cycle in mu, v or gamma (the one driver) that reports
//! where a Floquet multiplier of the return map passes through -1.

use serde::Serialize;

use crate::model::{Mode, ParamName, Params, State};

use super::super::continuation::{BranchEnd, BranchPoint, SpecialKind, SpecialPoint};
use super::super::orbits::continue_cycle;
use super::super::{attractor_orbit_for, AnalysisError, AnalysisOptions};
use super::poincare::{periodicity, Periodicity};
use super::signal::{spectrum as amplitude_spectrum, Peak, Spectrum};
use super::steady::{record_from_start, RunSpec, Trace};

/// Settings of the spectrum study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectrumOptions {
    pub run: RunSpec,
    /// Peaks reported (strongest first).
    pub max_peaks: usize,
    /// Peaks weaker than this fraction of the strongest are left out.
    pub min_rel: f64,
    /// Section points closer than this fraction of the orbit's size count
    /// as the same point.
    pub section_tol: f64,
    /// Largest period looked for.
    pub max_period: usize,
}

impl Default for SpectrumOptions {
    fn default() -> Self {
        Self {
            run: RunSpec {
                window: 20.0,
                ..RunSpec::default()
            },
            max_peaks: 8,
            min_rel: 0.05,
            section_tol: 1e-3,
            max_period: 16,
        }
    }
}

/// The study's answer at one parameter point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectrumResult {
    pub v: f64,
    pub mu: f64,
    pub beta: f64,
    pub gamma: f64,
    /// Bin spacing of the spectrum, 1 / window (Hz).
    pub resolution_hz: f64,
    pub window: &'static str,
    pub peaks: Vec<Peak>,
    /// "period-k" (k cycles of the body, see [`motion_period`]) or "not periodic".
    pub period: String,
    /// k for period-k; None when not periodic.
    pub period_count: Option<usize>,
    /// The period in seconds and in section returns (None when not periodic).
    pub period_s: Option<f64>,
    pub section_returns: Option<usize>,
    /// Impacts per period (None: not periodic, or no impacts asked for).
    pub impacts_per_period: Option<usize>,
    /// Impacts per second (None: no impacts asked for): impacts per period
    /// over the period where the motion is periodic, else the count over
    /// the window (see [`impact_rate`]).
    pub impacts_per_second: Option<f64>,
    /// Distinct section points among those recorded.
    pub distinct_section_points: usize,
    pub section_points: usize,
    pub note: String,
    #[serde(skip)]
    pub spectrum: Vec<(f64, f64)>,
    #[serde(skip)]
    pub trace: Trace,
}

impl SpectrumResult {
    /// The row of a point without an answer: only the parameters and why.
    pub fn unanswered(p: &Params, why: String) -> Self {
        Self {
            v: p.v,
            mu: p.mu,
            beta: p.beta(),
            gamma: p.gamma(),
            resolution_hz: 0.0,
            window: "hann",
            peaks: vec![],
            period: String::new(),
            period_count: None,
            period_s: None,
            section_returns: None,
            impacts_per_period: None,
            impacts_per_second: None,
            distinct_section_points: 0,
            section_points: 0,
            note: why,
            spectrum: vec![],
            trace: Trace::default(),
        }
    }
}

/// Section points scaled to metres: (x1, x2, x2' / omega1).
fn scaled(p: &Params, x: &State) -> [f64; 3] {
    [x[0], x[2], x[3] / p.omega1()]
}

/// Greedy count of points more than `tol` apart (max norm).
pub fn distinct<const D: usize>(points: &[[f64; D]], tol: f64) -> usize {
    let mut reps: Vec<[f64; D]> = Vec::new();
    for q in points {
        if !reps
            .iter()
            .any(|r| (0..D).all(|d| (r[d] - q[d]).abs() <= tol))
        {
            reps.push(*q);
        }
    }
    reps.len()
}

/// The period of a periodic motion, three ways.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotionPeriod {
    /// Section returns per period (what the Poincare points repeat after).
    pub returns: usize,
    /// The period (s): the mean over the whole periods recorded.
    pub seconds: f64,
    /// Cycles of the body per period: stick-slip cycles (stick events);
    /// for a motion that never sticks, section returns, or 1 when it
    /// impacts (an impacting orbit is period-1 with some impacts per
    /// period, as the classifier names it).
    pub cycles: usize,
    /// Impacts per period (0 without impacts).
    pub impacts: usize,
}

/// The period of a motion whose section points repeat every `returns`
/// crossings (at `section_times`), counted in seconds and in cycles of the
/// body. Why cycles: a period-doubled stick-slip orbit may cross the section
/// x1' = 0 rising only once per period, its second stick-slip cycle staying
/// below x1' = 0 (beta 0.4, gamma 1.2, v 0.45, mu 1.05 does), so counting
/// returns alone calls it period-1; counting its two stick events per
/// period calls it period-2, as the doubling from the parent cycle is.
/// Why not returns with impacts: a blow can reverse the body, adding
/// crossings of x1' = 0 within one period (three per period at the
/// impact-regime scene, whose orbit has one impact per period).
/// None when fewer than `returns + 1` crossings were recorded.
pub fn motion_period(
    section_times: &[f64],
    returns: usize,
    stick_times: &[f64],
    impact_times: &[f64],
) -> Option<MotionPeriod> {
    let n = section_times.len();
    if returns == 0 || n < returns + 1 {
        return None;
    }
    let whole = (n - 1) / returns;
    let (t0, t1) = (section_times[n - 1 - whole * returns], section_times[n - 1]);
    let seconds = (t1 - t0) / whole as f64;
    let within = |times: &[f64]| times.iter().filter(|&&t| t >= t0 && t < t1).count();
    let per_period = |n: usize| (n as f64 / whole as f64).round() as usize;
    let (sticks, impacts) = (within(stick_times), within(impact_times));
    let cycles = match (sticks, impacts) {
        (0, 0) => returns,
        (0, _) => 1,
        _ => per_period(sticks).max(1),
    };
    Some(MotionPeriod {
        returns,
        seconds,
        cycles,
        impacts: per_period(impacts),
    })
}

/// Impacts per second: k / T of a periodic motion (k impacts per period
/// T), else `count` impacts over the `window`. Why not the count alone: a
/// window holds a whole number of impacts but not of periods, so it is off
/// by up to one impact per window (33 in 20 s, 1.65 /s, beside a period of
/// 0.62415 s with one impact, 1.602 /s).
pub fn impact_rate(motion: Option<&MotionPeriod>, count: usize, window: f64) -> f64 {
    match motion {
        Some(m) if m.seconds > 0.0 => m.impacts as f64 / m.seconds,
        _ => count as f64 / window,
    }
}

/// The spectrum study at `p`, from the machine's start, with the impacts
/// of `o.run` if any.
pub fn spectrum(p: &Params, o: &SpectrumOptions) -> Result<SpectrumResult, AnalysisError> {
    let trace = record_from_start(p, &o.run)?;
    let v = trace.component(1);
    let s: Spectrum = amplitude_spectrum(&v, o.run.dt);
    let peaks = s.peaks(o.max_peaks, o.min_rel);
    let pts: Vec<[f64; 3]> = trace.sections.iter().map(|(_, x)| scaled(p, x)).collect();
    let size = trace
        .x
        .iter()
        .map(|x| x[0])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let tol = o.section_tol * (size.1 - size.0).max(1e-9);
    let per = periodicity(&pts, tol, o.max_period);
    let section_times: Vec<f64> = trace.sections.iter().map(|(t, _)| *t).collect();
    let motion = match per {
        Periodicity::Period(k) => {
            motion_period(&section_times, k, &trace.stick_times, &trace.impact_times)
        }
        Periodicity::NotPeriodic => None,
    };
    let mut note = String::new();
    let amp = v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    if amp < 1e-6 {
        note = "no oscillation at steady state (equilibrium)".into();
    } else if pts.len() < 3 {
        note = "too few section crossings in the window".into();
    }
    Ok(SpectrumResult {
        v: p.v,
        mu: p.mu,
        beta: p.beta(),
        gamma: p.gamma(),
        resolution_hz: s.resolution_hz,
        window: "hann",
        peaks,
        period: motion.map_or_else(|| per.to_string(), |m| format!("period-{}", m.cycles)),
        period_count: motion.map(|m| m.cycles),
        period_s: motion.map(|m| m.seconds),
        section_returns: motion.map(|m| m.returns),
        impacts_per_period: motion.filter(|_| o.run.impact.is_some()).map(|m| m.impacts),
        impacts_per_second: o
            .run
            .impact
            .map(|_| impact_rate(motion.as_ref(), trace.impact_times.len(), o.run.window)),
        distinct_section_points: distinct(&pts, tol),
        section_points: pts.len(),
        note,
        spectrum: s
            .amplitude
            .iter()
            .enumerate()
            .map(|(k, a)| (k as f64 * s.resolution_hz, *a))
            .collect(),
        trace,
    })
}

/// A continuation of the attracting period-1 cycle: a view of the one
/// branch the driver gives, its special points bisected.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DoublingScan {
    pub param: ParamName,
    pub branch: Vec<BranchSummary>,
    /// Parameter intervals [a, b] of the branch points between which a
    /// multiplier passed through -1.
    pub period_doublings: Vec<[f64; 2]>,
    /// The same for +1 (folds) and segment changes (sliding bifurcations).
    pub folds: Vec<[f64; 2]>,
    pub sliding: Vec<[f64; 2]>,
    /// The special points located on the branch (bisected, as on every
    /// branch).
    pub specials: Vec<SpecialPoint>,
    /// Where and why the branch ended before the steps asked for (None:
    /// it took them all).
    pub stopped: Option<ScanStop>,
}

/// Where a continuation ended early, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScanStop {
    /// The parameter at the branch's last point.
    pub last: f64,
    /// The parameter value beyond it where the branch ended, where known.
    pub at: Option<f64>,
    pub why: String,
}

/// One point of the branch, compactly.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchSummary {
    pub lambda: f64,
    pub period: f64,
    /// The most negative real multiplier (None if none is real and negative).
    pub most_negative_multiplier: Option<f64>,
    pub largest_modulus: f64,
    pub segments: Vec<Mode>,
    /// What was crossed between the previous point and this one:
    /// "period-doubling", "fold", "neimark-sacker" or "sliding" (None:
    /// nothing).
    pub crossed: Option<&'static str>,
}

fn summary(b: &BranchPoint) -> BranchSummary {
    BranchSummary {
        lambda: b.value,
        period: b.period,
        most_negative_multiplier: b
            .multipliers
            .iter()
            .filter(|m| m.im.abs() < 1e-9 && m.re < 0.0)
            .map(|m| m.re)
            .fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.min(v)))),
        largest_modulus: b.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max),
        segments: b.segments.clone(),
        crossed: None,
    }
}

/// Why the scan's one leg ended, None where it took all its steps.
fn stop_of(end: &BranchEnd, last: f64, param: &str) -> Option<ScanStop> {
    match end {
        BranchEnd::Budget { .. } => None,
        BranchEnd::Vanished { why, .. } => Some(ScanStop {
            last,
            at: None,
            why: why.clone(),
        }),
        e => Some(ScanStop {
            last,
            at: Some(e.value()),
            why: e.describe(param, None),
        }),
    }
}

/// Continues the attracting cycle at `p` in `param` for `steps` steps in
/// direction `dir` with the one driver and reports its bifurcations, and
/// where and why the branch ended early.
pub fn doubling_scan(
    p: &Params,
    param: ParamName,
    dir: f64,
    steps: usize,
    opts: &AnalysisOptions,
) -> Result<DoublingScan, AnalysisError> {
    if !(1..=2000).contains(&steps) {
        return Err(AnalysisError::Setting {
            name: "steps",
            why: "must lie in 1..=2000".into(),
        });
    }
    let orbit = attractor_orbit_for(p, opts)?;
    let found = continue_cycle(p, param, (orbit.x0, orbit.period), dir, steps, opts)?;
    let points = &found.points;
    let interval = |(a, b): (usize, usize)| [points[a].value, points[b].value];
    let mut scan = DoublingScan {
        param,
        branch: points.iter().map(summary).collect(),
        period_doublings: vec![],
        folds: vec![],
        sliding: vec![],
        specials: found.specials.clone(),
        stopped: match (found.ends.first(), points.last()) {
            (Some(e), Some(last)) => stop_of(e, last.value, param.name()),
            _ => None,
        },
    };
    let mut crossed: Vec<(usize, &'static str)> = Vec::new();
    for s in &found.specials {
        let name = match s.kind {
            SpecialKind::PeriodDoubling => {
                scan.period_doublings.push(interval(s.between));
                "period-doubling"
            }
            SpecialKind::Fold => {
                scan.folds.push(interval(s.between));
                "fold"
            }
            SpecialKind::NeimarkSacker => "neimark-sacker",
            SpecialKind::StickOnset | SpecialKind::Grazing => continue,
        };
        crossed.push((s.between.1, name));
    }
    for k in 1..points.len() {
        if points[k - 1].segments != points[k].segments {
            scan.sliding.push(interval((k - 1, k)));
            crossed.push((k, "sliding"));
        }
    }
    // A doubling and another change at the same step: the doubling shows.
    for (k, name) in crossed {
        let row = &mut scan.branch[k];
        if row.crossed.is_none() || name == "period-doubling" {
            row.crossed = Some(name);
        }
    }
    Ok(scan)
}
