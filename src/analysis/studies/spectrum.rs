//! Period doubling and spectrum (Fig. 14): the amplitude spectrum of the
//! steady body velocity x1' (Hann window, stated resolution), its peaks,
//! the period of the motion from the Poincare section x1' = 0 rising, and a
//! continuation of the period-1 cycle in mu or v that reports where a
//! Floquet multiplier of the return map passes through -1.

use serde::Serialize;

use crate::model::{Params, State};

use super::super::{
    attractor_orbit_for, continue_cycles, AnalysisError, AnalysisOptions, BranchPoint,
    ContinuationParam, SpecialPoint,
};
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
    /// "period-k" or "not periodic".
    pub period: String,
    /// k for period-k; None when not periodic.
    pub period_count: Option<usize>,
    /// Distinct section points among those recorded.
    pub distinct_section_points: usize,
    pub section_points: usize,
    pub note: String,
    #[serde(skip)]
    pub spectrum: Vec<(f64, f64)>,
    #[serde(skip)]
    pub trace: Trace,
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

/// The spectrum study at `p`, from the machine's start.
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
        period: per.to_string(),
        period_count: match per {
            Periodicity::Period(k) => Some(k),
            Periodicity::NotPeriodic => None,
        },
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

/// A continuation of the attracting period-1 cycle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DoublingScan {
    pub param: ContinuationParam,
    pub branch: Vec<BranchSummary>,
    /// Parameter intervals [a, b] in which a multiplier passed through -1.
    pub period_doublings: Vec<[f64; 2]>,
    /// The same for +1 (folds) and segment changes (sliding bifurcations).
    pub folds: Vec<[f64; 2]>,
    pub sliding: Vec<[f64; 2]>,
}

/// One point of the branch, compactly.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchSummary {
    pub lambda: f64,
    pub period: f64,
    /// The most negative real multiplier (None if none is real and negative).
    pub most_negative_multiplier: Option<f64>,
    pub largest_modulus: f64,
    pub segments: Vec<String>,
}

fn summary(b: &BranchPoint) -> BranchSummary {
    BranchSummary {
        lambda: b.lambda,
        period: b.period,
        most_negative_multiplier: b
            .map_multipliers
            .iter()
            .filter(|m| m[1].abs() < 1e-9 && m[0] < 0.0)
            .map(|m| m[0])
            .fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.min(v)))),
        largest_modulus: b
            .map_multipliers
            .iter()
            .map(|m| m[0].hypot(m[1]))
            .fold(0.0, f64::max),
        segments: b.segments.clone(),
    }
}

/// Continues the attracting cycle at `p` in `param` for `steps` steps in
/// direction `dir` and reports its bifurcations (the existing detector of
/// [`continue_cycles`]).
pub fn doubling_scan(
    p: &Params,
    param: ContinuationParam,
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
    let (branch, special) = continue_cycles(p, param, orbit.x0, orbit.period, dir, steps, opts)?;
    let interval = |k: usize| [branch[k - 1].lambda, branch[k].lambda];
    let mut scan = DoublingScan {
        param,
        branch: branch.iter().map(summary).collect(),
        period_doublings: vec![],
        folds: vec![],
        sliding: vec![],
    };
    for s in special {
        match s {
            SpecialPoint::PeriodDoubling { index } => scan.period_doublings.push(interval(index)),
            SpecialPoint::Fold { index } => scan.folds.push(interval(index)),
            SpecialPoint::Sliding { index, .. } => scan.sliding.push(interval(index)),
        }
    }
    Ok(scan)
}

/// Fig. 14: (a, b) the time-contained diagram (x1, x1', t) from two sides,
/// (c) the striker's portrait, (d) the spectrum of x1' with its trace.
pub fn draw(path: &std::path::Path, r: &SpectrumResult, span: f64) -> Result<(), AnalysisError> {
    use super::plots::{draw_grid, Curve3, Panel, Plot, Series, Style, BLUE_, RED_};
    let tr = &r.trace;
    let t0 = tr.t.first().copied().unwrap_or(0.0);
    let idx: Vec<usize> = (0..tr.t.len()).filter(|&i| tr.t[i] - t0 <= span).collect();
    let c3 = |yaw: f64, title: &str| Curve3 {
        title: title.into(),
        axes: ["x1 (mm)".into(), "x1' (m/s)".into(), "t (s)".into()],
        points: idx
            .iter()
            .map(|&i| (tr.x[i][0] * 1e3, tr.x[i][1], tr.t[i]))
            .collect(),
        overlay: vec![],
        yaw,
        pitch: 0.35,
    };
    let striker = Panel {
        title: format!("(c) striker: {}", r.period),
        x: "x2 (mm)".into(),
        y: "x2' (m/s)".into(),
        series: vec![Series::line(
            "",
            idx.iter()
                .map(|&i| (tr.x[i][2] * 1e3, tr.x[i][3]))
                .collect(),
            BLUE_,
            1,
        )],
        ..Panel::default()
    };
    let fmax = r.peaks.iter().map(|p| p.freq_hz).fold(10.0, f64::max) * 1.5;
    let peaks_text: Vec<String> = r
        .peaks
        .iter()
        .take(3)
        .map(|p| format!("{:.2} Hz", p.freq_hz))
        .collect();
    let spec = Panel {
        title: format!(
            "(d) spectrum of x1' (resolution {:.3} Hz): {}",
            r.resolution_hz,
            peaks_text.join(", ")
        ),
        x: "frequency (Hz)".into(),
        y: "amplitude (m/s)".into(),
        series: vec![
            Series::line(
                "",
                r.spectrum.iter().cloned().filter(|q| q.0 <= fmax).collect(),
                BLUE_,
                1,
            ),
            Series::line(
                "peaks",
                r.peaks.iter().map(|p| (p.freq_hz, p.amplitude)).collect(),
                RED_,
                1,
            )
            .styled(Style::Markers),
        ],
        x_range: Some((0.0, fmax)),
        ..Panel::default()
    };
    let vel = Panel {
        title: "(d) body velocity".into(),
        x: "t (s)".into(),
        y: "x1' (m/s)".into(),
        series: vec![Series::line(
            "",
            idx.iter().map(|&i| (tr.t[i], tr.x[i][1])).collect(),
            BLUE_,
            1,
        )],
        ..Panel::default()
    };
    let title = format!(
        "Period and spectrum (Fig. 14): beta = {:.2}, gamma = {:.2}, v = {} m/s, mu = {}",
        r.beta, r.gamma, r.v, r.mu
    );
    draw_grid(
        path,
        &title,
        &[
            Plot::D3(c3(0.6, "(a) time-contained phase diagram of the body")),
            Plot::D3(c3(-0.6, "(b) the same, turned")),
            Plot::D2(striker),
            Plot::D2(spec),
            Plot::D2(vel),
        ],
        2,
        (1400, 1500),
    )
}
