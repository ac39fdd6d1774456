//! The PNG of a branch (`orbit --continue --png`): a measure of the orbit
//! against the parameter, stable stretches solid and unstable ones dashed,
//! each branch in its own colour, the special points marked and labelled
//! (F fold, PD period doubling, NS Neimark-Sacker, G grazing, S stick
//! onset) with a legend.

use std::path::Path;

use plotters::style::RGBColor;

use super::error::FigureError;
use super::palette::rgb;
use super::panels::{draw_panels, fit, Series, Style, Subplot};
use crate::analysis::BranchMeasure;
use crate::analysis::{Branch, SpecialKind};
use crate::theme::line;

/// The branches' colours in turn (the first branch blue, a doubled one red).
const BRANCH: [RGBColor; 3] = [rgb(line::BLUE), rgb(line::RED), rgb(line::PURPLE)];
/// The special points' colour.
const MARK: RGBColor = rgb(line::GREEN);

/// The branch's runs of one stability, each with the point where the next
/// run starts (so the curve has no gaps).
fn runs(points: &[(f64, f64, bool)]) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut out: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for &(x, y, stable) in points {
        match out.last_mut() {
            Some((s, run)) if *s == stable => run.push((x, y)),
            last => {
                if let Some((_, run)) = last {
                    run.push((x, y));
                }
                out.push((stable, vec![(x, y)]));
            }
        }
    }
    out
}

/// The measure at a special point: linear between the points it lies
/// between (grazings and stick onsets: at the nearer point).
fn at_special(b: &Branch, m: BranchMeasure, value: f64, (i, j): (usize, usize)) -> f64 {
    let (Some(a), Some(c)) = (b.points.get(i), b.points.get(j)) else {
        return f64::NAN;
    };
    let (ya, yc) = (m.of(a), m.of(c));
    if i == j || a.value == c.value {
        return ya;
    }
    ya + (yc - ya) * ((value - a.value) / (c.value - a.value)).clamp(0.0, 1.0)
}

/// The y range of the series with room above for the legend (the key
/// sits upper right, where a rising branch ends).
fn headroom(series: &[Series]) -> (f64, f64) {
    let (lo, hi) = fit(series.iter().flat_map(|s| s.points.iter().map(|q| q.1)));
    (lo, hi + 0.3 * (hi - lo))
}

/// Draws `branches` (name, branch), all in the same parameter, as
/// `measure` against it into `path`.
pub fn draw_branch(
    path: &Path,
    title: &str,
    param_label: &str,
    branches: &[(&str, &Branch)],
    measure: BranchMeasure,
) -> Result<(), FigureError> {
    let mut series = Vec::new();
    let mut marks: Vec<(SpecialKind, Vec<(f64, f64)>)> = Vec::new();
    for (n, (name, b)) in branches.iter().enumerate() {
        let color = BRANCH[n % BRANCH.len()];
        let pts: Vec<_> = b
            .points
            .iter()
            .map(|p| (p.value, measure.of(p), p.stable))
            .filter(|(_, y, _)| y.is_finite())
            .collect();
        let (mut stable_named, mut unstable_named) = (false, false);
        for (stable, run) in runs(&pts) {
            let named = if stable {
                &mut stable_named
            } else {
                &mut unstable_named
            };
            let label = if *named {
                String::new()
            } else {
                format!(
                    "{name}, {}",
                    if stable {
                        "stable"
                    } else {
                        "unstable (dashed)"
                    }
                )
            };
            *named = true;
            let style = if stable { Style::Line } else { Style::Dashed };
            series.push(Series::line(&label, run, color, 2).styled(style));
        }
        for s in &b.specials {
            let y = at_special(b, measure, s.value, s.between);
            match marks.iter_mut().find(|(k, _)| *k == s.kind) {
                Some((_, at)) => at.push((s.value, y)),
                None => marks.push((s.kind, vec![(s.value, y)])),
            }
        }
    }
    for (kind, at) in marks {
        let label = format!("{} {}", kind.tag(), kind.label());
        series.push(Series::line(&label, at, MARK, 2).styled(Style::Tagged(kind.tag())));
    }
    let panel = Subplot {
        title: String::new(),
        x: param_label.into(),
        y: measure.label().into(),
        y_range: Some(headroom(&series)),
        series,
        ..Subplot::default()
    };
    draw_panels(path, title, &[panel], 1, (1000, 700))
}
