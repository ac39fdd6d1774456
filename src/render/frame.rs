//! Encoding one egui frame (panels and the mechanism's paint callbacks)
//! into a colour target: the one function behind the window and the
//! headless path, so a screenshot test sees what the window shows.

use egui_wgpu::{RenderState, RendererOptions, ScreenDescriptor, WgpuConfiguration, WgpuSetup};

use super::callback::MechanismCallback;

/// The one render-state constructor, for the window (with its `surface`)
/// and the headless path (none): the device, egui's renderer and the
/// mechanism and 3-D phase view pipelines installed in it.
pub fn create_render_state(
    instance: &wgpu::Instance,
    setup: WgpuSetup,
    options: RendererOptions,
    surface: Option<&wgpu::Surface<'static>>,
) -> Result<RenderState, egui_wgpu::WgpuError> {
    let config = WgpuConfiguration {
        wgpu_setup: setup,
        ..Default::default()
    };
    let state = pollster::block_on(RenderState::create(&config, instance, surface, options))?;
    MechanismCallback::install(&state);
    super::phase3d::Phase3dCallback::install(&state);
    Ok(state)
}

/// The one texture-upload helper: applies egui's new and changed textures
/// (glyphs, images) before a frame is drawn.
pub fn upload_textures(state: &RenderState, delta: &mut egui::TexturesDelta) {
    let mut renderer = state.renderer.write();
    for (id, images) in delta.set.drain() {
        for image in images {
            renderer.update_texture(&state.device, &state.queue, id, &image);
        }
    }
}

/// Frees the textures egui no longer uses, after the frame that last used them.
pub fn free_textures(state: &RenderState, delta: &mut egui::TexturesDelta) {
    let mut renderer = state.renderer.write();
    for id in delta.free.drain() {
        renderer.free_texture(&id);
    }
}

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
