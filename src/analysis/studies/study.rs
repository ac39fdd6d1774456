//! One Section 6 study as the command line and the app both run it: its
//! name, the figure a sweep plots, its one-line summary and the guard
//! that no study of the steady oscillation runs at a stable equilibrium
//! (where it would measure a decaying transient).

use crate::model::{ImpactLaw, Params};

use super::super::{classify, AnalysisError, AnalysisOptions, Regime};
use super::lobes::{lobes, LobeOptions, LobesResult};
use super::modes::{modes, ModesResult};
use super::modulation::{modulation, ModulationOptions, ModulationResult};
use super::settle::{settle, SettleOptions, SettleResult};
use super::spectrum::{spectrum, SpectrumOptions, SpectrumResult};
use super::steady::RunSpec;

/// A study at one parameter point. [`Study::run`] is the only entry the
/// callers use: it applies the stable-equilibrium guard first.
pub trait Study {
    type Options;
    type Result;
    /// The study's name (the CLI's `study NAME`, the app's list).
    const NAME: &'static str;
    /// What a sweep plots against the swept parameter.
    const FIGURE: &'static str;
    /// Whether the study measures the steady oscillation (and so is
    /// refused at a stable equilibrium); settle starts from the nudged
    /// equilibrium on purpose.
    const STEADY: bool = true;

    /// The impacts the options run with.
    fn impact(o: &Self::Options) -> Option<ImpactLaw>;
    /// The study itself, unguarded.
    fn compute(p: &Params, o: &Self::Options) -> Result<Self::Result, AnalysisError>;
    /// The number a sweep plots (None: no answer at this point).
    fn figure(r: &Self::Result) -> Option<f64>;
    /// The result in one line of words.
    fn summary(r: &Self::Result) -> String;
    /// Why the figure is missing, if it is.
    fn note(r: &Self::Result) -> &str;

    /// The study at `p`, refused where the attractor is the stable
    /// equilibrium ([`steady_oscillation`]) for a study of the steady
    /// oscillation.
    fn run(p: &Params, o: &Self::Options) -> Result<Self::Result, AnalysisError> {
        if Self::STEADY {
            steady_oscillation(p, Self::impact(o))?;
        }
        Self::compute(p, o)
    }
}

/// Refuses a point whose attractor from the machine's start is the stable
/// equilibrium (regime I; with the impacts `impact`): there is no steady
/// oscillation to study. The refusal says what the attractor is; a point
/// the classification cannot name is studied.
pub fn steady_oscillation(p: &Params, impact: Option<ImpactLaw>) -> Result<(), AnalysisError> {
    let opts = AnalysisOptions {
        impact,
        ..AnalysisOptions::default()
    };
    match classify(p, &opts) {
        Ok(c) if c.regime == Regime::I => Err(AnalysisError::NotFound(format!(
            "no oscillation at steady state: the attractor from the machine's start is the \
             stable equilibrium (regime I, {}; x1' decays to 0)",
            c.detail
        ))),
        Err(AnalysisError::Cancelled) => Err(AnalysisError::Cancelled),
        _ => Ok(()),
    }
}

/// `x` with its unit to three decimals, or "none".
fn fmt(x: Option<f64>, unit: &str) -> String {
    x.map_or("none".into(), |v| format!("{v:.3} {unit}"))
}

/// Settling time from the nudged equilibrium (Figs. 10, 11).
pub struct Settle;
/// Response modes (Figs. 12, 13).
pub struct Modes;
/// Spectrum and period (Fig. 14).
pub struct Spectrum;
/// Lobes of the striker's phase portrait (Figs. 15, 16).
pub struct Lobes;
/// Amplitude modulation of the body (Fig. 17).
pub struct Modulation;

impl Study for Settle {
    type Options = SettleOptions;
    type Result = SettleResult;
    const NAME: &'static str = "settle";
    const FIGURE: &'static str = "settling time (s)";
    const STEADY: bool = false;

    fn impact(o: &SettleOptions) -> Option<ImpactLaw> {
        o.impact
    }
    fn compute(p: &Params, o: &SettleOptions) -> Result<SettleResult, AnalysisError> {
        settle(p, o)
    }
    fn figure(r: &SettleResult) -> Option<f64> {
        r.settling_time
    }
    fn summary(r: &SettleResult) -> String {
        format!(
            "settling time {}, linear prediction {}, growth rate {}",
            fmt(r.settling_time, "s"),
            fmt(r.predicted_time, "s"),
            fmt(r.growth_rate, "1/s")
        )
    }
    fn note(r: &SettleResult) -> &str {
        &r.note
    }
}

