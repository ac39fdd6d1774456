//! The real window: winit 0.30 (ApplicationHandler) + a wgpu surface,
//! egui through egui-winit and egui-wgpu, the same [`App::ui`] as the
//! headless path.
//!
//! The surface is handled defensively: a zero-sized or minimised window
//! draws nothing (and does not configure a zero-sized surface); an
//! outdated surface is reconfigured; a lost one is recreated from the
//! window. With `STICKSLIP_WINDOW_SELFTEST=1` the window puts itself
//! through a zero-size resize, a minimise/restore and a surface loss, so a
//! CI run under Xvfb exercises those paths.

use std::sync::Arc;
use std::time::{Duration, Instant};

use egui_wgpu::{RenderState, ScreenDescriptor, WgpuConfiguration, WgpuSetup};
use thiserror::Error;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

use super::frame_stats::{distinct_colours, FrameStats};
use super::{App, Drive, WINDOW_SIZE};
use crate::render::frame::submit_frame;
use crate::render::headless::read_back;
use crate::render::MechanismCallback;
use crate::scene::Scene;

/// Why the window could not run.
#[derive(Debug, Error)]
pub enum WindowError {
    #[error("cannot start the event loop (is there a display?): {0}")]
    EventLoop(String),
    #[error("cannot create the window: {0}")]
    Window(String),
    #[error("cannot create a surface or device: {0}")]
    Graphics(String),
}

/// Frame pacing of the window (about 60 Hz).
const FRAME: Duration = Duration::from_millis(16);
/// Read a presented frame back this often (frames) to check it is not blank.
const READBACK_EVERY: u64 = 120;

