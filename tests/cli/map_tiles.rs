//! `stickslip map --adaptive`, `--tile` and `map merge` as separate processes.

use crate::cli_common;
use std::path::{Path, PathBuf};

fn run(args: &[&str]) -> (i32, String) {
    let out = cli_common::command().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    (out.status.code().unwrap_or(-1), err)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-map-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

const V: &str = "0.2:2.6:6";
const MU: &str = "0.05:1.1:9";

/// Four tiles computed by four processes running at once merge, in any order, into exactly the bytes of the single-process map.
#[test]
fn four_tiles_merge_bit_for_bit() {
    let d = tmp("tiles");
    let whole = d.join("whole.csv");
    assert_eq!(run(&["map", "--v", V, "--mu", MU, "--out", s(&whole)]).0, 0);
    let tiles: Vec<PathBuf> = (1..=4).map(|i| d.join(format!("t{i}.csv"))).collect();
    let children: Vec<_> = tiles
        .iter()
        .enumerate()
        .map(|(i, t)| {
            cli_common::command()
                .args(["map", "--v", V, "--mu", MU, "--out", s(t)])
                .args(["--tile", &format!("{}/4", i + 1)])
                .stderr(std::process::Stdio::null())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        assert!(c.wait_with_output().unwrap().status.success());
    }
    let merged = d.join("merged.csv");
    let png = d.join("merged.png");
    let order = [&tiles[2], &tiles[0], &tiles[3], &tiles[1]];
    let mut args = vec!["map", "merge"];
    args.extend(order.iter().map(|t| s(t)));
    args.extend(["--out", s(&merged), "--png", s(&png)]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let (a, b) = (
        std::fs::read(&whole).unwrap(),
        std::fs::read(&merged).unwrap(),
    );
    assert_eq!(a, b, "merged map differs from the single-process map");
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);

    // A tile left out, a tile given twice, a file that is not a map: exit 2.
    let bad: [Vec<&str>; 3] = [
        vec![s(&tiles[0]), s(&tiles[2]), s(&tiles[3])],
        vec![s(&tiles[0]), s(&tiles[1]), s(&tiles[1]), s(&tiles[2])],
        vec![s(&tiles[0]), "Cargo.toml"],
    ];
    for files in bad {
        let mut args = vec!["map", "merge"];
        args.extend(files);
        args.extend(["--out", s(&merged)]);
        let (code, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
    }
    let (code, _) = run(&["map", "merge", "/nonexistent/t.csv", "--out", s(&merged)]);
    assert_ne!(code, 0);
    let _ = std::fs::remove_dir_all(&d);
}

/// `--adaptive` writes every cell of the finest grid with the brute-force
/// columns plus `computed`, and a PNG with at least a pixel per cell.
#[test]
fn adaptive_csv_and_png() {
    let d = tmp("adaptive");
    let out = d.join("a.csv");
    let png = d.join("a.png");
    let (code, err) = run(&[
        "map",
        "--adaptive",
        "--v",
        "0.05:2.75:33",
        "--mu",
        "0.02:1.2:1000",
        "--out",
        s(&out),
        "--png",
        s(&png),
        "--tile",
        "1/40",
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    // A tile: its own line first (which tile of which map), then the CSV.
    assert!(lines
        .next()
        .unwrap()
        .starts_with("# stickslip map --tile 1/40 {"));
    assert_eq!(
        lines.next(),
        Some("v,mu,regime,period,min_y,stick_fraction,detail,impacts_per_period,max_multiplier,residual,settle_time,evidence_lambda1,evidence_lambda1_spread,evidence_lambda2,evidence_window,consistent,computed")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 33 * 25);
    let computed = rows.iter().filter(|r| r.ends_with(",true")).count();
    let filled = rows.iter().filter(|r| r.ends_with(",false")).count();
    assert_eq!(computed + filled, rows.len());
    assert!(
        computed > 0 && filled > 0,
        "{computed} computed, {filled} filled"
    );
    let img = std::fs::File::open(&png).unwrap();
    let info = png::Decoder::new(std::io::BufReader::new(img))
        .read_info()
        .unwrap()
        .info()
        .clone();
    assert!(info.width >= 900 && info.height >= 700);
    let big = d.join("big.png");
    let (code, err) = run(&[
        "map",
        "--adaptive",
        "--v",
        "0.05:2.75:1200",
        "--mu",
        "0.02:1.2:1000",
        "--out",
        s(&out),
        "--png",
        s(&big),
        "--tile",
        "1/500",
    ]);
    assert_eq!(code, 0, "{err}");
    let img = std::fs::File::open(&big).unwrap();
    let w = png::Decoder::new(std::io::BufReader::new(img))
        .read_info()
        .unwrap()
        .info()
        .width;
    assert!(w >= 1200, "a 1200-wide map drawn {w} pixels wide");
    let _ = std::fs::remove_dir_all(&d);
}

/// Bad map input exits with 2 and a message.
#[test]
fn bad_map_input_exits_with_2() {
    for args in [
        &["map", "--v", "0.1:1:2", "--mu", "0.1:1:2"][..],
        &[
            "map",
            "--adaptive",
            "--warm",
            "--v",
            "0.1:1:2",
            "--mu",
            "0.1:1:2",
            "--out",
            "/dev/null",
        ],
        &[
            "map",
            "--v",
            "0.1:1:100000",
            "--mu",
            "0.1:1:100000",
            "--out",
            "/dev/null",
        ],
        &["map", "merge", "--out", "/dev/null"],
        &[
            "map",
            "--v",
            "0.1:1:2",
            "--mu",
            "0.1:1:2",
            "--out",
            "/dev/null",
            "--tile",
            "0/4",
        ],
    ] {
        let (code, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(!err.is_empty());
    }
}

/// `map merge` refuses a cell that no run writes, naming the file and the
/// line: a III cell without a period (III is a stick-slip cycle, written
/// with its period), a stick fraction of 1.5 (a fraction of the time), an
/// I cell with a min y above its v (y = x1' + v, and a bounded x1 has
/// x1' <= 0 somewhere). The tile as written merges.
#[test]
fn merge_refuses_cells_no_run_writes() {
    let d = tmp("cells");
    let tile = d.join("t.csv");
    let (code, err) = run(&[
        "map",
        "--v",
        "0.2:2.8:6",
        "--mu",
        "0.05:0.95:4",
        "--tile",
        "1/1",
        "--out",
        s(&tile),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&tile).unwrap();
    let merged = d.join("merged.csv");
    let (code, err) = run(&["map", "merge", s(&tile), "--out", s(&merged)]);
    assert_eq!(code, 0, "the tile as written: {err}");
    let lines: Vec<&str> = text.lines().collect();
    // Lines 3.. are cells: v,mu,regime,period,min_y,stick_fraction,detail.
    let find = |regime: &str| {
        (2..lines.len())
            .find(|&i| lines[i].split(',').nth(2) == Some(regime))
            .unwrap_or_else(|| panic!("no {regime} cell in {text}"))
    };
    let edit = |i: usize, col: usize, value: &str| {
        let mut f: Vec<String> = lines[i].split(',').map(String::from).collect();
        f[col] = value.to_string();
        let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        out[i] = f.join(",");
        (out.join("\n") + "\n", i + 1)
    };
    let (iii, rest) = (find("III"), find("I"));
    let v_of_rest: f64 = lines[rest].split(',').next().unwrap().parse().unwrap();
    for (name, (bad, line), says) in [
        ("no period", edit(iii, 3, ""), "without a period"),
        ("stick 1.5", edit(iii, 5, "1.5"), "stick fraction 1.5"),
        (
            "min y above v",
            edit(rest, 4, &format!("{}", v_of_rest + 1.0)),
            "above the belt speed",
        ),
    ] {
        let path = d.join("bad.csv");
        std::fs::write(&path, bad).unwrap();
        let (code, err) = run(&["map", "merge", s(&path), "--out", s(&merged)]);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(err.contains(s(&path)), "{name}: names the file: {err}");
        assert!(err.contains(&format!("line {line}")), "{name}: {err}");
        assert!(err.contains(says), "{name}: {err}");
    }
    let _ = std::fs::remove_dir_all(&d);
}
