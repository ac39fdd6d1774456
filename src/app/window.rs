//! The real window: winit 0.30 (ApplicationHandler) + a wgpu surface,
//! egui through egui-winit and egui-wgpu, the same [`App::ui`] as the
//! headless path.
//!
//! Frames are drawn on demand: after input, when egui asks for one (an
//! animation, a tooltip), or when the simulation or the analysis sent
//! something new; never faster than [`FRAME`], and on a slow adapter no
//! faster than twice the time the last frames took, so a software
//! renderer slows the frame rate instead of taking every core. Paused and
//! untouched, the window only polls its channels a few times a second.
//!
//! The surface is handled defensively: a zero-sized or minimised window
//! draws nothing (and does not configure a zero-sized surface); an
//! outdated surface is reconfigured; a lost one is recreated from the
//! window. With `STICKSLIP_WINDOW_SELFTEST=1` the window puts itself
//! through a zero-size resize, a minimise/restore and a surface loss, so a
//! CI run under Xvfb exercises those paths.

use std::sync::Arc;
use std::time::{Duration, Instant};

use egui_wgpu::{RenderState, ScreenDescriptor, WgpuSetup};
use thiserror::Error;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

use super::frame_stats::{distinct_colours, FrameStats};
use super::{App, Drive, WINDOW_SIZE};
use crate::render::frame::{create_render_state, free_textures, submit_frame, upload_textures};
use crate::render::headless::read_back;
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

/// Shortest interval between frames (about 60 Hz).
const FRAME: Duration = Duration::from_millis(16);
/// Longest interval between frames while something changes (4 Hz).
const SLOWEST_FRAME: Duration = Duration::from_millis(250);
/// How often a progress bar moves while the analysis runs.
const PROGRESS_EVERY: Duration = Duration::from_millis(250);
/// How often an idle window looks at its channels (no frame unless needed).
const IDLE_POLL: Duration = Duration::from_millis(100);
/// Read a presented frame back this often (frames) to check it is not blank.
const READBACK_EVERY: u64 = 120;

