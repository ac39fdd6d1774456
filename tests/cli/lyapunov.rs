//! `stickslip lyapunov`: the JSON a script reads, and bad input refused
//! with exit code 2 before any work.

use crate::cli_common::run;

/// The JSON holds 4 exponents (a stick phase's as "-inf"), the running
/// estimates and the spread; the default point's flow direction is near 0.
#[test]
fn json_has_the_spectrum() {
    let (code, out, err) = run(&["lyapunov", "--v", "1", "--mu", "0.3", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let e = v["exponents"].as_array().unwrap();
    assert_eq!(e.len(), 4);
    assert_eq!(e[3], "-inf", "{e:?}");
    assert!(e[0].as_f64().unwrap().abs() < 1e-2, "{e:?}");
    assert!(!v["running"].as_array().unwrap().is_empty());
    assert_eq!(v["spread"].as_array().unwrap().len(), 4);
}

/// Each bad setting names its flag and exits with code 2.
#[test]
fn bad_input_exits_2_naming_the_flag() {
    for (args, flag) in [
        (vec!["--time", "10", "--transient", "60"], "--time"),
        (vec!["--time", "0"], "--time"),
        (vec!["--transient", "nan"], "--transient"),
        (vec!["--impact-gap", "0.03", "--impacts", "0"], "--impacts"),
        (vec!["--impacts", "5"], "--impact-gap"),
        (vec!["--v", "-1"], "v"),
    ] {
        let mut all = vec!["lyapunov"];
        all.extend(&args);
        let (code, _, err) = run(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}

/// Asking for more impacts than the time limit holds is refused (exit 2,
/// saying so: the impacts asked for do not occur), not a silent estimate.
#[test]
fn too_few_impacts_says_so() {
    let (code, _, err) = run(&[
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
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("impacts"), "{err}");
}
