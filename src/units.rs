//! Figures as people read them: a value with its unit at a sensible
//! precision (four significant digits, an SI prefix for the decade), and
//! "none" where there is none. The readouts and the CLI print through here
//! so that no figure overflows its panel (1e20 m is "1.000e20 m", not
//! twenty-one digits).

/// `value` with `unit` at four significant digits, e.g. "12.35 ms",
/// "0.3000", "-1.200 kN", "1.000e20 m"; "none" for None, "not a number"
/// and "+inf"/"-inf" where so.
pub fn quantity(value: Option<f64>, unit: &str) -> String {
    let Some(x) = value else {
        return "none".into();
    };
    number(x, unit)
}

/// Simulated time as a steady clock, "   4.000 s" (millisecond resolution
/// up to 10^6 s, then scientific).
pub fn clock(t: f64) -> String {
    if t.is_finite() && t.abs() < 1e6 {
        format!("{t:8.3} s")
    } else {
        format!("{t:.3e} s")
    }
}

/// A plain number (no unit) at four significant digits.
pub fn plain(x: f64) -> String {
    number(x, "")
}

fn number(x: f64, unit: &str) -> String {
    if x.is_nan() {
        return "not a number".into();
    }
    if x.is_infinite() {
        let s = if x > 0.0 { "+inf" } else { "-inf" };
        return join(s.into(), unit);
    }
    if x == 0.0 {
        return join("0".into(), unit);
    }
    let a = x.abs();
    // SI prefixes for units that take them, over the range they cover.
    if !unit.is_empty() && takes_prefix(unit) && (1e-9..1e9).contains(&a) {
        let (scale, prefix) = prefix_for(a);
        return join(sig4(x / scale), &format!("{prefix}{unit}"));
    }
    if (1e-3..1e5).contains(&a) {
        join(sig4(x), unit)
    } else {
        join(format!("{x:.3e}"), unit)
    }
}

/// Units written with an SI prefix (not %, not dimensionless, not /s rates).
fn takes_prefix(unit: &str) -> bool {
    matches!(unit, "s" | "m" | "N" | "m/s" | "J" | "W" | "Hz" | "kg")
}

fn prefix_for(a: f64) -> (f64, &'static str) {
    const P: [(f64, &str); 7] = [
        (1e6, "M"),
        (1e3, "k"),
        (1.0, ""),
        (1e-3, "m"),
        (1e-6, "u"),
        (1e-9, "n"),
        (1e-12, "p"),
    ];
    for (scale, name) in P {
        if a >= scale * (1.0 - 5e-5) {
            return (scale, name);
        }
    }
    (1e-12, "p")
}

/// Four significant digits, fixed notation (for 1e-3 <= |x| < 1e5).
fn sig4(x: f64) -> String {
    let a = x.abs();
    // Rounding may carry into the next decade (999.96 -> 1000).
    let digits = if a == 0.0 {
        0
    } else {
        let e = a.log10().floor() as i32;
        let rounded = (a / 10f64.powi(e - 3)).round() * 10f64.powi(e - 3);
        let e = rounded.log10().floor() as i32;
        (3 - e).max(0) as usize
    };
    format!("{x:.digits$}")
}

fn join(number: String, unit: &str) -> String {
    if unit.is_empty() {
        number
    } else {
        format!("{number} {unit}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed cases: prefixes, precision, rounding into the next decade,
    /// huge and tiny values, none, NaN and infinities.
    #[test]
    fn formats_with_unit_and_precision() {
        assert_eq!(quantity(Some(0.012345), "s"), "12.35 ms");
        assert_eq!(quantity(Some(1.0), "s"), "1.000 s");
        assert_eq!(quantity(Some(-1200.0), "N"), "-1.200 kN");
        assert_eq!(quantity(Some(0.3), ""), "0.3000");
        assert_eq!(quantity(Some(999.96), "s"), "1.000 ks");
        assert_eq!(quantity(Some(1e20), "m"), "1.000e20 m");
        assert_eq!(quantity(Some(1e-20), "m"), "1.000e-20 m");
        assert_eq!(quantity(None, "s"), "none");
        assert_eq!(quantity(Some(f64::NAN), "s"), "not a number");
        assert_eq!(quantity(Some(f64::INFINITY), "m"), "+inf m");
        assert_eq!(quantity(Some(0.0), "m/s"), "0 m/s");
        assert_eq!(plain(12.5), "12.50");
        assert_eq!(quantity(Some(45.0), "%"), "45.00 %");
        assert_eq!(clock(4.0), "   4.000 s");
        assert_eq!(clock(2e7), "2.000e7 s");
    }

    /// No figure is longer than a readout column holds, whatever the value.
    #[test]
    fn every_figure_is_short() {
        let mut x = 1e-300_f64;
        while x < 1e300 {
            for v in [x, -x, x * 3.7, -x * 9.9996] {
                for unit in ["", "s", "m/s", "%", "/s"] {
                    let s = quantity(Some(v), unit);
                    assert!(s.len() <= 16, "{v} {unit}: `{s}`");
                    let back: f64 = s.split_whitespace().next().unwrap().parse().unwrap();
                    let scale =
                        s.split_whitespace()
                            .nth(1)
                            .map_or(1.0, |u| match u.chars().next() {
                                Some('M') if u.len() > 1 && unit.len() < u.len() => 1e6,
                                Some('k') if unit.len() < u.len() => 1e3,
                                Some('m') if unit.len() < u.len() => 1e-3,
                                Some('u') if unit.len() < u.len() => 1e-6,
                                Some('n') if unit.len() < u.len() => 1e-9,
                                _ => 1.0,
                            });
                    let rel = (back * scale - v).abs() / v.abs();
                    assert!(rel < 1e-3, "{v} {unit}: `{s}` reads back {}", back * scale);
                }
            }
            x *= 7.3;
        }
    }
}
