//! `stickslip basins`: the two coexisting impacting orbits at v 1.5 m/s,
//! mu 0.55 (gap 30 mm, r 0.5), checked against `simulate` from a start in
//! each basin; fractions, reproducibility, tiles merged byte for byte, the
//! slice PNG, and bad input refused with exit code 2.

use crate::cli_common::run;

const CASE: [&str; 8] = [
    "--v",
    "1.5",
    "--mu",
    "0.55",
    "--impact-gap",
    "0.03",
    "--restitution",
    "0.5",
];

fn basins(extra: &[&str]) -> (i32, String, String) {
    let mut args = vec!["basins"];
    args.extend(CASE);
    args.extend(extra);
    run(&args)
}

/// The pre-impact states (t, x1, x1'-, x2, x2'-) of `simulate` from `x0`
/// after `from` s, from its events CSV.
fn simulated_impacts(x0: &[f64], t_end: f64, from: f64) -> Vec<(f64, [f64; 4])> {
    let dir = std::env::temp_dir().join(format!("stickslip-basins-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let events = dir.join(format!("ev-{}.csv", x0[0].to_bits()));
    let x0s = x0.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
    let mut args = vec!["simulate"];
    args.extend(CASE);
    let (t, e) = (t_end.to_string(), events.to_str().unwrap().to_string());
    let x0_flag = format!("--x0={x0s}");
    args.extend([
        x0_flag.as_str(),
        "--t-end",
        &t,
        "--dt",
        "1",
        "--out",
        "/dev/null",
        "--events",
        &e,
    ]);
    let (code, _, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&events).unwrap();
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let n = |i: usize| f[i].parse::<f64>().unwrap();
            (f[1] == "impact" && n(0) > from).then(|| (n(0), [n(2), n(6), n(4), n(7)]))
        })
        .collect()
}

/// The smallest k with which every impact of the second half of the
/// record repeats the one k before it (1e-6 of its size), and the period.
fn long_run_period(states: &[(f64, [f64; 4])]) -> Option<(usize, f64)> {
    let n = states.len();
    (1..=64.min(n / 2))
        .find(|&k| {
            (n / 2..n).all(|i| {
                let (a, b) = (states[i - k].1, states[i].1);
                let scale = 1e-3 + b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                (0..4).all(|j| (a[j] - b[j]).abs() < 1e-6 * scale)
            })
        })
        .map(|k| (k, states[n - 1].0 - states[n - 1 - k].0))
}

