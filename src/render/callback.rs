//! The egui paint callback that draws the mechanism in a UI rectangle.

use egui_wgpu::{CallbackResources, CallbackTrait, ScreenDescriptor};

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

impl CallbackTrait for MechanismCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(p) = resources.get_mut::<MechanismPipeline>() {
            p.prepare(
                device,
                queue,
                &self.view,
                screen.pixels_per_point,
                &self.shapes,
            );
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(p) = resources.get::<MechanismPipeline>() {
            p.paint(pass);
        }
    }
}
