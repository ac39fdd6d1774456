//! A valid point where the object asked for does not exist is a refusal
//! of that input: exit code 2, with a message saying what the attractor
//! is instead (README: exit codes), for every command that can say so.

use crate::cli_common::run;

/// Each command line is refused (exit 2) with each of the words.
fn refused(args: &[&str], words: &[&str]) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: no `{w}` in {err}");
    }
    assert!(
        out.trim().is_empty() || out.contains(','),
        "{args:?}: {out}"
    );
}

#[test]
fn a_belt_at_rest_has_no_cycle_and_no_slipping_equilibrium() {
    for sub in ["orbit", "equilibrium"] {
        refused(&[sub, "--v", "0"], &["belt at rest", "stays stuck"]);
    }
}

/// Point I of the paper (v 2.5, mu 0.2): the attractor is the stable
/// equilibrium, so there is no cycle, nothing to continue, and no steady
/// oscillation to study.
#[test]
fn at_the_stable_equilibrium_every_cycle_command_says_so() {
    let at = ["--v", "2.5", "--mu", "0.2"];
    let with = |head: &[&'static str], tail: &[&'static str]| -> Vec<&'static str> {
        head.iter().chain(&at).chain(tail).copied().collect()
    };
    refused(&with(&["orbit"], &[]), &["stable equilibrium"]);
    refused(
        &with(&["study", "spectrum"], &["--continue", "mu"]),
        &["stable equilibrium", "--continue mu"],
    );
    for study in ["spectrum", "modes", "lobes", "modulation"] {
        refused(
            &with(&["study", study], &["--transient", "5", "--window", "5"]),
            &["stable equilibrium", "regime I"],
        );
    }
    // In a sweep the point is a note, the others are answered.
    let (code, out, err) = run(&[
        "study",
        "spectrum",
        "--v",
        "1:2.5:2",
        "--mu",
        "0.3",
        "--transient",
        "5",
        "--window",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{out}");
    assert!(!rows[0].contains("stable equilibrium"), "{out}");
    assert!(rows[1].contains("stable equilibrium"), "{out}");
}

/// Asking for more impacts than the time limit holds: the impacts do not
/// occur, said so, exit 2.
#[test]
fn impacts_that_do_not_occur_are_refused() {
    refused(
        &[
            "lyapunov",
            "--v",
            "1.5",
            "--mu",
            "0.5",
            "--impact-gap",
            "0.03",
            "--time",
            "60",
            "--impacts",
            "100000",
        ],
        &["impacts"],
    );
}
