//! The visualiser's subcommands (render) and the window.

use std::path::PathBuf;
use std::time::Duration;

use clap::{Args, Subcommand};

use super::CliError;
use crate::app::{App, Drive};
use crate::render::headless::{write_png, Headless, Image};
use crate::scene::Scene;

#[derive(Debug, Subcommand)]
pub enum AppCommand {
    /// Render the whole window (panels and mechanism) to a PNG, off screen.
    Render(RenderArgs),
}

#[derive(Debug, Clone, Args)]
pub struct RenderArgs {
    /// A shipped scene name or a path to a scene .toml file.
    #[arg(long, default_value = "default")]
    pub scene: String,
    /// Simulated time to advance to before rendering (s).
    #[arg(long, default_value_t = 5.0)]
    pub t: f64,
    /// Image size WxH in pixels.
    #[arg(long, default_value = "1280x800", value_parser = parse_size)]
    pub size: [u32; 2],
    /// Output PNG file.
    #[arg(long)]
    pub out: PathBuf,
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

/// Longest wait for the simulation and the background analysis.
const RENDER_TIMEOUT: Duration = Duration::from_secs(300);

pub fn run(cmd: AppCommand) -> Result<(), CliError> {
    match cmd {
        AppCommand::Render(args) => render(&args),
    }
}

fn render(args: &RenderArgs) -> Result<(), CliError> {
    if !(args.t.is_finite() && (0.0..=MAX_RENDER_T).contains(&args.t)) {
        return Err(CliError::Usage(format!(
            "--t must be a number of seconds in 0..={MAX_RENDER_T}"
        )));
    }
    let scene = Scene::load(&args.scene).map_err(|e| CliError::Usage(e.to_string()))?;
    let (image, failed) = match render_scene(scene, &args.scene, args.t, args.size) {
        Ok(image) => (Some(image), None),
        Err((image, e)) => (image, Some(e)),
    };
    if let Some(image) = image {
        write_png(&image, &args.out)
            .map_err(|e| CliError::io(format!("writing {}", args.out.display()), e))?;
        eprintln!(
            "wrote {} ({}x{})",
            args.out.display(),
            image.width,
            image.height
        );
    }
    failed.map_or(Ok(()), Err)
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
