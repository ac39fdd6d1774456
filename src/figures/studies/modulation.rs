//! Fig. 17: the amplitude modulation.

use std::path::Path;

use super::super::error::FigureError;
use super::super::panels::{draw_grid, Curve3, Plot, Series, Subplot, BLUE_, RED_};
use crate::analysis::studies::modulation::ModulationResult;

/// Fig. 17: the time-contained diagram (x1, x1', t) and x1 with its envelope.
pub fn draw(path: &Path, r: &ModulationResult, span: f64) -> Result<(), FigureError> {
    let tr = &r.trace;
    let t0 = tr.t.first().copied().unwrap_or(0.0);
    let in_span = |t: f64| t - t0 <= span;
    let idx: Vec<usize> = (0..tr.t.len()).filter(|&i| in_span(tr.t[i])).collect();
    let env: Vec<(f64, f64)> = r
        .envelope
        .iter()
        .cloned()
        .filter(|q| in_span(q.0))
        .collect();
    let mean = tr.x.iter().map(|x| x[0]).sum::<f64>() / tr.x.len().max(1) as f64;
    let verdict = match (r.depth, r.mod_freq_hz) {
        (Some(d), Some(f)) => format!("depth {:.1}%, modulation {f:.2} Hz", d * 100.0),
        (Some(d), None) => format!("depth {:.1}%: {}", d * 100.0, r.note),
        _ => r.note.clone(),
    };
    let plots = [
        Plot::D3(Curve3 {
            title: "time-contained phase diagram of the body".into(),
            axes: ["x1 (mm)".into(), "x1' (m/s)".into(), "t (s)".into()],
            points: idx
                .iter()
                .map(|&i| (tr.x[i][0] * 1e3, tr.x[i][1], tr.t[i]))
                .collect(),
            overlay: vec![],
            yaw: 0.6,
            pitch: 0.35,
        }),
        Plot::D2(Subplot {
            title: format!("x1 and its envelope: {verdict}"),
            x: "t (s)".into(),
            y: "x1 (mm)".into(),
            series: vec![
                Series::line(
                    "x1",
                    idx.iter().map(|&i| (tr.t[i], tr.x[i][0] * 1e3)).collect(),
                    BLUE_,
                    1,
                ),
                Series::line(
                    "mean +- envelope",
                    env.iter().map(|q| (q.0, (mean + q.1) * 1e3)).collect(),
                    RED_,
                    2,
                ),
                Series::line(
                    "",
                    env.iter().map(|q| (q.0, (mean - q.1) * 1e3)).collect(),
                    RED_,
                    2,
                ),
            ],
            ..Subplot::default()
        }),
    ];
    let title = format!(
        "Amplitude modulation (Fig. 17): beta = {:.2}, gamma = {:.2}, v = {} m/s, mu = {}",
        r.beta, r.gamma, r.v, r.mu
    );
    draw_grid(path, &title, &plots, 2, (1600, 700))
}
