//! The checks behind every name for motion that no orbit closes on, one
//! set for the maps, `classify` and `basins`: a class is a claim about
//! the long run, so it needs evidence from two window lengths that agree.
//!
//! # The rules
//! - **Chaotic**: lambda1 > 0 by more than three spreads (and 0.01 /s) in
//!   both windows (half the run and all of it), the two estimates agreeing
//!   (within a quarter of the value plus two spreads).
//! - **Quasi-periodic**: lambda1 and lambda2 at 0 (within two spreads, or
//!   5e-3 /s) in both windows, each spread shrinking as the window grows
//!   and below [`MAX_ZERO_SPREAD`] in the longer one,
//!   and a section that lies on closed curves: the median distance to the
//!   nearest other point halves when the points double (a curve, dimension
//!   1), where a cloud of dimension 2 shrinks by only 1/sqrt(2). At least
//!   [`MIN_CURVE_POINTS`] points are needed to tell.
//! - Anything else is **transient**: still settling (or an orbit beyond the
//!   search), named with what was seen, never with a confident class.
//!
//! The spreads come from the running estimates of one spectrum run, so the
//! two windows cost one run (`attractors::two_windows`). This part depends
//! on no other: the classifiers of every folder use it.

use serde::Serialize;

use crate::model::State;

/// Section points below which the curve test cannot tell a curve.
pub const MIN_CURVE_POINTS: usize = 64;

/// Largest ratio of the median nearest-neighbour gap (all points / the
/// first half) for a curve: 0.5 for a smooth closed curve, 0.71 for a
/// surface; halfway in log terms, dimension 1.5.
pub const CURVE_RATIO: f64 = 0.63;

/// Largest spread (1/s) of the longer window with which an exponent at 0
/// counts as resolved: a torus needs its two zeros known to 0.02 /s, not
/// only "within two spreads" of a noisy estimate.
pub const MAX_ZERO_SPREAD: f64 = 1e-2;

/// How a trajectory approaches its periodic orbit (the impacting orbit
/// search measures it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Approach {
    /// |rho| of the largest multiplier.
    pub max_multiplier: f64,
    /// Predicted rate ln|rho|/T (1/s, negative).
    pub predicted_rate: f64,
    /// Measured rate: slope of ln(distance) over the window (1/s).
    pub measured_rate: f64,
    /// Relative distance of the last state to the orbit.
    pub distance: f64,
    /// Seconds until the distance is below 1e-6 at the predicted rate.
    pub settle_time: f64,
}

/// The spectrum's estimate at one window length.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindowEstimate {
    /// Seconds counted.
    pub time: f64,
    /// lambda1..lambda4 (1/s; -inf as the most negative finite number is
    /// not a value: a collapsed direction is `None`).
    pub exponents: [Option<f64>; 4],
    /// Largest minus smallest running estimate over the window's last quarter.
    pub spread: [f64; 4],
}

impl WindowEstimate {
    pub(crate) fn value(&self, i: usize) -> f64 {
        self.exponents[i].unwrap_or(f64::NEG_INFINITY)
    }
}

/// The exponents at half the run and at its end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TwoWindows {
    pub short: WindowEstimate,
    pub long: WindowEstimate,
}

/// How the section points fill space as they double in number.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionFill {
    pub points: usize,
    /// Median nearest-neighbour gap among the first half, and among all.
    pub gap_half: f64,
    pub gap_all: f64,
    /// gap_all / gap_half: 0.5 on a curve, 0.71 on a surface.
    pub ratio: f64,
}

/// What motion without a closing orbit is, by the rules above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Aperiodic {
    Chaotic,
    QuasiPeriodic,
    Transient,
}

/// The class with all the evidence it rests on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AperiodicVerdict {
    pub class: Aperiodic,
    pub windows: TwoWindows,
    pub section: Option<SectionFill>,
    /// Why a torus or chaos was not confirmed (None when it was).
    pub unconfirmed: Option<String>,
}

/// Max-norm distance of two states relative to their size.
fn gap(a: &State, b: &State) -> f64 {
    (0..4).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max)
}

/// The median nearest-neighbour gap of `pts`.
fn median_gap(pts: &[State]) -> f64 {
    let mut g: Vec<f64> = pts
        .iter()
        .enumerate()
        .map(|(i, a)| {
            pts.iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, b)| gap(a, b))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    g.sort_by(f64::total_cmp);
    g.get(g.len() / 2).copied().unwrap_or(f64::INFINITY)
}

/// How the points of a section fill space (None below [`MIN_CURVE_POINTS`]).
pub fn section_fill(pts: &[State]) -> Option<SectionFill> {
    if pts.len() < MIN_CURVE_POINTS {
        return None;
    }
    let (gap_half, gap_all) = (median_gap(&pts[..pts.len() / 2]), median_gap(pts));
    let ratio = if gap_half > 0.0 {
        gap_all / gap_half
    } else {
        1.0
    };
    Some(SectionFill {
        points: pts.len(),
        gap_half,
        gap_all,
        ratio,
    })
}

