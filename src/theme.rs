//! The one palette: named sRGB colours shared by the window's panels, the
//! headless renders and the PNG figures. It knows no analysis type (it sits
//! below the analysis): `crate::figures::palette` says which entry a
//! regime, a map class, a curve or a response mode takes.

use crate::sim::Mode;

/// An sRGB colour, 0..=255 per channel.
pub type Rgb = [u8; 3];

/// Fills of the regime maps' areas and classes (light, so the curves and
/// the labels on top of them read on screen and on paper).
pub mod fill {
    use super::Rgb;

    /// Area I: the stable equilibrium.
    pub const EQUILIBRIUM: Rgb = [235, 235, 235];
    /// Area II: the slip cycle.
    pub const SLIP: Rgb = [255, 214, 140];
    /// Area III: the stick-slip cycle.
    pub const STICK_SLIP: Rgb = [150, 200, 255];
    /// Area IV: the stick-slip cycle crossing y = 0.
    pub const STICK_SLIP_CROSSING: Rgb = [170, 230, 160];
    /// Anything else, and the period-k cycles among it.
    pub const OTHER: Rgb = [230, 120, 200];
    pub const QUASI_PERIODIC: Rgb = [150, 50, 140];
    /// Chaotic impacting (a positive Lyapunov exponent).
    pub const CHAOTIC: Rgb = [45, 45, 70];
    /// Motion still settling at the time limit.
    pub const TRANSIENT: Rgb = [215, 205, 170];
    pub const COEXISTING: Rgb = [245, 235, 90];
    pub const SLIP_CROSSING: Rgb = [110, 215, 215];
    pub const STUCK: Rgb = [150, 150, 150];
    pub const FAILED: Rgb = [70, 70, 70];
    /// The impacting regimes: one, two, more impacts per period.
    pub const IMPACT_1: Rgb = [255, 170, 120];
    pub const IMPACT_2: Rgb = [240, 130, 90];
    pub const IMPACT_MANY: Rgb = [200, 100, 70];
    pub const CHATTER_CONTACT: Rgb = [150, 110, 220];
    pub const IRREGULAR_IMPACTING: Rgb = [130, 70, 50];
    pub const CONTACT_HELD: Rgb = [90, 70, 160];
    /// The response modes of the mode map: in phase, anti-phase, mixed,
    /// no oscillation.
    pub const IN_PHASE: Rgb = [120, 180, 255];
    pub const ANTI_PHASE: Rgb = [255, 150, 90];
    pub const MIXED: Rgb = [200, 120, 210];
    pub const NO_MODE: Rgb = [225, 225, 225];
}

/// Line colours: the bifurcation curves and the plots' series.
pub mod line {
    use super::Rgb;

    pub const RED: Rgb = [200, 30, 30];
    pub const BLUE: Rgb = [20, 90, 200];
    pub const GREEN: Rgb = [20, 140, 40];
    pub const PURPLE: Rgb = [140, 40, 160];
    /// The impacting orbits' curves, clear of the impacting fills.
    pub const TEAL: Rgb = [0, 150, 150];
    pub const CHARCOAL: Rgb = [30, 30, 30];
    pub const MAGENTA: Rgb = [230, 0, 230];
    pub const OLIVE: Rgb = [110, 120, 0];
    /// Guides: reference lines, the discontinuity surface, the paper's values.
    pub const GREY: Rgb = [90, 90, 90];
}

/// Text drawn on a regime's fill.
pub const ON_REGIME: Rgb = [20, 20, 20];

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
