//! Tiles of the attractor analyses merge into the single run byte for
//! byte: `diagram --tile` (concatenated), `map --lyapunov --tile` (`map
//! merge`); `basins --tile` is in analysis_basins_cli.

use crate::cli_common::run;

const IMPACTS: [&str; 4] = ["--impact-gap", "0.03", "--restitution", "0.5"];

fn temp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("stickslip-att-tiles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_str().unwrap().to_string()
}

/// The diagram's tiles, concatenated in order, are the whole CSV.
#[test]
fn diagram_tiles_concatenate_into_the_whole_run() {
    let base = [
        "diagram",
        "--v",
        "1.5",
        "--param",
        "mu",
        "--range",
        "0.5:0.55:3",
        "--points",
        "6",
        "--transient",
        "30",
    ];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend(IMPACTS);
        a.extend(extra);
        let (code, out, err) = run(&a);
        assert_eq!(code, 0, "{err}");
        out
    };
    let whole = with(&[]);
    assert_eq!(whole.lines().count(), 1 + 3 * 6);
    let joined: String = (1..=2)
        .map(|i| with(&["--tile", &format!("{i}/2")]))
        .collect();
    assert_eq!(joined, whole);
}

/// `map --lyapunov` adds lambda1 per cell; along v = 1.5 the 9-impact
/// orbit at mu 0.50 has lambda1 = 0 (the flow direction; 0.05 /s covers a
/// 60 s count's spread), and the tiles merge into the whole map's bytes.
#[test]
fn lyapunov_map_tiles_merge_byte_for_byte() {
    let base = [
        "map",
        "--v",
        "1.5:1.5:1",
        "--mu",
        "0.5:0.55:2",
        "--lyapunov",
    ];
    let map = |extra: &[&str], out: &str| {
        let mut a = base.to_vec();
        a.extend(IMPACTS);
        a.extend(extra);
        a.extend(["--out", out]);
        let (code, _, err) = run(&a);
        assert_eq!(code, 0, "{err}");
    };
    let whole = temp("whole.csv");
    map(&[], &whole);
    let text = std::fs::read_to_string(&whole).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.ends_with(",consistent,lambda1"), "{header}");
    let first: Vec<&str> = lines.next().unwrap().split(',').collect();
    let l1: f64 = first[first.len() - 1].parse().unwrap();
    assert!(l1.abs() < 0.05, "lambda1 at mu 0.5: {l1}");
    let (t1, t2) = (temp("t1.csv"), temp("t2.csv"));
    map(&["--tile", "1/2"], &t1);
    map(&["--tile", "2/2"], &t2);
    let merged = temp("merged.csv");
    let (code, _, err) = run(&["map", "merge", &t2, &t1, "--out", &merged]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&merged).unwrap(), text.as_bytes());
}
