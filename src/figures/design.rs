//! The design map's PNG: the delivered power as a heat map (the palette's
//! ramp), the boundaries between attractor classes in black, each class
//! named once, a dot on each cell with coexisting attractors, and the
//! impacting orbits' fold, PD, NS and GI+ curves in the plane in their
//! palette colours, a key entry each. Drawn with the cell maps'
//! [`draw_cells_over`].

use std::path::Path;

use plotters::style::RGBColor;

use super::error::FigureError;
use super::palette::{self, heat, rgb};
use super::panels::{draw_cells_over, Overlay, OverlayLine};
pub use crate::analysis::{class_text, DesignPixel};
use crate::analysis::{Curve, CurveKind, DesignAxis, DesignMarks};
use crate::theme::fill;

/// The marks as the overlay: boundaries, dots and each class's name
/// (left of its cell's centre by 0.4 of a cell, to fit).
fn overlay(marks: &DesignMarks, dx: f64) -> Overlay {
    let pair = |[x, y]: [f64; 2]| (x, y);
    Overlay {
        segments: marks
            .boundaries
            .iter()
            .map(|&[a, b]| [pair(a), pair(b)])
            .collect(),
        dots: marks.coexisting.iter().map(|&p| pair(p)).collect(),
        texts: marks
            .labels
            .iter()
            .map(|([x, y], name)| (x - 0.4 * dx, *y, name.clone()))
            .collect(),
        ..Overlay::default()
    }
}

/// The curves as the overlay's polylines, one key entry a kind.
fn curve_lines(curves: &[Curve]) -> Vec<OverlayLine> {
    let mut named: Vec<CurveKind> = Vec::new();
    curves
        .iter()
        .filter(|c| c.points.len() >= 2)
        .map(|c| {
            let name = (!named.contains(&c.kind)).then(|| {
                named.push(c.kind);
                c.kind.label().to_string()
            });
            OverlayLine {
                points: c.points.iter().map(|p| (p[0], p[1])).collect(),
                color: rgb(palette::curve(c.kind)),
                name,
            }
        })
        .collect()
}

/// Draws the design map over the grid of `grid` (row order, y outer)
/// with the axis names `axes`, the analysis' `marks` and `curves` (points
/// in the same axes) over it.
pub fn draw_design(
    path: &Path,
    title: &str,
    axes: (&str, &str),
    (x, y): (&DesignAxis, &DesignAxis),
    pixels: &[DesignPixel],
    marks: &DesignMarks,
    curves: &[Curve],
) -> Result<(), FigureError> {
    let (nx, ny) = (x.count, y.count);
    if nx == 0 || ny == 0 || pixels.len() != nx * ny {
        return Err(FigureError::Draw {
            path: path.to_path_buf(),
            why: format!("{} cells for a {nx} x {ny} design map", pixels.len()),
        });
    }
    let top = pixels
        .iter()
        .map(|p| p.power)
        .filter(|p| p.is_finite())
        .fold(0.0_f64, f64::max);
    let color = |p: &DesignPixel| -> RGBColor {
        match p.key {
            None => rgb(fill::FAILED),
            Some(_) if p.power > 0.0 && top > 0.0 => rgb(heat(p.power / top)),
            Some(_) => rgb(fill::EQUILIBRIUM),
        }
    };
    let cells: Vec<(f64, f64, RGBColor)> = pixels.iter().map(|p| (p.x, p.y, color(p))).collect();
    let mut names: Vec<(String, RGBColor)> = Vec::new();
    if top > 0.0 {
        for t in [1.0, 2.0 / 3.0, 1.0 / 3.0, 0.0] {
            names.push((format!("{:.4} W", t * top), rgb(heat(t))));
        }
    }
    if pixels.iter().any(|p| p.key.is_some() && p.power <= 0.0) {
        names.push(("0 W (no impacts)".into(), rgb(fill::EQUILIBRIUM)));
    }
    if pixels.iter().any(|p| p.key.is_none()) {
        names.push(("failed".into(), rgb(fill::FAILED)));
    }
    let legend: Vec<(&str, RGBColor)> = names.iter().map(|(n, c)| (n.as_str(), *c)).collect();
    let mut over = overlay(marks, x.step());
    over.lines = curve_lines(curves);
    draw_cells_over(path, title, axes, &cells, &legend, &over)
}
