//! Shared by the command-line tests: run the built binary and collect its
//! exit code, stdout and stderr. (A folder with `mod.rs`, so cargo does not
//! build it as a test target of its own.)

use std::process::Command;

/// Runs `stickslip ARGS...`; the exit code is -1 when a signal ended it.
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_stickslip"))
        .args(args)
        .output()
        .expect("the stickslip binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
