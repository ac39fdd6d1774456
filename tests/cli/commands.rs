//! The analysis subcommands: outputs scripts rely on, and bad input -> exit code 2.

use crate::cli_common::run;

/// Bad flags and values give a message and exit code 2, never a panic.
#[test]
fn bad_input_exits_with_2() {
    for args in [
        &["classify", "--v", "nan", "--mu", "0.3"][..],
        &["equilibrium", "--v", "1", "--mu", "-1"],
        &["hopf", "--v", "1:2"],
        &[
            "map",
            "--v",
            "0.1:1:2",
            "--mu",
            "0.1:1:2",
            "--out",
            "/dev/null",
            "--tile",
            "3/2",
        ],
        &["orbit", "--v", "1", "--m1", "0"],
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// `classify --json` and `equilibrium --json` report the documented fields.
#[test]
fn json_outputs_have_the_fields() {
    let (code, out, _) = run(&["classify", "--v", "1.2", "--mu", "0.5", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["regime"], "IV");
    for k in [
        "period",
        "min_y",
        "stick_fraction",
        "multipliers",
        "segments",
    ] {
        assert!(v.get(k).is_some(), "{k}");
    }
    let (code, out, _) = run(&["equilibrium", "--v", "2.45", "--mu", "0.2", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stable"], true);
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 4);
}

/// `hopf` and `map` write the documented CSV columns; map tiles merge into the full map.
#[test]
fn csv_columns_and_tiles() {
    let dir = std::env::temp_dir().join(format!("stickslip-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hopf = dir.join("h.csv");
    let (code, _, _) = run(&["hopf", "--v", "0.5:3:6", "--out", hopf.to_str().unwrap()]);
    assert_eq!(code, 0);
    let text = std::fs::read_to_string(&hopf).unwrap();
    assert!(text.starts_with("v,mu_h,freq_hz,criticality\n"));
    assert!(text.contains("supercritical") && text.contains(",none"));
    let full = dir.join("full.csv");
    let args = |out: &str, tile: Option<&str>| {
        let mut a = vec!["map", "--v", "0.5:2.5:3", "--mu", "0.1:0.6:4", "--out"];
        a.push(Box::leak(out.to_string().into_boxed_str()));
        if let Some(t) = tile {
            a.extend(["--tile", Box::leak(t.to_string().into_boxed_str())]);
        }
        a
    };
    assert_eq!(run(&args(full.to_str().unwrap(), None)).0, 0);
    let mut tiles = vec!["map".to_string(), "merge".to_string()];
    for i in 1..=2 {
        let f = dir.join(format!("t{i}.csv"));
        assert_eq!(
            run(&args(f.to_str().unwrap(), Some(&format!("{i}/2")))).0,
            0
        );
        // A tile names itself and its map on its first line, then is a CSV.
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(text.starts_with(&format!("# stickslip map --tile {i}/2 {{")));
        tiles.push(f.to_str().unwrap().to_string());
    }
    let merged = dir.join("merged.csv");
    tiles.extend(["--out".to_string(), merged.to_str().unwrap().to_string()]);
    let tiles: Vec<&str> = tiles.iter().map(String::as_str).collect();
    assert_eq!(run(&tiles).0, 0);
    let whole = std::fs::read_to_string(&full).unwrap();
    assert!(whole.starts_with("v,mu,regime,period,min_y,stick_fraction,detail,impacts_per_period,max_multiplier,residual,settle_time,evidence_lambda1,evidence_lambda1_spread,evidence_lambda2,evidence_window,consistent\n"));
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), whole);
    let _ = std::fs::remove_dir_all(&dir);
}
