//! Which coordinate of a section point an orbit diagram plots upwards:
//! one choice for `stickslip diagram --png --measure` and the app's
//! Diagram tab, with the default for each section.

use serde::Serialize;

use super::diagram::{SectionKind, SectionPoint};

/// A coordinate of a section point (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum SectionCoord {
    X1,
    Dx1,
    X2,
    Dx2,
    /// The closing velocity w- before an impact (impact section only).
    W,
}

impl SectionCoord {
    pub const ALL: [SectionCoord; 5] = [
        SectionCoord::X1,
        SectionCoord::Dx1,
        SectionCoord::X2,
        SectionCoord::Dx2,
        SectionCoord::W,
    ];

    /// The short name (a picker's entry).
    pub fn name(self) -> &'static str {
        match self {
            SectionCoord::X1 => "x1",
            SectionCoord::Dx1 => "x1'",
            SectionCoord::X2 => "x2",
            SectionCoord::Dx2 => "x2'",
            SectionCoord::W => "w-",
        }
    }

    /// The axis label in SI units.
    pub fn label(self) -> &'static str {
        match self {
            SectionCoord::X1 => "x1 (m)",
            SectionCoord::Dx1 => "x1' (m/s)",
            SectionCoord::X2 => "x2 (m)",
            SectionCoord::Dx2 => "x2' (m/s)",
            SectionCoord::W => "w- (m/s)",
        }
    }

    /// The point's value in SI units (None: w- off the impact section).
    pub fn of(self, p: &SectionPoint) -> Option<f64> {
        match self {
            SectionCoord::X1 => Some(p.x[0]),
            SectionCoord::Dx1 => Some(p.x[1]),
            SectionCoord::X2 => Some(p.x[2]),
            SectionCoord::Dx2 => Some(p.x[3]),
            SectionCoord::W => p.w_before,
        }
    }

    /// The default for a section: w- where impacts close, x1 elsewhere.
    pub fn for_section(s: SectionKind) -> Self {
        match s {
            SectionKind::Impact => SectionCoord::W,
            SectionKind::Poincare | SectionKind::Stick => SectionCoord::X1,
        }
    }
}
