//! The visualiser's subcommands (render, one picture or an animation) and
//! the window.

use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;
use std::time::Duration;

use clap::{Args, Subcommand};

use super::output::{check_outputs, write_whole};
use super::CliError;
use crate::app::{App, Drive};
use crate::render::headless::{write_png, Headless, Image};
use crate::render::sequence::{frame_name, GifWriter};
use crate::scene::Scene;

#[derive(Debug, Subcommand)]
pub enum AppCommand {
    /// Render the window to a PNG off screen, or an animation with --frames.
    ///
    /// The whole window (panels and mechanism) of --scene after --t
    /// simulated seconds, drawn by the same frame code as the window, at
    /// --size WxH. With --frames N: N frames of the running window into the
    /// folder --out (frame_00000.png, ...), frame k at --t + k * speed / F
    /// seconds (F = --fps, speed the scene's playback speed); --gif also
    /// or instead writes them as a looping GIF. More: docs/window.md.
    Render(RenderArgs),
}

#[derive(Debug, Clone, Args)]
pub struct RenderArgs {
    /// A shipped scene name or a path to a scene .toml file.
    #[arg(long, default_value = "default")]
    pub scene: String,
    /// Simulated time to advance to before rendering (the first frame) (s).
    #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
    pub t: f64,
    /// Image size WxH in pixels.
    #[arg(long, default_value = "1280x800", value_parser = parse_size)]
    pub size: [u32; 2],
    /// Output PNG file; with --frames, the folder that receives
    /// frame_00000.png, frame_00001.png, ...
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Render this many frames of the running window (1..=10000).
    #[arg(long, allow_hyphen_values = true)]
    pub frames: Option<usize>,
    /// With --frames: frames per second of playback (0 < F <= 100, default
    /// 25): each frame advances the simulation by speed / F seconds, speed
    /// being the scene's playback speed (simulated seconds per wall-clock
    /// second).
    #[arg(long, allow_hyphen_values = true, requires = "frames")]
    pub fps: Option<f64>,
    /// With --frames: also write the frames as an animated GIF here.
    #[arg(long, requires = "frames")]
    pub gif: Option<PathBuf>,
}

/// Parses `WxH`.
pub fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WxH, e.g. 1280x800"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{t}` is not a whole number"))
    };
    let size = [num(w)?, num(h)?];
    if size.iter().any(|&n| !(16..=8192).contains(&n)) {
        return Err("each side must lie in 16..=8192 pixels".into());
    }
    Ok(size)
}

/// Longest simulated time `render` advances to (s). The simulator runs at
/// about 10^4 x real time, so this is seconds of work; a larger `--t` would
/// keep the simulation thread busy for hours and is refused up front.
pub const MAX_RENDER_T: f64 = 1.0e4;

/// Most frames of one `render --frames` (at 25 fps, 400 s of animation;
/// at 1280x800, about 4 GB of PNGs).
pub const MAX_FRAMES: usize = 10_000;

/// Highest `--fps`: a GIF counts frame delays in hundredths of a second.
pub const MAX_FPS: f64 = 100.0;

/// `--fps` unless given.
pub const DEFAULT_FPS: f64 = 25.0;

/// Longest wait for the simulation and the background analysis.
const RENDER_TIMEOUT: Duration = Duration::from_secs(300);

pub fn run(cmd: AppCommand) -> Result<(), CliError> {
    match cmd {
        AppCommand::Render(args) => render(&args),
    }
}

fn check_t(t: f64) -> Result<(), CliError> {
    if t.is_finite() && (0.0..=MAX_RENDER_T).contains(&t) {
        return Ok(());
    }
    Err(CliError::Usage(format!(
        "--t must be a number of seconds in 0..={MAX_RENDER_T}"
    )))
}

fn render(args: &RenderArgs) -> Result<(), CliError> {
    check_t(args.t)?;
    if args.frames.is_some() {
        return render_animation(args);
    }
    let Some(out) = &args.out else {
        return Err(CliError::Usage("--out FILE.png is required".into()));
    };
    check_outputs(&[("--out", Some(out))], &[])?;
    let scene = Scene::load(&args.scene).map_err(|e| CliError::Usage(e.to_string()))?;
    let (image, failed) = match render_scene(scene, &args.scene, args.t, args.size) {
        Ok(image) => (Some(image), None),
        Err((image, e)) => (image, Some(e)),
    };
    if let Some(image) = image {
        write_whole(out, |path| {
            write_png(&image, path)
                .map_err(|e| CliError::io(format!("cannot write {}", out.display()), e))
        })?;
        eprintln!("wrote {} ({}x{})", out.display(), image.width, image.height);
    }
    failed.map_or(Ok(()), Err)
}

/// When the frames of an animation are taken, in simulated time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FramePlan {
    /// Simulated time of the first frame (s).
    pub start: f64,
    /// Simulated time between frames (s): the scene's speed / fps.
    pub step: f64,
    pub frames: usize,
    pub fps: f64,
}

impl FramePlan {
    /// Checks `frames` and `fps` against their limits and the whole run
    /// against [`MAX_RENDER_T`].
    pub fn new(start: f64, frames: usize, fps: f64, speed: f64) -> Result<Self, CliError> {
        check_t(start)?;
        if !(1..=MAX_FRAMES).contains(&frames) {
            return Err(CliError::Usage(format!(
                "--frames must lie in 1..={MAX_FRAMES}"
            )));
        }
        if !(fps.is_finite() && fps > 0.0 && fps <= MAX_FPS) {
            return Err(CliError::Usage(format!(
                "--fps must be a number of frames per second in (0, {MAX_FPS}]"
            )));
        }
        let plan = Self {
            start,
            step: speed / fps,
            frames,
            fps,
        };
        let end = plan.time(frames - 1);
        if !(end.is_finite() && end <= MAX_RENDER_T) {
            return Err(CliError::Usage(format!(
                "the last frame would be at t = {end:.4e} s, beyond {MAX_RENDER_T} s: \
                 fewer --frames, a higher --fps or an earlier --t"
            )));
        }
        Ok(plan)
    }

