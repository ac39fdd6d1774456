//! Signal tools of the studies: a windowed amplitude spectrum (rustfft),
//! its peaks, the cross-spectral phase of two signals and the analytic
//! signal (Hilbert transform by FFT) for envelopes.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use serde::Serialize;

/// One-sided amplitude spectrum of a Hann-windowed signal.
///
/// `amplitude[k]` is scaled so that a sine of amplitude A centred on bin k
/// reads A; the bins are `resolution_hz` = 1 / (N dt) apart, and a single
/// tone leaks into its neighbours within two bins (the Hann main lobe).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    pub resolution_hz: f64,
    pub amplitude: Vec<f64>,
    /// The complex bins (window applied, unscaled), for phases.
    pub bins: Vec<Complex<f64>>,
}

/// A spectral peak, its frequency and amplitude refined between bins.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    pub freq_hz: f64,
    pub amplitude: f64,
}

/// The Hann window of length n (periodic form, which is what a DFT wants).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos())
        .collect()
}

fn fft(buf: &mut [Complex<f64>], inverse: bool) {
    let mut planner = FftPlanner::new();
    let plan = if inverse {
        planner.plan_fft_inverse(buf.len())
    } else {
        planner.plan_fft_forward(buf.len())
    };
    plan.process(buf);
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

/// The amplitude spectrum of `x` sampled every `dt` seconds, its mean
/// removed first (so the DC bin does not leak over the low bins).
pub fn spectrum(x: &[f64], dt: f64) -> Spectrum {
    let n = x.len();
    if n < 4 || dt.is_nan() || dt <= 0.0 {
        return Spectrum {
            resolution_hz: f64::NAN,
            amplitude: vec![],
            bins: vec![],
        };
    }
    let m = mean(x);
    let w = hann(n);
    let gain: f64 = w.iter().sum();
    let mut buf: Vec<Complex<f64>> = x
        .iter()
        .zip(&w)
        .map(|(v, w)| Complex::new((v - m) * w, 0.0))
        .collect();
    fft(&mut buf, false);
    buf.truncate(n / 2 + 1);
    let amplitude = buf
        .iter()
        .enumerate()
        .map(|(k, c)| c.norm() * if k == 0 { 1.0 } else { 2.0 } / gain)
        .collect();
    Spectrum {
        resolution_hz: 1.0 / (n as f64 * dt),
        amplitude,
        bins: buf,
    }
}

impl Spectrum {
    /// Local maxima above `min_rel` times the largest bin, strongest first,
    /// at most `max` of them, each refined between bins (see `refine`).
    pub fn peaks(&self, max: usize, min_rel: f64) -> Vec<Peak> {
        let a = &self.amplitude;
        let top = a.iter().skip(1).cloned().fold(0.0, f64::max);
        if a.len() < 3 || top <= 0.0 {
            return vec![];
        }
        let mut out: Vec<Peak> = (1..a.len() - 1)
            .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] >= min_rel * top)
            .map(|k| self.refine(k))
            .collect();
        out.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
        out.truncate(max);
        out
    }

    /// The bin with the largest amplitude (DC left out).
    pub fn strongest_bin(&self) -> Option<usize> {
        (1..self.amplitude.len()).max_by(|&i, &j| self.amplitude[i].total_cmp(&self.amplitude[j]))
    }

    /// Grandke's interpolation for the Hann window: with alpha the ratio
    /// of the larger neighbour to the peak bin, the tone sits
    /// d = (2 alpha - 1) / (alpha + 1) bins towards that neighbour, and the
    /// window's response there, sinc(d) / (1 - d^2), undoes the scalloping.
    /// Exact for one tone alone; other tones bias it by their leakage.
    fn refine(&self, k: usize) -> Peak {
        let a = &self.amplitude;
        let (side, sign) = if a[k + 1] >= a[k - 1] {
            (a[k + 1], 1.0)
        } else {
            (a[k - 1], -1.0)
        };
        let alpha = if a[k] > 0.0 { side / a[k] } else { 0.0 };
        let d = (sign * (2.0 * alpha - 1.0) / (alpha + 1.0)).clamp(-0.5, 0.5);
        let x = std::f64::consts::PI * d;
        let response = if d.abs() < 1e-9 {
            1.0
        } else {
            (x.sin() / x) / (1.0 - d * d)
        };
        Peak {
            freq_hz: (k as f64 + d) * self.resolution_hz,
            amplitude: a[k] / response,
        }
    }
}

/// Phase lag (degrees, in (-180, 180]) of `y` behind `x` and the amplitude
/// ratio |Y|/|X|, read from the cross-spectrum X conj(Y) at the strongest
/// bin of `x` (summed over that bin and its two neighbours, where the Hann
/// main lobe puts the tone). For x = cos(wt), y = r cos(wt - phi): (phi, r).
pub fn lag_and_ratio(x: &[f64], y: &[f64], dt: f64) -> Option<(f64, f64, f64)> {
    if x.len() != y.len() {
        return None;
    }
    let sx = spectrum(x, dt);
    let sy = spectrum(y, dt);
    let k = sx.strongest_bin()?;
    let range = k.saturating_sub(1).max(1)..(k + 2).min(sx.bins.len());
    let mut cross = Complex::new(0.0, 0.0);
    let (mut px, mut py) = (0.0, 0.0);
    for i in range {
        cross += sx.bins[i] * sy.bins[i].conj();
        px += sx.bins[i].norm_sqr();
        py += sy.bins[i].norm_sqr();
    }
    if px <= 0.0 {
        return None;
    }
    let lag = cross.arg().to_degrees();
    let lag = if lag <= -180.0 { lag + 360.0 } else { lag };
    Some((lag, (py / px).sqrt(), sx.refine(k).freq_hz))
}

/// The analytic signal x + i H[x] of the mean-free signal, by FFT (the
/// negative frequencies removed, the positive doubled).
pub fn analytic(x: &[f64]) -> Vec<Complex<f64>> {
    let n = x.len();
    if n == 0 {
        return vec![];
    }
    let m = mean(x);
    let mut buf: Vec<Complex<f64>> = x.iter().map(|v| Complex::new(v - m, 0.0)).collect();
    fft(&mut buf, false);
    for (k, c) in buf.iter_mut().enumerate() {
        let h = if k == 0 || (n % 2 == 0 && k == n / 2) {
            1.0
        } else if k < n.div_ceil(2) {
            2.0
        } else {
            0.0
        };
        *c *= h / n as f64;
    }
    fft(&mut buf, true);
    buf
}

/// The envelope |x + i H[x]| of the mean-free signal.
pub fn envelope(x: &[f64]) -> Vec<f64> {
    analytic(x).iter().map(|c| c.norm()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic signal of cos is e^{i w t}: its envelope is flat.
    #[test]
    fn envelope_of_a_pure_tone_is_flat() {
        let n = 1000;
        let x: Vec<f64> = (0..n)
            .map(|i| 2.0 * (std::f64::consts::TAU * 10.0 * i as f64 / n as f64).cos())
            .collect();
        for e in envelope(&x) {
            assert!((e - 2.0).abs() < 1e-9, "{e}");
        }
    }
}
