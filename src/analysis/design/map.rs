//! The design map (`stickslip design`): the figure of merit over two
//! parameters of the impacting machine, warm-started along each row.
//!
//! # How a row is computed
//! Each row (one value of the y parameter) runs along x: its first cell
//! from the stuck start only, every later cell from the stuck start and
//! from the orbit the cell before it settled on (see [`merit_at`]). Where
//! the two reach different attractors the cell lists both (coexisting).
//! The seed passed on is the neighbour start's attractor when it was a
//! new one (the row follows that branch), else the stuck start's. Rows
//! are independent, so a tile of rows holds exactly the cells the whole
//! map has there, and rows run in parallel.

use std::ops::Range;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{Machine, MachineParam, State};

use super::merit::{merit_at, Merit, MeritClass};
use crate::analysis::{grid_value, AnalysisError, AnalysisOptions};

/// One axis of a design map: `count` values of `param` from `start` to
/// `end` (both included, [`grid_value`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignAxis {
    pub param: MachineParam,
    pub start: f64,
    pub end: f64,
    pub count: usize,
}

impl DesignAxis {
    /// The i-th value.
    pub fn value(&self, i: usize) -> f64 {
        grid_value(self.start, self.end, self.count, i)
    }

    /// Every value, in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count).map(|i| self.value(i)).collect()
    }

    /// The step between neighbouring values (1 for a single value, as
    /// the cell maps take it): a cell's width.
    pub fn step(&self) -> f64 {
        if self.count > 1 {
            (self.end - self.start) / (self.count - 1) as f64
        } else {
            1.0
        }
    }
}

/// One cell: the attractors found there, the stuck start's first.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignCell {
    pub x: f64,
    pub y: f64,
    pub merits: Vec<Merit>,
    /// Why the cell has no merit (the analysis failed there).
    pub error: Option<String>,
}

impl DesignCell {
    /// The attractor the map shows: the stuck start's.
    pub fn shown(&self) -> Option<&Merit> {
        self.merits.first()
    }

    /// Whether two attractors were found.
    pub fn coexisting(&self) -> bool {
        self.merits.len() > 1
    }

    /// What the class boundaries separate: the shown attractor's class and
    /// impacts per period (None for a failed cell).
    pub fn class_key(&self) -> Option<(MeritClass, Option<usize>)> {
        self.shown().map(|m| (m.class, m.impacts_per_period))
    }

    /// The state a neighbour starts from (see the module docs).
    fn seed(&self) -> Option<State> {
        self.merits.iter().rev().find_map(|m| m.orbit_state)
    }
}

/// The machine at cell (x, y).
pub fn design_machine(
    m: &Machine,
    (xa, ya): (&DesignAxis, &DesignAxis),
    (x, y): (f64, f64),
) -> Result<Machine, AnalysisError> {
    let at_x = xa.param.with(m, x)?;
    Ok(ya.param.with(&at_x, y)?)
}

/// Refuses axes that cannot make a design map, before any work: no impact
/// law, one parameter on both axes, an empty or reversed range.
pub fn validate_design(m: &Machine, x: &DesignAxis, y: &DesignAxis) -> Result<(), AnalysisError> {
    let bad = |name, why: String| Err(AnalysisError::Setting { name, why });
    if m.impact.is_none() {
        return bad(
            "impact-gap",
            "the design map is the impacts' power: give the impact law".into(),
        );
    }
    if x.param == y.param {
        return bad(
            "y",
            format!("is {} as --x is: two different parameters", x.param.name()),
        );
    }
    for (name, a) in [("x", x), ("y", y)] {
        if a.count == 0 {
            return bad(name, "needs at least one point".into());
        }
        if a.start.partial_cmp(&a.end) != Some(std::cmp::Ordering::Less) {
            return bad(name, format!("needs A < B, got {}:{}", a.start, a.end));
        }
    }
    Ok(())
}

/// Rows `rows` of the design map (all x values each), in row order; cells
/// done are counted in `opts.cancel`'s progress (on from what it holds:
/// the caller sets the total, so a map run in parts counts as one). A
/// cell whose analysis fails holds the reason; a cancel stops the whole map.
pub fn design_rows(
    m: &Machine,
    (x, y): (&DesignAxis, &DesignAxis),
    rows: Range<usize>,
    opts: &AnalysisOptions,
) -> Result<Vec<DesignCell>, AnalysisError> {
    validate_design(m, x, y)?;
    let rows: Vec<Vec<DesignCell>> = rows
        .into_par_iter()
        .map(|j| design_row(m, (x, y), j, opts))
        .collect::<Result<_, _>>()?;
    Ok(rows.into_iter().flatten().collect())
}

/// Row `j`, warm-started along x.
fn design_row(
    m: &Machine,
    (xa, ya): (&DesignAxis, &DesignAxis),
    j: usize,
    opts: &AnalysisOptions,
) -> Result<Vec<DesignCell>, AnalysisError> {
    let yv = ya.value(j);
    let mut seed: Option<State> = None;
    let mut row = Vec::with_capacity(xa.count);
    for i in 0..xa.count {
        let xv = xa.value(i);
        let found = design_machine(m, (xa, ya), (xv, yv))
            .and_then(|cell| merit_at(&cell, seed.as_ref(), &with_law(opts, &cell)));
        let cell = match found {
            Ok(merits) => DesignCell {
                x: xv,
                y: yv,
                merits,
                error: None,
            },
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            Err(e) => DesignCell {
                x: xv,
                y: yv,
                merits: Vec::new(),
                error: Some(e.to_string()),
            },
        };
        seed = cell.seed();
        row.push(cell);
        opts.cancel.advance();
    }
    Ok(row)
}

/// The options with the cell's impact law (the gap and restitution may
/// be the axes).
fn with_law(opts: &AnalysisOptions, m: &Machine) -> AnalysisOptions {
    AnalysisOptions {
        impact: m.impact,
        ..opts.clone()
    }
}
