use std::fmt::Display;
use std::path::{Path, PathBuf};

use thiserror::Error;

/// Why a PNG figure could not be made (the path says which one).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FigureError {
    /// Plotters could not lay out or draw a part of the figure.
    #[error("cannot draw {}: {why}", path.display())]
    Draw { path: PathBuf, why: String },
    /// The finished bitmap could not be saved (I/O or PNG encoding).
    #[error("cannot write {}: {why}", path.display())]
    Write { path: PathBuf, why: String },
}

/// Maps a plotters error of a drawing step of the figure at `path`.
pub(super) fn draw_error<E: Display>(path: &Path) -> impl Fn(E) -> FigureError + Copy + '_ {
    move |e| FigureError::Draw {
        path: path.to_path_buf(),
        why: e.to_string(),
    }
}

/// Maps a plotters error of saving the figure at `path` (its `present`).
pub(super) fn write_error<E: Display>(path: &Path) -> impl Fn(E) -> FigureError + Copy + '_ {
    move |e| FigureError::Write {
        path: path.to_path_buf(),
        why: e.to_string(),
    }
}
