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

/// Stuck throughout (v 0, mu 0.3): the body's velocity direction collapses
/// ("-inf", last), its position is neutral (0), and the striker's pair sits
/// at -c2 / (2 m2) = -1.25 /s; the JSON keeps them as numbers and "-inf".
#[test]
fn stuck_throughout_has_a_collapsed_direction() {
    let (code, out, err) = run(&["lyapunov", "--v", "0", "--mu", "0.3", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let e = v["exponents"].as_array().unwrap();
    assert_eq!(e[3], "-inf", "{e:?}");
    let l: Vec<f64> = e[..3].iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(l[0].abs() < 5e-3, "{l:?}");
    assert!(l[1..].iter().all(|x| (x + 1.25).abs() < 5e-3), "{l:?}");
}

/// A count too short to give an exponent (0.01 s, under 10 periods of the
/// fastest mode) is refused naming --time, before any work, with either
/// method; so is a section count with too few returns.
#[test]
fn too_short_a_count_is_refused_naming_time() {
    for method in ["flow", "section"] {
        let (code, out, err) = run(&[
            "lyapunov",
            "--time",
            "0.01",
            "--transient",
            "0",
            "--method",
            method,
        ]);
        assert_eq!(code, 2, "{method}: {out} {err}");
        assert!(
            err.contains("--time") && err.contains("fastest mode"),
            "{err}"
        );
        assert!(out.is_empty(), "{out}");
    }
}

/// `--method section` at the period-1 impacting orbit of v 1.5, mu 0.4:
/// the JSON carries the estimate, its spread and window as numbers, and the
/// estimate is ln|rho_max| / T of the multipliers `classify` shoots, within
/// the spread.
#[test]
fn section_method_json_matches_the_shot_multipliers() {
    let at = [
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--impact-gap",
        "0.03",
        "--json",
    ];
    let json = |cmd: &[&str]| -> serde_json::Value {
        let (code, out, err) = run(&[cmd, &at[..]].concat());
        assert_eq!(code, 0, "{cmd:?}: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let s = json(&["lyapunov", "--method", "section", "--time", "1000"]);
    assert_eq!(s["method"], "section", "{s}");
    assert_eq!(s["section"], "impact", "{s}");
    let (l, spread, time) = (
        s["largest"].as_f64().unwrap(),
        s["spread"].as_f64().unwrap(),
        s["time"].as_f64().unwrap(),
    );
    assert!(
        s["returns"].as_u64().unwrap() > 1000 && time >= 1000.0,
        "{s}"
    );
    let c = json(&["classify"]);
    let rho = c["multipliers"][0].as_array().unwrap();
    let (re, im) = (rho[0].as_f64().unwrap(), rho[1].as_f64().unwrap());
    let want = re.hypot(im).ln() / c["period"].as_f64().unwrap();
    assert!((l - want).abs() <= spread, "{l} +- {spread} vs {want}");
}