impl Study for Modes {
    type Options = RunSpec;
    type Result = ModesResult;
    const NAME: &'static str = "modes";
    const FIGURE: &'static str = "lag of x2 behind x1 (deg)";

    fn impact(o: &RunSpec) -> Option<ImpactLaw> {
        o.impact
    }
    fn compute(p: &Params, o: &RunSpec) -> Result<ModesResult, AnalysisError> {
        modes(p, o)
    }
    fn figure(r: &ModesResult) -> Option<f64> {
        r.phase_lag_deg
    }
    fn summary(r: &ModesResult) -> String {
        format!(
            "lag of x2 behind x1 {}, amplitude ratio {}, mode {}",
            fmt(r.phase_lag_deg, "deg"),
            fmt(r.amplitude_ratio, ""),
            r.mode.map_or("none", |m| m.as_str())
        )
    }
    fn note(r: &ModesResult) -> &str {
        &r.note
    }
}

impl Study for Spectrum {
    type Options = SpectrumOptions;
    type Result = SpectrumResult;
    const NAME: &'static str = "spectrum";
    const FIGURE: &'static str = "strongest line of x1' (Hz)";

    fn impact(o: &SpectrumOptions) -> Option<ImpactLaw> {
        o.run.impact
    }
    fn compute(p: &Params, o: &SpectrumOptions) -> Result<SpectrumResult, AnalysisError> {
        spectrum(p, o)
    }
    fn figure(r: &SpectrumResult) -> Option<f64> {
        r.peaks.first().map(|q| q.freq_hz)
    }
    fn summary(r: &SpectrumResult) -> String {
        let peaks: Vec<String> = r
            .peaks
            .iter()
            .take(3)
            .map(|q| format!("{:.2} Hz", q.freq_hz))
            .collect();
        let impacts = r.impacts_per_period.map_or(String::new(), |k| {
            format!(", {k} impact{} per period", if k == 1 { "" } else { "s" })
        });
        format!(
            "{}, {}{impacts}; lines {} (resolution {:.3} Hz)",
            r.period,
            r.period_s
                .map_or("no period".into(), |t| format!("{t:.4} s")),
            peaks.join(", "),
            r.resolution_hz
        )
    }
    fn note(r: &SpectrumResult) -> &str {
        &r.note
    }
}

impl Study for Lobes {
    type Options = LobeOptions;
    type Result = LobesResult;
    const NAME: &'static str = "lobes";
    const FIGURE: &'static str = "lobes per cycle";

    fn impact(o: &LobeOptions) -> Option<ImpactLaw> {
        o.run.impact
    }
    fn compute(p: &Params, o: &LobeOptions) -> Result<LobesResult, AnalysisError> {
        lobes(p, o)
    }
    fn figure(r: &LobesResult) -> Option<f64> {
        r.lobes.map(|k| k as f64)
    }
    fn summary(r: &LobesResult) -> String {
        format!(
            "{} lobes (floor(gamma) = {}), {}, {}",
            r.lobes.map_or("no".into(), |k| k.to_string()),
            r.floor_gamma,
            match r.symmetric {
                Some(true) => "symmetric",
                Some(false) => "not symmetric",
                None => "symmetry unknown",
            },
            r.period
        )
    }
    fn note(r: &LobesResult) -> &str {
        &r.note
    }
}

impl Study for Modulation {
    type Options = ModulationOptions;
    type Result = ModulationResult;
    const NAME: &'static str = "modulation";
    const FIGURE: &'static str = "modulation depth";

    fn impact(o: &ModulationOptions) -> Option<ImpactLaw> {
        o.run.impact
    }
    fn compute(p: &Params, o: &ModulationOptions) -> Result<ModulationResult, AnalysisError> {
        modulation(p, o)
    }
    fn figure(r: &ModulationResult) -> Option<f64> {
        r.depth
    }
    fn summary(r: &ModulationResult) -> String {
        format!(
            "depth {}, modulation {}, carrier {}",
            r.depth
                .map_or("none".into(), |d| format!("{:.2} %", 100.0 * d)),
            fmt(r.mod_freq_hz, "Hz"),
            fmt(r.carrier_hz, "Hz")
        )
    }
    fn note(r: &ModulationResult) -> &str {
        &r.note
    }
}
