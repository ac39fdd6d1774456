//! A picture of cells as one texture (a pixel per cell), remade only when
//! its key says another picture arrived: the regime map's and the design
//! map's.

use std::sync::Arc;

use egui::{Color32, ColorImage, TextureHandle, TextureOptions};

use super::class_colour;
use crate::app::background::MapPicture;

/// The texture of the last picture drawn and the key it was made for.
pub struct Picture<K> {
    shown: Option<(K, TextureHandle)>,
}

impl<K> Default for Picture<K> {
    fn default() -> Self {
        Self { shown: None }
    }
}

impl<K: PartialEq> Picture<K> {
    /// The texture for `key`, made by `image` when `key` is not the one
    /// drawn last.
    pub fn texture(
        &mut self,
        ctx: &egui::Context,
        name: &str,
        key: K,
        image: impl FnOnce() -> ColorImage,
    ) -> egui::TextureId {
        if let Some((k, t)) = &self.shown {
            if *k == key {
                return t.id();
            }
        }
        let tex = ctx.load_texture(name, image(), TextureOptions::NEAREST);
        let id = tex.id();
        self.shown = Some((key, tex));
        id
    }
}

/// A value compared by identity: a new picture is a new `Arc`.
pub struct Same<T>(pub Arc<T>);

impl<T> PartialEq for Same<T> {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// `nx` x `ny` cells, `fill(col, row)` each; row 0 is the plot's bottom
/// (the smallest y), so the image's first row is the top row of cells.
pub fn cells_image(nx: usize, ny: usize, fill: impl Fn(usize, usize) -> Color32) -> ColorImage {
    let mut pixels = Vec::with_capacity(nx * ny);
    for row in (0..ny).rev() {
        for col in 0..nx {
            pixels.push(fill(col, row));
        }
    }
    ColorImage::new([nx, ny], pixels)
}

/// The regime map's picture: each cell's class shade.
pub fn map_image(m: &MapPicture) -> ColorImage {
    let nv = m.extent.v.2;
    cells_image(nv, m.extent.mu.2, |col, row| {
        m.cells
            .get(row * nv + col)
            .map_or(Color32::TRANSPARENT, |c| class_colour(c.class()))
    })
}
