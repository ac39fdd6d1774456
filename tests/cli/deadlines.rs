//! Inputs that used to hang (issue 18) answer or are refused within
//! seconds: far initial states, stiff parameters (mu counted), a heavy
//! striker, a striker far too slow, the Hopf curve's largest sweep, and
//! the friction flags that do nothing. Each run has a deadline, so a
//! regression fails instead of hanging the suite.

use crate::cli_common::run_within;

/// Exit code 2 before any work, naming every one of `names`.
fn refused(args: &[&str], names: &[&str]) -> String {
    let (code, _, err) = run_within(20, args);
    assert_eq!(code, 2, "{args:?}: {err}");
    for n in names {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    err
}

/// A far initial state took 59 s (x1 = 1e10 m: the cubic law is steep at
/// the velocities it reaches) or underflowed the step (1e300); both are
/// refused naming the --x0 component. A Coulomb law is not stiff there,
/// but the state is still past the 1e6 m the model represents.
#[test]
fn far_initial_states_are_refused_naming_x0() {
    refused(
        &["simulate", "--t-end", "1", "--x0=1e10,0,0,0"],
        &["--x0 component x1", "out of range"],
    );
    let err = refused(
        &["simulate", "--t-end", "1", "--x0=1e5,0,0,0"],
        &["--x0 component x1", "too stiff"],
    );
    assert!(!err.contains("--k1"), "{err}");
    let err = refused(
        &["simulate", "--x0=1e300,0,0,0"],
        &["--x0 component x1", "out of range"],
    );
    assert!(!err.contains("underflow"), "{err}");
    refused(
        &["simulate", "--friction", "coulomb", "--x0=0,0,0,-1e7"],
        &["--x0 component dx2", "out of range"],
    );
    // Near the equilibrium a state is simulated as before.
    let (code, _, err) = run_within(20, &["simulate", "--t-end", "1", "--x0=0.01,0,0,0"]);
    assert_eq!(code, 0, "{err}");
}

/// The stiffness refusal names its cause: mu (counted in the friction
/// slope now), the belt speed, the Stribeck velocity, the heavy striker
/// of --beta, and k1; none of them advises lowering k1 but the last.
#[test]
fn stiff_sets_name_their_cause() {
    for (args, cause) in [
        (&["simulate", "--mu", "1e6"][..], "--mu"),
        (&["classify", "--v", "1000"][..], "--v"),
        (
            &[
                "classify",
                "--friction",
                "stribeck",
                "--stribeck-velocity",
                "1e-7",
            ][..],
            "--stribeck-velocity",
        ),
        (&["simulate", "--g", "1e6"][..], "--g"),
        (&["classify", "--k1", "1e15"][..], "--k1"),
    ] {
        let err = refused(args, &["too stiff", cause]);
        if cause != "--k1" {
            assert!(!err.contains("--k1"), "{args:?}: {err}");
        }
    }
}

/// `classify --beta 1e9` took 90 s and `study settle --beta 1e9` over 60:
/// the heavy striker's spring rate (5.9e5 /s) is over the limit, refused
/// naming --beta.
#[test]
fn a_heavy_striker_is_refused_naming_beta() {
    refused(&["classify", "--beta", "1e9"], &["too stiff", "--beta"]);
    refused(
        &["study", "settle", "--beta", "1e9"],
        &["too stiff", "--beta"],
    );
    // A striker whose own period is 10^9 fast steps: --gamma named.
    refused(&["classify", "--gamma", "1e-9"], &["--gamma", "slower"]);
}

/// A set just under the rate limit is accepted, but its classification
/// would crawl through millions of steps; the run's step budget stops it
/// within seconds and says why (exit 1: the input was valid).
#[test]
fn a_classification_past_its_step_budget_says_so() {
    let (code, _, err) = run_within(60, &["classify", "--beta", "2.5e7"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("budget"), "{err}");
}

/// The documented maximum of `hopf --v` (10^6 points) finishes, with its
/// progress on stderr, and every row is there.
#[test]
fn the_largest_hopf_sweep_finishes_with_progress() {
    let (code, out, err) = run_within(120, &["hopf", "--v", "0.1:2.5:1000000"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 1_000_001);
    assert!(err.contains("of 1000000 belt speeds"), "{err}");
}

/// The Stribeck law's flags (and the cubic law's vcr) given with another
/// law did nothing without a word; now they are refused naming the flags.
#[test]
fn friction_flags_of_another_law_are_refused() {
    refused(
        &["classify", "--stribeck-ratio", "0.3"],
        &[
            "--stribeck-ratio",
            "--stribeck-velocity",
            "--friction stribeck",
        ],
    );
    refused(
        &[
            "simulate",
            "--friction",
            "coulomb",
            "--stribeck-velocity",
            "0.1",
        ],
        &["--stribeck-velocity", "--stribeck-ratio"],
    );
    refused(
        &["classify", "--friction", "coulomb", "--vcr", "2"],
        &["--vcr"],
    );
    let err = refused(
        &[
            "classify",
            "--friction",
            "stribeck",
            "--stribeck-ratio",
            "2",
        ],
        &["--stribeck-ratio"],
    );
    assert!(!err.contains("kinetic_ratio"), "{err}");
    let (code, _, err) = run_within(
        20,
        &[
            "classify",
            "--friction",
            "stribeck",
            "--stribeck-ratio",
            "0.6",
        ],
    );
    assert_eq!(code, 0, "{err}");
}