    /// Simulated time of frame `k` (s).
    pub fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }
}

fn render_animation(args: &RenderArgs) -> Result<(), CliError> {
    let scene = Scene::load(&args.scene).map_err(|e| CliError::Usage(e.to_string()))?;
    let fps = args.fps.unwrap_or(DEFAULT_FPS);
    let plan = FramePlan::new(args.t, args.frames.unwrap_or(0), fps, scene.speed)?;
    if args.out.is_none() && args.gif.is_none() {
        return Err(CliError::Usage(
            "--frames needs --out DIR (PNG frames) and/or --gif FILE".into(),
        ));
    }
    check_outputs(
        &[("--gif", args.gif.as_deref())],
        &[("--out", args.out.as_deref())],
    )?;
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Usage(format!("--out {}: {e}", dir.display())))?;
    }
    let [w, h] = args.size;
    let mut gif = match &args.gif {
        Some(path) => {
            let file = File::create(path).map_err(|e| {
                CliError::Usage(format!("cannot write --gif {}: {e}", path.display()))
            })?;
            Some(
                GifWriter::new(BufWriter::new(file), [w, h], plan.fps)
                    .map_err(|e| CliError::Failed(format!("{}: {e}", path.display())))?,
            )
        }
        None => None,
    };
    let mut sink = |k: usize, image: &Image| -> Result<(), CliError> {
        if let Some(dir) = &args.out {
            let path = dir.join(frame_name(k));
            write_png(image, &path)
                .map_err(|e| CliError::io(format!("writing {}", path.display()), e))?;
        }
        if let (Some(g), Some(path)) = (gif.as_mut(), &args.gif) {
            g.add(image)
                .map_err(|e| CliError::Failed(format!("{}: {e}", path.display())))?;
        }
        Ok(())
    };
    let result = render_frames(scene, &args.scene, &plan, args.size, &mut sink);
    if let (Some(g), Some(path)) = (gif, &args.gif) {
        g.finish()
            .map_err(|e| CliError::Failed(format!("{}: {e}", path.display())))?;
    }
    result?;
    let to = [
        args.out.as_ref().map(|d| format!("{}/", d.display())),
        args.gif.as_ref().map(|g| g.display().to_string()),
    ];
    let to: Vec<String> = to.into_iter().flatten().collect();
    eprintln!(
        "wrote {} frames ({w}x{h}, {} fps, {:.4} s of simulated time each) to {}",
        plan.frames,
        plan.fps,
        plan.step,
        to.join(" and ")
    );
    Ok(())
}

/// Renders the frames of `plan`, each after advancing the simulation to its
/// time, handing each image to `sink`. A failed simulation still hands on
/// its frame (with the error bar, as the window shows it), then stops with
/// the error.
pub fn render_frames(
    scene: Scene,
    name: &str,
    plan: &FramePlan,
    size: [u32; 2],
    sink: &mut dyn FnMut(usize, &Image) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let mut app = App::new(scene, name, Drive::Headless);
    let mut headless = Headless::new().map_err(|e| CliError::Failed(e.to_string()))?;
    for k in 0..plan.frames {
        let run = app.session.run_to(plan.time(k), RENDER_TIMEOUT);
        let image = headless
            .render(size, 3, |ui| app.frame(ui))
            .map_err(|e| CliError::Failed(e.to_string()))?;
        sink(k, &image)?;
        if let Err(e) = run {
            return Err(CliError::Failed(format!("frame {k}: {e}")));
        }
    }
    Ok(())
}

/// Advances `scene` deterministically to `t` and renders the window.
///
/// When the simulation fails, the image is still rendered (with the error
/// bar, as the window shows it) and returned beside the error.
pub fn render_scene(
    scene: Scene,
    name: &str,
    t: f64,
    size: [u32; 2],
) -> Result<Image, (Option<Image>, CliError)> {
    let mut app = App::new(scene, name, Drive::Headless);
    let run = app.session.run_to(t, RENDER_TIMEOUT);
    let mut headless = Headless::new().map_err(|e| (None, CliError::Failed(e.to_string())))?;
    let image = headless
        .render(size, 3, |ui| app.frame(ui))
        .map_err(|e| (None, CliError::Failed(e.to_string())))?;
    match run {
        Ok(()) => Ok(image),
        Err(e) => Err((Some(image), CliError::Failed(e.to_string()))),
    }
}
/// Opens the window on `scene` (default: the default scene); closes after
/// `exit_after` seconds if given.
pub fn open_window(
    scene: Option<String>,
    exit_after: Option<f64>,
    paused: bool,
) -> Result<(), CliError> {
    if let Some(s) = exit_after {
        if !(s.is_finite() && s >= 0.0) {
            return Err(CliError::Usage(
                "--exit-after must be a non-negative number of seconds".into(),
            ));
        }
    }
    let name = scene.unwrap_or_else(|| "default".to_string());
    let scene = Scene::load(&name).map_err(|e| CliError::Usage(e.to_string()))?;
    let exit_after = exit_after.map(Duration::from_secs_f64);
    let stats = crate::app::window::run(scene, &name, exit_after, paused)
        .map_err(|e| CliError::Failed(e.to_string()))?;
    eprintln!("window closed: {}", stats.summary());
    Ok(())
}
