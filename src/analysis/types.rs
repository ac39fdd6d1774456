//! The results the app and the command line show.

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::model::Mode;

/// The areas of the paper's Fig. 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Regime {
    /// A stable equilibrium (slipping at y = v), nothing else.
    #[serde(rename = "I")]
    I,
    /// A stable pure-slip limit cycle (y > 0 throughout).
    #[serde(rename = "II")]
    II,
    /// A stable stick-slip cycle with y >= 0 throughout.
    #[serde(rename = "III")]
    III,
    /// A stable stick-slip cycle that crosses into y < 0 before it sticks.
    #[serde(rename = "IV")]
    IV,
    /// Period-k, quasi-periodic, coexisting attractors (see the detail).
    #[serde(rename = "other")]
    Other,
}

impl Regime {
    pub fn as_str(self) -> &'static str {
        match self {
            Regime::I => "I",
            Regime::II => "II",
            Regime::III => "III",
            Regime::IV => "IV",
            Regime::Other => "other",
        }
    }
}

impl std::fmt::Display for Regime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What [`classify`](super::classify) found at one (v, mu).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Classification {
    pub regime: Regime,
    /// e.g. "equilibrium", "slip cycle", "stick-slip cycle", "period-2".
    pub detail: String,
    /// Period of the attracting cycle (s); None for an equilibrium.
    pub period: Option<f64>,
    /// Minimum of y = x1' + v over the cycle (y = v for an equilibrium).
    pub min_y: f64,
    /// Stick time / period.
    pub stick_fraction: f64,
    /// Floquet multipliers of the cycle's monodromy matrix (JSON: [re, im]),
    /// largest modulus first, the trivial multiplier 1 included.
    pub multipliers: Vec<Complex<f64>>,
    /// Segment sequence over one cycle from the section x1' = 0 rising.
    pub segments: Vec<Mode>,
}

/// Which bifurcation a curve of Fig. 3 is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CurveKind {
    /// Hopf bifurcation of the equilibrium.
    H,
    /// Grazing-sliding: a slip cycle touches y = 0 tangentially.
    GS,
    /// Switching-sliding: the cycle reaches y = 0 at |F_s| = mu m1 g.
    SS,
}

impl CurveKind {
    pub fn as_str(self) -> &'static str {
        match self {
            CurveKind::H => "H",
            CurveKind::GS => "GS",
            CurveKind::SS => "SS",
        }
    }
}

/// A curve of Fig. 3 as (v, mu) points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    pub kind: CurveKind,
    pub points: Vec<[f64; 2]>,
}
