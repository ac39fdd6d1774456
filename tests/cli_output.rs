//! The CLI's outputs: a closed pipe and a full disk.

use std::process::{Command, Stdio};

fn stickslip() -> Command {
    Command::new(env!("CARGO_BIN_EXE_stickslip"))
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
