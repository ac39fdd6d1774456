//! PNG figures of the studies: panels of line plots, a 3-D curve and a
//! cell map (plotters on a bitmap, the embedded font).

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::error::{draw_error, write_error, FigureError};
use super::palette::rgb;
use crate::theme::line;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    Line,
    Dashed,
    Markers,
    /// Markers, each with this tag beside it (special points).
    Tagged(&'static str),
}

/// One curve of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub width: u32,
    pub style: Style,
}

impl Series {
    pub fn line(label: &str, points: Vec<(f64, f64)>, color: RGBColor, width: u32) -> Self {
        Self {
            label: label.into(),
            points,
            color,
            width,
            style: Style::Line,
        }
    }
    pub fn styled(mut self, style: Style) -> Self {
        self.style = style;
        self
    }
}

/// One chart: axes, their names and the curves on them.
#[derive(Debug, Clone, Default)]
pub struct Subplot {
    pub title: String,
    pub x: String,
    pub y: String,
    pub series: Vec<Series>,
    /// Fixed ranges (None: fitted to the data with a margin).
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
}

/// The series colours of the study figures: the palette's, which the app's
/// studies panel draws its series in too (blue first, then red).
pub const BLUE_: RGBColor = rgb(line::BLUE);
pub const RED_: RGBColor = rgb(line::RED);
/// Guides: reference lines, the discontinuity surface, the paper's values.
pub const GREY_: RGBColor = rgb(line::GREY);

/// The range of the finite values with a 5% margin each side ((0, 1) for none).
pub(super) fn fit(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(1e-12 * lo.abs().max(1e-12));
    (lo - 0.05 * span, hi + 0.05 * span)
}

fn draw_panel(
    path: &Path,
    area: &DrawingArea<BitMapBackend, Shift>,
    p: &Subplot,
) -> Result<(), FigureError> {
    let fig_err = draw_error(path);
    let xr = p
        .x_range
        .unwrap_or_else(|| fit(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))));
    let yr = p
        .y_range
        .unwrap_or_else(|| fit(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1))));
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(fig_err)?;
    chart
        .configure_mesh()
        .x_desc(&p.x)
        .y_desc(&p.y)
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(fig_err)?;
    let mut labelled = false;
    for s in &p.series {
        let style = s.color.stroke_width(s.width);
        let pts = s
            .points
            .iter()
            .cloned()
            .filter(|q| q.0.is_finite() && q.1.is_finite());
        let anno = match s.style {
            Style::Line => chart.draw_series(LineSeries::new(pts, style)),
            Style::Dashed => chart.draw_series(DashedLineSeries::new(pts, 6, 5, style)),
            Style::Markers => {
                chart.draw_series(pts.map(|q| Circle::new(q, 3 + s.width as i32, s.color.filled())))
            }
            Style::Tagged(tag) => {
                let (c, r) = (s.color, 3 + s.width as i32);
                chart.draw_series(pts.map(move |q| {
                    EmptyElement::at(q)
                        + Circle::new((0, 0), r, c.filled())
                        + Text::new(
                            tag,
                            (r + 2, -r - 14),
                            ("sans-serif", 16).into_font().color(&c),
                        )
                }))
            }
        }
        .map_err(fig_err)?;
        if !s.label.is_empty() {
            labelled = true;
            let c = s.color;
            let w = s.width;
            anno.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(w.max(2)))
            });
        }
    }
    if labelled {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(fig_err)?;
    }
    Ok(())
}

/// Panels in a grid of `cols` columns under one title.
pub fn draw_panels(
    path: &Path,
    title: &str,
    panels: &[Subplot],
    cols: usize,
    size: (u32, u32),
) -> Result<(), FigureError> {
    let plots: Vec<Plot> = panels.iter().cloned().map(Plot::D2).collect();
    draw_grid(path, title, &plots, cols, size)
}

/// A curve in 3-D (x, y, t), seen from the given yaw and pitch (radians).
pub struct Curve3 {
    pub title: String,
    pub axes: [String; 3],
    pub points: Vec<(f64, f64, f64)>,
    /// A second curve (e.g. the envelope), drawn thicker.
    pub overlay: Vec<(f64, f64, f64)>,
    pub yaw: f64,
    pub pitch: f64,
}

