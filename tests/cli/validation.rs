//! Issue 18: every command validates its point (or every grid value) the
//! same way before any work, names the flag, and exits with code 2.

use crate::cli_common::run;

/// Runs `args`, expects exit 2 and a message naming `flag`.
fn refused(args: &[&str], flag: &str) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {out}{err}");
    assert!(err.contains(flag), "{args:?} should name {flag}: {err}");
    assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
}

#[test]
fn equilibrium_refuses_a_huge_mu() {
    refused(&["equilibrium", "--mu", "1e308"], "--mu");
}

#[test]
fn hopf_validates_every_grid_value() {
    refused(&["hopf", "--v=1e-308:1e308:5"], "--v");
    refused(&["hopf", "--v=-1:1:3"], "--v");
}

#[test]
fn map_validates_every_grid_value() {
    let out = ["--out", "/dev/null"];
    refused(
        &[&["map", "--v=-1:1:3", "--mu", "0:0.5:2"][..], &out].concat(),
        "--v",
    );
    refused(
        &[&["map", "--v", "0.5:1:2", "--mu=-0.5:0.5:3"][..], &out].concat(),
        "--mu",
    );
    refused(
        &[&["map", "--v=1e-308:1e308:3", "--mu", "0:0.5:2"][..], &out].concat(),
        "--v",
    );
}

/// The model's field names are translated to flags, and a stiff set names
/// its cause.
#[test]
fn messages_name_flags_and_the_stiff_cause() {
    let (code, _, err) = run(&[
        "classify",
        "--friction",
        "stribeck",
        "--stribeck-ratio",
        "2",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--stribeck-ratio") && !err.contains("kinetic_ratio"),
        "{err}"
    );
    let (code, _, err) = run(&["classify", "--v", "1e5"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--v") && !err.contains("lower --k1"), "{err}");
    let (code, _, err) = run(&["classify", "--k1", "1e15"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--k1"), "{err}");
}

/// A lobe threshold is a fraction in (0, 1): 0 used to give 0 lobes.
#[test]
fn lobes_refuse_a_threshold_outside_0_1() {
    for t in ["0", "1", "-0.5", "NaN"] {
        refused(&["study", "lobes", "--threshold", t], "--threshold");
    }
}