/// Two attractors at the point: the orbit with one impact every
/// 0.2006 s and the 17-impact orbit (6.342 s); each one's example start,
/// simulated for 500 s by `simulate`, settles on an orbit of the same
/// impacts per period and period (to 1e-6 s: both are recurrences to 1e-4
/// or better of a converged orbit, whose period the simulation fixes to
/// ~1e-9). The fractions sum to 1 and the same seed gives the same bytes.
#[test]
fn two_coexisting_orbits_at_mu_055() {
    let flags = ["--starts", "12", "--seed", "7", "--json"];
    let (code, out, err) = basins(&flags);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("box: (x1, dx1, x2, dx2)"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let atts = v["attractors"].as_array().unwrap();
    let periodic: Vec<&serde_json::Value> =
        atts.iter().filter(|a| a["class"] == "periodic").collect();
    let mut found: Vec<(u64, f64)> = periodic
        .iter()
        .map(|a| {
            (
                a["impacts_per_period"].as_u64().unwrap(),
                a["period"].as_f64().unwrap(),
            )
        })
        .collect();
    found.sort_by_key(|f| f.0);
    assert_eq!(found.len(), 2, "{err}");
    assert_eq!(found[0].0, 1, "{err}");
    assert!((found[0].1 - 0.2006).abs() < 5e-5, "{err}");
    assert_eq!(found[1].0, 17, "{err}");
    assert!((found[1].1 - 6.3419).abs() < 1e-3, "{err}");
    let sum: f64 = atts.iter().map(|a| a["fraction"].as_f64().unwrap()).sum();
    assert!((sum - 1.0).abs() < 1e-12, "{sum}");
    for a in &periodic {
        // The exponent along the flow of a periodic orbit is 0.
        let l1 = a["lambda1"].as_f64().unwrap();
        assert!(l1.abs() < 0.02, "lambda1 {l1}");
        let k = a["impacts_per_period"].as_u64().unwrap() as usize;
        assert_eq!(a["w_before"].as_array().unwrap().len(), k);
        let x0: Vec<f64> = a["example_start"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let run = simulated_impacts(&x0, 500.0, 300.0);
        let (k_sim, t_sim) = long_run_period(&run).expect("the simulation repeats");
        assert_eq!(k_sim, k, "start {x0:?}");
        let period = a["period"].as_f64().unwrap();
        assert!((t_sim - period).abs() < 1e-6, "{t_sim} vs {period}");
    }
    let (code2, out2, _) = basins(&flags);
    assert_eq!(code2, 0);
    assert_eq!(out, out2, "the same seed gives the same result");
}

/// Tiles of the starts, merged with --merge, give the whole run's CSV byte
/// for byte; a missing tile or other flags are refused.
#[test]
fn tiles_merge_into_the_whole_run() {
    let dir = std::env::temp_dir().join(format!("stickslip-basin-tiles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let common = ["--starts", "5", "--seed", "2", "--budget", "300"];
    let (code, whole, err) = basins(&common);
    assert_eq!(code, 0, "{err}");
    let mut tiles = Vec::new();
    for i in 1..=3 {
        let path = dir.join(format!("t{i}.txt"));
        let tile = format!("{i}/3");
        let mut args = common.to_vec();
        args.extend(["--tile", &tile, "--out", path.to_str().unwrap()]);
        let (code, _, err) = basins(&args);
        assert_eq!(code, 0, "{err}");
        tiles.push(path.to_str().unwrap().to_string());
    }
    let mut args = common.to_vec();
    args.push("--merge");
    args.extend(tiles.iter().rev().map(String::as_str));
    let (code, merged, err) = basins(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(merged, whole);
    let mut args = common.to_vec();
    args.extend(["--merge", &tiles[0], &tiles[2]]);
    let (code, _, err) = basins(&args);
    assert_eq!(code, 2);
    assert!(err.contains("--merge") && err.contains("missing"), "{err}");
    let mut args = vec!["--starts", "5", "--seed", "3", "--budget", "300", "--merge"];
    args.extend(tiles.iter().map(String::as_str));
    let (code, _, err) = basins(&args);
    assert_eq!(code, 2);
    assert!(err.contains("other flags"), "{err}");
}

/// The slice PNG is written, a colour per attractor.
#[test]
fn the_slice_png_is_drawn() {
    let dir = std::env::temp_dir().join(format!("stickslip-basin-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("slice.png");
    let (code, _, err) = basins(&[
        "--starts",
        "2",
        "--grid",
        "3",
        "--budget",
        "300",
        "--slice",
        "x1,x2",
        "--png",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

/// K < 1, an empty or malformed box, an unknown coordinate and a budget
/// shorter than the transient are refused at once, naming the flag.
#[test]
fn bad_input_names_the_flag() {
    for (args, flag) in [
        (vec!["--starts", "0"], "--starts"),
        (vec!["--box", "0,0,0,0"], "--box"),
        (vec!["--box", "0.01,1"], "--box"),
        (vec!["--box", "0.01,-1,0,0"], "--box"),
        (vec!["--png", "/tmp/x.png", "--slice", "x1,y"], "--slice"),
        (vec!["--budget", "50"], "--budget"),
    ] {
        let (code, _, err) = basins(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
    let (code, _, err) = run(&["basins", "--section", "impact"]);
    assert_eq!(code, 2);
    assert!(err.contains("--section"), "{err}");
}
