//! Shared by every test that runs the command line: the built binary as a
//! separate process, its exit code, stdout and stderr, with or without a
//! deadline. (Under `tests/common/`, which cargo does not build as a test
//! target of its own.)
#![allow(dead_code)]

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The `stickslip` binary as a command, for tests that set their own
/// stdin, stdout, environment or working folder.
pub fn command() -> Command {
    Command::new(env!("CARGO_BIN_EXE_stickslip"))
}

/// Runs `stickslip ARGS...`; the exit code is -1 when a signal ended it.
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = command()
        .args(args)
        .output()
        .expect("the stickslip binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `stickslip ARGS...` and kills it past `secs`: (exit code,
/// stdout, stderr); a run past its deadline fails the test.
pub fn run_within(secs: u64, args: &[&str]) -> (i32, String, String) {
    let mut child = command()
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the stickslip binary runs");
    let mut out = child.stdout.take().expect("piped stdout");
    let mut err = child.stderr.take().expect("piped stderr");
    // Drain both pipes while waiting, so a large output cannot block it.
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        out.read_to_string(&mut s).ok();
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = String::new();
        err.read_to_string(&mut s).ok();
        s
    });
    let start = Instant::now();
    let code = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status.code().unwrap_or(-1);
        }
        if start.elapsed() > Duration::from_secs(secs) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("stickslip {args:?} ran past {secs} s");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let stdout = reader.join().unwrap_or_default();
    let stderr = err_reader.join().unwrap_or_default();
    (code, stdout, stderr)
}
