//! `stickslip optimize`: bad input refused with exit 2 before any work,
//! and a small run's JSON.

use crate::cli_common::run;

const POINT: [&str; 4] = ["--v", "1", "--mu", "0.3"];

fn optimize(extra: &[&str]) -> (i32, String, String) {
    let mut args = vec!["optimize"];
    args.extend(POINT);
    args.extend(extra);
    run(&args)
}

#[test]
fn bad_boxes_are_refused_naming_the_flag() {
    for (extra, flag) in [
        (
            vec!["--vary", "gap,gap", "--within", "0.03:0.07,0.03:0.07"],
            "--vary",
        ),
        (
            vec!["--vary", "gap", "--within", "0.03:0.07,0.5:1"],
            "--within",
        ),
        (vec!["--vary", "gap", "--within", "0.07:0.03"], "--within"),
        (vec!["--vary", "gap", "--within", "0.05:0.05"], "--within"),
        (vec!["--vary", "gap", "--within", "-0.01:0.05"], "--within"),
        (vec!["--vary", "gap", "--within", "0.03:nan"], "--within"),
        (
            vec![
                "--vary",
                "restitution",
                "--within",
                "0.2:1.5",
                "--impact-gap",
                "0.05",
            ],
            "--within",
        ),
        (vec!["--vary", "gamma", "--within", "0.5:1"], "--impact-gap"),
        (vec!["--vary", "", "--within", "0.5:1"], "--vary"),
        (vec!["--vary", "stiffness", "--within", "0.5:1"], "--vary"),
        (
            vec!["--vary", "gap", "--within", "0.03:0.07", "--scan", "1"],
            "--scan",
        ),
        (
            vec!["--vary", "gap", "--within", "0.03:0.07", "--tol", "0"],
            "--tol",
        ),
        (vec!["--within", "0.03:0.07"], "--vary"),
        (
            vec![
                "--vary",
                "gap",
                "--within",
                "0.03:0.07",
                "--starts",
                "20000",
            ],
            "--starts",
        ),
    ] {
        let (code, out, err) = optimize(&extra);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(flag), "{extra:?} should name {flag}: {err}");
        assert!(out.is_empty(), "{extra:?}: {out}");
    }
}

#[test]
fn a_coarse_run_reports_the_optimum_and_its_margins_as_json() {
    let (code, out, err) = optimize(&[
        "--vary",
        "gap",
        "--within",
        "0.045:0.06",
        "--scan",
        "4",
        "--tol",
        "1e-3",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let gap = v["at"][0].as_f64().unwrap();
    assert!((0.045..=0.06).contains(&gap), "{gap}");
    assert!(
        v["merit"]["delivered_power"].as_f64().unwrap() > 20.0,
        "{out}"
    );
    assert_eq!(v["vary"][0], "gap");
    assert!(v["evaluations"].as_u64().unwrap() >= 4);
    assert_eq!(v["margins"][0]["param"], "gap", "{out}");
    // The seeded starts at the optimum: every one reaches an attractor.
    let attractors = v["basins"]["attractors"].as_array().unwrap();
    let starts: u64 = attractors
        .iter()
        .map(|a| a["starts"].as_u64().unwrap())
        .sum();
    assert_eq!(starts, 16, "{out}");
}
