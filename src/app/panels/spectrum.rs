//! The live spectrum: the amplitude spectrum of the body's velocity x1'
//! over the trace window of the running simulation, its peaks labelled in
//! Hz, and (for the readout) the lag of the striker behind the body with
//! its mode. The same signal tools as the spectrum and modes studies
//! (rustfft, Hann window), on the history resampled to a uniform grid.

use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Text};

use super::map::colour;
use super::Panel;
use crate::analysis::studies::modes::ModeKind;
use crate::analysis::studies::signal::{lag_and_ratio, spectrum, Peak};
use crate::app::session::Session;
use crate::figures::palette;
use crate::sim::Sample;

/// Samples of the uniform grid (a power of two for the FFT).
const N: usize = 2048;
/// Shortest window worth a spectrum (s): a few cycles at 2 Hz.
const MIN_SPAN: f64 = 1.0;
/// Peaks labelled, and the weakest as a fraction of the strongest.
const MAX_PEAKS: usize = 4;
const MIN_REL: f64 = 0.1;

/// The trace window on a uniform grid: x1, x1', x2 at step `dt`.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveSignal {
    pub dt: f64,
    pub x1: Vec<f64>,
    pub v1: Vec<f64>,
    pub x2: Vec<f64>,
}

/// Linear interpolation of `samples` (sorted in t) onto `n` points from
/// their first to their last time; None when they span less than `min_span`.
pub fn resample(samples: &[&Sample], n: usize, min_span: f64) -> Option<LiveSignal> {
    let (first, last) = (samples.first()?, samples.last()?);
    let span = last.t - first.t;
    if !(span.is_finite() && span >= min_span) || samples.len() < 16 || n < 16 {
        return None;
    }
    let dt = span / (n - 1) as f64;
    let mut out = LiveSignal {
        dt,
        x1: Vec::with_capacity(n),
        v1: Vec::with_capacity(n),
        x2: Vec::with_capacity(n),
    };
    let mut j = 0;
    for i in 0..n {
        let t = first.t + dt * i as f64;
        while j + 2 < samples.len() && samples[j + 1].t < t {
            j += 1;
        }
        let (a, b) = (samples[j], samples[(j + 1).min(samples.len() - 1)]);
        let w = if b.t > a.t {
            ((t - a.t) / (b.t - a.t)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let at = |k: usize| a.x[k] + w * (b.x[k] - a.x[k]);
        out.x1.push(at(0));
        out.v1.push(at(1));
        out.x2.push(at(2));
    }
    Some(out)
}

/// The session's trace window, resampled.
pub fn live_signal(s: &Session) -> Option<LiveSignal> {
    let t_now = s.live()?.t;
    let samples: Vec<&Sample> = s.history().since(t_now - s.view().trace_window).collect();
    resample(&samples, N, MIN_SPAN)
}

/// The lag of the striker behind the body at the fundamental (deg) and
/// the mode it means, over the trace window; None while the body hardly
/// moves (no fundamental to speak of).
pub fn live_lag(s: &Session) -> Option<(f64, ModeKind)> {
    let sig = live_signal(s)?;
    let (lo, hi) = sig
        .x1
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if hi - lo <= 1e-7 || !(hi - lo).is_finite() {
        return None;
    }
    let (lag, _, _) = lag_and_ratio(&sig.x1, &sig.x2, sig.dt)?;
    lag.is_finite().then(|| (lag, ModeKind::of_lag(lag)))
}

/// The panel's own state: the peaks last drawn (for tests and tools).
#[derive(Debug, Default)]
pub struct LiveSpectrum {
    pub peaks: Vec<Peak>,
    pub resolution_hz: Option<f64>,
}

impl Panel for LiveSpectrum {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

impl LiveSpectrum {
    fn show(&mut self, ui: &mut egui::Ui, session: &Session) {
        ui.heading("Spectrum of x1' (trace window)");
        let Some(sig) = live_signal(session) else {
            self.peaks.clear();
            self.resolution_hz = None;
            ui.label(format!(
                "waiting for {MIN_SPAN} s of motion in the trace window"
            ));
            return;
        };
        let s = spectrum(&sig.v1, sig.dt);
        self.peaks = s.peaks(MAX_PEAKS, MIN_REL);
        self.resolution_hz = Some(s.resolution_hz);
        let fmax = self.peaks.iter().map(|p| p.freq_hz).fold(5.0, f64::max) * 2.0;
        let line: Vec<[f64; 2]> = s
            .amplitude
            .iter()
            .enumerate()
            .map(|(k, a)| [k as f64 * s.resolution_hz, *a])
            .take_while(|q| q[0] <= fmax)
            .collect();
        let top = self.peaks.iter().map(|p| p.amplitude).fold(0.0, f64::max);
        let height = (ui.available_width() * 0.7).clamp(140.0, 300.0);
        let blue = colour(palette::curve(crate::analysis::CurveKind::GS));
        let red = colour(palette::curve(crate::analysis::CurveKind::H));
        Plot::new("live_spectrum")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .include_y(0.0)
            .include_y(top * 1.2)
            .x_axis_label("frequency (Hz)")
            .y_axis_label("amplitude (m/s)")
            .show(ui, |plot| {
                plot.line(Line::new("x1'", PlotPoints::new(line)).color(blue));
                let pts: Vec<[f64; 2]> = self
                    .peaks
                    .iter()
                    .map(|p| [p.freq_hz, p.amplitude])
                    .collect();
                plot.points(
                    Points::new("peaks", PlotPoints::new(pts))
                        .color(red)
                        .radius(3.5),
                );
                for p in &self.peaks {
                    let at = PlotPoint::new(p.freq_hz, p.amplitude + 0.08 * top);
                    plot.text(Text::new("peak", at, format!("{:.2} Hz", p.freq_hz)).color(red));
                }
            });
        let names: Vec<String> = self
            .peaks
            .iter()
            .map(|p| format!("{:.2} Hz", p.freq_hz))
            .collect();
        ui.label(format!("peaks: {}", names.join(", ")));
        ui.small(format!(
            "Hann window over {:.1} s, resolution {:.3} Hz",
            sig.dt * (sig.v1.len() - 1) as f64,
            s.resolution_hz
        ));
    }
}
