//! PNG figures: the Fig. 3 diagram and regime maps (plotters, embedded font).

use std::path::Path;

use plotters::prelude::*;

use crate::model::Params;

use super::error::{draw_error, write_error, FigureError};
use super::palette::{self, rgb};
use crate::analysis::{Curve, CurveKind, MapCell};

fn curve_color(kind: CurveKind) -> RGBColor {
    rgb(palette::curve(kind))
}

/// The diagram's caption: the paper's Fig. 3, or with the impacts it was
/// computed with (the areas are then the impacting regimes).
pub fn regime_map_title(impact: Option<&crate::sim::effects::ImpactLaw>) -> String {
    match impact {
        None => "Two-parameter bifurcation diagram (Fig. 3)".into(),
        Some(l) => format!(
            "Regime map with impacts (gap {:.3} mm, r = {:.2})",
            1e3 * l.gap,
            l.restitution
        ),
    }
}

/// Draws the curves (and optionally map cells under them) in (v, mu), with
/// the areas I-IV labelled at `labels` (v, mu, text), under `title`
/// ([`regime_map_title`]).
pub fn draw_regime_map(
    path: &Path,
    title: &str,
    p: &Params,
    curves: &[Curve],
    cells: &[MapCell],
    labels: &[(f64, f64, &str)],
) -> Result<(), FigureError> {
    crate::plot::register_fonts();
    let fig_err = draw_error(path);
    let v_max = p.vcr;
    let mu_max = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|q| q[1]))
        .chain(cells.iter().map(|c| c.mu))
        .fold(0.0_f64, f64::max)
        .max(0.1)
        * 1.05;
    // A map is framed by its cells' edges (a zoomed map fills the figure);
    // the curves alone by the paper's range from the origin.
    let (v_range, mu_range) = match cell_edges(cells) {
        Some(edges) => edges,
        None => ((0.0, v_max), (0.0, mu_max)),
    };
    let root = BitMapBackend::new(path, figure_size(cells)).into_drawing_area();
    root.fill(&WHITE).map_err(fig_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 26))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(60)
        .build_cartesian_2d(v_range.0..v_range.1, mu_range.0..mu_range.1)
        .map_err(fig_err)?;
    chart
        .configure_mesh()
        .x_desc("belt velocity v (m/s)")
        .y_desc("friction coefficient mu")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(fig_err)?;
    if !cells.is_empty() {
        let dv = cell_step(cells.iter().map(|c| c.v));
        let dm = cell_step(cells.iter().map(|c| c.mu));
        chart
            .draw_series(cells.iter().map(|c| {
                Rectangle::new(
                    [
                        (c.v - dv / 2.0, c.mu - dm / 2.0),
                        (c.v + dv / 2.0, c.mu + dm / 2.0),
                    ],
                    rgb(palette::map_class(c.class())).filled(),
                )
            }))
            .map_err(fig_err)?;
        // A key entry for every class the map shows (in legend order).
        for class in crate::analysis::MapClass::all() {
            if !cells.iter().any(|c| c.class() == class) {
                continue;
            }
            let fill = rgb(palette::map_class(class));
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                .map_err(fig_err)?
                .label(class.label())
                .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], fill.filled()));
        }
    }
    // plotters does not clip: draw only the runs of points inside the frame.
    let inside = |v: f64, mu: f64| {
        (v_range.0..=v_range.1).contains(&v) && (mu_range.0..=mu_range.1).contains(&mu)
    };
    // One key entry a kind (the impacting kinds may have several curves).
    let mut labelled_kinds: Vec<CurveKind> = Vec::new();
    for c in curves {
        let color = curve_color(c.kind);
        let runs = c
            .points
            .split(|q| !inside(q[0], q[1]))
            .filter(|r| r.len() >= 2);
        let mut labelled = labelled_kinds.contains(&c.kind);
        for run in runs {
            let series = chart
                .draw_series(LineSeries::new(
                    run.iter().map(|q| (q[0], q[1])),
                    color.stroke_width(3),
                ))
                .map_err(fig_err)?;
            if !labelled {
                labelled = true;
                labelled_kinds.push(c.kind);
                series.label(c.kind.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                });
            }
        }
    }
    for (v, mu, text) in labels.iter().filter(|(v, mu, _)| inside(*v, *mu)) {
        chart
            .draw_series(std::iter::once(Text::new(
                text.to_string(),
                (*v, *mu),
                ("sans-serif", 30).into_font(),
            )))
            .map_err(fig_err)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(fig_err)?;
    root.present().map_err(write_error(path))?;
    Ok(())
}

/// 900 x 700, or larger so that every map cell gets at least a pixel
/// (the plot area is the figure less about 100 x 130 pixels of margins).
fn figure_size(cells: &[MapCell]) -> (u32, u32) {
    let count = |values: Vec<f64>| {
        let mut v = values;
        v.sort_by(f64::total_cmp);
        v.dedup();
        v.len() as u32
    };
    if cells.is_empty() {
        return (900, 700);
    }
    let nv = count(cells.iter().map(|c| c.v).collect());
    let nm = count(cells.iter().map(|c| c.mu).collect());
    // The axes reach 2-5% past the cells: 10% spare keeps a pixel per cell.
    ((nv + nv / 10 + 110).max(900), (nm + nm / 10 + 140).max(700))
}

/// The (v, mu) ranges the cells cover, to their edges; None without cells.
fn cell_edges(cells: &[MapCell]) -> Option<((f64, f64), (f64, f64))> {
    if cells.is_empty() {
        return None;
    }
    let range = |x: &dyn Fn(&MapCell) -> f64| {
        let lo = cells.iter().map(x).fold(f64::INFINITY, f64::min);
        let hi = cells.iter().map(x).fold(f64::NEG_INFINITY, f64::max);
        let h = 0.5 * cell_step(cells.iter().map(x));
        (lo - h, hi + h)
    };
    let (v, mu) = (range(&|c| c.v), range(&|c| c.mu));
    let ok = |(a, b): (f64, f64)| a.is_finite() && b.is_finite() && b > a;
    (ok(v) && ok(mu)).then_some((v, mu))
}

/// The grid spacing of a set of axis values.
fn cell_step(values: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    if v.len() < 2 {
        0.01
    } else {
        (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64
    }
}
