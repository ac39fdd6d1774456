//! Which entry of the palette ([`crate::theme`]) each analysis kind takes,
//! for the window's panels and the PNG figures alike: regimes and map
//! classes fill the maps, curve kinds draw the Fig. 3 lines and (in the
//! order GS, H, SS: blue, red, green) the plots' series.

use plotters::style::RGBColor;

use crate::analysis::studies::modes::ModeKind;
use crate::analysis::{ColumnClass, CurveKind, MapClass, Regime};
use crate::theme::{fill, line, Rgb};

/// Fill of a regime's area in maps.
pub fn regime(r: Regime) -> Rgb {
    match r {
        Regime::I => fill::EQUILIBRIUM,
        Regime::II => fill::SLIP,
        Regime::III => fill::STICK_SLIP,
        Regime::IV => fill::STICK_SLIP_CROSSING,
        Regime::Other => fill::OTHER,
        Regime::Impact1 => fill::IMPACT_1,
        Regime::Impact2 => fill::IMPACT_2,
        Regime::ImpactMany => fill::IMPACT_MANY,
        Regime::ChatterContact => fill::CHATTER_CONTACT,
    }
}

/// Fill of a map cell's class: its regime's, and for the kinds of
/// `Other` shades of their own.
pub fn map_class(c: MapClass) -> Rgb {
    match c {
        MapClass::Regime(r) => regime(r),
        MapClass::PeriodK => fill::OTHER,
        MapClass::QuasiPeriodic => fill::QUASI_PERIODIC,
        MapClass::Chaotic => fill::CHAOTIC,
        MapClass::Transient => fill::TRANSIENT,
        MapClass::Coexisting => fill::COEXISTING,
        MapClass::SlipCrossing => fill::SLIP_CROSSING,
        MapClass::Stuck => fill::STUCK,
        MapClass::IrregularImpacting => fill::IRREGULAR_IMPACTING,
        MapClass::ContactHeld => fill::CONTACT_HELD,
        MapClass::Failed => fill::FAILED,
    }
}

/// Band colour of an orbit diagram's value: the impacting shades by the
/// period on the section, `Other`'s for no repeat, light grey for none.
pub fn column_class(c: ColumnClass) -> Rgb {
    match c {
        ColumnClass::Periodic(1) => fill::IMPACT_1,
        ColumnClass::Periodic(2) => fill::IMPACT_2,
        ColumnClass::Periodic(_) => fill::IMPACT_MANY,
        ColumnClass::NoRepeat => fill::OTHER,
        ColumnClass::NoPoints => fill::EQUILIBRIUM,
    }
}

/// Line colour of a bifurcation curve of Fig. 3.
pub fn curve(k: CurveKind) -> Rgb {
    match k {
        CurveKind::H => line::RED,
        CurveKind::GS => line::BLUE,
        CurveKind::SS => line::GREEN,
        CurveKind::GI => line::PURPLE,
        CurveKind::GIN => line::TEAL,
        CurveKind::PD => line::CHARCOAL,
        CurveKind::Fold => line::MAGENTA,
        CurveKind::NS => line::OLIVE,
    }
}

/// Fill of a response mode in the mode map (None: no oscillation).
pub fn mode(m: Option<ModeKind>) -> Rgb {
    match m {
        Some(ModeKind::InPhase) => fill::IN_PHASE,
        Some(ModeKind::AntiPhase) => fill::ANTI_PHASE,
        Some(ModeKind::Mixed) => fill::MIXED,
        None => fill::NO_MODE,
    }
}

/// Fill of attractor `id` (1, 2, ...) in a basin figure: the series
/// colours, then regime fills, in turn; starts that did not settle take
/// the transient class's fill.
pub fn attractor(id: usize, transient: bool) -> Rgb {
    const TURN: [Rgb; 8] = [
        line::BLUE,
        line::RED,
        line::GREEN,
        line::PURPLE,
        fill::SLIP,
        fill::STICK_SLIP,
        fill::IMPACT_2,
        fill::SLIP_CROSSING,
    ];
    if transient {
        return fill::TRANSIENT;
    }
    TURN[id.saturating_sub(1) % TURN.len()]
}

/// Fill of a heat map value `t` in [0, 1] (the design map's power over
/// its largest): the ramp from the coexisting yellow through the impact
/// oranges to the chaotic dark, light to dark as the value grows.
pub fn heat(t: f64) -> Rgb {
    const RAMP: [Rgb; 4] = [
        fill::COEXISTING,
        fill::IMPACT_2,
        line::PURPLE,
        fill::CHAOTIC,
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let at = t * (RAMP.len() - 1) as f64;
    let i = (at.floor() as usize).min(RAMP.len() - 2);
    let f = at - i as f64;
    let (a, b) = (RAMP[i], RAMP[i + 1]);
    std::array::from_fn(|k| (a[k] as f64 + f * (b[k] as f64 - a[k] as f64)).round() as u8)
}

/// A palette entry as plotters' colour.
pub const fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}
