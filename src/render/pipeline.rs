//! The mechanism's wgpu pipeline and buffers, created once per device: an
//! [`Overlay`] of instanced rounded boxes ([`Shape`]) under the view
//! uniform that `shaders/mechanism.wgsl` declares.

use bytemuck::{Pod, Zeroable};

use super::overlay::{Overlay, OverlaySpec};

use super::shape::Shape;
use super::view::View;

/// Mirrors `View` in `shaders/mechanism.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct ViewUniform {
    clip_from_world: [f32; 16],
    world_per_pixel: f32,
    _pad: [f32; 3],
}

// WGSL `View`: mat4x4<f32> (64 bytes) + four f32 = 80 bytes, 16-aligned.
const _: () = assert!(std::mem::size_of::<ViewUniform>() == 80);
// WGSL `Instance`: four vec2<f32> + two vec4<f32> = 64 bytes per instance.
const _: () = assert!(std::mem::size_of::<Shape>() == 64);

const INITIAL_CAPACITY: usize = 512;

/// GPU resources of the mechanism view; lives in egui_wgpu's callback resources.
pub struct MechanismPipeline {
    overlay: Overlay<Shape>,
}

impl MechanismPipeline {
    /// Builds the pipeline for egui's render pass (its target format, no depth, `samples` MSAA).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let attributes = wgpu::vertex_attr_array![
            0 => Float32x2, 1 => Float32x2, 2 => Float32x2, 3 => Float32x2,
            4 => Float32x4, 5 => Float32x4
        ];
        let zero = ViewUniform::zeroed();
        let spec = OverlaySpec {
            label: "mechanism",
            wgsl: include_str!("../../shaders/mechanism.wgsl"),
            uniform: bytemuck::bytes_of(&zero),
            attributes: &attributes,
            step_mode: wgpu::VertexStepMode::Instance,
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            initial_capacity: INITIAL_CAPACITY,
        };
        Self {
            overlay: Overlay::new(device, &spec, format, samples),
        }
    }

    /// Uploads this frame's view and shapes.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        view: &View,
        pixels_per_point: f32,
        shapes: &[Shape],
    ) {
        let uniform = ViewUniform {
            clip_from_world: view.clip_from_world().to_cols_array(),
            world_per_pixel: 1.0 / (view.scale() * pixels_per_point).max(1e-6),
            _pad: [0.0; 3],
        };
        self.overlay
            .prepare(device, queue, bytemuck::bytes_of(&uniform), shapes);
    }

    /// Draws the uploaded shapes: one instanced draw call (a 4-vertex
    /// strip per shape).
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>) {
        self.overlay.paint(pass, 4);
    }
}