/// A value at 0 within two spreads, or 5e-3 /s.
fn at_zero(l: f64, spread: f64) -> bool {
    l.abs() <= (2.0 * spread).max(5e-3)
}

/// The verdict on a spectrum run and the section points seen over it
/// (see the module docs).
pub fn aperiodic_verdict(windows: TwoWindows, section: &[State]) -> AperiodicVerdict {
    let (a, b) = (windows.short, windows.long);
    let fill = section_fill(section);
    let positive = |w: &WindowEstimate| w.value(0) > (3.0 * w.spread[0]).max(0.01);
    let agree = (a.value(0) - b.value(0)).abs()
        <= 0.25 * a.value(0).abs().max(b.value(0).abs()) + 2.0 * a.spread[0].max(b.spread[0]);
    let zeros =
        |w: &WindowEstimate| at_zero(w.value(0), w.spread[0]) && at_zero(w.value(1), w.spread[1]);
    let shrinking = (0..2).all(|i| b.spread[i] <= a.spread[i] || b.spread[i] <= 1e-4);
    let resolved = (0..2).all(|i| b.spread[i] <= MAX_ZERO_SPREAD);
    let verdict = |class, unconfirmed: Option<String>| AperiodicVerdict {
        class,
        windows,
        section: fill,
        unconfirmed,
    };
    if positive(&b) {
        if positive(&a) && agree {
            return verdict(Aperiodic::Chaotic, None);
        }
        return verdict(
            Aperiodic::Transient,
            Some(format!(
                "lambda1 {:+.3} /s over {:.0} s but {:+.3} /s over {:.0} s: not converged",
                b.value(0),
                b.time,
                a.value(0),
                a.time
            )),
        );
    }
    if zeros(&a) && zeros(&b) {
        if !shrinking {
            return verdict(
                Aperiodic::Transient,
                Some(
                    "two exponents near 0, but their spread does not shrink as the window grows"
                        .into(),
                ),
            );
        }
        if !resolved {
            return verdict(
                Aperiodic::Transient,
                Some(format!(
                    "two exponents near 0, but not resolved (spreads {:.1e}, {:.1e} /s over {:.0} s; a torus needs both below {MAX_ZERO_SPREAD:.0e})",
                    b.spread[0], b.spread[1], b.time
                )),
            );
        }
        return match fill {
            Some(f) if f.ratio <= CURVE_RATIO => verdict(Aperiodic::QuasiPeriodic, None),
            Some(f) => verdict(
                Aperiodic::Transient,
                Some(format!(
                    "two exponents at 0, but the section is not a closed curve (gaps shrink by {:.2} as the points double; a curve gives 0.5)",
                    f.ratio
                )),
            ),
            None => verdict(
                Aperiodic::Transient,
                Some(format!(
                    "two exponents at 0, but fewer than {MIN_CURVE_POINTS} section points to show a closed curve"
                )),
            ),
        };
    }
    verdict(
        Aperiodic::Transient,
        Some(format!(
            "lambda1 {:+.2e}, lambda2 {:+.2e} /s over {:.0} s: neither chaos nor a torus",
            b.value(0),
            b.value(1),
            b.time
        )),
    )
}

/// What a name rests on, as numbers: the class, the multipliers and the
/// shooting residual of an orbit, how the trajectory approaches it, the
/// exponents over two windows, the section's shape, and whether all of it
/// fits the class ([`Evidence::checked`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evidence {
    pub class: LongRun,
    pub impacts_per_period: Option<usize>,
    /// |rho| of the largest nontrivial Floquet multiplier of an orbit.
    pub max_multiplier: Option<f64>,
    /// The shooting's last relative residual.
    pub residual: Option<f64>,
    /// How the trajectory approaches its orbit.
    pub approach: Option<Approach>,
    /// Largest real part of an equilibrium's eigenvalues (1/s).
    pub max_real_eigenvalue: Option<f64>,
    pub exponents: Option<TwoWindows>,
    pub section: Option<SectionFill>,
    /// Whether the evidence fits the class.
    pub consistent: bool,
    /// What was seen where a class was withheld, or what did not fit.
    pub note: Option<String>,
}

/// The long-run class a name claims.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LongRun {
    /// At rest at a stable equilibrium (slipping, or held in contact).
    Equilibrium,
    /// Stuck to the belt at rest (v = 0).
    Stuck,
    Periodic,
    QuasiPeriodic,
    Chaotic,
    /// Chattering summed to contact phases on a periodic attractor.
    ChatterContact,
    /// Chattering with contacts that do not repeat (no exponents exist).
    Irregular,
    /// Still settling: no claim about the long run.
    Transient,
}

impl Evidence {
    /// Evidence of `class` with nothing measured yet.
    pub fn of(class: LongRun) -> Self {
        Self {
            class,
            impacts_per_period: None,
            max_multiplier: None,
            residual: None,
            approach: None,
            max_real_eigenvalue: None,
            exponents: None,
            section: None,
            consistent: true,
            note: None,
        }
    }

