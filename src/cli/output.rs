//! Every output of the CLI goes through here: text on stdout and files.
//!
//! A closed stdout (`| head`) ends the command quietly with exit code 0;
//! any other failed write (a full disk) is an error, exit code 1.

use std::io::{self, Write};
use std::path::Path;

use super::CliError;

/// Prints `text` on stdout.
pub fn print(text: &str) -> Result<(), CliError> {
    let mut out = io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| match e.kind() {
            io::ErrorKind::BrokenPipe => CliError::StdoutClosed,
            _ => CliError::io("cannot write stdout", e),
        })
}

/// `println!` through [`print`]: `?` ends the command when stdout fails.
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cli::output::print(&format!("{}\n", format_args!($($arg)*)))?
    };
}
pub(crate) use say;

/// Writes `text` to the file `path`.
pub fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text)
        .map_err(|e| CliError::io(format!("cannot write {}", path.display()), e))
}
