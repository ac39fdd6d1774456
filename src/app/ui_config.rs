//! The window's layout kept between runs: the panel sizes the user dragged
//! to, in `$XDG_CONFIG_HOME/stickslip/ui.toml` (or `~/.config/...`). A
//! missing file means the defaults; a broken one is ignored with a log
//! line (never an error the user has to act on, never a panic).

use std::path::{Path, PathBuf};

use super::layout::PanelSizes;

/// Where the layout is kept; None when neither `XDG_CONFIG_HOME` nor
/// `HOME` is set.
pub fn path() -> Option<PathBuf> {
    let env = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty());
    let base = env("XDG_CONFIG_HOME")
        .map(PathBuf::from)
        .or_else(|| env("HOME").map(|h| PathBuf::from(h).join(".config")))?;
    Some(base.join("stickslip").join("ui.toml"))
}

/// Panel sizes outside this range (points) are not a layout but a broken file.
const SANE: std::ops::RangeInclusive<f32> = 16.0..=16384.0;

/// The saved sizes, or None (missing file: silently; unreadable or
/// invalid: with a line on stderr saying the file is ignored).
pub fn load(path: &Path) -> Option<PanelSizes> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => {
            eprintln!("stickslip: ignoring {}: {e}", path.display());
            return None;
        }
    };
    match parse(&text) {
        Ok(s) => Some(s),
        Err(why) => {
            eprintln!("stickslip: ignoring {}: {why}", path.display());
            None
        }
    }
}

/// The sizes in `text`, or why they are not usable.
pub fn parse(text: &str) -> Result<PanelSizes, String> {
    let s: PanelSizes = toml::from_str(text).map_err(|e| e.message().to_string())?;
    for (name, v) in [
        ("controls", s.controls),
        ("analysis", s.analysis),
        ("plots", s.plots),
    ] {
        if !SANE.contains(&v) {
            return Err(format!(
                "`{name}` = {v} is not a panel size in {}..={} points",
                SANE.start(),
                SANE.end()
            ));
        }
    }
    Ok(s)
}

/// Writes `sizes` to `path` (creating its folder).
pub fn save(path: &Path, sizes: &PanelSizes) -> std::io::Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let body = toml::to_string(sizes).map_err(std::io::Error::other)?;
    let text = format!(
        "# stickslip window layout: panel sizes in points (delete the file to reset)\n{body}"
    );
    std::fs::write(path, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("stickslip-ui-{}-{name}", std::process::id()));
        std::fs::remove_dir_all(&d).ok();
        d
    }

    #[test]
    fn sizes_round_trip_through_the_file() {
        let path = dir("rt").join("stickslip").join("ui.toml");
        assert_eq!(load(&path), None, "no file: defaults");
        let s = PanelSizes {
            controls: 211.5,
            analysis: 377.0,
            plots: 190.25,
        };
        save(&path, &s).unwrap();
        assert_eq!(load(&path), Some(s));
        std::fs::remove_dir_all(dir("rt")).ok();
    }

    #[test]
    fn a_broken_file_is_ignored() {
        for text in [
            "",
            "not toml at all [[[",
            "controls = 200.0\nanalysis = 300.0",
            "controls = \"wide\"\nanalysis = 300.0\nplots = 200.0",
            "controls = -5.0\nanalysis = 300.0\nplots = 200.0",
            "controls = nan\nanalysis = 300.0\nplots = 200.0",
            "controls = inf\nanalysis = 300.0\nplots = 200.0",
            "controls = 1e300\nanalysis = 300.0\nplots = 200.0",
            "controls = 200.0\nanalysis = 300.0\nplots = 200.0\nextra = 1",
        ] {
            assert!(parse(text).is_err(), "accepted {text:?}");
        }
        let path = dir("broken").join("ui.toml");
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
        assert_eq!(load(&path), None);
        std::fs::remove_dir_all(dir("broken")).ok();
    }
}
