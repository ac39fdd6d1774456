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
    let done = write(&temp.path).map_err(|e| temp.named_as(e, path));
    let done = done.and_then(|value| {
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

    /// `e` with the temporary path in its message replaced by `path`: a
    /// figure's error names the file the user asked for.
    fn named_as(&self, e: CliError, path: &Path) -> CliError {
        let (from, to) = (self.path.display().to_string(), path.display().to_string());
        match e {
            CliError::Failed(m) => CliError::Failed(m.replace(&from, &to)),
            other => other,
        }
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

/// Why `path` cannot take an output file, checked before any work: a
/// folder, a missing folder, a place where no file can be created (a
/// read-only folder, `/proc`). Existing non-files (`/dev/null`, a pipe) are
/// written directly and pass. The probe is a file created beside `path`
/// and removed at once, as the temporary file of [`FileOut`] will be.
pub fn file_problem(path: &Path) -> Option<String> {
    if path.as_os_str().is_empty() {
        return Some("an empty path".into());
    }
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => return Some("a folder, not a file".into()),
        Ok(m) if !m.is_file() => return None,
        _ => {}
    }
    let Some(name) = path.file_name() else {
        return Some("names no file".into());
    };
    if path
        .as_os_str()
        .to_string_lossy()
        .ends_with(std::path::MAIN_SEPARATOR)
    {
        return Some("names a folder, not a file".into());
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    match std::fs::metadata(parent) {
        Ok(m) if m.is_dir() => probe(parent, name),
        Ok(_) => Some(format!("{} is not a folder", parent.display())),
        Err(_) => Some(format!("the folder {} does not exist", parent.display())),
    }
}

/// Why `dir` cannot take output files: not a folder, or no file can be
/// created in it or (when missing, as it will be created) in the nearest
/// existing folder above it.
pub fn folder_problem(dir: &Path) -> Option<String> {
    if dir.as_os_str().is_empty() {
        return Some("an empty path".into());
    }
    let mut at = dir;
    loop {
        match std::fs::metadata(at) {
            Ok(m) if m.is_dir() => return probe(at, std::ffi::OsStr::new("probe")),
            Ok(_) if at == dir => return Some("a file, not a folder".into()),
            Ok(_) => return Some(format!("{} is a file, not a folder", at.display())),
            Err(_) if at == Path::new(".") => return Some("no folder to create it in".into()),
            Err(_) => match at.parent() {
                Some(p) if !p.as_os_str().is_empty() => at = p,
                _ => at = Path::new("."),
            },
        }
    }
}

/// Creates and removes a hidden file `name` in `dir`: None when that works.
fn probe(dir: &Path, name: &std::ffi::OsStr) -> Option<String> {
    let mut t = std::ffi::OsString::from(format!(".{}.probe.", std::process::id()));
    t.push(name);
    let probe = dir.join(t);
    match std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
    {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            None
        }
        Err(e) => Some(format!("no file can be created in {}: {e}", dir.display())),
    }
}

/// clap value parser of an output file flag (`--out F`, `--png F`): a
/// path that cannot take the file is refused while parsing (exit code 2,
/// the flag named by clap), before any work.
pub fn output_file(s: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(s);
    file_problem(&path).map_or(Ok(path), Err)
}

/// clap value parser of an output folder flag (`figures --out DIR`).
pub fn output_folder(s: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(s);
    folder_problem(&path).map_or(Ok(path), Err)
}

/// Checks output flags whose kind is known only after parsing (`render
/// --out` is a file, or a folder with `--frames`), and that no two name the
/// same file: a usage error (exit code 2) naming the flag and the path.
pub fn check_outputs(
    files: &[(&str, Option<&Path>)],
    folders: &[(&str, Option<&Path>)],
) -> Result<(), CliError> {
    let named = |list: &[(&str, Option<&Path>)], problem: fn(&Path) -> Option<String>| {
        for (flag, path) in list {
            if let Some(why) = path.and_then(problem) {
                let path = path
                    .map(Path::display)
                    .map(|d| d.to_string())
                    .unwrap_or_default();
                return Err(CliError::Usage(format!("{flag} {path}: {why}")));
            }
        }
        Ok(())
    };
    named(files, file_problem)?;
    named(folders, folder_problem)?;
    distinct_outputs(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("stickslip-output-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// A failed figure names the file asked for, not the temporary file
    /// it was drawn into, and leaves nothing behind.
    #[test]
    fn write_whole_names_the_path_asked_for() {
        let dir = scratch("whole");
        let path = dir.join("fig.png");
        let e = write_whole(&path, |tmp| -> Result<(), CliError> {
            Err(CliError::Failed(format!(
                "cannot write {}: disk full",
                tmp.display()
            )))
        })
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("cannot write {}: disk full", path.display())
        );
        assert!(std::fs::read_dir(&dir).unwrap().next().is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Which paths can take an output file or folder, and why not.
    #[test]
    fn output_paths_are_judged_before_writing() {
        let dir = scratch("paths");
        let file = dir.join("f.csv");
        std::fs::write(&file, "x").unwrap();
        assert_eq!(file_problem(&dir.join("new.csv")), None);
        assert_eq!(file_problem(&file), None);
        assert_eq!(file_problem(Path::new("/dev/null")), None);
        assert_eq!(file_problem(&dir).as_deref(), Some("a folder, not a file"));
        let why = file_problem(&dir.join("no/x.csv")).unwrap();
        assert!(why.contains("does not exist"), "{why}");
        assert!(file_problem(Path::new("/proc/x.csv")).is_some());
        assert!(file_problem(Path::new("")).is_some());
        assert_eq!(folder_problem(&dir), None);
        assert_eq!(folder_problem(&dir.join("a/b")), None);
        assert!(folder_problem(&file).is_some());
        assert!(folder_problem(&file.join("sub")).is_some());
        assert!(folder_problem(Path::new("/proc/figs")).is_some());
        // The probes leave nothing behind.
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
