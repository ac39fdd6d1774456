//! Export of the map shown: CSV (the columns of `stickslip map --adaptive`)
//! and PNG (the CLI's figure, same palette).

use std::path::{Path, PathBuf};

use crate::analysis;
use crate::app::background::MapPicture;
use crate::figures;
use crate::model::Params;

/// `typed` with the extension `ext`; an error for an empty name.
pub fn target(typed: &str, ext: &str) -> Result<PathBuf, String> {
    let typed = typed.trim();
    if typed.is_empty() {
        return Err("type a file name to export to".into());
    }
    Ok(Path::new(typed).with_extension(ext))
}

/// Writes the map's CSV to `path`; what was written, or why not.
pub fn write_csv(map: &MapPicture, path: &Path) -> Result<String, String> {
    let csv = analysis::map_csv(&map.cells, Some(&map.computed), true);
    std::fs::write(path, csv).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(format!(
        "wrote {} ({} cells)",
        path.display(),
        map.cells.len()
    ))
}

/// Draws the map with its curves and the Fig. 3 labels of the areas it
/// shows (as `stickslip map --png` does) to the PNG `path`.
pub fn write_png(map: &MapPicture, p: &Params, path: &Path) -> Result<String, String> {
    let title = figures::regime_map_title(map.key.impact().as_ref());
    let labels = analysis::fig3_labels_on(&map.cells);
    figures::draw_regime_map(path, &title, p, &map.curves, &map.cells, &labels)
        .map_err(|e| e.to_string())?;
    Ok(format!("wrote {}", path.display()))
}
