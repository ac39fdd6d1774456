//! What a map cell can hold: the rules every cell a run writes obeys, so
//! that `map merge` can refuse a tile line that no run wrote (edited by
//! hand, cut, or from another program) instead of drawing it.

use std::fmt;

use super::{MapCell, Regime};

/// Why a cell cannot be one a run wrote.
#[derive(Debug, Clone, PartialEq)]
pub enum CellFault {
    /// A cycle's regime without its period.
    NoPeriod(Regime),
    /// The equilibrium with a period.
    PeriodAtRest,
    /// A stick fraction outside [0, 1].
    StickFraction(f64),
    /// A slipping motion that sticks.
    SticksWhileSlipping(Regime, f64),
    /// min y above the belt speed its figures were computed at.
    MinYAboveV { min_y: f64, v: f64 },
}

impl fmt::Display for CellFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CellFault::NoPeriod(r) => write!(
                f,
                "a {r} cell without a period: every {r} cell is a periodic orbit, written with \
                 its period"
            ),
            CellFault::PeriodAtRest => write!(
                f,
                "an I cell (the stable equilibrium) with a period: an equilibrium has none"
            ),
            CellFault::StickFraction(s) => {
                write!(
                    f,
                    "stick fraction {s} is not a fraction of the time in [0, 1]"
                )
            }
            CellFault::SticksWhileSlipping(r, s) => write!(
                f,
                "a {r} cell with a stick fraction of {s}: {r} slips throughout"
            ),
            CellFault::MinYAboveV { min_y, v } => write!(
                f,
                "min y = {min_y} above the belt speed v = {v}: y = x1' + v, and a bounded x1 \
                 makes x1' <= 0 somewhere, so min y <= v"
            ),
        }
    }
}

impl std::error::Error for CellFault {}

/// Whether a regime names a periodic orbit, which is written with its
/// period (`other` may or may not be periodic).
fn periodic(r: Regime) -> bool {
    !matches!(r, Regime::I | Regime::Other)
}

/// Checks `cell` against what a run writes. `v_bound` is the largest belt
/// speed its figures can come from: its own v where it was computed, the
/// map's largest where an adaptive map filled it from a corner (whose
/// figures it carries). NaN figures (a failed cell) are not checked here.
pub fn check_cell(cell: &MapCell, v_bound: f64) -> Result<(), CellFault> {
    let r = cell.regime;
    if periodic(r) && cell.period.is_none() {
        return Err(CellFault::NoPeriod(r));
    }
    if r == Regime::I && cell.period.is_some() {
        return Err(CellFault::PeriodAtRest);
    }
    let s = cell.stick_fraction;
    if !s.is_nan() && !(0.0..=1.0).contains(&s) {
        return Err(CellFault::StickFraction(s));
    }
    if matches!(r, Regime::I | Regime::II) && s > 0.0 {
        return Err(CellFault::SticksWhileSlipping(r, s));
    }
    // Rounding: min y and v are written to the digit, min y = v at rest.
    if cell.min_y > v_bound + 1e-12 * v_bound.abs().max(1.0) {
        return Err(CellFault::MinYAboveV {
            min_y: cell.min_y,
            v: v_bound,
        });
    }
    Ok(())
}
