//! The design map's plane for the impacting orbits' curves: the plane of
//! its two axes and the curves' starts among its stable periodic cells.

use crate::analysis::{CurvePlane, PlaneStart};

use super::map::{DesignAxis, DesignCell};

/// The fewest cells a family needs to seed curves: one the map resolves.
/// (A family of a cell or two is often a long orbit, k = 8 say, whose
/// branches take 10 s and more each.)
const FAMILY_CELLS: usize = 3;

/// Up to three cells of each periodic family the map found stable (the
/// same impacts per period and a period within 10 %) on at least
/// [`FAMILY_CELLS`] cells, spread over its cells in row order: the
/// curves' starts.
pub fn design_curve_starts(cells: &[DesignCell]) -> Vec<PlaneStart> {
    type Family = (usize, f64, Vec<PlaneStart>);
    let mut families: Vec<Family> = Vec::new();
    for c in cells {
        for m in &c.merits {
            let (Some(k), Some(t), Some(x0), true) =
                (m.impacts_per_period, m.period, m.orbit_state, m.stable)
            else {
                continue;
            };
            let start = PlaneStart {
                at: [c.x, c.y],
                x0,
                impacts: k,
            };
            let same = |f: &&mut Family| f.0 == k && (f.1 - t).abs() < 0.1 * f.1;
            match families.iter_mut().find(same) {
                Some(f) => f.2.push(start),
                None => families.push((k, t, vec![start])),
            }
        }
    }
    families
        .into_iter()
        .filter(|(_, _, v)| v.len() >= FAMILY_CELLS)
        .flat_map(|(_, _, v)| {
            let n = v.len();
            let mut picks = vec![0, n / 2, n - 1];
            picks.dedup();
            picks.into_iter().map(move |i| v[i])
        })
        .collect()
}

/// The plane of the map's axes, its chord a quarter of a cell (the
/// polyline is drawn over the cells).
pub fn design_plane(x: &DesignAxis, y: &DesignAxis) -> CurvePlane {
    let span = |a: &DesignAxis| (a.start.min(a.end), a.start.max(a.end));
    let (xr, yr) = (span(x), span(y));
    let cell = |a: &DesignAxis, (lo, hi): (f64, f64)| (hi - lo) / (a.count.max(2) - 1) as f64 / 4.0;
    CurvePlane {
        axes: [x.param, y.param],
        ranges: [xr, yr],
        chord: [cell(x, xr), cell(y, yr)],
    }
}
