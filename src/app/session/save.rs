//! Saving the scene: what [`Session::current_scene`] holds (the map's
//! zoomed box among it), as TOML without float noise, written whole.

use std::path::{Path, PathBuf};

use super::Session;
use crate::app::error::AppError;
use crate::scene::{MapExtent, Scene};

impl Session {
    /// Writes [`Session::current_scene`] as TOML to `path` (through a
    /// temporary file renamed over it, so a failed write leaves the old
    /// file); returns the full path written. It reopens to the same
    /// scene, each number as set (see [`clean`]).
    pub fn save_scene(&self, path: &Path) -> Result<PathBuf, AppError> {
        let full = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        let err = |why: String| AppError::Save {
            path: full.display().to_string(),
            why,
        };
        let text = scene_text(&self.current_scene()).map_err(err)?;
        let name = full
            .file_name()
            .ok_or_else(|| err("not a file name".into()))?;
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(".tmp");
        let tmp = full.with_file_name(tmp_name);
        std::fs::write(&tmp, text).map_err(|e| err(e.to_string()))?;
        std::fs::rename(&tmp, &full).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            err(e.to_string())
        })?;
        Ok(full)
    }
}

/// The scene as its saved file reads back: every number [`clean`]ed.
pub fn saved_form(scene: &Scene) -> Result<Scene, String> {
    let mut value = toml::Value::try_from(scene).map_err(|e| e.to_string())?;
    clean_value(&mut value);
    value.try_into().map_err(|e| e.to_string())
}

/// The scene's TOML, in its own field order, without float noise.
pub fn scene_text(scene: &Scene) -> Result<String, String> {
    toml::to_string(&saved_form(scene)?).map_err(|e| e.to_string())
}

fn clean_value(v: &mut toml::Value) {
    match v {
        toml::Value::Float(x) => *x = clean(*x),
        toml::Value::Array(a) => a.iter_mut().for_each(clean_value),
        toml::Value::Table(t) => t.iter_mut().for_each(|(_, v)| clean_value(v)),
        _ => {}
    }
}

/// Significant digits of the shortest decimal that reads back as `x`.
fn digits(x: f64) -> usize {
    let s = format!("{x:e}");
    let mantissa = s.split('e').next().unwrap_or("");
    mantissa.chars().filter(char::is_ascii_digit).count()
}

/// `x` without float noise: a number whose shortest form is a short
/// decimal plus noise in the last places (rtol * 1e-3 =
/// 1.0000000000000002e-12, 0.1 + 0.2) becomes that decimal; any other
/// number (one typed or dragged to, however many digits) stays exact.
pub fn clean(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    let rounded: f64 = format!("{x:.14e}").parse().unwrap_or(x);
    if digits(rounded) + 3 <= digits(x) {
        rounded
    } else {
        x
    }
}

/// The box of `e`'s cells (their outer edges) cut into `nv` x `nm` cells:
/// the map region the panel shows, in the scene's own cell counts.
pub fn retiled(e: &MapExtent, nv: usize, nm: usize) -> MapExtent {
    let (dv, dm) = e.steps();
    let axis = |(a, b, _): (f64, f64, usize), d: f64, n: usize| {
        // A scene holds no negative v or mu.
        let (lo, hi) = ((a - 0.5 * d).max(0.0), b + 0.5 * d);
        let h = (hi - lo) / n as f64;
        (lo + 0.5 * h, hi - 0.5 * h, n)
    };
    MapExtent {
        v: axis(e.v, dv, nv),
        mu: axis(e.mu, dm, nm),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Noise goes, numbers as set stay, to the bit.
    #[test]
    fn clean_drops_noise_only() {
        assert_eq!(clean(1e-9 * 1e-3), 1e-12);
        assert_eq!(clean(0.1 + 0.2), 0.3);
        for x in [1.0 / 3.0, 0.123_456_789_012_345_67, 2.5, 1e-300, -7.25] {
            assert_eq!(clean(x), x);
        }
    }

    /// Retiling keeps the box and takes the counts asked for.
    #[test]
    fn retiled_keeps_the_box() {
        let e = MapExtent {
            v: (1.0125, 1.5875, 24),
            mu: (0.2525, 0.5475, 60),
        };
        let r = retiled(&e, 14, 10);
        let (dv, dm) = r.steps();
        assert_eq!((r.v.2, r.mu.2), (14, 10));
        assert!((r.v.0 - 0.5 * dv - 1.0).abs() < 1e-12);
        assert!((r.mu.1 + 0.5 * dm - 0.55).abs() < 1e-12);
    }
}
