//! What a plot of a branch shows upwards: one list for the CLI's PNG
//! (`--measure`) and the app's branch view.

use serde::Serialize;

use super::branch::BranchPoint;

/// A measure of a branch point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The period (s).
    Period,
    /// The largest multiplier's modulus (1: a bifurcation).
    Multiplier,
    /// The delivered power (W).
    Power,
    /// The closing velocities w- of the period's impacts (m/s).
    W,
    /// x1 on the section (m): at the first impact, or at x1' = 0.
    X1,
    /// The least y = x1' + v over the period (m/s).
    MinY,
    /// The least gap of a near miss between impacts (mm).
    NearMiss,
}

impl Measure {
    pub const ALL: [Measure; 7] = [
        Measure::Period,
        Measure::Multiplier,
        Measure::Power,
        Measure::W,
        Measure::MinY,
        Measure::NearMiss,
        Measure::X1,
    ];

    /// The short name (the app's picker).
    pub fn name(self) -> &'static str {
        match self {
            Measure::Period => "period",
            Measure::Multiplier => "max |rho|",
            Measure::Power => "power",
            Measure::W => "w-",
            Measure::X1 => "x1",
            Measure::MinY => "min y",
            Measure::NearMiss => "near miss",
        }
    }

    /// The axis label, with the unit.
    pub fn label(self) -> &'static str {
        match self {
            Measure::Period => "period T (s)",
            Measure::Multiplier => "largest |multiplier|",
            Measure::Power => "delivered power (W)",
            Measure::W => "w- of the impacts (m/s)",
            Measure::X1 => "x1 on the section (m)",
            Measure::MinY => "min y = x1' + v (m/s)",
            Measure::NearMiss => "least near miss (mm)",
        }
    }

    /// Whether it needs impacts (the cycle without them has no blows).
    pub fn needs_impacts(self) -> bool {
        matches!(self, Measure::Power | Measure::W)
    }

    /// The point's values: one per impact for w-, none for a near miss
    /// that does not happen.
    pub fn values(self, p: &BranchPoint) -> Vec<f64> {
        let one = |x: f64| if x.is_finite() { vec![x] } else { vec![] };
        match self {
            Measure::W => p.impact_velocities.clone(),
            m => one(m.of(p)),
        }
    }

    /// The point's one value: the largest w- for w-, inf for a near miss
    /// that does not happen.
    pub fn of(self, p: &BranchPoint) -> f64 {
        match self {
            Measure::Period => p.period,
            Measure::Multiplier => p.multipliers.first().map_or(0.0, |m| m.norm()),
            Measure::Power => p.delivered_power,
            Measure::W => p.impact_velocities.iter().copied().fold(0.0, f64::max),
            Measure::X1 => p.x0[0],
            Measure::MinY => p.min_y,
            Measure::NearMiss => 1e3 * p.near_miss,
        }
    }
}
