//! The PNG of a branch (`orbit --continue --png`): a measure of the orbit
//! against the parameter, stable stretches solid and unstable ones dashed,
//! each branch in its own colour, the special points marked and labelled
//! (F fold, PD period doubling, NS Neimark-Sacker, G grazing, S stick
//! onset) with a legend.

use std::path::Path;

use plotters::style::RGBColor;
use serde::Serialize;

use super::error::FigureError;
use super::palette::rgb;
use super::panels::{draw_panels, fit, Panel, Series, Style};
use crate::analysis::{ImpactBranch, ImpactBranchPoint, SpecialKind};
use crate::theme::line;

/// What the branch PNG plots upwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum BranchMeasure {
    /// The delivered power (W).
    Power,
    /// The largest closing velocity w- of the period (m/s).
    W,
    /// The period (s).
    Period,
    /// x1 on the section (m): at the first impact, or at x1' = 0.
    X1,
    /// The least y = x1' + v over the period (m/s).
    MinY,
    /// The largest multiplier's modulus.
    Multiplier,
}

impl BranchMeasure {
    pub fn label(self) -> &'static str {
        match self {
            BranchMeasure::Power => "delivered power (W)",
            BranchMeasure::W => "largest w- (m/s)",
            BranchMeasure::Period => "period (s)",
            BranchMeasure::X1 => "x1 on the section (m)",
            BranchMeasure::MinY => "least y (m/s)",
            BranchMeasure::Multiplier => "largest |multiplier|",
        }
    }

    /// The measure at a point of a branch.
    pub fn of(self, p: &ImpactBranchPoint) -> f64 {
        match self {
            BranchMeasure::Power => p.delivered_power,
            BranchMeasure::W => p.impact_velocities.iter().copied().fold(0.0, f64::max),
            BranchMeasure::Period => p.period,
            BranchMeasure::X1 => p.x0[0],
            BranchMeasure::MinY => p.min_y,
            BranchMeasure::Multiplier => p.multipliers.first().map_or(0.0, |m| m.norm()),
        }
    }
}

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
fn at_special(b: &ImpactBranch, m: BranchMeasure, value: f64, (i, j): (usize, usize)) -> f64 {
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
    branches: &[(&str, &ImpactBranch)],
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
    let panel = Panel {
        title: String::new(),
        x: param_label.into(),
        y: measure.label().into(),
        y_range: Some(headroom(&series)),
        series,
        ..Panel::default()
    };
    draw_panels(path, title, &[panel], 1, (1000, 700))
}
