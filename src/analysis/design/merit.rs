//! The drill's figure of merit at one point of the impacting machine: what
//! the attractor delivers in blows (power, energy per blow, blows per
//! second), from the stuck start and, warm, from a neighbour's orbit.
//!
//! The blow energy is the relative kinetic energy 1/2 mu w-^2 the contact
//! has to absorb (mu = m1 m2 / (m1 + m2), w- the closing velocity), the
//! simulator's "delivered" energy (a summed chattering sequence counts as
//! one blow carrying the whole series, 1/2 mu w-^2 / (1 - r^2)). The power
//! is their sum per second, the blow energy their mean: power divided by
//! impacts per second, so the two never disagree.

use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Machine, Params, State};
use crate::sim::effects::ImpactLaw;

use crate::analysis::impact::attractor::{
    impact_attractor, impact_attractor_from, ImpactRates, ImpactRegime,
};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// What kind of attractor a merit belongs to (the design map's class).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MeritClass {
    NoImpacts,
    ContactHeld,
    Periodic,
    ChatterContact,
    Chaotic,
    QuasiPeriodic,
    Transient,
    Irregular,
}

impl MeritClass {
    /// Every class, in the order of the legend.
    pub const ALL: [MeritClass; 8] = [
        Self::NoImpacts,
        Self::ContactHeld,
        Self::Periodic,
        Self::ChatterContact,
        Self::Chaotic,
        Self::QuasiPeriodic,
        Self::Transient,
        Self::Irregular,
    ];

    /// The CSV word: "no-impacts", "periodic", ...
    pub fn name(self) -> &'static str {
        match self {
            Self::NoImpacts => "no-impacts",
            Self::ContactHeld => "contact-held",
            Self::Periodic => "periodic",
            Self::ChatterContact => "chatter-contact",
            Self::Chaotic => "chaotic",
            Self::QuasiPeriodic => "quasi-periodic",
            Self::Transient => "transient",
            Self::Irregular => "irregular",
        }
    }

    /// The class named `s` (as [`MeritClass::name`] writes it).
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == s)
    }
}

/// Which start reached an attractor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MeritStart {
    /// The machine's start: the body stuck to the belt at rest.
    Rest,
    /// A neighbour's orbit state (a warm start).
    Neighbour,
}

/// The figure of merit of one attractor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Merit {
    pub start: MeritStart,
    pub class: MeritClass,
    /// The attractor in words ("period-1 impacting, 2 impacts per period").
    pub label: String,
    /// Seconds per period of a periodic attractor (and of chatter-contact).
    pub period: Option<f64>,
    /// Impacts per period of a periodic impacting orbit.
    pub impacts_per_period: Option<usize>,
    pub impacts_per_second: f64,
    /// Mean closing velocity w- of the impacts (m/s; 0 without impacts).
    pub impact_velocity: f64,
    /// Mean energy per blow, 1/2 mu w-^2 (J; 0 without impacts).
    pub blow_energy: f64,
    /// Energy of the blows per second (W): the drill's figure of merit.
    pub delivered_power: f64,
    /// Settled on a repeating motion: a stable impacting orbit, a
    /// chatter-contact cycle, or motion without impacts. Chaotic,
    /// quasi-periodic, transient and irregular impacting are not.
    pub stable: bool,
    /// Floquet multipliers of a periodic impacting orbit (largest first).
    pub multipliers: Vec<Complex64>,
    /// Whether the body sticks to the belt on the orbit (periodic only).
    pub sticks: Option<bool>,
    /// Smallest y = x1' + v over the deciding window (0 at a stick).
    pub min_y: f64,
    /// The state just before the orbit's first impact: the warm start of
    /// a neighbouring point (periodic only).
    pub orbit_state: Option<State>,
}

