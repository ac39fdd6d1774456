//! Fig. 14 (period and spectrum) and the continuation scan for period
//! doublings.

use std::path::Path;

use crate::model::Params;

use super::super::error::FigureError;
use super::super::panels::{
    draw_grid, draw_panels, Curve3, Plot, Series, Style, Subplot, BLUE_, GREY_, RED_,
};
use crate::analysis::studies::spectrum::{DoublingScan, SpectrumResult};
use crate::analysis::SpecialKind;

/// The continuation's figure: the most negative real multiplier of the
/// return map against the parameter (a doubling where it passes -1,
/// marked) and the period of the cycle.
pub fn draw_scan(path: &Path, p: &Params, scan: &DoublingScan) -> Result<(), FigureError> {
    let name = scan.param.label();
    let lam: Vec<f64> = scan.branch.iter().map(|b| b.lambda).collect();
    let (lo, hi) = lam
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let neg: Vec<(f64, f64)> = scan
        .branch
        .iter()
        .filter_map(|b| b.most_negative_multiplier.map(|m| (b.lambda, m)))
        .collect();
    let doublings: Vec<f64> = scan
        .specials
        .iter()
        .filter(|s| s.kind == SpecialKind::PeriodDoubling)
        .map(|s| s.value)
        .collect();
    let marks: Vec<(f64, f64)> = doublings.iter().map(|&v| (v, -1.0)).collect();
    let multipliers = Subplot {
        title: format!(
            "most negative real multiplier; period doublings: {}",
            if marks.is_empty() {
                "none".to_string()
            } else {
                doublings
                    .iter()
                    .map(|v| format!("{v:.4}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        ),
        x: name.clone(),
        y: "multiplier".into(),
        series: vec![
            Series::line("-1", vec![(lo, -1.0), (hi, -1.0)], GREY_, 1),
            Series::line("multiplier", neg, BLUE_, 2),
            Series::line("period doubling", marks, RED_, 1).styled(Style::Markers),
        ],
        ..Subplot::default()
    };
    let period = Subplot {
        title: "period of the continued cycle".into(),
        x: name.clone(),
        y: "period (s)".into(),
        series: vec![Series::line(
            "",
            scan.branch.iter().map(|b| (b.lambda, b.period)).collect(),
            BLUE_,
            2,
        )],
        ..Subplot::default()
    };
    let title = format!(
        "Continuation in {name}: beta = {:.2}, gamma = {:.2}, v = {} m/s, mu = {}",
        p.beta(),
        p.gamma(),
        p.v,
        p.mu
    );
    draw_panels(path, &title, &[multipliers, period], 1, (900, 900))
}

/// Fig. 14: (a, b) the time-contained diagram (x1, x1', t) from two sides,
/// (c) the striker's portrait, (d) the spectrum of x1' with its trace.
pub fn draw(path: &Path, r: &SpectrumResult, span: f64) -> Result<(), FigureError> {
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
    let striker = Subplot {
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
        ..Subplot::default()
    };
    let fmax = r.peaks.iter().map(|p| p.freq_hz).fold(10.0, f64::max) * 1.5;
    let peaks_text: Vec<String> = r
        .peaks
        .iter()
        .take(3)
        .map(|p| format!("{:.2} Hz", p.freq_hz))
        .collect();
    let spec = Subplot {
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
        ..Subplot::default()
    };
    let vel = Subplot {
        title: "(d) body velocity".into(),
        x: "t (s)".into(),
        y: "x1' (m/s)".into(),
        series: vec![Series::line(
            "",
            idx.iter().map(|&i| (tr.t[i], tr.x[i][1])).collect(),
            BLUE_,
            1,
        )],
        ..Subplot::default()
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