/// Opens the window and runs until it is closed or `exit_after` passes.
pub fn run(
    scene: Scene,
    name: &str,
    exit_after: Option<Duration>,
    paused: bool,
) -> Result<FrameStats, WindowError> {
    let event_loop = EventLoop::new().map_err(|e| WindowError::EventLoop(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let selftest = std::env::var("STICKSLIP_WINDOW_SELFTEST").is_ok_and(|v| v == "1");
    let ui_file = super::ui_config::path();
    let mut app = App::with_paused(scene, name, Drive::Live, paused);
    if let Some(sizes) = ui_file.as_deref().and_then(super::ui_config::load) {
        app.restore_panel_sizes(sizes);
    }
    let mut handler = Handler {
        app,
        ctx: egui::Context::default(),
        gfx: None,
        start: Instant::now(),
        exit_after,
        stats: FrameStats::default(),
        error: None,
        pacing: Pacing::default(),
        selftest: selftest.then(SelfTest::default),
        pause_at: pause_after(),
    };
    event_loop
        .run_app(&mut handler)
        .map_err(|e| WindowError::EventLoop(e.to_string()))?;
    // The panel sizes for the next run (a failure costs only the layout).
    if let (Some(path), Some(sizes)) = (&ui_file, handler.app.panel_sizes()) {
        if let Err(e) = super::ui_config::save(path, &sizes) {
            eprintln!(
                "stickslip: cannot save the layout to {}: {e}",
                path.display()
            );
        }
    }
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
    pacing: Pacing,
    selftest: Option<SelfTest>,
    /// Pause the run at this time, as the Pause button would (benchmarks).
    pause_at: Option<Duration>,
}

/// When the next frame is due.
struct Pacing {
    /// Something changed that is not drawn yet.
    dirty: bool,
    /// egui asked for a frame at this time.
    egui_wants: Option<Instant>,
    /// No frame before this (the frame-rate limit).
    earliest: Instant,
    /// Smoothed wall time of a frame (s).
    frame_cost: f64,
}

impl Default for Pacing {
    fn default() -> Self {
        Self {
            dirty: true,
            egui_wants: None,
            earliest: Instant::now(),
            frame_cost: 0.0,
        }
    }
}

impl Pacing {
    /// After a frame that took `cost` and asked for a repaint in `delay`:
    /// the next one waits for [`FRAME`] from this one's start and for as
    /// long as frames take (up to [`SLOWEST_FRAME`]) from its end, so a
    /// slow adapter spends at most half the time drawing.
    fn drawn(&mut self, started: Instant, cost: Duration, delay: Duration) {
        self.frame_cost = 0.8 * self.frame_cost + 0.2 * cost.as_secs_f64();
        let rest = Duration::from_secs_f64(self.frame_cost).min(SLOWEST_FRAME);
        self.earliest = (started + FRAME).max(started + cost + rest);
        self.egui_wants = (delay < Duration::from_secs(3600)).then(|| Instant::now() + delay);
        if debug() {
            eprintln!("frame took {cost:?}; egui asks for the next in {delay:?}");
        }
    }

    /// Whether a frame should be drawn now.
    fn due(&self, now: Instant) -> bool {
        let wanted = self.dirty || self.egui_wants.is_some_and(|t| t <= now);
        wanted && now >= self.earliest
    }

    /// When to wake up next.
    fn next_wake(&self, now: Instant, running: bool) -> Instant {
        let poll = if running { FRAME } else { IDLE_POLL };
        let mut at = now + poll;
        if self.dirty {
            at = at.min(self.earliest.max(now));
        }
        if let Some(t) = self.egui_wants {
            at = at.min(t.max(self.earliest));
        }
        at
    }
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
        let options = crate::render::headless::window_options();
        let state = create_render_state(&instance, setup, options, Some(&surface))
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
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
    /// `repaint` gets the delay after which egui wants the next frame.
    fn frame(
        &mut self,
        ctx: &egui::Context,
        app: &mut App,
        stats: &mut FrameStats,
        repaint: &mut Duration,
    ) -> Result<bool, WindowError> {
        let started = Instant::now();
        let input = self.egui.take_egui_input(&self.window);
        let mut output = ctx.run_ui(input, |ui| app.ui(ui));
        *repaint = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(Duration::MAX, |v| v.repaint_delay);
        self.egui
            .handle_platform_output(&self.window, std::mem::take(&mut output.platform_output));
        upload_textures(&self.state, &mut output.textures_delta);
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
                if debug() {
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
        free_textures(&self.state, delta);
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
        self.pacing.dirty = true;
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
        let response = g.egui.on_window_event(&g.window, &event);
        // egui-winit asks for a repaint on every RedrawRequested too; that
        // one is being answered.
        let redraw = matches!(event, WindowEvent::RedrawRequested);
        if response.repaint && !redraw {
            if debug() {
                eprintln!("repaint for {event:?}");
            }
            self.pacing.dirty = true;
        }
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                g.resize(size.width, size.height, &mut self.stats);
                self.pacing.dirty = true;
            }
            WindowEvent::Occluded(occluded) => g.hidden = occluded || g.config.width == 0,
            WindowEvent::RedrawRequested => {
                let started = Instant::now();
                let mut delay = Duration::MAX;
                let result = g.frame(&self.ctx, &mut self.app, &mut self.stats, &mut delay);
                self.pacing.drawn(started, started.elapsed(), delay);
                match result {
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
        if self.pause_at.is_some_and(|d| self.start.elapsed() >= d) {
            self.pause_at = None;
            self.app.session.set_paused(true);
        }
        if self.app.update() {
            if debug() {
                eprintln!("repaint for an update");
            }
            self.pacing.dirty = true;
        }
        let now = Instant::now();
        // A running analysis shows its progress a few times a second.
        if self.app.session.analysis().busy() && now >= self.pacing.earliest + PROGRESS_EVERY {
            self.pacing.dirty = true;
        }
        if self.pacing.due(now) {
            self.pacing.dirty = false;
            self.pacing.egui_wants = None;
            if let Some(g) = &self.gfx {
                g.window.request_redraw();
            }
        }
        let running = self.app.session.running() || self.app.session.analysis().busy();
        let wake = self.pacing.next_wake(now, running);
        event_loop.set_control_flow(ControlFlow::WaitUntil(wake));
    }
}

/// `STICKSLIP_WINDOW_DEBUG=1`: say why frames are drawn or skipped.
fn debug() -> bool {
    std::env::var_os("STICKSLIP_WINDOW_DEBUG").is_some()
}

/// `STICKSLIP_PAUSE_AFTER=S`: pause the run S seconds after the start,
/// as the Pause button does (the window CPU benchmark's "paused later").
fn pause_after() -> Option<Duration> {
    let s: f64 = std::env::var("STICKSLIP_PAUSE_AFTER").ok()?.parse().ok()?;
    Duration::try_from_secs_f64(s).ok()
}

/// Vsync unless `STICKSLIP_NO_VSYNC=1` (benchmarks).
fn present_mode() -> wgpu::PresentMode {
    if std::env::var("STICKSLIP_NO_VSYNC").is_ok_and(|v| v == "1") {
        wgpu::PresentMode::AutoNoVsync
    } else {
        wgpu::PresentMode::AutoVsync
    }
}
