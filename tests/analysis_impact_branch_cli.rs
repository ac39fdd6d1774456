//! `stickslip orbit --impact-gap D --continue PARAM --range A:B`: the
//! branch's CSV and special points, and bad input refused with exit 2.

#[path = "cli_common/mod.rs"]
mod cli_common;

use cli_common::run;

const START: [&str; 8] = [
    "orbit",
    "--v",
    "1.5",
    "--mu",
    "0.4",
    "--impact-gap",
    "0.03",
    "--restitution",
];

fn orbit(extra: &[&str]) -> (i32, String, String) {
    let mut args = START.to_vec();
    args.push("0.5");
    args.extend(extra);
    run(&args)
}

/// The period-1 orbit at mu 0.4 continued in mu: one impact per period on
/// every row, the Neimark-Sacker point and both grazings reported, and
/// stderr saying why each end ended.
#[test]
fn continue_in_mu_reports_the_branch_and_its_ends() {
    let (code, out, err) = orbit(&["--continue", "mu", "--range", "0.1:0.7"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Neimark-Sacker at mu = 0.31"), "{out}");
    assert_eq!(out.matches("grazing at mu = ").count(), 2, "{out}");
    assert_eq!(err.matches("grazed at mu = ").count(), 2, "{err}");
    let mut lines = out.lines().skip_while(|l| !l.starts_with("value,"));
    assert_eq!(
        lines.next(),
        Some("value,period,impacts,stable,max_multiplier,delivered_power,near_miss,min_y,w_before")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 10, "{} rows", rows.len());
    let mut last = f64::NEG_INFINITY;
    for r in &rows {
        assert_eq!(r[2], "1", "{r:?}");
        let mu: f64 = r[0].parse().unwrap();
        assert!(mu > last, "rows in order of mu");
        last = mu;
        // Stable exactly where the largest multiplier is inside the circle.
        let m: f64 = r[4].parse().unwrap();
        assert_eq!(r[3] == "true", m < 1.0, "{r:?}");
    }
}

/// A range that leaves out the start, a range the wrong way round, no
/// impacts, and a start with no impacting orbit: exit 2, flag named.
#[test]
fn bad_continuation_input_exits_with_2() {
    for (extra, flag) in [
        (&["--continue", "mu", "--range", "0.5:0.7"][..], "--range"),
        (&["--continue", "mu", "--range", "0.7:0.1"][..], "--range"),
        (
            &["--continue", "sideways", "--range", "0.1:0.7"][..],
            "--continue",
        ),
        (&["--continue", "mu"][..], "--range"),
    ] {
        let (code, _, err) = orbit(extra);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(flag), "{extra:?}: {err}");
    }
    let (code, _, err) = run(&[
        "orbit",
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--continue",
        "mu",
        "--range",
        "0.1:0.7",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--impact-gap"), "{err}");
    // mu 0.3 from rest settles on chaos: there is no orbit to continue.
    let (code, _, err) = run(&[
        "orbit",
        "--v",
        "1.5",
        "--mu",
        "0.3",
        "--impact-gap",
        "0.03",
        "--continue",
        "mu",
        "--range",
        "0.1:0.7",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no stable impacting orbit"), "{err}");
}
