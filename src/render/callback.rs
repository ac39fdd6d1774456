//! The egui paint callback that draws the mechanism in a UI rectangle.

use super::overlay::OverlayFrame;
use super::pipeline::MechanismPipeline;
use super::shape::Shape;
use super::view::View;

/// One frame's copy of the shapes and view, handed to egui_wgpu.
/// Does nothing if no [`MechanismPipeline`] was installed (e.g. a UI test
/// without a GPU).
pub struct MechanismCallback {
    pub view: View,
    pub shapes: Vec<Shape>,
}

impl MechanismCallback {
    /// Installs the pipeline in a renderer's callback resources (once).
    pub fn install(state: &egui_wgpu::RenderState) {
        super::overlay::install(state, |device, format| {
            MechanismPipeline::new(device, format, 1)
        });
    }
}

impl OverlayFrame for MechanismCallback {
    type Pipeline = MechanismPipeline;

    fn prepare(
        &self,
        pipeline: &mut MechanismPipeline,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        pixels_per_point: f32,
    ) {
        pipeline.prepare(device, queue, &self.view, pixels_per_point, &self.shapes);
    }

    fn paint(pipeline: &MechanismPipeline, pass: &mut wgpu::RenderPass<'static>) {
        pipeline.paint(pass);
    }
}
