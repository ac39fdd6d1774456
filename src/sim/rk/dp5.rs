//! Dormand-Prince 5(4) with Shampine's continuous extension.

use super::{scaled_rms, Pair, Rhs, Tolerance};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Stage storage of DOPRI5 for dimension N.
#[derive(Clone)]
pub struct Dp5<const N: usize> {
    k2: [f64; N],
    k3: [f64; N],
    k4: [f64; N],
    k5: [f64; N],
    k6: [f64; N],
    k7: [f64; N],
    r: [[f64; N]; 5],
}

impl<const N: usize> Default for Dp5<N> {
    fn default() -> Self {
        Self {
            k2: [0.0; N],
            k3: [0.0; N],
            k4: [0.0; N],
            k5: [0.0; N],
            k6: [0.0; N],
            k7: [0.0; N],
            r: [[0.0; N]; 5],
        }
    }
}

impl<const N: usize> Pair<N> for Dp5<N> {
    const ERROR_EXPONENT: f64 = 0.2 - 0.04 * 0.75;
    const PI_BETA: f64 = 0.04;

    #[inline]
    fn attempt<R: Rhs<N>>(
        &mut self,
        rhs: &mut R,
        t: f64,
        y0: &[f64; N],
        k1: &[f64; N],
        h: f64,
        tol: &Tolerance,
        y1: &mut [f64; N],
    ) -> (f64, u64) {
        let mut yt = [0.0; N];
        for i in 0..N {
            yt[i] = y0[i] + h * A21 * k1[i];
        }
        rhs.eval(t + C2 * h, &yt, &mut self.k2);
        for i in 0..N {
            yt[i] = y0[i] + h * (A31 * k1[i] + A32 * self.k2[i]);
        }
        rhs.eval(t + C3 * h, &yt, &mut self.k3);
        for i in 0..N {
            yt[i] = y0[i] + h * (A41 * k1[i] + A42 * self.k2[i] + A43 * self.k3[i]);
        }
        rhs.eval(t + C4 * h, &yt, &mut self.k4);
        for i in 0..N {
            yt[i] =
                y0[i] + h * (A51 * k1[i] + A52 * self.k2[i] + A53 * self.k3[i] + A54 * self.k4[i]);
        }
        rhs.eval(t + C5 * h, &yt, &mut self.k5);
        for i in 0..N {
            yt[i] = y0[i]
                + h * (A61 * k1[i]
                    + A62 * self.k2[i]
                    + A63 * self.k3[i]
                    + A64 * self.k4[i]
                    + A65 * self.k5[i]);
        }
        rhs.eval(t + h, &yt, &mut self.k6);
        for i in 0..N {
            y1[i] = y0[i]
                + h * (B1 * k1[i]
                    + B3 * self.k3[i]
                    + B4 * self.k4[i]
                    + B5 * self.k5[i]
                    + B6 * self.k6[i]);
        }
        rhs.eval(t + h, y1, &mut self.k7);
        let mut err = [0.0; N];
        for i in 0..N {
            err[i] = h
                * (E1 * k1[i]
                    + E3 * self.k3[i]
                    + E4 * self.k4[i]
                    + E5 * self.k5[i]
                    + E6 * self.k6[i]
                    + E7 * self.k7[i]);
        }
        (scaled_rms(&err, y0, y1, tol), 6)
    }

    #[inline]
    fn end_derivative<R: Rhs<N>>(
        &mut self,
        _: &mut R,
        _: f64,
        _: &[f64; N],
        f1: &mut [f64; N],
    ) -> u64 {
        *f1 = self.k7;
        0
    }

    fn prepare_dense<R: Rhs<N>>(
        &mut self,
        _: &mut R,
        _: f64,
        y0: &[f64; N],
        k1: &[f64; N],
        y1: &[f64; N],
        f1: &[f64; N],
        h: f64,
    ) -> u64 {
        for i in 0..N {
            let dy = y1[i] - y0[i];
            let bspl = h * k1[i] - dy;
            self.r[0][i] = y0[i];
            self.r[1][i] = dy;
            self.r[2][i] = bspl;
            self.r[3][i] = dy - h * f1[i] - bspl;
            self.r[4][i] = h
                * (D1 * k1[i]
                    + D3 * self.k3[i]
                    + D4 * self.k4[i]
                    + D5 * self.k5[i]
                    + D6 * self.k6[i]
                    + D7 * f1[i]);
        }
        0
    }

    #[inline]
    fn dense(&self, s: f64, out: &mut [f64; N]) {
        let s1 = 1.0 - s;
        let r = &self.r;
        for i in 0..N {
            out[i] = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * r[4][i])));
        }
    }
}
