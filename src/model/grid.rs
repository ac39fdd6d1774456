//! The values of a grid `A:B:N` without float noise: the i-th value is
//! A + (B - A) i / (N - 1) computed exactly in decimal from the shortest
//! digits of A and B, then rounded once to the nearest f64. Printed with
//! `{}` (the shortest text that round-trips), `0.01:0.05:5` gives 0.03,
//! not 0.030000000000000002, and the ends are A and B exactly.

/// The i-th of `n` values from `a` to `b`, both included (i = 0 is `a`,
/// i = n - 1 is `b`; one point is `a`).
pub fn grid_value(a: f64, b: f64, n: usize, i: usize) -> f64 {
    if n <= 1 || i == 0 {
        return a;
    }
    if i >= n - 1 {
        return b;
    }
    exact(a, b, n, i).unwrap_or_else(|| a + (b - a) * i as f64 / (n - 1) as f64)
}

/// The `n` values of [`grid_value`].
pub fn grid_values(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| grid_value(a, b, n, i)).collect()
}

/// `x` as m 10^e with the shortest digits that give `x` back.
fn decimal(x: f64) -> Option<(i128, i32)> {
    let text = format!("{x:e}");
    let (mantissa, exp) = text.split_once('e')?;
    let exp: i32 = exp.parse().ok()?;
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let m: i128 = format!("{int}{frac}").parse().ok()?;
    Some((m, exp - frac.len() as i32))
}

/// 10^k as an i128, if it fits.
fn pow10(k: u32) -> Option<i128> {
    10i128.checked_pow(k)
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.abs()
}

/// The grid value when it is a decimal of at most 38 digits (the values
/// between decimal ends, with N - 1 a product of 2s and 5s or dividing
/// the span), else None (then the float formula, whose noise is below
/// the value's own digits).
fn exact(a: f64, b: f64, n: usize, i: usize) -> Option<f64> {
    let ((ma, ea), (mb, eb)) = (decimal(a)?, decimal(b)?);
    let e = ea.min(eb);
    let ma = ma.checked_mul(pow10((ea - e) as u32)?)?;
    let mb = mb.checked_mul(pow10((eb - e) as u32)?)?;
    let (den, i) = ((n - 1) as i128, i as i128);
    // value = (ma (n-1) + (mb - ma) i) / (n-1) * 10^e
    let num = ma
        .checked_mul(den)?
        .checked_add(mb.checked_sub(ma)?.checked_mul(i)?)?;
    let g = gcd(num, den).max(1);
    let (mut num, mut den, mut e) = (num / g, den / g, e);
    // A denominator of 2s and 5s ends the decimal after k more digits.
    let (mut twos, mut fives) = (0u32, 0u32);
    while den % 2 == 0 {
        den /= 2;
        twos += 1;
    }
    while den % 5 == 0 {
        den /= 5;
        fives += 1;
    }
    if den != 1 {
        return None;
    }
    let k = twos.max(fives);
    num = num.checked_mul(
        2i128
            .checked_pow(k - twos)?
            .checked_mul(5i128.checked_pow(k - fives)?)?,
    )?;
    e -= k as i32;
    format!("{num}e{e}").parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Decimal grids print as the decimals they are; the ends are the ends.
    #[test]
    fn decimal_grids_are_clean() {
        let shown = |a, b, n| -> Vec<String> {
            grid_values(a, b, n).iter().map(|x| x.to_string()).collect()
        };
        assert_eq!(
            shown(0.01, 0.05, 5),
            ["0.01", "0.02", "0.03", "0.04", "0.05"]
        );
        assert_eq!(
            shown(0.0002, 0.0506, 5),
            ["0.0002", "0.0128", "0.0254", "0.038", "0.0506"]
        );
        assert_eq!(shown(1.0, 0.5, 3), ["1", "0.75", "0.5"]);
        assert_eq!(shown(-0.5, 0.5, 3), ["-0.5", "0", "0.5"]);
        assert_eq!(
            shown(0.1, 0.7, 7),
            ["0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"]
        );
        assert_eq!(shown(2.5, 2.5, 1), ["2.5"]);
    }

    /// Grids that are not decimals, or whose ends span too many digits,
    /// fall back to the float formula and still end at B.
    #[test]
    fn other_grids_keep_the_formula() {
        let v = grid_values(0.0, 1.0, 4);
        assert_eq!(v[1], 1.0 / 3.0);
        assert_eq!(v[3], 1.0);
        let w = grid_values(1e-308, 1e308, 3);
        assert_eq!((w[0], w[1], w[2]), (1e-308, 5e307, 1e308));
        assert!(w.iter().all(|x| x.is_finite()));
        let x = grid_values(f64::MIN_POSITIVE, 3.0, 5);
        assert_eq!(x[4], 3.0);
    }
}
