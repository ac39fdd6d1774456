//! The CLI tells the truth or refuses (issue 18): `map merge` refuses
//! tiles that do not make one whole map, bad output paths are refused
//! before any work, flags that would do nothing are refused, and swept
//! values print without float noise.

use std::path::{Path, PathBuf};

use crate::cli_common::run;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-truth-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Exit code 2 with every one of `words` in the message.
fn refused(args: &[&str], words: &[&str]) -> String {
    let (code, _, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: no `{w}` in {err}");
    }
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    err
}

/// A 2 x 3 map in three tiles of one row (two cells each, milliseconds).
fn tiles(d: &Path, extra: &[&str]) -> Vec<PathBuf> {
    (1..=3)
        .map(|i| {
            let t = d.join(format!("t{i}{}.csv", extra.join("")));
            let tile = format!("{i}/3");
            let mut a = vec!["map", "--v", "0.5:2.5:2", "--mu", "0.1:0.5:3"];
            a.extend(extra);
            a.extend(["--tile", &tile, "--out", s(&t)]);
            let (code, _, err) = run(&a);
            assert_eq!(code, 0, "{err}");
            t
        })
        .collect()
}

/// Merging refuses a missing first, middle or last tile, a repeated one,
/// tiles of another grid or other flags, and cells that are duplicated,
/// of an unknown regime or with NaN / inf figures, each naming the file
/// and why; all tiles merge into the single run's bytes.
#[test]
fn merge_refuses_what_is_not_one_map() {
    let d = scratch("merge");
    let t = tiles(&d, &[]);
    let out = d.join("m.csv");
    let merge = |files: &[&Path], words: &[&str]| {
        let mut a = vec!["map", "merge"];
        a.extend(files.iter().map(|f| s(f)));
        a.extend(["--out", s(&out)]);
        refused(&a, words);
    };
    merge(&[&t[0], &t[1]], &["tile 3/3", "missing"]);
    merge(&[&t[1], &t[2]], &["tile 1/3", "missing"]);
    merge(&[&t[0], &t[2]], &["tile 2/3", "missing"]);
    merge(&[&t[0], &t[1], &t[1], &t[2]], &["t2.csv", "tile 2/3"]);
    let other_grid = d.join("g.csv");
    let a = [
        "map",
        "--v",
        "0.5:2.5:2",
        "--mu",
        "0.1:0.6:3",
        "--tile",
        "3/3",
    ];
    assert_eq!(run(&[&a[..], &["--out", s(&other_grid)]].concat()).0, 0);
    merge(
        &[&t[0], &t[1], &other_grid],
        &["g.csv", "another map", "--mu"],
    );
    let beta = tiles(&d, &["--beta", "0.3"]);
    merge(&[&t[0], &t[1], &beta[2]], &["another map", "parameter"]);

    // Corrupted copies of tile 2: its second cell replaced.
    let text = std::fs::read_to_string(&t[1]).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let first: Vec<&str> = lines[2].split(',').collect();
    let with = |k: usize, value: &str| {
        let mut f = first.clone();
        f[k] = value;
        f.join(",")
    };
    for (name, cell, why) in [
        ("dup", lines[2].to_string(), "line 4"),
        ("regime", with(2, "VI"), "unknown regime `VI`"),
        ("period", with(3, "NaN"), "period `NaN`"),
        ("inf", with(4, "inf"), "min_y `inf`"),
    ] {
        let mut cell = cell;
        if name != "dup" {
            // The first cell corrupted in place (its grid point kept).
            let bad = format!("{}\n{cell}\n{}\n", lines[..2].join("\n"), lines[3]);
            cell = bad;
        } else {
            cell = format!("{}\n{cell}\n", lines[..3].join("\n"));
        }
        let f = d.join(format!("bad-{name}.csv"));
        std::fs::write(&f, cell).unwrap();
        merge(&[&t[0], &f, &t[2]], &["bad-", why]);
    }
    merge(
        &[&t[0], Path::new("Cargo.toml"), &t[2]],
        &["Cargo.toml", "not a tile"],
    );

    let whole = d.join("whole.csv");
    assert_eq!(
        run(&[
            "map",
            "--v",
            "0.5:2.5:2",
            "--mu",
            "0.1:0.5:3",
            "--out",
            s(&whole)
        ])
        .0,
        0
    );
    let (code, _, err) = run(&[
        "map",
        "merge",
        s(&t[2]),
        s(&t[0]),
        s(&t[1]),
        "--out",
        s(&out),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&whole).unwrap());
    let _ = std::fs::remove_dir_all(&d);
}

