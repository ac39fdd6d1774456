//! The work-precision figure: period error against the time one simulated
//! second costs (thread CPU time, which on a shared machine is the stable
//! estimate of wall time on an idle core), log-log, one line per method and
//! variant.

use std::path::Path;

use plotters::prelude::*;

/// One curve: its label, colour, marker kind and (cost, error) points.
pub struct Curve {
    pub label: String,
    pub color: RGBColor,
    /// 0: filled circle (event-driven), 1: circle, 2: triangle, 3: cross,
    /// 4: square, 5: filled triangle, 6: filled square.
    pub marker: u8,
    pub width: u32,
    pub points: Vec<(f64, f64)>,
}

/// Errors below this are drawn at it (exact agreement with the reference).
pub const ERROR_FLOOR: f64 = 1e-15;

const HEIGHT: u32 = 1000;

fn marker_style(c: &Curve) -> ShapeStyle {
    match c.marker {
        0 | 5 | 6 => c.color.filled(),
        _ => c.color.stroke_width(2),
    }
}

/// Draws one marker of kind `$kind` (see [`Curve::marker`]) at `$at` on
/// the drawing area `$area` (sizes in pixels, whatever the coordinates).
macro_rules! draw_marker {
    ($area:expr, $at:expr, $kind:expr, $style:expr) => {{
        let at = EmptyElement::at($at);
        match $kind {
            0 | 1 => $area.draw(&(at + Circle::new((0, 0), 5, $style)))?,
            2 | 5 => $area.draw(&(at + TriangleMarker::new((0, 0), 6, $style)))?,
            4 | 6 => $area.draw(&(at + Rectangle::new([(-4, -4), (4, 4)], $style)))?,
            _ => $area.draw(&(at + Cross::new((0, 0), 5, $style)))?,
        }
    }};
}

pub fn draw(
    path: &Path,
    curves: &[Curve],
    target_error: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    stickslip::plot::register_fonts();
    let pts = curves
        .iter()
        .flat_map(|c| c.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y1) = (f64::INFINITY, 0.0_f64, 0.0_f64);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    if !(x0.is_finite() && x1 > 0.0) {
        return Err("no finite points to plot".into());
    }
    let xr = (
        10f64.powf(x0.log10().floor()),
        10f64.powf(x1.log10().ceil()),
    );
    let yr = (ERROR_FLOOR / 2.0, 10f64.powf(y1.max(1e-3).log10().ceil()));

    let root = BitMapBackend::new(path, (1400, HEIGHT)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot_area, legend_area) = root.split_horizontally(1040);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(
            "Work-precision: stick-slip cycle, v = 1.0 m/s, mu = 0.3 (reference: event-driven DP8, rtol 1e-13)",
            ("sans-serif", 19),
        )
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(80)
        .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("CPU time per simulated second (s/s, one thread, median of repeats; = wall time on an idle core)")
        .y_desc("relative error of the period")
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()?;
    // The target error level and the 10,000x-real-time line, dashed.
    let guide = ShapeStyle::from(&RGBColor(220, 40, 40)).stroke_width(1);
    let dashes = |a: (f64, f64), b: (f64, f64)| {
        let n = 60;
        (0..n).step_by(2).map(move |i| {
            let f = |k: usize| {
                let s = k as f64 / n as f64;
                (a.0 * (b.0 / a.0).powf(s), a.1 * (b.1 / a.1).powf(s))
            };
            PathElement::new(vec![f(i), f(i + 1)], guide)
        })
    };
    chart.draw_series(dashes((xr.0, target_error), (xr.1, target_error)))?;
    chart.draw_series(dashes((1e-4, yr.0), (1e-4, yr.1)))?;

    for c in curves {
        let points: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|&(x, y)| (x, y.max(ERROR_FLOOR)))
            .collect();
        let style = ShapeStyle::from(&c.color).stroke_width(c.width);
        chart.draw_series(LineSeries::new(points.clone(), style))?;
        let style = marker_style(c);
        let area = chart.plotting_area();
        for &p in &points {
            draw_marker!(area, p, c.marker, style);
        }
    }

    // Legend in its own panel, so it never hides data.
    let notes = [
        "red dashed, horizontal: period error 1e-8",
        "red dashed, vertical: 1e-4 s/s = 10,000x real time",
        "left = faster",
        "each line: rtol 1e-3 ... 1e-12 (event-driven, diffsol roots),",
        "  1e-3 ... 1e-11 (smoothed), in that order",
        "eps < 1e-5: beyond the issue's range",
        "errors below 1e-15 drawn at 1e-15",
    ];
    // Rows shrink with the number of curves so that the legend fits.
    let room = HEIGHT as i32 - 75 - 20 - 18 * notes.len() as i32 - 10;
    let row = (room / curves.len().max(1) as i32).clamp(12, 26);
    let text = ("sans-serif", if row >= 20 { 16 } else { 13 }).into_font();
    legend_area.draw(&Text::new(
        "Legend",
        (20, 40),
        ("sans-serif", 20).into_font(),
    ))?;
    for (i, c) in curves.iter().enumerate() {
        let y = 75 + row * i as i32;
        let style = ShapeStyle::from(&c.color).stroke_width(c.width.max(2));
        legend_area.draw(&PathElement::new(vec![(20, y), (60, y)], style))?;
        draw_marker!(legend_area, (40, y), c.marker, marker_style(c));
        legend_area.draw(&Text::new(
            c.label.clone(),
            (70, y - row.min(16) / 2),
            text.clone(),
        ))?;
    }
    let y = 75 + row * curves.len() as i32 + 20;
    for (k, line) in notes.iter().enumerate() {
        legend_area.draw(&Text::new(
            *line,
            (20, y + 18 * k as i32),
            ("sans-serif", 14).into_font(),
        ))?;
    }
    root.present()?;
    Ok(())
}
