//! The Section 5 figures (Figs. 4-9): time plots and phase portraits of
//! the attractors at the points I-IV, with the discontinuity surface
//! y = 0 (x1' = -v) dotted, and Fig. 9(b)'s close look at the crossing.

use std::path::Path;

use crate::model::Params;

use super::super::error::FigureError;
use super::super::panels::{draw_panels, Series, Style, Subplot, BLUE_, GREY_, RED_};
use crate::analysis::studies::section5::PointTrace;
use crate::analysis::studies::Trace;

/// The indices of the last full cycle (between the last two section
/// crossings), or the whole trace when there are fewer than two.
fn last_cycle(t: &Trace) -> Vec<usize> {
    let s = &t.sections;
    let (a, b) = if s.len() >= 2 {
        (s[s.len() - 2].0, s[s.len() - 1].0)
    } else {
        (f64::NEG_INFINITY, f64::INFINITY)
    };
    (0..t.t.len())
        .filter(|&i| t.t[i] >= a && t.t[i] <= b)
        .collect()
}

fn surface(v: f64, x_range: (f64, f64), label: &str) -> Series {
    Series::line(label, vec![(x_range.0, -v), (x_range.1, -v)], GREY_, 1).styled(Style::Dashed)
}

fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    })
}

fn params_text(p: &Params) -> String {
    format!("v = {} m/s, mu = {}", p.v, p.mu)
}

/// Fig. 4: the body's position from the start at point I (transient back
/// to the equilibrium), from [`start_trace`](crate::analysis::studies::section5::start_trace).
pub fn fig4(path: &Path, p: &Params, tr: &Trace) -> Result<(), FigureError> {
    let panel = Subplot {
        title: "x1 from the start (stuck to the belt)".into(),
        x: "t (s)".into(),
        y: "x1 (mm)".into(),
        series: vec![Series::line(
            "",
            tr.t.iter()
                .zip(&tr.x)
                .map(|(t, x)| (*t, x[0] * 1e3))
                .collect(),
            BLUE_,
            2,
        )],
        ..Subplot::default()
    };
    draw_panels(
        path,
        &format!(
            "Fig. 4: transient to the equilibrium, point I ({})",
            params_text(p)
        ),
        &[panel],
        1,
        (1000, 500),
    )
}

/// Phase portraits (x1, x1') and (x2, x2') of several points, the
/// discontinuity surface dotted in the body's (Figs. 5, 7, 9(a)).
pub fn portraits(path: &Path, title: &str, points: &[PointTrace]) -> Result<(), FigureError> {
    let colors = [BLUE_, RED_];
    let mut body = Subplot {
        title: "(a) body: x1' against x1 (dashed: y = 0)".into(),
        x: "x1 (mm)".into(),
        y: "x1' (m/s)".into(),
        ..Subplot::default()
    };
    let mut striker = Subplot {
        title: "(b) striker: x2' against x2".into(),
        x: "x2 (mm)".into(),
        y: "x2' (m/s)".into(),
        ..Subplot::default()
    };
    for (k, pt) in points.iter().enumerate() {
        let c = colors[k % 2];
        let idx = last_cycle(&pt.trace);
        let x = &pt.trace.x;
        let name = format!("{} ({})", pt.label, params_text(&pt.p));
        let last = x[x.len() - 1];
        // No cycle (no section crossings, or a ring-down below 1e-3 v left
        // crossing the section: point I after 200 s): the equilibrium,
        // drawn as a point (a zero-size loop would be invisible).
        let swing = span(idx.iter().map(|&i| x[i][1]));
        if pt.trace.sections.len() < 2 || swing.1 - swing.0 < 1e-3 * pt.p.v {
            let name = format!("{name}: equilibrium");
            let at = |i: usize, j: usize| vec![(last[i] * 1e3, last[j])];
            body.series
                .push(Series::line(&name, at(0, 1), c, 3).styled(Style::Markers));
            striker
                .series
                .push(Series::line(&name, at(2, 3), c, 3).styled(Style::Markers));
            continue;
        }
        let b: Vec<(f64, f64)> = idx.iter().map(|&i| (x[i][0] * 1e3, x[i][1])).collect();
        body.series.push(Series::line(&name, b, c, 2));
        let s: Vec<(f64, f64)> = idx.iter().map(|&i| (x[i][2] * 1e3, x[i][3])).collect();
        striker.series.push(Series::line(&name, s, c, 2));
    }
    let xr = span(
        body.series
            .iter()
            .flat_map(|s| s.points.iter().map(|q| q.0)),
    );
    let xr = (
        xr.0 - 0.05 * (xr.1 - xr.0).max(1e-3),
        xr.1 + 0.05 * (xr.1 - xr.0).max(1e-3),
    );
    for pt in points {
        body.series.push(surface(pt.p.v, xr, ""));
    }
    draw_panels(path, title, &[body, striker], 2, (1500, 650))
}