/// A bad output path (a folder, a missing folder, `/proc`) is refused with
/// exit code 2 naming the flag and the path, before any work: no progress
/// line, no file left behind.
#[test]
fn bad_output_paths_are_refused_first() {
    let d = scratch("paths");
    let dir = s(&d);
    let missing = d.join("no/such/x.csv");
    let missing = s(&missing);
    let map = ["map", "--v", "0.2:2.8:200", "--mu", "0.05:0.95:200"];
    for (args, flag, path) in [
        (vec!["--out", dir], "--out", dir),
        (vec!["--out", missing], "--out", missing),
        (vec!["--out", "/proc/x.csv"], "--out", "/proc/x.csv"),
    ] {
        let err = refused(&[&map[..], &args].concat(), &[flag, path]);
        assert!(!err.contains("cells"), "work started: {err}");
    }
    let ok = d.join("ok.csv");
    let err = refused(
        &[&map[..], &["--out", s(&ok), "--png", missing]].concat(),
        &["--png", missing],
    );
    assert!(!err.contains("cells"), "work started: {err}");
    let samples = d.join("samples.csv");
    refused(
        &["simulate", "--out", s(&samples), "--events", dir],
        &["--events", dir],
    );
    assert!(
        !samples.exists(),
        "--out was written although --events is a folder"
    );
    for args in [
        vec!["hopf", "--v", "0.5:3:5", "--out", "/proc/x.csv"],
        vec!["curves", "--png", dir],
        vec![
            "diagram", "--param", "v", "--range", "1:2:3", "--out", missing,
        ],
        vec!["study", "settle", "--png", missing],
        vec!["map", "merge", "Cargo.toml", "--out", dir],
        vec!["figures", "--out", "Cargo.toml"],
        vec!["figures", "--out", "/proc/figs"],
    ] {
        let flag = args.iter().rev().nth(1).copied().unwrap_or_default();
        refused(&args, &[flag]);
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// Flags that would do nothing are refused, naming the flag.
#[test]
fn flags_that_do_nothing_are_refused() {
    for (args, flag) in [
        (&["--scene", "default", "simulate"][..], "--scene"),
        (&["--paused", "classify"], "--paused"),
        (
            &["--exit-after", "1", "hopf", "--v", "1:2:2"],
            "--exit-after",
        ),
    ] {
        refused(args, &[flag]);
    }
    #[cfg(feature = "app")]
    refused(
        &["render", "--fps", "10", "--out", "/dev/null"],
        &["--frames"],
    );
}

/// Every number of `csv`'s column `col` (after the header) printed as a
/// decimal of at most `digits` decimals: no float noise.
fn clean_column(csv: &str, col: usize, digits: usize) -> Vec<String> {
    let values: Vec<String> = csv
        .lines()
        .skip(1)
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').nth(col).unwrap().to_string())
        .collect();
    for v in &values {
        let decimals = v.split_once('.').map_or(0, |(_, f)| f.len());
        assert!(decimals <= digits, "float noise: {v}");
    }
    values
}

/// Swept values print as the decimals they are (0.03, not
/// 0.030000000000000002), in every command that sweeps.
#[test]
fn swept_values_carry_no_float_noise() {
    let (code, out, err) = run(&["hopf", "--v", "0.01:0.05:5"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        clean_column(&out, 0, 2),
        ["0.01", "0.02", "0.03", "0.04", "0.05"]
    );
    let d = scratch("grid");
    let map = d.join("m.csv");
    let args = [
        "map",
        "--v",
        "0.1:0.5:5",
        "--mu",
        "0.0002:0.0506:5",
        "--out",
        s(&map),
    ];
    let (code, _, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&map).unwrap();
    clean_column(&text, 0, 1);
    let mus = clean_column(&text, 1, 4);
    assert!(mus.contains(&"0.0254".to_string()), "{mus:?}");
    let (code, out, err) = run(&[
        "diagram",
        "--param",
        "v",
        "--range",
        "0.1:0.7:7",
        "--transient",
        "1",
        "--points",
        "1",
    ]);
    assert_eq!(code, 0, "{err}");
    clean_column(&out, 0, 1);
    let _ = std::fs::remove_dir_all(&d);
}
