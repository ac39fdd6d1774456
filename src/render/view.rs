//! The world-to-screen transform of the mechanism view.

use glam::{Mat4, Vec2};

/// The part of the world the view always shows (diagram metres).
pub const WORLD_MIN: Vec2 = Vec2::new(-2.25, -0.45);
pub const WORLD_MAX: Vec2 = Vec2::new(2.25, 1.75);

/// Maps world coordinates onto a screen rectangle (in points), keeping the
/// aspect ratio and centring the diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Screen rectangle (points): min corner and size.
    pub origin: Vec2,
    pub size: Vec2,
    /// Visible world rectangle.
    pub world_min: Vec2,
    pub world_max: Vec2,
}

impl View {
    /// Fits [`WORLD_MIN`]..[`WORLD_MAX`] into the rectangle.
    pub fn fit(origin: Vec2, size: Vec2) -> Self {
        let size = size.max(Vec2::splat(1.0));
        let want = WORLD_MAX - WORLD_MIN;
        let scale = (size.x / want.x).min(size.y / want.y);
        let visible = size / scale;
        let centre = (WORLD_MIN + WORLD_MAX) * 0.5;
        Self {
            origin,
            size,
            world_min: centre - visible * 0.5,
            world_max: centre + visible * 0.5,
        }
    }

    /// Points per world unit.
    pub fn scale(&self) -> f32 {
        self.size.x / (self.world_max.x - self.world_min.x)
    }

    /// World to clip space of the viewport that covers the rectangle.
    pub fn clip_from_world(&self) -> Mat4 {
        Mat4::orthographic_rh(
            self.world_min.x,
            self.world_max.x,
            self.world_min.y,
            self.world_max.y,
            -1.0,
            1.0,
        )
    }

    /// World to screen (points, y down).
    pub fn to_screen(&self, w: Vec2) -> Vec2 {
        let s = self.scale();
        Vec2::new(
            self.origin.x + (w.x - self.world_min.x) * s,
            self.origin.y + (self.world_max.y - w.y) * s,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fitted view keeps the whole diagram on screen at any aspect ratio.
    #[test]
    fn fit_contains_diagram() {
        for size in [
            Vec2::new(800.0, 300.0),
            Vec2::new(300.0, 800.0),
            Vec2::new(1.0, 1.0),
        ] {
            let v = View::fit(Vec2::ZERO, size);
            for c in [WORLD_MIN, WORLD_MAX] {
                let p = v.to_screen(c);
                assert!(p.x >= -1e-3 && p.x <= size.x + 1e-3, "{p:?} {size:?}");
                assert!(p.y >= -1e-3 && p.y <= size.y + 1e-3, "{p:?} {size:?}");
            }
        }
    }
}