impl Merit {
    /// The merit of an attractor `regime` reached from `start`.
    pub fn from_regime(regime: &ImpactRegime, start: MeritStart, min_y: f64) -> Self {
        let mut m = Merit {
            start,
            class: MeritClass::NoImpacts,
            label: regime.label(),
            period: None,
            impacts_per_period: None,
            impacts_per_second: 0.0,
            impact_velocity: 0.0,
            blow_energy: 0.0,
            delivered_power: 0.0,
            stable: true,
            multipliers: Vec::new(),
            sticks: None,
            min_y,
            orbit_state: None,
        };
        let (class, rates) = match regime {
            ImpactRegime::NoImpacts => (MeritClass::NoImpacts, None),
            ImpactRegime::ContactHeld => (MeritClass::ContactHeld, None),
            ImpactRegime::Periodic { orbit, .. } => {
                let n = orbit.impact_velocities.len().max(1) as f64;
                m.period = Some(orbit.period);
                m.impacts_per_period = Some(orbit.impacts);
                m.stable = orbit.stable;
                m.multipliers = orbit.multipliers.clone();
                m.sticks = Some(orbit.sticks);
                m.orbit_state = Some(orbit.x0);
                let rates = (
                    orbit.impacts as f64 / orbit.period,
                    orbit.impact_velocities.iter().sum::<f64>() / n,
                    orbit.delivered_power,
                );
                (MeritClass::Periodic, Some(rates))
            }
            ImpactRegime::ChatterContact {
                period,
                impacts_per_second,
                impact_velocity,
                delivered_power,
                ..
            } => {
                m.period = Some(*period);
                let rates = (*impacts_per_second, *impact_velocity, *delivered_power);
                (MeritClass::ChatterContact, Some(rates))
            }
            ImpactRegime::Chaotic { rates, .. } => (MeritClass::Chaotic, Some(rates_of(rates))),
            ImpactRegime::QuasiPeriodic { rates, .. } => {
                (MeritClass::QuasiPeriodic, Some(rates_of(rates)))
            }
            ImpactRegime::Transient { rates, .. } => (MeritClass::Transient, Some(rates_of(rates))),
            ImpactRegime::Irregular { rates } => (MeritClass::Irregular, Some(rates_of(rates))),
        };
        m.class = class;
        if !matches!(
            class,
            MeritClass::NoImpacts | MeritClass::ContactHeld | MeritClass::Periodic
        ) {
            m.stable = class == MeritClass::ChatterContact;
        }
        if let Some((rate, w, power)) = rates {
            m.impacts_per_second = rate;
            m.impact_velocity = w;
            m.delivered_power = power;
            m.blow_energy = if rate > 0.0 { power / rate } else { 0.0 };
        }
        m
    }

    /// Whether two merits are one attractor. Two repeating motions
    /// (periodic, chatter-contact) are when their impacts per period
    /// agree, their periods within 1e-4 and powers within 1e-3 (relative;
    /// far below what tells two orbits of the machine apart, far above
    /// the shooting's and the window's noise). Motions that do not repeat
    /// (chaotic, quasi-periodic, transient, irregular) and those without
    /// impacts are told apart by class alone: a window's averages of the
    /// same chaotic attractor differ from start to start.
    pub fn same_attractor(&self, other: &Merit) -> bool {
        let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol * a.abs().max(b.abs()) + 1e-12;
        if self.class != other.class {
            return false;
        }
        if !matches!(
            self.class,
            MeritClass::Periodic | MeritClass::ChatterContact
        ) {
            return true;
        }
        self.impacts_per_period == other.impacts_per_period
            && match (self.period, other.period) {
                (Some(a), Some(b)) => close(a, b, 1e-4),
                (None, None) => true,
                _ => false,
            }
            && close(self.delivered_power, other.delivered_power, 1e-3)
    }
}

/// (impacts per second, mean w-, power) of a window's rates.
fn rates_of(r: &ImpactRates) -> (f64, f64, f64) {
    (r.impacts_per_second, r.impact_velocity, r.delivered_power)
}

/// Share of `opts.transient` a warm start runs before its window: it
/// starts on the neighbour's attractor, so only the drift to this point's
/// nearby one is left (the window and the shooting pin it down).
pub const WARM_TRANSIENT: f64 = 0.25;

/// The impact law of `m`, or a refusal naming the flag.
fn law_of(m: &Machine) -> Result<ImpactLaw, AnalysisError> {
    m.impact.ok_or_else(|| AnalysisError::Setting {
        name: "impact-gap",
        why: "the figure of merit is the impacts' power: give the impact law".into(),
    })
}

/// `x` on this point's impact section: x2 = x1 + gap (a neighbour's
/// pre-impact state sits on its own gap's section).
fn on_section(x: &State, gap: f64) -> State {
    [x[0], x[1], x[0] + gap, x[3]]
}

/// The merit of what `m` settles to from the stuck start and, with
/// `start` (a neighbour's [`Merit::orbit_state`]), from there: one entry
/// per attractor found, the stuck start's first. Both starts reaching the
/// same attractor give one entry (the stuck start's); different ones give
/// two (coexisting attractors). A warm start that fails (its state is not
/// admissible here, its simulation fails) is dropped, not an error.
pub fn merit_at(
    m: &Machine,
    start: Option<&State>,
    opts: &AnalysisOptions,
) -> Result<Vec<Merit>, AnalysisError> {
    m.validate()?;
    let law = law_of(m)?;
    let p: &Params = &m.params;
    let (regime, stats) = impact_attractor(p, &law, opts)?;
    let cold = Merit::from_regime(&regime, MeritStart::Rest, stats.min_y);
    let mut out = vec![cold];
    let Some(x) = start else {
        return Ok(out);
    };
    if x.iter().any(|v| !v.is_finite()) {
        return Ok(out);
    }
    let wopts = AnalysisOptions {
        transient: WARM_TRANSIENT * opts.transient,
        ..opts.clone()
    };
    match impact_attractor_from(p, &law, on_section(x, law.gap), &wopts) {
        Ok((regime, stats)) => {
            let warm = Merit::from_regime(&regime, MeritStart::Neighbour, stats.min_y);
            if !out[0].same_attractor(&warm) {
                out.push(warm);
            }
        }
        Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
        Err(_) => {}
    }
    Ok(out)
}