    /// The evidence with `consistent` set by the class's check: an
    /// equilibrium's eigenvalues all in the left half-plane, an orbit's
    /// multipliers inside the unit circle, a torus's two exponents and a
    /// chaotic attractor's positive one in the longer window.
    pub fn checked(mut self) -> Self {
        let long = self.exponents.map(|w| w.long);
        let ok = match self.class {
            LongRun::Equilibrium => self.max_real_eigenvalue.is_none_or(|l| l < 0.0),
            LongRun::Periodic => self.max_multiplier.is_none_or(|r| r < 1.0),
            LongRun::QuasiPeriodic => long.is_some_and(|w| {
                at_zero(w.value(0), w.spread[0]) && at_zero(w.value(1), w.spread[1])
            }),
            LongRun::Chaotic => long.is_some_and(|w| w.value(0) > 3.0 * w.spread[0]),
            _ => true,
        };
        if !ok && self.note.is_none() {
            self.note = Some(format!("the evidence does not fit {}", self.class.name()));
        }
        self.consistent = ok;
        self
    }
}

impl Evidence {
    /// One line of the evidence for a readout (the app's hover, `classify`).
    pub fn summary(&self) -> String {
        let mut parts = vec![self.class.name().to_string()];
        if let Some(k) = self.impacts_per_period {
            parts.push(format!(
                "{k} impact{} per period",
                if k == 1 { "" } else { "s" }
            ));
        }
        if let Some(r) = self.max_multiplier {
            parts.push(format!("|rho| {r:.4}"));
        }
        if let Some(r) = self.residual {
            parts.push(format!("residual {r:.1e}"));
        }
        if let Some(a) = self.approach.filter(|a| a.settle_time > 0.0) {
            parts.push(format!("settles in about {:.0} s", a.settle_time));
        }
        if let Some(l) = self.max_real_eigenvalue {
            parts.push(format!("max Re eigenvalue {l:+.4} /s"));
        }
        if let Some(w) = self.exponents {
            let shown = |x: Option<f64>| x.map_or("-inf".to_string(), |v| format!("{v:+.3}"));
            parts.push(format!(
                "lambda1 {} +- {:.1e}, lambda2 {} /s over {:.0} s ({} over {:.0} s)",
                shown(w.long.exponents[0]),
                w.long.spread[0],
                shown(w.long.exponents[1]),
                w.long.time,
                shown(w.short.exponents[0]),
                w.short.time
            ));
        }
        if let Some(f) = self.section {
            parts.push(format!(
                "section gap ratio {:.2} ({} points)",
                f.ratio, f.points
            ));
        }
        parts.push(
            if self.consistent {
                "consistent"
            } else {
                "INCONSISTENT"
            }
            .into(),
        );
        parts.join(", ")
    }
}

impl LongRun {
    pub fn name(self) -> &'static str {
        match self {
            Self::Equilibrium => "equilibrium",
            Self::Stuck => "stuck",
            Self::Periodic => "periodic",
            Self::QuasiPeriodic => "quasi-periodic",
            Self::Chaotic => "chaotic",
            Self::ChatterContact => "chatter-contact",
            Self::Irregular => "irregular",
            Self::Transient => "transient",
        }
    }
}

impl From<Aperiodic> for LongRun {
    fn from(a: Aperiodic) -> Self {
        match a {
            Aperiodic::Chaotic => Self::Chaotic,
            Aperiodic::QuasiPeriodic => Self::QuasiPeriodic,
            Aperiodic::Transient => Self::Transient,
        }
    }
}

impl AperiodicVerdict {
    /// The verdict as evidence.
    pub fn evidence(&self) -> Evidence {
        Evidence {
            exponents: Some(self.windows),
            section: self.section,
            note: self.unconfirmed.clone(),
            ..Evidence::of(self.class.into())
        }
        .checked()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points on a circle at an irrational rotation: a closed curve; points
    /// spread over a square: a surface.
    #[test]
    fn a_curve_and_a_surface_fill_differently() {
        let golden = 0.5 * (5f64.sqrt() - 1.0);
        let circle: Vec<State> = (0..400)
            .map(|n| {
                let a = std::f64::consts::TAU * golden * n as f64;
                [0.01 * a.cos(), 0.5 * a.sin(), 0.0, 0.0]
            })
            .collect();
        let c = section_fill(&circle).unwrap();
        assert!(c.ratio <= CURVE_RATIO, "circle ratio {}", c.ratio);
        // A 2-D Halton-like cloud: base 2 and base 3 radical inverses.
        let inv = |mut n: usize, b: usize| {
            let (mut f, mut r) = (1.0, 0.0);
            while n > 0 {
                f /= b as f64;
                r += f * (n % b) as f64;
                n /= b;
            }
            r
        };
        let cloud: Vec<State> = (1..=400)
            .map(|n| [inv(n, 2), inv(n, 3), 0.0, 0.0])
            .collect();
        let s = section_fill(&cloud).unwrap();
        assert!(s.ratio > CURVE_RATIO, "cloud ratio {}", s.ratio);
        assert!(section_fill(&circle[..10]).is_none());
    }
}
