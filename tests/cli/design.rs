//! `stickslip design`: tiles that merge into the whole map byte for byte,
//! a cell's power equal to `simulate --json`'s along its orbit, and bad
//! input refused with exit code 2 naming the flag before any work.

use crate::cli_common;
use std::path::{Path, PathBuf};

/// Runs `stickslip ARGS`; no run may panic.
fn run(args: &[&str]) -> (i32, String, String) {
    let out = cli_common::run(args);
    assert!(!out.2.contains("panicked"), "{args:?}: {}", out.2);
    out
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-design-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A 3 x 4 map over (gap, gamma) at v = 1 m/s, mu = 0.3 with a short
/// transient: around the gap study's best point, period-1 orbits and
/// their edges.
const MAP: [&str; 10] = [
    "design",
    "--x",
    "gap",
    "0.05:0.056:3",
    "--y",
    "gamma",
    "0.6:0.9:4",
    "--v",
    "1",
    "--transient",
];

fn map_args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut a: Vec<&str> = MAP.to_vec();
    a.extend(["10", "--mu", "0.3"]);
    a.extend(extra);
    a
}

/// Three tiles merge, in any order, into exactly the bytes of the whole
/// map; the merge draws the PNG; a missing tile, a repeated one and a
/// file that is not a design tile exit 2.
#[test]
fn tiles_merge_to_the_whole_byte_for_byte() {
    let d = tmp("tiles");
    let whole = d.join("whole.csv");
    let (code, _, err) = run(&map_args(&["--out", s(&whole)]));
    assert_eq!(code, 0, "{err}");
    let tiles: Vec<PathBuf> = (1..=3).map(|i| d.join(format!("t{i}.csv"))).collect();
    for (i, t) in tiles.iter().enumerate() {
        let tile = format!("{}/3", i + 1);
        let (code, _, err) = run(&map_args(&["--tile", &tile, "--out", s(t)]));
        assert_eq!(code, 0, "{err}");
        let text = std::fs::read_to_string(t).unwrap();
        assert!(text.starts_with(&format!("# stickslip design --tile {tile} {{")));
    }
    let merged = d.join("merged.csv");
    let png = d.join("merged.png");
    let (code, _, err) = run(&[
        "design",
        "merge",
        s(&tiles[2]),
        s(&tiles[0]),
        s(&tiles[1]),
        "--out",
        s(&merged),
        "--png",
        s(&png),
    ]);
    assert_eq!(code, 0, "{err}");
    let (a, b) = (
        std::fs::read(&whole).unwrap(),
        std::fs::read(&merged).unwrap(),
    );
    assert_eq!(a, b, "the merged map differs from the whole");
    assert_eq!(String::from_utf8(a).unwrap().lines().count(), 1 + 12);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    for bad in [
        vec![s(&tiles[0]), s(&tiles[2])],
        vec![s(&tiles[0]), s(&tiles[1]), s(&tiles[1]), s(&tiles[2])],
        vec![s(&tiles[0]), "Cargo.toml"],
        vec![s(&tiles[0]), s(&whole)],
    ] {
        let mut args = vec!["design", "merge"];
        args.extend(&bad);
        args.extend(["--out", s(&merged)]);
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{bad:?}: {err}");
    }
}

