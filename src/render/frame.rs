//! Encoding one egui frame (panels and the mechanism's paint callbacks)
//! into a colour target: the one function behind the window and the
//! headless path, so a screenshot test sees what the window shows.

use egui_wgpu::{RenderState, ScreenDescriptor};

/// Uploads the frame's buffers, clears `view` and draws `primitives` into
/// it, then submits everything on the state's queue.
pub fn submit_frame(
    state: &RenderState,
    view: &wgpu::TextureView,
    primitives: &[egui::ClippedPrimitive],
    screen: &ScreenDescriptor,
    label: &'static str,
) {
    let device = &state.device;
    let queue = &state.queue;
    let mut encoder = device.create_command_encoder(&Default::default());
    let mut renderer = state.renderer.write();
    let user = renderer.update_buffers(device, queue, &mut encoder, primitives, screen);
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(label),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                ..Default::default()
            })
            .forget_lifetime();
        renderer.render(&mut pass, primitives, screen);
    }
    drop(renderer);
    queue.submit(user.into_iter().chain(std::iter::once(encoder.finish())));
}
