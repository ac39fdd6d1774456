//! What a design map shows, decided once for `stickslip design` (JSON and
//! PNG), `design merge` and the app's design view: the best cell, the
//! class boundaries, the coexisting cells and each class's label.

use serde::Serialize;

use super::map::{DesignAxis, DesignCell};
use super::merit::{Merit, MeritClass};

/// What the class boundaries separate: a cell's shown class and impacts
/// per period (None: the analysis failed there).
pub type ClassKey = Option<(MeritClass, Option<usize>)>;

/// A class's short name on the map: "k = 2" for a periodic orbit of 2
/// impacts per period, else the class's word.
pub fn class_text(key: ClassKey) -> String {
    match key {
        Some((MeritClass::Periodic, Some(k))) => format!("k = {k}"),
        Some((class, _)) => class.name().into(),
        None => "failed".into(),
    }
}

/// What one cell shows: its place, its class, its power, whether two
/// attractors were found there (from a [`DesignCell`] or a CSV line).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignPixel {
    pub x: f64,
    pub y: f64,
    /// Class and impacts per period (None: the analysis failed).
    pub key: ClassKey,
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

/// The best cell: the largest delivered power on a stable attractor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BestCell<'a> {
    pub x: f64,
    pub y: f64,
    pub merit: &'a Merit,
}

/// The largest finite delivered power on a stable attractor over every
/// attractor of every cell (a coexisting cell's second attractor counts:
/// the map found it, from the neighbour's orbit). Of equal powers the
/// last in row order.
pub fn best_cell<'a>(cells: impl IntoIterator<Item = &'a DesignCell>) -> Option<BestCell<'a>> {
    cells
        .into_iter()
        .flat_map(|c| c.merits.iter().map(move |m| (c, m)))
        .filter(|(_, m)| m.stable && m.delivered_power.is_finite())
        .max_by(|a, b| a.1.delivered_power.total_cmp(&b.1.delivered_power))
        .map(|(c, merit)| BestCell {
            x: c.x,
            y: c.y,
            merit,
        })
}

/// What is drawn over the cells, in the axes' values.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DesignMarks {
    /// Cell edges between computed neighbours of different classes.
    pub boundaries: Vec<[[f64; 2]; 2]>,
    /// Cells where two attractors were found.
    pub coexisting: Vec<[f64; 2]>,
    /// Each class's name, at its cell nearest the centroid of its cells
    /// (distances in cell steps).
    pub labels: Vec<([f64; 2], String)>,
}

/// The boundaries, dots and labels over the grid of `x` and `y`:
/// `cells` in row order (y outer), None where not computed yet.
pub fn design_marks(x: &DesignAxis, y: &DesignAxis, cells: &[Option<DesignPixel>]) -> DesignMarks {
    let (nx, ny) = (x.count, y.count);
    let (dx, dy) = (x.step(), y.step());
    let at = |i: usize, j: usize| {
        (i < nx && j < ny)
            .then(|| cells.get(j * nx + i))
            .flatten()
            .and_then(Option::as_ref)
    };
    let differ = |c: &DesignPixel, n: Option<&DesignPixel>| n.is_some_and(|n| n.key != c.key);
    let mut marks = DesignMarks::default();
    for j in 0..ny {
        for i in 0..nx {
            let Some(c) = at(i, j) else { continue };
            if differ(c, at(i + 1, j)) {
                let e = c.x + 0.5 * dx;
                marks
                    .boundaries
                    .push([[e, c.y - 0.5 * dy], [e, c.y + 0.5 * dy]]);
            }
            if differ(c, at(i, j + 1)) {
                let e = c.y + 0.5 * dy;
                marks
                    .boundaries
                    .push([[c.x - 0.5 * dx, e], [c.x + 0.5 * dx, e]]);
            }
            if c.coexisting {
                marks.coexisting.push([c.x, c.y]);
            }
        }
    }
    marks.labels = labels(cells.iter().flatten(), (dx, dy));
    marks
}

/// Each class named once, at the cell nearest the centroid of its cells
/// (inside the class, whatever its shape), in order of first appearance.
fn labels<'a>(
    cells: impl Iterator<Item = &'a DesignPixel> + Clone,
    (dx, dy): (f64, f64),
) -> Vec<([f64; 2], String)> {
    let mut keys: Vec<ClassKey> = Vec::new();
    for p in cells.clone() {
        if !keys.contains(&p.key) {
            keys.push(p.key);
        }
    }
    keys.into_iter()
        .filter_map(|key| {
            let own: Vec<&DesignPixel> = cells.clone().filter(|p| p.key == key).collect();
            let n = own.len() as f64;
            let (cx, cy) = own
                .iter()
                .fold((0.0, 0.0), |(a, b), p| (a + p.x / n, b + p.y / n));
            let d = |p: &&&DesignPixel| ((p.x - cx) / dx).powi(2) + ((p.y - cy) / dy).powi(2);
            let p = own.iter().min_by(|a, b| d(a).total_cmp(&d(b)))?;
            Some(([p.x, p.y], class_text(key)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::MachineParam;

    fn axis(count: usize) -> DesignAxis {
        DesignAxis {
            param: MachineParam::Gap,
            start: 0.0,
            end: (count - 1) as f64,
            count,
        }
    }

    fn pixel(x: f64, y: f64, k: usize) -> Option<DesignPixel> {
        Some(DesignPixel {
            x,
            y,
            key: Some((MeritClass::Periodic, Some(k))),
            power: 1.0,
            coexisting: false,
        })
    }

    /// Two classes side by side: one boundary per row between them, none
    /// to a row not computed, each class labelled once.
    #[test]
    fn marks_separate_classes_of_computed_cells_only() {
        let (x, y) = (axis(2), axis(2));
        let cells = [pixel(0.0, 0.0, 1), pixel(1.0, 0.0, 2), None, None];
        let m = design_marks(&x, &y, &cells);
        assert_eq!(m.boundaries, vec![[[0.5, -0.5], [0.5, 0.5]]]);
        assert!(m.coexisting.is_empty());
        let names: Vec<&str> = m.labels.iter().map(|l| l.1.as_str()).collect();
        assert_eq!(names, ["k = 1", "k = 2"]);
    }
}
