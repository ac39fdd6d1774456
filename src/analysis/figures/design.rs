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
use crate::analysis::{Curve, CurveKind, DesignCell, MeritClass};
use crate::theme::fill;

/// What one cell shows: its place, its class, its power, whether two
/// attractors were found there (from a [`DesignCell`] or a CSV line).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignPixel {
    pub x: f64,
    pub y: f64,
    /// Class and impacts per period (None: the analysis failed).
    pub key: Option<(MeritClass, Option<usize>)>,
    /// Delivered power (W).
    pub power: f64,
    pub coexisting: bool,
}

impl From<&DesignCell> for DesignPixel {
    fn from(c: &DesignCell) -> Self {
        Self {
            x: c.x,
            y: c.y,
            key: c.class_key(),
            power: c.shown().map_or(0.0, |m| m.delivered_power),
            coexisting: c.coexisting(),
        }
    }
}

/// A class's short name on the map: "k = 2" for a periodic orbit of 2
/// impacts per period, else the class's word.
pub fn class_text(key: Option<(MeritClass, Option<usize>)>) -> String {
    match key {
        Some((MeritClass::Periodic, Some(k))) => format!("k = {k}"),
        Some((class, _)) => class.name().into(),
        None => "failed".into(),
    }
}

/// The step between grid values `a` and `b` `n` apart (1 for one value,
/// as the cell maps take it).
fn step(a: f64, b: f64, n: usize) -> f64 {
    if n > 1 {
        (b - a) / (n - 1) as f64
    } else {
        1.0
    }
}

/// The boundaries, labels and dots over `nx` x `ny` cells in row order.
fn overlay(pixels: &[DesignPixel], (nx, ny): (usize, usize)) -> Overlay {
    let mut o = Overlay::default();
    let at = |i: usize, j: usize| &pixels[j * nx + i];
    let dx = step(at(0, 0).x, at(nx - 1, 0).x, nx);
    let dy = step(at(0, 0).y, at(0, ny - 1).y, ny);
    for j in 0..ny {
        for i in 0..nx {
            let c = at(i, j);
            if i + 1 < nx && at(i + 1, j).key != c.key {
                let x = c.x + 0.5 * dx;
                o.segments.push([(x, c.y - 0.5 * dy), (x, c.y + 0.5 * dy)]);
            }
            if j + 1 < ny && at(i, j + 1).key != c.key {
                let y = c.y + 0.5 * dy;
                o.segments.push([(c.x - 0.5 * dx, y), (c.x + 0.5 * dx, y)]);
            }
            if c.coexisting {
                o.dots.push((c.x, c.y));
            }
        }
    }
    // Each class named at its cell nearest the centroid of its cells.
    let mut keys: Vec<Option<(MeritClass, Option<usize>)>> = Vec::new();
    for p in pixels {
        if !keys.contains(&p.key) {
            keys.push(p.key);
        }
    }
    for key in keys {
        let own: Vec<&DesignPixel> = pixels.iter().filter(|p| p.key == key).collect();
        let n = own.len() as f64;
        let (cx, cy) = own
            .iter()
            .fold((0.0, 0.0), |(a, b), p| (a + p.x / n, b + p.y / n));
        let d = |p: &&&DesignPixel| ((p.x - cx) / dx).powi(2) + ((p.y - cy) / dy).powi(2);
        if let Some(p) = own.iter().min_by(|a, b| d(a).total_cmp(&d(b))) {
            o.texts.push((p.x - 0.4 * dx, p.y, class_text(key)));
        }
    }
    o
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

/// Draws the design map of `nx` x `ny` cells (row order, y outer) with
/// the axis names `axes`, and `curves` (points in the same axes) over it.
pub fn draw_design(
    path: &Path,
    title: &str,
    axes: (&str, &str),
    (nx, ny): (usize, usize),
    pixels: &[DesignPixel],
    curves: &[Curve],
) -> Result<(), FigureError> {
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
    let mut over = overlay(pixels, (nx, ny));
    over.lines = curve_lines(curves);
    draw_cells_over(path, title, axes, &cells, &legend, &over)
}
