//! The CLI's outputs: a closed pipe, a full disk, files written whole,
//! and two output flags naming one file.

use crate::cli_common;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn stickslip() -> Command {
    cli_common::command()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stickslip-out-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// `stickslip ... | head` where the reader has gone before the command
/// writes: it stops quietly with exit code 0 (no panic, no message).
#[test]
fn closed_pipe_ends_quietly() {
    for args in [
        &["simulate", "--t-end", "0.5"][..],
        &["simulate", "--t-end", "0.5", "--json"],
        &["hopf", "--v", "0.5:3:50"],
    ] {
        let mut child = stickslip()
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
    }
}

/// `> /dev/full`: the write fails, the command says so and exits with 1.
#[test]
fn full_disk_is_an_error() {
    for args in [&["hopf", "--v", "0.5:3:3"][..], &["equilibrium"]] {
        let out = stickslip()
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains("cannot write stdout"), "{args:?}: {err}");
    }
}

/// A run whose events cannot be written (`--events /dev/full`) fails and
/// leaves neither the samples file nor a temporary file behind; a run
/// that succeeds leaves exactly its files, replacing an older one whole.
#[test]
fn failed_run_leaves_no_half_file() {
    let dir = scratch("half");
    let samples = dir.join("s.csv");
    let out = stickslip()
        .args(["simulate", "--t-end", "2", "--out"])
        .arg(&samples)
        .args(["--events", "/dev/full"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write output"), "{err}");
    assert_eq!(files_in(&dir), Vec::<String>::new());

    std::fs::write(&samples, "old\n").unwrap();
    let out = stickslip()
        .args(["simulate", "--t-end", "0.5", "--out"])
        .arg(&samples)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    assert_eq!(files_in(&dir), ["s.csv"]);
    let text = std::fs::read_to_string(&samples).unwrap();
    assert!(text.starts_with("t,x1,dx1,x2,dx2,mode\n"), "{text}");
    assert_eq!(text.lines().count(), 502);
    std::fs::remove_dir_all(&dir).ok();
}

/// `--out F --events F` would write both tables to one file: refused
/// (exit code 2) before anything runs, also when the paths differ only
/// in spelling.
#[test]
fn same_file_twice_is_refused() {
    let dir = scratch("twice");
    let f = dir.join("run.csv");
    let other_spelling = dir.join(".").join("run.csv");
    for events in [&f, &other_spelling] {
        let out = stickslip()
            .args(["simulate", "--out"])
            .arg(&f)
            .arg("--events")
            .arg(events)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(
            err.contains("--out and --events name the same file"),
            "{err}"
        );
    }
    assert_eq!(files_in(&dir), Vec::<String>::new());
    std::fs::remove_dir_all(&dir).ok();
}

/// The figures go through a temporary file too: a study that draws one
/// leaves exactly its PNG and CSV; one whose figure is refused after the
/// computation (a mode map needs --beta and --gamma) leaves nothing.
#[test]
fn figures_are_written_whole() {
    let dir = scratch("png");
    let run = |extra: &[&str], png: &str| {
        stickslip()
            .args(["study", "modes", "--window", "3", "--transient", "5"])
            .args(extra)
            .arg("--png")
            .arg(dir.join(png))
            .output()
            .unwrap()
    };
    let out = run(&["--out", dir.join("m.csv").to_str().unwrap()], "m.png");
    assert!(out.status.success(), "{out:?}");
    assert_eq!(files_in(&dir), ["m.csv", "m.png"]);
    let png = std::fs::read(dir.join("m.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG"));

    let out = run(&["--v", "1:1.2:2", "--mu", "0.3:0.35:2"], "map.png");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("the mode map is drawn over"), "{err}");
    assert_eq!(files_in(&dir), ["m.csv", "m.png"]);
    std::fs::remove_dir_all(&dir).ok();
}