/// The cell at gap 54 mm (v = 1 m/s, mu = 0.3, r = 0.5, on the stable
/// period-1 orbit) delivers what `simulate --json` counts over 20 periods
/// from its orbit state: to 2e-5, the 1e-4 T the run stops short of the
/// 21st period's first impact (5e-6 of the time) plus the integration's
/// error at rtol 1e-9 along a stable orbit, which does not grow.
#[test]
fn cell_power_is_simulates_delivered_power() {
    let (code, out, err) = run(&[
        "design",
        "--x",
        "gap",
        "0.054:0.06:2",
        "--y",
        "mu",
        "0.3:0.4:1",
        "--v",
        "1",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    let cell = &doc["cells"][0];
    assert_eq!(cell["x"], 0.054);
    let m = &cell["merits"][0];
    assert_eq!(m["class"], "periodic", "{m}");
    let power = m["delivered_power"].as_f64().unwrap();
    let period = m["period"].as_f64().unwrap();
    let x0: Vec<String> = m["orbit_state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap().to_string())
        .collect();
    let blow = m["blow_energy"].as_f64().unwrap() * m["impacts_per_second"].as_f64().unwrap();
    assert!((blow - power).abs() < 1e-12 * power);
    let t_end = 20.0 * period - 1e-4 * period;
    let (code, out, err) = run(&[
        "simulate",
        "--v",
        "1",
        "--mu",
        "0.3",
        "--impact-gap",
        "0.054",
        "--restitution",
        "0.5",
        "--x0",
        &x0.join(","),
        "--t-end",
        &t_end.to_string(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let sim: serde_json::Value = serde_json::from_str(&out).unwrap();
    let simulated = sim["impacts"]["delivered_power"].as_f64().unwrap() * t_end / (20.0 * period);
    assert!(
        (simulated - power).abs() < 2e-5 * power,
        "simulate {simulated} W, design {power} W"
    );
}

/// Each bad input exits 2, naming its flag, before any work: cases as
/// "XPARAM XGRID YPARAM YGRID [FLAGS...]" and the flag the message names.
#[test]
fn bad_design_input_exits_with_2() {
    let d = tmp("bad");
    let cases = [
        ("gap 0.05:0.06:3 gap 0.05:0.06:2", "--y"),
        ("zeta 0.05:0.06:3 mu 0.2:0.3:2", "--x"),
        ("gap 0.06:0.05:3 mu 0.2:0.3:2", "--x"),
        ("gap 0.05:0.06:3 mu 0.3:0.3:2", "--y"),
        ("gap 0.05:0.06:2000 mu 0.2:0.3:2000", "--tile"),
        ("gamma -1:0.6:3 gap 0.05:0.06:2", "--x"),
        ("restitution 0.5:1.5:3 gap 0.05:0.06:2", "--x"),
        ("gamma 0.5:0.6:3 mu 0.2:0.3:2", "--impact-gap"),
        (
            "gap 0.05:0.06:3 mu 0.2:0.3:2 --png /nonexistent/d.png",
            "--png",
        ),
        ("gap 0.05:0.06:3 mu 0.2:0.3:2 --transient -1", "--transient"),
    ];
    for (case, flag) in cases {
        let w: Vec<&str> = case.split(' ').collect();
        let mut a = vec!["design", "--x", w[0], w[1], "--y", w[2], w[3]];
        a.extend(&w[4..]);
        let (code, _, err) = run(&a);
        assert_eq!(code, 2, "{case}: {err}");
        assert!(err.contains(flag), "{case} should name {flag}: {err}");
        assert!(!err.contains("design: 0/"), "{case}: work began: {err}");
    }
    let tile = d.join("t.csv");
    let (code, _, err) = run(&[
        "design",
        "--x",
        "gap",
        "0.05:0.06:3",
        "--y",
        "mu",
        "0.2:0.3:2",
        "--tile",
        "3/2",
        "--out",
        s(&tile),
    ]);
    assert_eq!(code, 2, "{err}");
}

/// `--json` carries the impacting orbits' curves in the map's plane,
/// seeded from its stable periodic cells, and `--png` draws them: over
/// (gap 40-70 mm, gamma 0.55-0.75) at v 1.5, mu 0.3 the period-1 orbit's
/// PD and NS curves, every point inside the plane.
#[test]
fn json_and_png_carry_the_curves_of_the_plane() {
    let dir = tmp("curves");
    let png = dir.join("design.png");
    let (code, out, err) = run(&[
        "design",
        "--x",
        "gap",
        "0.04:0.07:4",
        "--y",
        "gamma",
        "0.55:0.75:5",
        "--v",
        "1.5",
        "--mu",
        "0.3",
        "--impact-gap",
        "0.05",
        "--json",
        "--png",
        s(&png),
    ]);
    assert_eq!(code, 0, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let curves = json["curves"].as_array().expect("a curves array");
    let kinds: Vec<&str> = curves.iter().filter_map(|c| c["kind"].as_str()).collect();
    for k in ["PD", "NS"] {
        assert!(kinds.contains(&k), "{kinds:?}");
    }
    for c in curves {
        for p in c["points"].as_array().unwrap() {
            let (a, b) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            assert!(
                (0.04..=0.07).contains(&a) && (0.55..=0.75).contains(&b),
                "{a}, {b}"
            );
        }
    }
    assert!(err.contains("design: curves: "), "{err}");
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.starts_with(b"\x89PNG"), "not a PNG");
    let _ = std::fs::remove_dir_all(&dir);
}
