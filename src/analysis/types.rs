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
    /// With impacts: a stable periodic orbit with one impact per period.
    #[serde(rename = "impact-1")]
    Impact1,
    /// With impacts: a stable periodic orbit with two impacts per period.
    #[serde(rename = "impact-2")]
    Impact2,
    /// With impacts: a stable periodic orbit with 3 to 8 impacts per
    /// period (the detail gives k).
    #[serde(rename = "impact-3+")]
    ImpactMany,
    /// With impacts: chattering summed to its accumulation point, a held
    /// contact and a release on the attractor.
    #[serde(rename = "chatter-contact")]
    ChatterContact,
}

impl Regime {
    /// Every regime, in legend order (the legends and parsers read this).
    pub const ALL: [Regime; 9] = [
        Regime::I,
        Regime::II,
        Regime::III,
        Regime::IV,
        Regime::Other,
        Regime::Impact1,
        Regime::Impact2,
        Regime::ImpactMany,
        Regime::ChatterContact,
    ];

    /// The name in CSV files and JSON (the serde name).
    pub fn as_str(self) -> &'static str {
        match self {
            Regime::I => "I",
            Regime::II => "II",
            Regime::III => "III",
            Regime::IV => "IV",
            Regime::Other => "other",
            Regime::Impact1 => "impact-1",
            Regime::Impact2 => "impact-2",
            Regime::ImpactMany => "impact-3+",
            Regime::ChatterContact => "chatter-contact",
        }
    }

    /// The regime named `s` ([`Regime::as_str`]), if any.
    pub fn parse(s: &str) -> Option<Regime> {
        Regime::ALL.into_iter().find(|r| r.as_str() == s)
    }

    /// Whether the regime exists only with the impact effect on.
    pub fn is_impacting(self) -> bool {
        matches!(
            self,
            Regime::Impact1 | Regime::Impact2 | Regime::ImpactMany | Regime::ChatterContact
        )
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
    /// What the name rests on, as numbers (None where the classifier has
    /// no more to show than the fields above).
    pub evidence: Option<super::Evidence>,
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
    /// Grazing-impact: the non-impacting cycle's largest x2 - x1 equals
    /// the gap (impacts begin); only with the impact effect on.
    GI,
    /// Period doubling of an impacting orbit: a multiplier of its impact
    /// map at -1.
    PD,
    /// Fold of impacting orbits: a multiplier of the impact map at +1.
    #[serde(rename = "fold")]
    Fold,
    /// Neimark-Sacker point of an impacting orbit: a complex pair of
    /// multipliers on the unit circle.
    NS,
    /// Grazing on an impacting orbit: a near miss between impacts reaches
    /// the gap and a new impact is born.
    #[serde(rename = "GI+")]
    GIN,
}

impl CurveKind {
    /// Every curve kind, in legend order.
    pub const ALL: [CurveKind; 8] = [
        CurveKind::H,
        CurveKind::GS,
        CurveKind::SS,
        CurveKind::GI,
        CurveKind::GIN,
        CurveKind::PD,
        CurveKind::Fold,
        CurveKind::NS,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            CurveKind::H => "H",
            CurveKind::GS => "GS",
            CurveKind::SS => "SS",
            CurveKind::GI => "GI",
            CurveKind::PD => "PD",
            CurveKind::Fold => "fold",
            CurveKind::NS => "NS",
            CurveKind::GIN => "GI+",
        }
    }

    /// The curve's name as the legends give it.
    pub fn label(self) -> &'static str {
        match self {
            CurveKind::H => "H (Hopf)",
            CurveKind::GS => "GS (grazing-sliding)",
            CurveKind::SS => "SS (switching-sliding)",
            CurveKind::GI => "GI (grazing-impact)",
            CurveKind::PD => "PD (impacting period doubling)",
            CurveKind::Fold => "fold (impacting orbits)",
            CurveKind::NS => "NS (impacting Neimark-Sacker)",
            CurveKind::GIN => "GI+ (a new impact grazes)",
        }
    }
}

/// A curve of Fig. 3 as (v, mu) points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    pub kind: CurveKind,
    pub points: Vec<[f64; 2]>,
}