/// Time histories over one period: positions, and velocities with the
/// discontinuity surface dotted (Figs. 6, 8).
pub fn histories(path: &Path, title: &str, pt: &PointTrace) -> Result<(), FigureError> {
    let idx = last_cycle(&pt.trace);
    let (t, x) = (&pt.trace.t, &pt.trace.x);
    let t0 = idx.first().map_or(0.0, |&i| t[i]);
    let s = |c: usize, scale: f64| -> Vec<(f64, f64)> {
        idx.iter().map(|&i| (t[i] - t0, x[i][c] * scale)).collect()
    };
    let tr = (0.0, idx.last().map_or(1.0, |&i| t[i] - t0));
    let pos = Subplot {
        title: "(a) positions".into(),
        x: "t (s)".into(),
        y: "mm".into(),
        series: vec![
            Series::line("x1", s(0, 1e3), BLUE_, 2),
            Series::line("x2", s(2, 1e3), RED_, 2),
        ],
        ..Subplot::default()
    };
    let vel = Subplot {
        title: "(b) velocities (dashed: y = 0)".into(),
        x: "t (s)".into(),
        y: "m/s".into(),
        series: vec![
            Series::line("x1'", s(1, 1.0), BLUE_, 2),
            Series::line("x2'", s(3, 1.0), RED_, 2),
            surface(pt.p.v, tr, ""),
        ],
        ..Subplot::default()
    };
    draw_panels(
        path,
        &format!("{title}, point {} ({})", pt.label, params_text(&pt.p)),
        &[pos, vel],
        2,
        (1500, 600),
    )
}

/// Fig. 9: (a) the body's portrait at point IV, (b) a close look where
/// the cycle crosses y = 0 into y < 0 before it sticks.
pub fn fig9(path: &Path, pt: &PointTrace) -> Result<(), FigureError> {
    let idx = last_cycle(&pt.trace);
    let x = &pt.trace.x;
    let v = pt.p.v;
    let all: Vec<(f64, f64)> = idx.iter().map(|&i| (x[i][0] * 1e3, x[i][1])).collect();
    let xr = span(all.iter().map(|q| q.0));
    let a = Subplot {
        title: "(a) x1' against x1 (dashed: y = 0)".into(),
        x: "x1 (mm)".into(),
        y: "x1' (m/s)".into(),
        series: vec![Series::line("", all.clone(), BLUE_, 2), surface(v, xr, "")],
        ..Subplot::default()
    };
    // The excursion below the surface, and a margin around it.
    let depth = all.iter().map(|q| -v - q.1).fold(0.0, f64::max);
    let band = 4.0 * depth.max(1e-4);
    let near: Vec<(f64, f64)> = all
        .iter()
        .cloned()
        .filter(|q| (q.1 + v).abs() <= band)
        .collect();
    let zx = span(near.iter().filter(|q| q.1 < -v + depth).map(|q| q.0));
    let zx = if zx.0.is_finite() {
        let w = (zx.1 - zx.0).max(1e-3);
        (zx.0 - w, zx.1 + w)
    } else {
        xr
    };
    let b = Subplot {
        title: format!(
            "(b) close look: y goes down to {:.2e} m/s before sticking",
            -depth
        ),
        x: "x1 (mm)".into(),
        y: "x1' (m/s)".into(),
        series: vec![
            Series::line(
                "",
                all.iter()
                    .cloned()
                    .filter(|q| q.0 >= zx.0 && q.0 <= zx.1)
                    .collect(),
                BLUE_,
                2,
            ),
            surface(v, zx, "y = 0"),
        ],
        x_range: Some(zx),
        y_range: Some((-v - 1.5 * depth.max(1e-4), -v + band)),
    };
    draw_panels(
        path,
        &format!("Fig. 9: point IV ({})", params_text(&pt.p)),
        &[a, b],
        2,
        (1500, 650),
    )
}
