//! One instance of the mechanism's only primitive: a rotated rounded box.

use bytemuck::{Pod, Zeroable};
use glam::Vec2;

/// A filled, optionally outlined, rotated rounded box in world units
/// (a capsule when `radius` equals the half height, a disc when both halves
/// equal it). Mirrors `Instance` in `shaders/mechanism.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Shape {
    pub center: [f32; 2],
    pub half_size: [f32; 2],
    /// (cos, sin) of the rotation.
    pub axis: [f32; 2],
    /// Corner radius and outline width.
    pub radius_outline: [f32; 2],
    /// Premultiplication happens in the shader; these are straight sRGB-space colours.
    pub fill: [f32; 4],
    pub line: [f32; 4],
}

/// An sRGB colour with alpha, 0..=1.
pub type Rgba = [f32; 4];

pub const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
    [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0]
}

impl Shape {
    /// An axis-aligned box with rounded corners.
    pub fn rect(
        center: Vec2,
        size: Vec2,
        radius: f32,
        fill: Rgba,
        outline: f32,
        line: Rgba,
    ) -> Self {
        let half = size * 0.5;
        Self {
            center: center.into(),
            half_size: half.into(),
            axis: [1.0, 0.0],
            radius_outline: [radius.min(half.x).min(half.y), outline],
            fill,
            line,
        }
    }

    /// A disc.
    pub fn disc(center: Vec2, radius: f32, fill: Rgba, outline: f32, line: Rgba) -> Self {
        Self::rect(
            center,
            Vec2::splat(radius * 2.0),
            radius,
            fill,
            outline,
            line,
        )
    }

    /// A segment with round caps of the given width.
    pub fn segment(a: Vec2, b: Vec2, width: f32, colour: Rgba) -> Self {
        let d = b - a;
        let len = d.length();
        let axis = if len > 1e-9 { d / len } else { Vec2::X };
        let half = Vec2::new(len * 0.5 + width * 0.5, width * 0.5);
        Self {
            center: ((a + b) * 0.5).into(),
            half_size: half.into(),
            axis: axis.into(),
            radius_outline: [width * 0.5, 0.0],
            fill: colour,
            line: colour,
        }
    }
}
