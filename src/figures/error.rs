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
        why: io_reason(&e.to_string()),
    }
}

/// The I/O reason inside a plotters save error, which shows it only as
/// debug text (`backend error: ImageError(IoError(Os { code: 2, kind:
/// NotFound, message: "No such file or directory" }))`): the message
/// alone, else the whole text.
fn io_reason(text: &str) -> String {
    let reason = text
        .split_once("message: \"")
        .and_then(|(_, rest)| rest.split_once('"'))
        .map(|(message, _)| message.to_string());
    reason.unwrap_or_else(|| text.to_string())
}

#[cfg(test)]
mod tests {
    /// A save error reads as its reason, not as nested debug text.
    #[test]
    fn save_errors_read_as_their_reason() {
        let plotters = "backend error: ImageError(IoError(Os { code: 2, kind: NotFound, \
                        message: \"No such file or directory\" }))";
        assert_eq!(super::io_reason(plotters), "No such file or directory");
        assert_eq!(super::io_reason("disk full"), "disk full");
    }
}
