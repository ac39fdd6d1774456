//! Every output of the CLI goes through here: text on stdout and files.
//!
//! A closed stdout (`| head`) ends the command quietly with exit code 0;
//! any other failed write (a full disk) is an error, exit code 1. A file
//! is written to a temporary file beside it and renamed over it once
//! complete, so a run that fails leaves no half-written file.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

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

/// Writes `text` to the file `path` (whole or not at all).
pub fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    let mut f = FileOut::create(path)?;
    f.write_all(text.as_bytes())
        .map_err(|e| CliError::io(format!("cannot write {}", path.display()), e))?;
    f.commit()
}

/// Runs `write` on a temporary path beside `path` and renames the result
/// over `path` when it succeeds (else removes it): for the files that a
/// library writes by path, the PNG figures.
pub fn write_whole<T>(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<T, CliError>,
) -> Result<T, CliError> {
    let Some(temp) = Temp::beside(path) else {
        return write(path);
    };
    let done = write(&temp.path).and_then(|value| {
        temp.put_in_place(path)
            .map(|()| value)
            .map_err(|e| CliError::io(format!("cannot write {}", path.display()), e))
    });
    if done.is_err() {
        let _ = std::fs::remove_file(&temp.path);
    }
    done
}

/// Where a file is written before it is renamed into place.
struct Temp {
    /// Hidden, beside the file, with the same extension (the figures'
    /// encoder goes by it).
    path: PathBuf,
    /// Those of the file it replaces, if any.
    permissions: Option<std::fs::Permissions>,
}

impl Temp {
    /// None for a path that is not a regular file (`/dev/null`, a pipe):
    /// that is written directly.
    fn beside(path: &Path) -> Option<Self> {
        let existing = std::fs::symlink_metadata(path);
        let replaceable = match &existing {
            Ok(m) => m.file_type().is_file(),
            Err(e) => e.kind() == io::ErrorKind::NotFound,
        };
        let name = path.file_name().filter(|_| replaceable)?;
        let mut t = std::ffi::OsString::from(format!(".{}.tmp.", std::process::id()));
        t.push(name);
        Some(Self {
            path: path.with_file_name(t),
            permissions: existing.ok().map(|m| m.permissions()),
        })
    }

    fn put_in_place(&self, path: &Path) -> io::Result<()> {
        if let Some(p) = &self.permissions {
            std::fs::set_permissions(&self.path, p.clone())?;
        }
        std::fs::rename(&self.path, path)
    }
}

/// Refuses two output flags that name the same file (the second would
/// overwrite the first).
pub fn distinct_outputs(outputs: &[(&str, Option<&Path>)]) -> Result<(), CliError> {
    let named: Vec<(&str, &Path)> = outputs
        .iter()
        .filter_map(|(flag, p)| p.map(|p| (*flag, p)))
        .collect();
    for (i, (a, pa)) in named.iter().enumerate() {
        if let Some((b, _)) = named[i + 1..].iter().find(|(_, pb)| same_file(pa, pb)) {
            return Err(CliError::Usage(format!(
                "{a} and {b} name the same file {}",
                pa.display()
            )));
        }
    }
    Ok(())
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => std::path::absolute(a).ok() == std::path::absolute(b).ok(),
    }
}

/// An output file being written: a temporary file beside its path until
/// [`FileOut::commit`] renames it (dropped uncommitted, it is removed).
/// Paths that are not regular files (`/dev/null`, a pipe) are written
/// directly.
pub struct FileOut {
    path: PathBuf,
    /// The temporary file, None when writing `path` directly.
    temp: Option<Temp>,
    file: BufWriter<File>,
}

impl FileOut {
    pub fn create(path: &Path) -> Result<Self, CliError> {
        let temp = Temp::beside(path);
        let target = temp.as_ref().map_or(path, |t| t.path.as_path());
        let file = File::create(target)
            .map_err(|e| CliError::io(format!("cannot create {}", path.display()), e))?;
        Ok(Self {
            path: path.to_path_buf(),
            temp,
            file: BufWriter::new(file),
        })
    }

    /// Flushes the file and puts it in place.
    pub fn commit(mut self) -> Result<(), CliError> {
        let cannot = |e| CliError::io(format!("cannot write {}", self.path.display()), e);
        self.file.flush().map_err(cannot)?;
        if let Some(t) = self.temp.take() {
            if let Err(e) = t.put_in_place(&self.path) {
                let _ = std::fs::remove_file(&t.path);
                return Err(cannot(e));
            }
        }
        Ok(())
    }
}

impl Write for FileOut {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.file.write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.file.flush()
    }
}

impl Drop for FileOut {
    fn drop(&mut self) {
        if let Some(t) = &self.temp {
            let _ = std::fs::remove_file(&t.path);
        }
    }
}
