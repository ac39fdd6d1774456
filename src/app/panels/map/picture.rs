//! The map's cells as one texture (a pixel per cell), rebuilt only when
//! another picture arrives.

use std::sync::Arc;

use egui::{ColorImage, TextureHandle, TextureOptions};

use super::class_colour;
use crate::app::analysis::MapResult;

/// The texture of the last picture drawn.
#[derive(Default)]
pub struct Picture {
    shown: Option<(Arc<MapResult>, TextureHandle)>,
}

impl Picture {
    /// The texture of `map` (made when `map` is not the one drawn last).
    pub fn texture(&mut self, ctx: &egui::Context, map: Arc<MapResult>) -> egui::TextureId {
        if let Some((m, t)) = &self.shown {
            if Arc::ptr_eq(m, &map) {
                return t.id();
            }
        }
        let tex = ctx.load_texture("regime-map", image(&map), TextureOptions::NEAREST);
        let id = tex.id();
        self.shown = Some((map, tex));
        id
    }
}

/// Row 0 of the image is the top of the plot: the largest mu.
fn image(m: &MapResult) -> ColorImage {
    let (nv, nm) = (m.extent.v.2, m.extent.mu.2);
    let mut pixels = Vec::with_capacity(nv * nm);
    for row in (0..nm).rev() {
        for col in 0..nv {
            let c = m.cells.get(row * nv + col).map(|c| class_colour(c.class()));
            pixels.push(c.unwrap_or(egui::Color32::TRANSPARENT));
        }
    }
    ColorImage::new([nv, nm], pixels)
}
