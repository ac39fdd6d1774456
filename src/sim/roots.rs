//! Root finding and minimisation of a scalar function of time on one step.

/// Finds the first crossing of g from >= 0 to < 0 in [ta, tb] given
/// g(ta) >= 0 > g(tb). Returns (left, right) bracketing the root with
/// g(left) >= 0 > g(right) and right - left <= tol (Illinois method,
/// falling back to bisection when it stalls).
pub fn bracket_root(
    mut g: impl FnMut(f64) -> f64,
    mut ta: f64,
    mut ga: f64,
    mut tb: f64,
    mut gb: f64,
    tol: f64,
) -> (f64, f64) {
    let mut side = 0i8;
    for _ in 0..200 {
        if tb - ta <= tol {
            break;
        }
        // Regula falsi point, kept away from the ends.
        let mut t = (ta * gb - tb * ga) / (gb - ga);
        let w = tb - ta;
        if !(t > ta + 0.01 * w && t < tb - 0.01 * w && t.is_finite()) {
            t = 0.5 * (ta + tb);
        }
        if t <= ta || t >= tb {
            break;
        }
        let gt = g(t);
        if gt >= 0.0 {
            ta = t;
            ga = gt;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            tb = t;
            gb = gt;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    (ta, tb)
}

/// Golden-section search for the minimum of g on [a, b]; stops early and
/// returns as soon as a negative value is seen. Returns (t, g(t)).
pub fn min_or_negative(mut g: impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_8;
    let (mut a, mut b) = (a, b);
    let mut c = b - R * (b - a);
    let mut d = a + R * (b - a);
    let (mut gc, mut gd) = (g(c), g(d));
    for _ in 0..80 {
        if gc < 0.0 {
            return (c, gc);
        }
        if gd < 0.0 {
            return (d, gd);
        }
        if (b - a).abs() <= 1e-14 * b.abs().max(1.0) {
            break;
        }
        if gc < gd {
            b = d;
            d = c;
            gd = gc;
            c = b - R * (b - a);
            gc = g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + R * (b - a);
            gd = g(d);
        }
    }
    if gc < gd {
        (c, gc)
    } else {
        (d, gd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bracket closes on a known root to the requested width.
    #[test]
    fn finds_known_root() {
        let g = |t: f64| 1.0 - t * t * t;
        let (a, b) = bracket_root(g, 0.0, 1.0, 2.0, -7.0, 1e-14);
        assert!(b - a <= 1e-14 && a <= 1.0 && b >= 1.0 - 1e-14, "{a} {b}");
        assert!(g(a) >= 0.0 && g(b) < 0.0);
    }

    /// A dip below zero between two positive ends is found.
    #[test]
    fn finds_a_dip() {
        let g = |t: f64| (t - 0.3).powi(2) - 1e-6;
        let (t, gt) = min_or_negative(g, 0.0, 1.0);
        assert!(gt < 0.0 && (t - 0.3).abs() < 1e-3);
    }
}