fn draw_curve3(
    path: &Path,
    area: &DrawingArea<BitMapBackend, Shift>,
    c: &Curve3,
) -> Result<(), FigureError> {
    let fig_err = draw_error(path);
    let all = || c.points.iter().chain(&c.overlay);
    let xr = fit(all().map(|q| q.0));
    let yr = fit(all().map(|q| q.1));
    let zr = fit(all().map(|q| q.2));
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!(
                "{}: {} across, {} in depth, {} up",
                c.title, c.axes[0], c.axes[1], c.axes[2]
            ),
            ("sans-serif", 16),
        )
        .margin(20)
        .build_cartesian_3d(xr.0..xr.1, zr.0..zr.1, yr.0..yr.1)
        .map_err(fig_err)?;
    chart.with_projection(|mut pb| {
        pb.yaw = c.yaw;
        pb.pitch = c.pitch;
        pb.scale = 0.8;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .label_style(("sans-serif", 12))
        .light_grid_style(RGBColor(230, 230, 230))
        .draw()
        .map_err(fig_err)?;
    chart
        .draw_series(LineSeries::new(
            c.points.iter().map(|q| (q.0, q.2, q.1)),
            BLUE_.stroke_width(1),
        ))
        .map_err(fig_err)?;
    if !c.overlay.is_empty() {
        chart
            .draw_series(LineSeries::new(
                c.overlay.iter().map(|q| (q.0, q.2, q.1)),
                RED_.stroke_width(3),
            ))
            .map_err(fig_err)?;
    }
    Ok(())
}

/// A chart of a grid: 2-D panel or 3-D curve.
pub enum Plot {
    D2(Subplot),
    D3(Curve3),
}

/// Plots in a grid of `cols` columns under one title.
pub fn draw_grid(
    path: &Path,
    title: &str,
    plots: &[Plot],
    cols: usize,
    size: (u32, u32),
) -> Result<(), FigureError> {
    crate::plot::register_fonts();
    let fig_err = draw_error(path);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(fig_err)?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(fig_err)?;
    let cols = cols.max(1);
    let rows = plots.len().div_ceil(cols).max(1);
    for (a, p) in root.split_evenly((rows, cols)).iter().zip(plots) {
        match p {
            Plot::D2(panel) => draw_panel(path, a, panel)?,
            Plot::D3(curve) => draw_curve3(path, a, curve)?,
        }
    }
    root.present().map_err(write_error(path))?;
    Ok(())
}

/// A map of coloured cells on a grid (x, y, colour), with a legend.
pub fn draw_cells(
    path: &Path,
    title: &str,
    axes: (&str, &str),
    cells: &[(f64, f64, RGBColor)],
    legend: &[(&str, RGBColor)],
) -> Result<(), FigureError> {
    draw_cells_over(path, title, axes, cells, legend, &Overlay::default())
}

/// What is drawn over a cell map at data coordinates: in black, line
/// segments (boundaries), dots (marked cells) and texts (labels); and
/// coloured polylines with key entries (curves).
#[derive(Debug, Clone, Default)]
pub struct Overlay {
    pub segments: Vec<[(f64, f64); 2]>,
    pub dots: Vec<(f64, f64)>,
    pub texts: Vec<(f64, f64, String)>,
    pub lines: Vec<OverlayLine>,
}

/// A polyline over the cells in its colour, with its key entry (None: the
/// entry is another polyline's).
#[derive(Debug, Clone)]
pub struct OverlayLine {
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub name: Option<String>,
}

/// [`draw_cells`] with `overlay` drawn over the cells.
pub fn draw_cells_over(
    path: &Path,
    title: &str,
    axes: (&str, &str),
    cells: &[(f64, f64, RGBColor)],
    legend: &[(&str, RGBColor)],
    overlay: &Overlay,
) -> Result<(), FigureError> {
    crate::plot::register_fonts();
    let fig_err = draw_error(path);
    let step = |vals: Vec<f64>| {
        let mut v = vals;
        v.sort_by(f64::total_cmp);
        v.dedup();
        if v.len() < 2 {
            (v.first().copied().unwrap_or(0.0), 1.0)
        } else {
            (v[0], (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64)
        }
    };
    let (_, dx) = step(cells.iter().map(|c| c.0).collect());
    let (_, dy) = step(cells.iter().map(|c| c.1).collect());
    let xr = fit(cells.iter().flat_map(|c| [c.0 - dx / 2.0, c.0 + dx / 2.0]));
    let yr = fit(cells.iter().flat_map(|c| [c.1 - dy / 2.0, c.1 + dy / 2.0]));
    let root = BitMapBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(fig_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(fig_err)?;
    chart
        .configure_mesh()
        .x_desc(axes.0)
        .y_desc(axes.1)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(fig_err)?;
    chart
        .draw_series(cells.iter().map(|c| {
            Rectangle::new(
                [
                    (c.0 - dx / 2.0, c.1 - dy / 2.0),
                    (c.0 + dx / 2.0, c.1 + dy / 2.0),
                ],
                c.2.filled(),
            )
        }))
        .map_err(fig_err)?;
    chart
        .draw_series(
            overlay
                .segments
                .iter()
                .map(|s| PathElement::new(s.to_vec(), BLACK.stroke_width(2))),
        )
        .map_err(fig_err)?;
    chart
        .draw_series(
            overlay
                .dots
                .iter()
                .map(|&d| Circle::new(d, 3, BLACK.filled())),
        )
        .map_err(fig_err)?;
    for line in &overlay.lines {
        let c = line.color;
        let series = chart
            .draw_series(std::iter::once(PathElement::new(
                line.points.clone(),
                c.stroke_width(3),
            )))
            .map_err(fig_err)?;
        if let Some(name) = &line.name {
            series.label(name.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(3))
            });
        }
    }
    // Labels on a white box, readable over any fill (about 8 px a letter).
    chart
        .draw_series(overlay.texts.iter().map(|(x, y, t)| {
            let w = 8 * t.chars().count() as i32 + 6;
            EmptyElement::at((*x, *y))
                + Rectangle::new([(0, -9), (w, 9)], WHITE.mix(0.85).filled())
                + Text::new(t.clone(), (3, -8), ("sans-serif", 15).into_font())
        }))
        .map_err(fig_err)?;
    let entries: Vec<(String, RGBColor)> =
        legend.iter().map(|(n, c)| (n.to_string(), *c)).collect();
    draw_key(&mut chart, path, &entries, 15)?;
    root.present().map_err(write_error(path))?;
    Ok(())
}

/// A chart on f64 axes of a bitmap figure.
pub(super) type Chart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The key, upper right: a filled box per entry, after the chart's own
/// labelled series.
pub(super) fn draw_key<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    path: &Path,
    entries: &[(String, RGBColor)],
    font: u32,
) -> Result<(), FigureError> {
    let fig_err = draw_error(path);
    let half = font as i32 / 2 - 2;
    for (name, color) in entries {
        let c = *color;
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(fig_err)?
            .label(name.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - half), (x + 16, y + half)], c.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", font))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(fig_err)?;
    Ok(())
}