/// Opens the window and runs until it is closed or `exit_after` passes.
pub fn run(
    scene: Scene,
    name: &str,
    exit_after: Option<Duration>,
) -> Result<FrameStats, WindowError> {
    let event_loop = EventLoop::new().map_err(|e| WindowError::EventLoop(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let selftest = std::env::var("STICKSLIP_WINDOW_SELFTEST").is_ok_and(|v| v == "1");
    let mut handler = Handler {
        app: App::new(scene, name, Drive::Live),
        ctx: egui::Context::default(),
        gfx: None,
        start: Instant::now(),
        exit_after,
        stats: FrameStats::default(),
        error: None,
        next_frame: Instant::now(),
        selftest: selftest.then(SelfTest::default),
    };
    event_loop
        .run_app(&mut handler)
        .map_err(|e| WindowError::EventLoop(e.to_string()))?;
    if let Some(e) = handler.error {
        return Err(e);
    }
    if let Some(t) = &handler.selftest {
        eprintln!(
            "selftest: steps={} frames_after={}",
            t.step,
            handler.stats.frames - t.frames_at_last_step
        );
    }
    Ok(handler.stats)
}

/// The window and everything that draws into it.
struct Gfx {
    window: Arc<Window>,
    egui: egui_winit::State,
    state: RenderState,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    /// The window has no area (zero size or minimised): draw nothing.
    hidden: bool,
}

#[derive(Default)]
struct SelfTest {
    step: usize,
    frames_at_last_step: u64,
}

struct Handler {
    app: App,
    ctx: egui::Context,
    gfx: Option<Gfx>,
    start: Instant,
    exit_after: Option<Duration>,
    stats: FrameStats,
    error: Option<WindowError>,
    next_frame: Instant,
    selftest: Option<SelfTest>,
}

impl Handler {
    fn create(&mut self, event_loop: &ActiveEventLoop) -> Result<Gfx, WindowError> {
        let attrs = Window::default_attributes()
            .with_title("stickslip: friction-driven stick-slip oscillator")
            .with_inner_size(winit::dpi::LogicalSize::new(WINDOW_SIZE[0], WINDOW_SIZE[1]));
        let window = Arc::new(
            event_loop
                .create_window(attrs)
                .map_err(|e| WindowError::Window(e.to_string()))?,
        );
        let setup = WgpuSetup::CreateNew(egui_wgpu::WgpuSetupCreateNew::without_display_handle());
        let instance = pollster::block_on(setup.new_instance());
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        let config = WgpuConfiguration {
            wgpu_setup: setup,
            ..Default::default()
        };
        let options = crate::render::headless::window_options();
        let state = pollster::block_on(RenderState::create(
            &config,
            &instance,
            Some(&surface),
            options,
        ))
        .map_err(|e| WindowError::Graphics(e.to_string()))?;
        MechanismCallback::install(&state);
        let size = window.inner_size();
        let caps = surface.get_capabilities(&state.adapter);
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if caps.usages.contains(wgpu::TextureUsages::COPY_SRC) {
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let surface_config = wgpu::SurfaceConfiguration {
            usage,
            format: state.target_format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: present_mode(),
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
            color_space: wgpu::SurfaceColorSpace::Auto,
        };
        let hidden = size.width == 0 || size.height == 0;
        if !hidden {
            surface.configure(&state.device, &surface_config);
        }
        let max_side = state.device.limits().max_texture_dimension_2d as usize;
        let egui = egui_winit::State::new(
            self.ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        Ok(Gfx {
            window,
            egui,
            state,
            surface,
            config: surface_config,
            hidden,
        })
    }
}

impl Gfx {
    /// A new size: zero means hidden (nothing is configured or drawn).
    fn resize(&mut self, width: u32, height: u32, stats: &mut FrameStats) {
        self.hidden = width == 0 || height == 0;
        if self.hidden {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.state.device, &self.config);
        stats.surface_reconfigures += 1;
    }

    /// Recreates a lost surface from the window.
    fn recreate_surface(&mut self, stats: &mut FrameStats) -> Result<(), WindowError> {
        self.surface = self
            .state
            .instance
            .create_surface(self.window.clone())
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        let size = self.window.inner_size();
        self.resize(size.width, size.height, stats);
        Ok(())
    }

    /// Runs the UI and presents one frame; Ok(false) if it was skipped.
    fn frame(
        &mut self,
        ctx: &egui::Context,
        app: &mut App,
        stats: &mut FrameStats,
    ) -> Result<bool, WindowError> {
        let started = Instant::now();
        let input = self.egui.take_egui_input(&self.window);
        let mut output = ctx.run_ui(input, |ui| app.ui(ui));
        self.egui
            .handle_platform_output(&self.window, std::mem::take(&mut output.platform_output));
        {
            let mut renderer = self.state.renderer.write();
            for (id, images) in output.textures_delta.set.drain() {
                for image in images {
                    renderer.update_texture(&self.state.device, &self.state.queue, id, &image);
                }
            }
        }
        let mut delta = std::mem::take(&mut output.textures_delta);
        let output = output;
        if self.hidden {
            self.free(&mut delta);
            return Ok(false);
        }
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => t,
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
                // Draw this one, reconfigure for the next.
                let size = self.window.inner_size();
                self.draw(ctx, output.shapes, output.pixels_per_point, &t, stats)?;
                self.state.queue.present(t);
                self.resize(size.width, size.height, stats);
                self.free(&mut delta);
                stats.cpu_time += started.elapsed();
                return Ok(true);
            }
            wgpu::CurrentSurfaceTexture::Outdated => {
                let size = self.window.inner_size();
                self.resize(size.width, size.height, stats);
                self.free(&mut delta);
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                self.recreate_surface(stats)?;
                self.free(&mut delta);
                return Ok(false);
            }
            other => {
                // Timeout, occluded, validation: skip this frame.
                if std::env::var_os("STICKSLIP_WINDOW_DEBUG").is_some() {
                    eprintln!("frame skipped: {other:?}");
                }
                self.free(&mut delta);
                return Ok(false);
            }
        };
        self.draw(ctx, output.shapes, output.pixels_per_point, &texture, stats)?;
        self.state.queue.present(texture);
        self.free(&mut delta);
        stats.cpu_time += started.elapsed();
        Ok(true)
    }

    fn free(&mut self, delta: &mut egui::TexturesDelta) {
        let mut renderer = self.state.renderer.write();
        for id in delta.free.drain() {
            renderer.free_texture(&id);
        }
    }

    fn draw(
        &mut self,
        ctx: &egui::Context,
        shapes: Vec<egui::epaint::ClippedShape>,
        ppp: f32,
        texture: &wgpu::SurfaceTexture,
        stats: &mut FrameStats,
    ) -> Result<(), WindowError> {
        let device = &self.state.device;
        let queue = &self.state.queue;
        let screen = ScreenDescriptor {
            size_in_pixels: [self.config.width, self.config.height],
            pixels_per_point: ppp,
        };
        let primitives = ctx.tessellate(shapes, ppp);
        let view = texture.texture.create_view(&Default::default());
        submit_frame(&self.state, &view, &primitives, &screen, "window egui");
        stats.frames += 1;
        let readable = self.config.usage.contains(wgpu::TextureUsages::COPY_SRC);
        if readable && (stats.frames == 5 || stats.frames % READBACK_EVERY == 0) {
            if let Ok(img) = read_back(device, queue, &texture.texture, self.config.format) {
                stats.distinct_colours = distinct_colours(&img.rgba);
            }
        }
        Ok(())
    }
}

impl Handler {
    /// The self-test schedule: zero-size resize, minimise/restore, surface loss.
    fn selftest_step(&mut self) {
        let (Some(t), Some(g)) = (self.selftest.as_mut(), self.gfx.as_mut()) else {
            return;
        };
        let elapsed = self.start.elapsed().as_secs_f64();
        let due = [1.0, 1.5, 2.0, 2.5, 3.0];
        if t.step >= due.len() || elapsed < due[t.step] {
            return;
        }
        match t.step {
            0 => g.resize(0, 0, &mut self.stats),
            1 => {
                let s = g.window.inner_size();
                g.resize(s.width, s.height, &mut self.stats);
                g.window.set_minimized(true);
            }
            2 => {
                g.window.set_minimized(false);
                let s = g.window.inner_size();
                g.resize(s.width, s.height, &mut self.stats);
            }
            3 => {
                if let Err(e) = g.recreate_surface(&mut self.stats) {
                    self.error = Some(e);
                }
            }
            _ => {
                let _ = g
                    .window
                    .request_inner_size(winit::dpi::PhysicalSize::new(900, 600));
            }
        }
        eprintln!(
            "selftest: step {} at {elapsed:.2} s, frames so far {}",
            t.step, self.stats.frames
        );
        t.step += 1;
        t.frames_at_last_step = self.stats.frames;
    }
}

impl ApplicationHandler for Handler {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_some() {
            return;
        }
        match self.create(event_loop) {
            Ok(g) => self.gfx = Some(g),
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(g) = self.gfx.as_mut() else { return };
        let _ = g.egui.on_window_event(&g.window, &event);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => g.resize(size.width, size.height, &mut self.stats),
            WindowEvent::Occluded(occluded) => g.hidden = occluded || g.config.width == 0,
            WindowEvent::RedrawRequested => {
                match g.frame(&self.ctx, &mut self.app, &mut self.stats) {
                    Ok(true) => {}
                    Ok(false) => self.stats.skipped += 1,
                    Err(e) => {
                        self.error = Some(e);
                        event_loop.exit();
                    }
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if self.exit_after.is_some_and(|d| self.start.elapsed() >= d) {
            event_loop.exit();
            return;
        }
        self.selftest_step();
        let now = Instant::now();
        if now >= self.next_frame {
            self.next_frame = now + FRAME;
            if let Some(g) = &self.gfx {
                g.window.request_redraw();
            }
        }
        event_loop.set_control_flow(ControlFlow::WaitUntil(self.next_frame));
    }
}

/// Vsync unless `STICKSLIP_NO_VSYNC=1` (benchmarks).
fn present_mode() -> wgpu::PresentMode {
    if std::env::var("STICKSLIP_NO_VSYNC").is_ok_and(|v| v == "1") {
        wgpu::PresentMode::AutoNoVsync
    } else {
        wgpu::PresentMode::AutoVsync
    }
}
