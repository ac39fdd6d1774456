//! The Design view's words: a cell under the pointer and the optimum
//! with its margins.

use crate::analysis::{class_text, DesignCell, Limit, Margin, Merit, PowerOptimum};

use super::job::DesignGrid;

/// One attractor's figures: power, blow energy, impacts per second, class.
pub fn merit_text(m: &Merit) -> String {
    let stable = if m.stable { "stable" } else { "not stable" };
    format!(
        "{:.4} W, {:.3e} J per blow, {:.2} impacts/s: {} ({stable})",
        m.delivered_power, m.blow_energy, m.impacts_per_second, m.label
    )
}

/// The cell under the pointer: where it is and each attractor found
/// there (a coexisting cell names both, the shown one first); a cell of
/// a row not computed yet says so.
pub fn cell_text(g: &DesignGrid, (x, y): (f64, f64), cell: Option<&DesignCell>) -> String {
    let at = format!(
        "{} = {x:.4}, {} = {y:.4}",
        g.x.param.name(),
        g.y.param.name()
    );
    let Some(c) = cell else {
        return format!("{at}: not computed yet");
    };
    if let Some(e) = &c.error {
        return format!("{at}: failed ({e})");
    }
    let kind = class_text(c.class_key());
    let all: Vec<String> = c.merits.iter().map(merit_text).collect();
    match all.len() {
        0 => format!("{at}: {kind}"),
        1 => format!("{at}: {}", all[0]),
        n => format!("{at}: {n} attractors; shown {}", all.join("; also ")),
    }
}

/// The margin to one limit: its distance and what it is.
fn side(l: &Limit, d: f64) -> String {
    match l {
        Limit::Bound { .. } => format!("{d:.2e} to the box's edge"),
        other => format!("{d:.2e} to the {} at {:.4}", other.label(), other.value()),
    }
}

/// The margins in one parameter, below and above.
pub fn margin_text(g: &Margin) -> String {
    format!(
        "{}: -{}, +{}",
        g.param,
        side(&g.below, g.below_margin),
        side(&g.above, g.above_margin)
    )
}

/// The optimum in one line: where, what it delivers, what it took and
/// the margins (or why there are none).
pub fn optimum_text(o: &PowerOptimum) -> String {
    let at: Vec<String> = o
        .vary
        .iter()
        .zip(&o.at)
        .map(|(p, x)| format!("{p} = {x:.5}"))
        .collect();
    let mut s = format!(
        "optimum {}: {}; {} evaluations",
        at.join(", "),
        merit_text(&o.merit),
        o.evaluations
    );
    if !o.converged {
        s += " (NOT converged: the budget ran out)";
    }
    if let Some(note) = &o.margin_note {
        s += &format!("; margins: {note}");
    } else if !o.margins.is_empty() {
        let m: Vec<String> = o.margins.iter().map(margin_text).collect();
        s += &format!("; margins {}", m.join("; "));
    }
    s
}
