//! Static figures as PNG files (plotters on a bitmap, no system fonts).

use std::sync::Once;

use plotters::style::FontStyle;

/// Registers the embedded font as "sans-serif" for plotters' text, once.
/// The font comes from egui's default fonts, so figures need no system fonts.
pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [
            FontStyle::Normal,
            FontStyle::Bold,
            FontStyle::Italic,
            FontStyle::Oblique,
        ] {
            // The bytes are a valid TrueType font shipped by a dependency.
            let _ = plotters::style::register_font(
                "sans-serif",
                style,
                epaint_default_fonts::UBUNTU_LIGHT,
            );
        }
    });
}
