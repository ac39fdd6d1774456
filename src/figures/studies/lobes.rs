//! Figs. 15 and 16 (the lobes of the striker's portrait) and the lobe sweep.

use std::path::Path;

use super::super::error::FigureError;
use super::super::panels::{draw_panels, Series, Style, Subplot, BLUE_, GREY_, RED_};
use crate::analysis::studies::lobes::LobesResult;

/// Figs. 15, 16: the body's and the striker's portraits over the counted period.
pub fn draw(path: &Path, r: &LobesResult) -> Result<(), FigureError> {
    let mm = |v: &[(f64, f64)]| v.iter().map(|q| (q.0 * 1e3, q.1)).collect::<Vec<_>>();
    let verdict = match (r.lobes, r.symmetric) {
        (Some(l), Some(s)) => format!(
            "{l} lobes ({}), floor(gamma) = {}",
            if s { "symmetric" } else { "not symmetric" },
            r.floor_gamma
        ),
        _ => r.note.clone(),
    };
    let panels = [
        Subplot {
            title: "(a) body".into(),
            x: "x1 (mm)".into(),
            y: "x1' (m/s)".into(),
            series: vec![Series::line("", mm(&r.body), BLUE_, 1)],
            ..Subplot::default()
        },
        Subplot {
            title: format!("(b) striker: {verdict}"),
            x: "x2 (mm)".into(),
            y: "x2' (m/s)".into(),
            series: vec![Series::line("", mm(&r.portrait), RED_, 1)],
            ..Subplot::default()
        },
    ];
    let title = format!(
        "Phase portraits ({}): beta = {:.2}, gamma = {:.2}, v = {} m/s, mu = {}",
        r.period, r.beta, r.gamma, r.v, r.mu
    );
    draw_panels(path, &title, &panels, 2, (1400, 620))
}

/// Lobes and floor(gamma) against the swept parameter.
pub fn draw_sweep(
    path: &Path,
    axis: &str,
    xs: &[f64],
    results: &[LobesResult],
) -> Result<(), FigureError> {
    let sym: Vec<(f64, f64)> = xs
        .iter()
        .zip(results)
        .filter_map(|(x, r)| match (r.lobes, r.symmetric) {
            (Some(l), Some(true)) => Some((*x, l as f64)),
            _ => None,
        })
        .collect();
    let asym: Vec<(f64, f64)> = xs
        .iter()
        .zip(results)
        .filter_map(|(x, r)| match (r.lobes, r.symmetric) {
            (Some(l), Some(false)) => Some((*x, l as f64)),
            _ => None,
        })
        .collect();
    let floor: Vec<(f64, f64)> = xs
        .iter()
        .zip(results)
        .map(|(x, r)| (*x, r.floor_gamma as f64))
        .collect();
    let panel = Subplot {
        title: format!(
            "lobes per period (threshold {})",
            results.first().map_or(0.2, |r| r.threshold)
        ),
        x: axis.into(),
        y: "lobes".into(),
        series: vec![
            Series::line("paper: floor(gamma)", floor, GREY_, 2).styled(Style::Dashed),
            Series::line("symmetric", sym, BLUE_, 2).styled(Style::Markers),
            Series::line("not symmetric", asym, RED_, 2).styled(Style::Markers),
        ],
        ..Subplot::default()
    };
    let r0 = results.first();
    let title = format!(
        "Striker lobes against {axis}{}",
        r0.map_or(String::new(), |r| format!(
            ": v = {} m/s, mu = {}, beta = {:.2} where fixed",
            r.v, r.mu, r.beta
        ))
    );
    draw_panels(path, &title, &[panel], 1, (1000, 600))
}
