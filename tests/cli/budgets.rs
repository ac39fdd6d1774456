//! Every impacting classification, settling run and Lyapunov run bounds
//! its work (issue 18): a hostile but valid point (a striker at the rate
//! limit, a settling limit of hours with a band it never holds) stops on
//! its step budget within seconds, exit code 1, naming the budget and the
//! flag behind the fastest rate. Each run has a deadline, so a regression
//! fails instead of hanging the suite.

use crate::cli_common;
use std::process::Stdio;
use std::time::{Duration, Instant};

/// Runs `stickslip ARGS...`, killed past a minute (the runs here stop in
/// a few seconds): (exit code, stdout, stderr).
fn run_bounded(args: &[&str]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!(
        "stickslip-budgets-{}-{}",
        std::process::id(),
        args.join("_").len()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let (out, err) = (dir.join("out"), dir.join("err"));
    let mut child = cli_common::command()
        .args(args)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code().unwrap_or(-1);
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("stickslip {args:?} ran past a minute");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let read = |p| std::fs::read_to_string(p).unwrap_or_default();
    let r = (code, read(&out), read(&err));
    std::fs::remove_dir_all(&dir).ok();
    r
}

/// A refusal on the budget: exit 1, the budget, the flag.
fn stops_on_budget(args: &[&str], what: &str) {
    let (code, _, err) = run_bounded(args);
    assert_eq!(code, 1, "{args:?}: {err}");
    for w in [what, "budget", "--beta"] {
        assert!(err.contains(w), "{args:?}: no `{w}` in {err}");
    }
}

/// The impacting classification of a striker at the rate limit (beta
/// 2.5e7: 9.4e4 /s): its transient alone would be 10^7 steps.
#[test]
fn a_stiff_impacting_classification_stops_on_its_budget() {
    stops_on_budget(
        &[
            "classify",
            "--v",
            "1.5",
            "--mu",
            "0.5",
            "--impact-gap",
            "0.001",
            "--beta",
            "2.5e7",
        ],
        "impacting classification",
    );
}

/// A settling run of the same striker with the longest limit and a band
/// it never holds (10^-12) would take an hour of work.
#[test]
fn a_stiff_settling_run_stops_on_its_budget() {
    for extra in [&[][..], &["--impact-gap", "0.001"][..]] {
        let mut args = vec![
            "study",
            "settle",
            "--beta",
            "2.5e7",
            "--t-max",
            "10000",
            "--steady-tol",
            "1e-12",
        ];
        args.extend(extra);
        stops_on_budget(&args, "settling run");
    }
}

/// A Lyapunov run of 1000 s of that striker.
#[test]
fn a_stiff_lyapunov_run_stops_on_its_budget() {
    stops_on_budget(
        &["lyapunov", "--beta", "2.5e7", "--time", "1000"],
        "Lyapunov run",
    );
}

/// A long run of the paper's machine is not blamed on a parameter: its
/// rate is modest, so the message says to shorten the run.
#[test]
fn a_long_lyapunov_run_of_a_modest_model_says_to_shorten_it() {
    let (code, _, err) = run_bounded(&["lyapunov", "--time", "100000", "--transient", "1"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("budget") && err.contains("shorten"), "{err}");
    assert!(!err.contains("the cause is"), "{err}");
}
