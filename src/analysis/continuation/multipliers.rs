//! The one set of test functions of the multiplier crossings, used by the
//! one-parameter driver (bisected along a branch) and by the augmented
//! systems of the two-parameter curves (a defining condition).
//!
//! For multipliers m_i of a map's Jacobian DP:
//!
//! * fold: prod (m_i - 1) = det(DP - I);
//! * period doubling: prod (m_i + 1) = det(DP + I);
//! * Neimark-Sacker: the product of m_i m_j - 1 over all pairs
//!   = det(adj(DP) - I) for a 3 x 3 DP (real for a real matrix, and
//!   continuous where a complex pair meets on the real axis, which a
//!   product over the complex pairs alone is not); it also vanishes at a
//!   neutral saddle (real m_i m_j = 1), which [`pair_on_circle`] tells apart.
//!
//! A complex pair adds the positive factor |m - 1|^2 or |m + 1|^2 to the
//! first two, so their signs change exactly where a real multiplier
//! passes +1 or -1.

use nalgebra::Matrix3;
use num_complex::Complex64;

use super::branch::SpecialKind;

/// The kinds the test functions detect, in the order of [`tests`].
pub(crate) const KINDS: [SpecialKind; 3] = [
    SpecialKind::Fold,
    SpecialKind::PeriodDoubling,
    SpecialKind::NeimarkSacker,
];

/// The fold, period-doubling and Neimark-Sacker test functions.
pub(crate) fn tests(ms: &[Complex64]) -> [f64; 3] {
    let product = |shift: f64| {
        ms.iter()
            .fold(Complex64::new(1.0, 0.0), |acc, m| acc * (m + shift))
    };
    let mut ns = Complex64::new(1.0, 0.0);
    for (i, a) in ms.iter().enumerate() {
        for b in &ms[i + 1..] {
            ns *= a * b - 1.0;
        }
    }
    [product(-1.0).re, product(1.0).re, ns.re]
}

/// Whether a complex pair lies on the unit circle to `tol` (a part of the
/// imaginary `im` of its modulus or more counts as complex): the zeros of
/// the Neimark-Sacker test that are the bifurcation, not a neutral saddle.
pub(crate) fn pair_on_circle(ms: &[Complex64], im: f64, tol: f64) -> bool {
    ms.iter()
        .any(|m| m.im.abs() > im * m.norm().max(1.0) && (m.norm() - 1.0).abs() < tol)
}

/// The eigenvalues of DP, largest modulus first.
pub(crate) fn multipliers_of(dp: &Matrix3<f64>) -> Vec<Complex64> {
    let mut ms: Vec<Complex64> = dp.complex_eigenvalues().iter().copied().collect();
    ms.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
    ms
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(list: &[[f64; 2]]) -> Vec<Complex64> {
        list.iter()
            .map(|&[re, im]| Complex64::new(re, im))
            .collect()
    }

    /// A real multiplier passing -1 changes the sign of the doubling's
    /// test, one passing +1 the fold's, a complex pair leaving the unit
    /// circle the Neimark-Sacker's; a complex pair moving inside the
    /// circle changes none.
    #[test]
    fn signs_change_at_the_crossings() {
        let sign = |m: &[[f64; 2]]| tests(&ms(m)).map(f64::signum);
        let inside = sign(&[[-0.8, 0.0], [0.3, 0.2], [0.3, -0.2]]);
        assert_eq!(inside, sign(&[[-0.95, 0.0], [0.2, 0.2], [0.2, -0.2]]));
        let pd = sign(&[[-1.05, 0.0], [0.2, 0.1], [0.2, -0.1]]);
        assert_eq!([pd[0], pd[2]], [inside[0], inside[2]]);
        assert_ne!(pd[1], inside[1]);
        let before = sign(&[[-1.1, 0.0], [0.9, 0.0], [0.1, 0.0]]);
        let fold = sign(&[[-1.1, 0.0], [1.2, 0.0], [0.1, 0.0]]);
        assert_ne!(before[0], fold[0]);
        assert_eq!(before[1], fold[1]);
        let ns_in = sign(&[[0.5, 0.0], [0.0, 0.9], [0.0, -0.9]]);
        let ns_out = sign(&[[0.5, 0.0], [0.0, 1.1], [0.0, -1.1]]);
        assert_ne!(ns_in[2], ns_out[2]);
        assert_eq!([ns_in[0], ns_in[1]], [ns_out[0], ns_out[1]]);
    }

    /// The products are the determinants of the augmented systems.
    #[test]
    fn products_are_the_determinants() {
        let dp = Matrix3::new(0.3, -1.2, 0.1, 0.8, 0.2, -0.4, 0.05, 0.3, -0.7);
        let i = Matrix3::identity();
        let t = tests(&multipliers_of(&dp));
        assert!((t[0] - (dp - i).determinant()).abs() < 1e-12);
        assert!((t[1] - (dp + i).determinant()).abs() < 1e-12);
    }
}
