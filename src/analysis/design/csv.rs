//! The design map as CSV: one line per cell in row order (y outer, x
//! inner), the shown attractor's merit and, in a coexisting cell, the
//! other's class and power. No field holds a comma, so `design merge`
//! reads the lines as they are.

use serde::Serialize;

use super::map::{DesignAxis, DesignCell};
use super::merit::Merit;
use crate::table::{csv_text, num, opt, Shown};

/// The columns after the two parameters.
pub const DESIGN_COLUMNS: &str = "class,impacts_per_period,period,impacts_per_second,\
impact_velocity,blow_energy,delivered_power,stable,coexisting,other_class,\
other_delivered_power,detail";

/// The header line: the axes' parameter names, then [`DESIGN_COLUMNS`].
pub fn design_header(x: &DesignAxis, y: &DesignAxis) -> String {
    format!("{},{},{DESIGN_COLUMNS}", x.param.name(), y.param.name())
}

#[derive(Serialize, Default)]
struct Row {
    x: Shown<f64>,
    y: Shown<f64>,
    class: &'static str,
    impacts_per_period: Option<usize>,
    period: Option<Shown<f64>>,
    impacts_per_second: Option<Shown<f64>>,
    impact_velocity: Option<Shown<f64>>,
    blow_energy: Option<Shown<f64>>,
    delivered_power: Option<Shown<f64>>,
    stable: Option<bool>,
    coexisting: bool,
    other_class: Option<&'static str>,
    other_delivered_power: Option<Shown<f64>>,
    detail: String,
}

/// A text as one CSV field that never needs quoting.
fn field(s: &str) -> String {
    s.replace([',', '"', '\n'], ";")
}

/// One attractor in a detail: its label and power.
fn short(m: &Merit) -> String {
    format!("{} ({:.4} W)", m.label, m.delivered_power)
}

fn row(c: &DesignCell) -> Row {
    let mut r = Row {
        x: num(c.x),
        y: num(c.y),
        class: "failed",
        ..Row::default()
    };
    let Some(m) = c.shown() else {
        r.detail = field(c.error.as_deref().unwrap_or("no attractor"));
        return r;
    };
    r.class = m.class.name();
    r.impacts_per_period = m.impacts_per_period;
    r.period = opt(m.period);
    r.impacts_per_second = Some(num(m.impacts_per_second));
    r.impact_velocity = Some(num(m.impact_velocity));
    r.blow_energy = Some(num(m.blow_energy));
    r.delivered_power = Some(num(m.delivered_power));
    r.stable = Some(m.stable);
    r.coexisting = c.coexisting();
    r.detail = field(&m.label);
    if let Some(o) = c.merits.get(1) {
        r.other_class = Some(o.class.name());
        r.other_delivered_power = Some(num(o.delivered_power));
        let names: Vec<String> = c.merits.iter().map(short).collect();
        r.detail = field(&format!("coexisting: {}", names.join(" | ")));
    }
    r
}

/// The cells' lines, with the header line first when `header`.
pub fn design_csv(x: &DesignAxis, y: &DesignAxis, cells: &[DesignCell], header: bool) -> String {
    let body = csv_text(cells.iter().map(row), false);
    if header {
        format!("{}\n{body}", design_header(x, y))
    } else {
        body
    }
}
