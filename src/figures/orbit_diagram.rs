//! The bifurcation (orbit) diagram's PNG: each value's section points as
//! dots (blue sweeping up, red sweeping down), over a thin band per sweep
//! that colours each value by what its record shows (period k on the
//! section, no repeat, no point).

use std::path::Path;

use plotters::prelude::*;

use super::error::{draw_error, write_error, FigureError};
use super::palette::{column_class, rgb};
use super::panels::{draw_key, BLUE_, RED_};
use crate::analysis::{ColumnClass, DiagramColumn, Direction, SectionCoord};

/// What the PNG shows besides the columns.
pub struct OrbitDiagram<'a> {
    pub title: &'a str,
    /// The swept parameter's axis label.
    pub param: &'a str,
    pub measure: SectionCoord,
    pub columns: &'a [DiagramColumn],
}

/// The key's entry of a class: periods of 3 and more share a shade.
fn key_label(k: ColumnClass) -> String {
    match k {
        ColumnClass::Periodic(k) if k >= 3 => "period 3+ on the section".into(),
        other => other.label(),
    }
}

/// The distinct key entries in first-seen order.
fn key(columns: &[DiagramColumn]) -> Vec<(String, RGBColor)> {
    let mut seen: Vec<(String, RGBColor)> = Vec::new();
    for c in columns {
        let entry = (key_label(c.class()), rgb(column_class(c.class())));
        if !seen.contains(&entry) {
            seen.push(entry);
        }
    }
    seen
}

/// The width of one value's column: the smallest spacing of the values.
fn column_width(columns: &[DiagramColumn]) -> f64 {
    let mut xs: Vec<f64> = columns.iter().map(|c| c.value).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let least = xs
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if least.is_finite() {
        least
    } else {
        1e-3 * xs.first().map_or(1.0, |x| x.abs().max(1.0))
    }
}

/// Draws the diagram at `path` (900 x 600).
pub fn draw_orbit_diagram(path: &Path, d: &OrbitDiagram) -> Result<(), FigureError> {
    crate::plot::register_fonts();
    let fig_err = draw_error(path);
    let dots: Vec<(f64, f64, Direction)> = d
        .columns
        .iter()
        .flat_map(|c| {
            c.points
                .iter()
                .filter_map(move |p| d.measure.of(p).map(|y| (c.value, y, c.dir)))
        })
        .filter(|q| q.0.is_finite() && q.1.is_finite())
        .collect();
    let (lo, hi) = dots
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
            (a.min(q.1), b.max(q.1))
        });
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let span = (hi - lo).max(1e-9 * lo.abs().max(1e-9));
    let both = d.columns.iter().any(|c| c.dir == Direction::Down);
    let bands = if both { 2.0 } else { 1.0 };
    let band_h = 0.04 * span;
    let y_lo = lo - 0.03 * span - bands * (band_h + 0.01 * span);
    let y_hi = hi + 0.05 * span;
    let w = column_width(d.columns);
    let (x_lo, x_hi) = d
        .columns
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
            (a.min(c.value - w / 2.0), b.max(c.value + w / 2.0))
        });
    let root = BitMapBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(fig_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(d.title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
        .map_err(fig_err)?;
    chart
        .configure_mesh()
        .x_desc(d.param)
        .y_desc(d.measure.label())
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(fig_err)?;
    // The class bands: up nearest the data, down below it, each named.
    for c in d.columns {
        let row = if c.dir == Direction::Down { 1.0 } else { 0.0 };
        let top = lo - 0.03 * span - row * (band_h + 0.01 * span);
        let fill = rgb(column_class(c.class())).filled();
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(c.value - w / 2.0, top - band_h), (c.value + w / 2.0, top)],
                fill,
            )))
            .map_err(fig_err)?;
    }
    for (row, name) in [(0.0, "up"), (1.0, "down")]
        .into_iter()
        .take(bands as usize)
    {
        let top = lo - 0.03 * span - row * (band_h + 0.01 * span);
        chart
            .draw_series(std::iter::once(Text::new(
                name,
                (x_lo + 0.005 * (x_hi - x_lo), top - 0.2 * band_h),
                ("sans-serif", 12).into_font().color(&BLACK),
            )))
            .map_err(fig_err)?;
    }
    // Both ways, the up dots sit in the left half of their column and the
    // down dots in the right half, so coinciding branches both show.
    let shift = if both { 0.2 * w } else { 0.0 };
    for (dir, color, name, dx) in [
        (Direction::Up, BLUE_, "sweeping up", -shift),
        (Direction::Down, RED_, "sweeping down", shift),
    ] {
        if dir == Direction::Down && !both {
            continue;
        }
        chart
            .draw_series(
                dots.iter()
                    .filter(|q| q.2 == dir)
                    .map(|q| Circle::new((q.0 + dx, q.1), 1, color.filled())),
            )
            .map_err(fig_err)?
            .label(name)
            .legend(move |(x, y)| Circle::new((x + 8, y), 3, color.filled()));
    }
    draw_key(&mut chart, path, &key(d.columns), 14)?;
    root.present().map_err(write_error(path))?;
    Ok(())
}
