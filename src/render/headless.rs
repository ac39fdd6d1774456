//! The whole window rendered into an off-screen texture (no window, no
//! display): the same egui UI and the same mechanism callback as the real
//! window, read back as RGBA pixels.

use std::iter;
use std::sync::mpsc;
use std::time::Duration;

use egui_wgpu::{RenderState, RendererOptions, ScreenDescriptor, WgpuSetup};
use thiserror::Error;

use super::frame::{free_textures, submit_frame, upload_textures};

/// Why an off-screen render failed.
#[derive(Debug, Error)]
pub enum RenderError {
    #[error("no usable graphics adapter: {0}")]
    Adapter(String),
    #[error("the GPU did not finish: {0}")]
    Poll(String),
    #[error("cannot read the frame back: {0}")]
    Readback(String),
    #[error("image size {0}x{1} is out of range (1..=8192)")]
    Size(u32, u32),
}

/// An RGBA8 image, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

/// A wgpu device and egui renderer without a surface.
pub struct Headless {
    pub state: RenderState,
    pub ctx: egui::Context,
    texture: Option<wgpu::Texture>,
}

/// A render state without a surface (see [`super::frame::create_render_state`]).
pub fn create_render_state(
    setup: WgpuSetup,
    options: RendererOptions,
) -> Result<RenderState, RenderError> {
    let instance = pollster::block_on(setup.new_instance());
    super::frame::create_render_state(&instance, setup, options, None)
        .map_err(|e| RenderError::Adapter(e.to_string()))
}

impl Headless {
    /// Any adapter wgpu offers (a software one on a machine without a GPU),
    /// with egui's predictable (software-filtered) texture sampling.
    pub fn new() -> Result<Self, RenderError> {
        Self::with_options(RendererOptions::PREDICTABLE)
    }

    /// As [`Headless::new`] with the given renderer options (the window's
    /// are [`window_options`]).
    pub fn with_options(options: RendererOptions) -> Result<Self, RenderError> {
        let setup = WgpuSetup::CreateNew(egui_wgpu::WgpuSetupCreateNew::without_display_handle());
        let state = create_render_state(setup, options)?;
        Ok(Self {
            state,
            ctx: egui::Context::default(),
            texture: None,
        })
    }

    /// Runs the UI `passes` times at `size` points (1 pixel per point) and
    /// renders the last pass.
    pub fn render(
        &mut self,
        size: [u32; 2],
        passes: usize,
        mut ui_fn: impl FnMut(&mut egui::Ui),
    ) -> Result<Image, RenderError> {
        let [w, h] = size;
        if !(1..=8192).contains(&w) || !(1..=8192).contains(&h) {
            return Err(RenderError::Size(w, h));
        }
        let mut output = None;
        for pass in 0..passes.max(1) {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(w as f32, h as f32),
                )),
                time: Some(pass as f64 / 60.0),
                ..Default::default()
            };
            let mut out = self.ctx.run_ui(input, &mut ui_fn);
            upload_textures(&self.state, &mut out.textures_delta);
            if pass + 1 < passes.max(1) {
                free_textures(&self.state, &mut out.textures_delta);
            }
            output = Some(out);
        }
        let Some(output) = output else {
            return Err(RenderError::Readback("no frame".into()));
        };
        self.draw(size, output)
    }

    /// One timed frame without read-back: (UI + tessellation, whole frame
    /// including waiting for the GPU). For the frame-time benchmark.
    pub fn timed_frame(
        &mut self,
        size: [u32; 2],
        ui_fn: impl FnMut(&mut egui::Ui),
    ) -> Result<(Duration, Duration), RenderError> {
        let start = std::time::Instant::now();
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(size[0] as f32, size[1] as f32),
            )),
            ..Default::default()
        };
        let mut out = self.ctx.run_ui(input, ui_fn);
        upload_textures(&self.state, &mut out.textures_delta);
        let primitives = self.ctx.tessellate(std::mem::take(&mut out.shapes), 1.0);
        let cpu = start.elapsed();
        let texture = self.target(size);
        self.submit(size, &primitives, &texture);
        free_textures(&self.state, &mut out.textures_delta);
        self.state
            .device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(Duration::from_secs(30)),
            })
            .map_err(|e| RenderError::Poll(e.to_string()))?;
        Ok((cpu, start.elapsed()))
    }

    fn draw(&mut self, size: [u32; 2], mut output: egui::FullOutput) -> Result<Image, RenderError> {
        let primitives = self.ctx.tessellate(std::mem::take(&mut output.shapes), 1.0);
        let texture = self.target(size);
        self.submit(size, &primitives, &texture);
        free_textures(&self.state, &mut output.textures_delta);
        read_back(
            &self.state.device,
            &self.state.queue,
            &texture,
            self.state.target_format,
        )
    }

    /// The off-screen colour target (kept while the size stays the same).
    fn target(&mut self, size: [u32; 2]) -> wgpu::Texture {
        if let Some(t) = &self.texture {
            if [t.width(), t.height()] == size {
                return t.clone();
            }
        }
        let t = self.state.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("headless frame"),
            size: wgpu::Extent3d {
                width: size[0],
                height: size[1],
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.state.target_format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        self.texture = Some(t.clone());
        t
    }

    fn submit(
        &mut self,
        size: [u32; 2],
        primitives: &[egui::ClippedPrimitive],
        texture: &wgpu::Texture,
    ) {
        let screen = ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: 1.0,
        };
        let view = texture.create_view(&Default::default());
        submit_frame(&self.state, &view, primitives, &screen, "headless egui");
    }
}

/// The renderer options of the real window: no MSAA (the mechanism
/// shader anti-aliases itself), hardware texture filtering, dithering.
pub fn window_options() -> RendererOptions {
    RendererOptions {
        msaa_samples: 1,
        ..Default::default()
    }
}

/// Copies a texture into memory as RGBA8 (swapping from BGRA if needed).
pub fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    format: wgpu::TextureFormat,
) -> Result<Image, RenderError> {
    let (w, h) = (texture.width(), texture.height());
    let unpadded = 4 * w as usize;
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as usize;
    let padded = unpadded.div_ceil(align) * align;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("read back"),
        size: (padded * h as usize) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded as u32),
                rows_per_image: None,
            },
        },
        texture.size(),
    );
    let index = queue.submit(iter::once(encoder.finish()));
    let slice = buffer.slice(..);
    let (tx, rx) = mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| drop(tx.send(r)));
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: Some(Duration::from_secs(30)),
        })
        .map_err(|e| RenderError::Poll(e.to_string()))?;
    rx.recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let mut rgba = Vec::with_capacity(unpadded * h as usize);
    for row in data.chunks_exact(padded) {
        rgba.extend_from_slice(&row[..unpadded]);
    }
    drop(data);
    buffer.unmap();
    if matches!(
        format,
        wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
    ) {
        for px in rgba.chunks_exact_mut(4) {
            px.swap(0, 2);
        }
    }
    Ok(Image {
        width: w,
        height: h,
        rgba,
    })
}

/// Writes an image as PNG.
pub fn write_png(image: &Image, path: &std::path::Path) -> std::io::Result<()> {
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut enc = png::Encoder::new(file, image.width, image.height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(std::io::Error::other)?;
    writer
        .write_image_data(&image.rgba)
        .map_err(std::io::Error::other)?;
    writer.finish().map_err(std::io::Error::other)
}
