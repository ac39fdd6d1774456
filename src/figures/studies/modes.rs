//! Figs. 12 and 13 (in-phase and anti-phase motion), the mode map over
//! (beta, gamma) and the mode sweep.

use std::path::Path;

use plotters::style::RGBColor;

use super::super::error::FigureError;
use super::super::palette::{self, rgb};
use super::super::panels::{draw_cells, draw_panels, Series, Style, Subplot, BLUE_, RED_};
use crate::analysis::studies::modes::{ModeKind, ModesResult};

/// Figs. 12, 13: x1 (thick) and x2 (thin) against time over `span` seconds.
pub fn draw_motion(path: &Path, r: &ModesResult, span: f64) -> Result<(), FigureError> {
    let t0 = r.trace.t.first().copied().unwrap_or(0.0);
    let keep = |i: usize| r.trace.t[i] - t0 <= span;
    let pts = |c: usize| -> Vec<(f64, f64)> {
        (0..r.trace.t.len())
            .filter(|&i| keep(i))
            .map(|i| (r.trace.t[i], r.trace.x[i][c] * 1e3))
            .collect()
    };
    let verdict = match (r.mode, r.phase_lag_deg, r.amplitude_ratio) {
        (Some(m), Some(l), Some(a)) => format!("{}: lag {l:.0} deg, ratio {a:.2}", m.as_str()),
        _ => r.note.clone(),
    };
    let panel = Subplot {
        title: verdict,
        x: "t (s)".into(),
        y: "displacement (mm)".into(),
        series: vec![
            Series::line("x1 body", pts(0), BLUE_, 3),
            Series::line("x2 striker", pts(2), RED_, 1),
        ],
        ..Subplot::default()
    };
    let title = format!(
        "Body and striker: beta = {:.2}, gamma = {:.2}, v = {} m/s, mu = {}",
        r.beta, r.gamma, r.v, r.mu
    );
    draw_panels(path, &title, &[panel], 1, (1000, 500))
}

/// The colour of a mode in maps (the palette's).
fn mode_color(m: Option<ModeKind>) -> RGBColor {
    rgb(palette::mode(m))
}

/// A (beta, gamma) mode map: one cell per result.
pub fn draw_map(path: &Path, results: &[ModesResult]) -> Result<(), FigureError> {
    let cells: Vec<_> = results
        .iter()
        .map(|r| (r.beta, r.gamma, mode_color(r.mode)))
        .collect();
    let r0 = results.first();
    let title = format!(
        "Response mode over (beta, gamma){}",
        r0.map_or(String::new(), |r| format!(
            ": v = {} m/s, mu = {}",
            r.v, r.mu
        ))
    );
    draw_cells(
        path,
        &title,
        ("mass ratio beta", "frequency ratio gamma"),
        &cells,
        &[
            ("in-phase", mode_color(Some(ModeKind::InPhase))),
            ("anti-phase", mode_color(Some(ModeKind::AntiPhase))),
            ("mixed", mode_color(Some(ModeKind::Mixed))),
            ("no oscillation", mode_color(None)),
        ],
    )
}

/// A one-parameter sweep: phase lag and amplitude ratio against `axis`.
pub fn draw_sweep(
    path: &Path,
    axis: &str,
    xs: &[f64],
    results: &[ModesResult],
) -> Result<(), FigureError> {
    let pts = |f: &dyn Fn(&ModesResult) -> Option<f64>| -> Vec<(f64, f64)> {
        xs.iter()
            .zip(results)
            .filter_map(|(x, r)| f(r).map(|y| (*x, y)))
            .collect()
    };
    let lag = pts(&|r| r.phase_lag_deg);
    let ratio = pts(&|r| r.amplitude_ratio);
    let panels = [
        Subplot {
            title: "phase lag of x2 behind x1 (0: in phase, +-180: anti-phase)".into(),
            x: axis.into(),
            y: "lag (deg)".into(),
            series: vec![
                Series::line("", lag.clone(), BLUE_, 1),
                Series::line("", lag, BLUE_, 1).styled(Style::Markers),
            ],
            y_range: Some((-190.0, 190.0)),
            ..Subplot::default()
        },
        Subplot {
            title: "amplitude ratio |X2| / |X1| at the fundamental".into(),
            x: axis.into(),
            y: "ratio".into(),
            series: vec![
                Series::line("", ratio.clone(), RED_, 1),
                Series::line("", ratio, RED_, 1).styled(Style::Markers),
            ],
            ..Subplot::default()
        },
    ];
    let r0 = results.first();
    let title = format!(
        "Response mode against {axis}{}",
        r0.map_or(String::new(), |r| format!(
            ": v = {} m/s, mu = {}, beta = {:.2}, gamma = {:.2} where fixed",
            r.v, r.mu, r.beta, r.gamma
        ))
    );
    draw_panels(path, &title, &panels, 1, (1000, 800))
}
