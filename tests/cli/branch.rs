//! `stickslip orbit [--impact-gap D] --continue PARAM --range A:B`: the
//! branch's CSV and special points, with and without impacts, the doubled
//! branch of --switch, the PNG, and bad input refused with exit 2.

use crate::cli_common::run;

/// `orbit` at v 1.5, mu 0.4 with the impact law (gap, r), then `extra`.
fn impacting<'a>(gap: &'a str, r: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "orbit",
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--impact-gap",
        gap,
        "--restitution",
        r,
    ];
    args.extend(extra);
    args
}

fn orbit(extra: &[&str]) -> (i32, String, String) {
    run(&impacting("0.03", "0.5", extra))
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
    // The CSV's comments say why each end ended, as stderr does.
    assert_eq!(
        out.matches("# branch main grazed at mu = ").count(),
        2,
        "{out}"
    );
    let rows = csv_rows(&out);
    assert!(rows.len() > 10, "{} rows", rows.len());
    let mut last = f64::NEG_INFINITY;
    for r in &rows {
        assert_eq!((r[0], r[3]), ("main", "1"), "{r:?}");
        let mu: f64 = r[1].parse().unwrap();
        assert!(mu > last, "rows in order of mu");
        last = mu;
        // Stable exactly where the largest multiplier is inside the circle.
        let m: f64 = r[5].parse().unwrap();
        assert_eq!(r[4] == "true", m < 1.0, "{r:?}");
    }
}

const HEADER: &str = "branch,value,period,impacts,stable,max_multiplier,multipliers,\
                      delivered_power,near_miss,min_y,special,w_before";

/// The CSV rows after the header (which must be [`HEADER`]).
fn csv_rows(out: &str) -> Vec<Vec<&str>> {
    let mut lines = out.lines().skip_while(|l| !l.starts_with("branch,"));
    assert_eq!(lines.next(), Some(HEADER));
    lines.map(|l| l.split(',').collect()).collect()
}

/// Without --impact-gap the cycle without impacts is continued (v 1, mu
/// 0.17 down to just past the Hopf point): no impacts and no power on every
/// row, its stick onset reported and marked in the `special` column;
/// --switch finds no doubling and says so (exit 0); the PNG is written.
#[test]
fn continue_without_impacts_reports_the_stick_onset() {
    let png = std::env::temp_dir().join(format!("branch-smooth-{}.png", std::process::id()));
    let png_arg = png.to_string_lossy().to_string();
    let (code, out, err) = run(&[
        "orbit",
        "--v",
        "1",
        "--mu",
        "0.17",
        "--continue",
        "mu",
        "--range",
        "0.153:0.2",
        "--switch",
        "--png",
        &png_arg,
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("stick onset (grazing-sliding) at mu = 0.15"),
        "{out}"
    );
    assert!(err.contains("no period doubling"), "{err}");
    let rows = csv_rows(&out);
    assert!(rows.len() > 5);
    for r in &rows {
        assert_eq!((r[3], r[7]), ("0", "0"), "{r:?}");
    }
    assert_eq!(
        rows.iter()
            .filter(|r| r[10].contains("stick onset"))
            .count(),
        1
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let _ = std::fs::remove_file(&png);
}

/// Gap 3 mm, r 0.9: --switch appends the doubled branch (8 impacts per
/// period, labelled `doubled1`) to the CSV after the 4-impact one, and
/// --json carries it under `switched` with its label.
#[test]
fn switch_appends_the_doubled_branch() {
    let args = impacting(
        "0.003",
        "0.9",
        &[
            "--continue",
            "mu",
            "--range",
            "0.395:0.45",
            "--steps",
            "60",
            "--switch",
        ],
    );
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("# branch doubled1: period-doubled: 8 impacts"),
        "{out}"
    );
    let rows = csv_rows(&out);
    let doubled: Vec<_> = rows.iter().filter(|r| r[0] == "doubled1").collect();
    assert!(doubled.len() >= 2, "{out}");
    assert!(doubled.iter().all(|r| r[3] == "8"));
    assert!(rows
        .iter()
        .any(|r| r[0] == "main" && r[10] == "period doubling"));
    let mut json_args = args.clone();
    json_args.push("--json");
    let (code, out, err) = run(&json_args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["orbit"], "impacting");
    assert_eq!(v["switched"].as_array().map(Vec::len), Some(1));
    assert!(v["switched"][0]["label"]
        .as_str()
        .is_some_and(|l| l.contains("8 impacts")));
    assert!(v["ends"].as_array().is_some_and(|e| e.len() == 2));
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
        // Past the validated parameter space at one end.
        (&["--continue", "gamma", "--range", "-1:2"][..], "--range"),
        (&["--continue", "mu", "--range", "0.1:1e12"][..], "--range"),
        (
            &["--continue", "mu", "--range", "0.1:0.7", "--steps", "1"][..],
            "--steps",
        ),
        (
            &[
                "--continue",
                "mu",
                "--range",
                "0.1:0.7",
                "--measure",
                "period",
            ][..],
            "--png",
        ),
    ] {
        let (code, _, err) = orbit(extra);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(flag), "{extra:?}: {err}");
    }
    // The impact law's parameter without impacts.
    let (code, _, err) = run(&[
        "orbit",
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--continue",
        "gap",
        "--range",
        "0.01:0.05",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--impact-gap"), "{err}");
    // Blows measured on the cycle without impacts.
    let (code, _, err) = run(&[
        "orbit",
        "--v",
        "1",
        "--mu",
        "0.17",
        "--continue",
        "mu",
        "--range",
        "0.153:0.2",
        "--png",
        "unused.png",
        "--measure",
        "w",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--measure w"), "{err}");
    // Below the Hopf point the equilibrium attracts: no cycle to continue.
    let (code, _, err) = run(&[
        "orbit",
        "--v",
        "1",
        "--mu",
        "0.1",
        "--continue",
        "mu",
        "--range",
        "0.05:0.3",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--continue") && err.contains("equilibrium"),
        "{err}"
    );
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
