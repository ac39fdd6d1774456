//! Root finding and minimisation of a scalar function of time on one step,
//! and the one bisection on a predicate that every scalar bracket uses.

/// Bisection of [lo, hi] on a predicate: `low(x)` says x lies on lo's side
/// of the root. Halves the bracket at most `iters` times, stopping once
/// hi - lo <= rel * |hi| (rel 0: only the iterations end it); returns the
/// final (lo, hi).
pub fn bisect(
    mut low: impl FnMut(f64) -> bool,
    mut lo: f64,
    mut hi: f64,
    iters: usize,
    rel: f64,
) -> (f64, f64) {
    for _ in 0..iters {
        let mid = 0.5 * (lo + hi);
        if low(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= rel * hi.abs() {
            break;
        }
    }
    (lo, hi)
}

/// Finds the first crossing of g from >= 0 to < 0 in [ta, tb] given
/// g(ta) >= 0 > g(tb). Returns (left, right) bracketing the root with
/// g(left) >= 0 > g(right) and right - left <= tol (Illinois method;
/// bisection only where the secant point is not finite).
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
        // Regula falsi point, at least tol/2 inside the bracket: once the
        // estimate is within tol of the root the next point lands across it
        // and closes the bracket. (Keeping it a fixed fraction of the width
        // away from the ends instead turns every late iteration into a
        // bisection, ~45 evaluations per root instead of ~10.)
        let mut t = (ta * gb - tb * ga) / (gb - ga);
        if !t.is_finite() {
            t = 0.5 * (ta + tb);
        }
        t = t.clamp(ta + 0.5 * tol, tb - 0.5 * tol);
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

/// Brent's minimisation (golden sections with parabolic steps) of g on
/// [a, b]; returns as soon as a negative value is seen. Returns (t, g(t)).
///
/// The search ends when the bracket is 1e-7 of the step: near a minimum g
/// is flat, so the value found is within ~(1e-7 h)^2 g'' of the true
/// minimum, far below anything a tolerance can resolve; a minimum closer
/// to zero than that is a tangency either answer describes. A smooth dip
/// takes ~10 evaluations (golden sections alone took ~35).
pub fn min_or_negative(mut g: impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    const C: f64 = 0.381_966_011_250_105_1;
    let tol = 1e-7 * (b - a).abs();
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + C * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = g(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        if fx < 0.0 {
            break;
        }
        let m = 0.5 * (a + b);
        let tol2 = 2.0 * tol;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            // Parabola through (v, fv), (w, fw), (x, fx).
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol.copysign(m - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= m { a - x } else { b - x };
            d = C * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let fu = g(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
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

    /// The Illinois iteration keeps its superlinear convergence: a smooth
    /// simple root in a step-sized bracket is closed to 4 ulp in far fewer
    /// evaluations than bisection's ~45 (event location runs this per event).
    #[test]
    fn converges_superlinearly() {
        // Brackets as event location makes them: one cell (1/8) of a step,
        // the guard a smooth curve (here an oscillation at 25 rad/s).
        for (root, cell) in [(0.3, 6e-3), (37.004_1, 2e-3), (5.000_000_1, 1e-4)] {
            let f = |t: f64| -(25.0 * (t - root)).sin() - 0.5 * (25.0 * (t - root)).powi(2);
            let (t0, t1) = (root - 0.6 * cell, root + 0.4 * cell);
            let mut n = 0;
            let g = |t: f64| {
                n += 1;
                f(t)
            };
            let tol = 4.0 * f64::EPSILON * t1.abs().max(1.0);
            let (a, b) = bracket_root(g, t0, f(t0), t1, f(t1), tol);
            assert!(b - a <= tol && f(a) >= 0.0 && f(b) < 0.0, "{a} {b}");
            assert!(n <= 12, "{n} evaluations for root {root}");
        }
        // A root exactly at the left end closes at once.
        let (a, b) = bracket_root(|t| -t, 0.0, 0.0, 1e-3, -1e-3, 1e-15);
        assert!(a == 0.0 && b - a <= 1e-15, "{a} {b}");
    }

    /// A dip below zero between two positive ends is found.
    #[test]
    fn finds_a_dip() {
        let g = |t: f64| (t - 0.3).powi(2) - 1e-6;
        let (t, gt) = min_or_negative(g, 0.0, 1.0);
        assert!(gt < 0.0 && (t - 0.3).abs() < 1e-3);
    }

    /// A smooth positive minimum is located to the search's tolerance in
    /// few evaluations (the dip test runs this once per cycle).
    #[test]
    fn locates_a_positive_minimum_cheaply() {
        let mut n = 0;
        let (t, gt) = min_or_negative(
            |t: f64| {
                n += 1;
                1e-3 + (1.0 - (25.0 * (t - 0.0123)).cos())
            },
            0.0,
            0.03,
        );
        assert!(
            (t - 0.0123).abs() < 1e-6 && (gt - 1e-3).abs() < 1e-9,
            "{t} {gt}"
        );
        assert!(n <= 20, "{n} evaluations");
    }
}
