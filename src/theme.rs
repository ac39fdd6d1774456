//! The one palette: regimes, bifurcation curves and modes look the same in
//! the window's panels and in the PNG figures (plain sRGB triples, so the
//! physics-side figures need no GUI type).

use crate::analysis::{CurveKind, MapClass, Regime};
use crate::sim::Mode;

/// An sRGB colour, 0..=255 per channel.
pub type Rgb = [u8; 3];

/// Fill of a regime's area in maps (light, so the curves and the labels
/// on top of it read on screen and on paper).
pub fn regime(r: Regime) -> Rgb {
    match r {
        Regime::I => [235, 235, 235],
        Regime::II => [255, 214, 140],
        Regime::III => [150, 200, 255],
        Regime::IV => [170, 230, 160],
        Regime::Other => [230, 120, 200],
        Regime::Impact1 => [255, 170, 120],
        Regime::Impact2 => [240, 130, 90],
        Regime::ImpactMany => [200, 100, 70],
        Regime::ChatterContact => [150, 110, 220],
    }
}

/// Fill of a map cell's class: its regime's, and for the kinds of
/// `Other` shades of their own.
pub fn map_class(c: MapClass) -> Rgb {
    match c {
        MapClass::Regime(r) => regime(r),
        MapClass::PeriodK => [230, 120, 200],
        MapClass::QuasiPeriodic => [150, 50, 140],
        MapClass::Coexisting => [245, 235, 90],
        MapClass::SlipCrossing => [110, 215, 215],
        MapClass::Stuck => [150, 150, 150],
        MapClass::IrregularImpacting => [130, 70, 50],
        MapClass::ContactHeld => [90, 70, 160],
        MapClass::Failed => [70, 70, 70],
    }
}

/// Text drawn on a regime's fill.
pub const ON_REGIME: Rgb = [20, 20, 20];

/// Line colour of a bifurcation curve of Fig. 3.
pub fn curve(k: CurveKind) -> Rgb {
    match k {
        CurveKind::H => [200, 30, 30],
        CurveKind::GS => [20, 90, 200],
        CurveKind::SS => [20, 140, 40],
        CurveKind::GI => [140, 40, 160],
    }
}

/// The curve's name as the legends give it.
pub fn curve_label(k: CurveKind) -> &'static str {
    match k {
        CurveKind::H => "H (Hopf)",
        CurveKind::GS => "GS (grazing-sliding)",
        CurveKind::SS => "SS (switching-sliding)",
        CurveKind::GI => "GI (grazing-impact)",
    }
}

/// The body's colour per mode: stick blue, slip+ orange, slip- red.
pub fn mode(m: Mode) -> Rgb {
    match m {
        Mode::Stick => [60, 120, 220],
        Mode::SlipPos => [235, 150, 40],
        Mode::SlipNeg => [220, 50, 60],
    }
}

/// The error bar's text.
pub const ERROR: Rgb = [220, 60, 60];
/// The "behind real time" warning.
pub const WARNING: Rgb = [230, 120, 30];
