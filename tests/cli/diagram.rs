//! `stickslip diagram`: the orbit diagram's CSV and JSON, attractor
//! following, tiles that concatenate into the whole run, and bad input
//! refused with exit code 2.

use crate::cli_common::run;

const IMPACTS: [&str; 6] = ["--v", "1.5", "--impact-gap", "0.03", "--restitution", "0.5"];

fn diagram(extra: &[&str]) -> (i32, String, String) {
    let mut args = vec!["diagram"];
    args.extend(IMPACTS);
    args.extend(extra);
    run(&args)
}

/// Along mu at v 1.5 m/s the impact section shows the 9- and 17-impact
/// orbits as 9 and 17 repeating points (the JSON's period per value), and
/// the CSV has one row per point with the closing velocity.
#[test]
fn impact_section_shows_the_long_orbits() {
    let (code, out, err) = diagram(&[
        "--param",
        "mu",
        "--range",
        "0.5:0.55:2",
        "--points",
        "40",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let periods: Vec<u64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["period"].as_u64().unwrap_or(0))
        .collect();
    assert_eq!(periods, [9, 17], "{out}");

    let (code, csv, err) = diagram(&["--param", "mu", "--range", "0.5:0.5:1", "--points", "18"]);
    assert_eq!(code, 0, "{err}");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("mu,dir,k,t,x1,dx1,x2,dx2,w_before"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 18);
    for r in &rows {
        let (dx1, dx2, w): (f64, f64, f64) = (
            r[5].parse().unwrap(),
            r[7].parse().unwrap(),
            r[8].parse().unwrap(),
        );
        assert!((w - (dx2 - dx1)).abs() < 1e-12 && w > 0.0, "{r:?}");
    }
    // The orbit repeats after 9 impacts: the 10th point is the 1st (to the
    // 1e-4 the period is recognised with).
    let w = |i: usize| rows[i][8].parse::<f64>().unwrap();
    assert!((w(9) - w(0)).abs() < 1e-4 * w(0), "{} vs {}", w(9), w(0));
}

/// The tiles of a sweep, concatenated in order, are the whole run byte for
/// byte (only tile 1 writes the header).
#[test]
fn tiles_concatenate_into_the_whole_run() {
    let common = [
        "--param",
        "v",
        "--range",
        "1.0:1.6:4",
        "--points",
        "5",
        "--transient",
        "20",
    ];
    let (code, whole, err) = diagram(&common);
    assert_eq!(code, 0, "{err}");
    let mut joined = String::new();
    for t in ["1/3", "2/3", "3/3"] {
        let mut a = common.to_vec();
        a.extend(["--tile", t]);
        let (code, part, err) = diagram(&a);
        assert_eq!(code, 0, "{t}: {err}");
        joined += &part;
    }
    assert_eq!(joined, whole);
}

/// Following up and down gives both directions; without impacts the
/// default section is the turning point (no w_before).
#[test]
fn both_ways_and_the_poincare_section() {
    let (code, out, err) = run(&[
        "diagram",
        "--param",
        "mu",
        "--range",
        "0.3:0.4:3",
        "--points",
        "3",
        "--follow",
        "--both-ways",
        "--transient",
        "20",
    ]);
    assert_eq!(code, 0, "{err}");
    let dirs: Vec<&str> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(dirs.iter().filter(|d| **d == "up").count(), 9);
    assert_eq!(dirs.iter().filter(|d| **d == "down").count(), 9);
    assert!(
        out.lines().skip(1).all(|l| l.ends_with(',')),
        "no w_before off the impact section"
    );
}

/// Each bad input names its flag and exits with code 2.
#[test]
fn bad_input_exits_2() {
    let mu = ["diagram", "--param", "mu", "--range", "0.3:0.4:3"];
    for (args, flag) in [
        (
            vec!["diagram", "--param", "mu", "--range", "0.3:0.4:0"],
            "--range",
        ),
        (
            vec!["diagram", "--param", "zeta", "--range", "0.3:0.4:3"],
            "zeta",
        ),
        (vec!["--section", "impact"], "--section"),
        (vec!["--points", "0"], "--points"),
        (vec!["--both-ways"], "--both-ways"),
        (
            vec!["diagram", "--param", "gap", "--range", "0.01:0.02:3"],
            "gap",
        ),
        (
            vec!["diagram", "--param", "mu", "--range", "-1:0.4:3"],
            "mu",
        ),
        (vec!["--follow", "--tile", "1/2"], "--tile"),
    ] {
        // Flags alone are added to the mu sweep.
        let args: Vec<&str> = if args[0] == "diagram" {
            args
        } else {
            mu.iter().chain(&args).copied().collect()
        };
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
    // Impacts on, but the gap is wider than any motion: say so.
    let (code, _, err) = run(&[
        "diagram",
        "--param",
        "mu",
        "--range",
        "0.3:0.4:2",
        "--impact-gap",
        "5",
        "--points",
        "2",
        "--transient",
        "5",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no value reached the section"), "{err}");
}
