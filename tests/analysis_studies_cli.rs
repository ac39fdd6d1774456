//! `stickslip study ...` and `stickslip figures`: outputs and bad input.

mod cli_common;
use cli_common::run;

/// Bad flags and values: a message and exit code 2, never a panic.
#[test]
fn bad_input_exits_with_2() {
    for (args, says) in [
        (
            &["study", "settle", "--gamma", "1:2:0"][..],
            "number of points",
        ),
        (&["study", "settle", "--gamma", "-1"], "gamma"),
        (&["study", "modes", "--gamma", "0:1:3"], "gamma"),
        (&["study", "lobes", "--gamma", "nan"], "finite"),
        (
            &["study", "settle", "--v", "1:2:3", "--gamma", "1:2:3"],
            "at most 1",
        ),
        (&["study", "settle", "--fraction", "1.5"], "fraction"),
        (&["study", "spectrum", "--dt", "0"], "dt"),
        (&["study", "modulation", "--window", "-3"], "window"),
        (&["study", "lobes", "--threshold", "2"], "threshold"),
        (
            &["study", "modes", "--beta", "0.3", "--m2", "40"],
            "cannot be used",
        ),
        (&["figures", "--out", "/tmp", "--only", "2"], "no figure 2"),
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A self-excited point whose time limit is too short to settle: the CSV
/// row says why and the exit code is 2; a stable point says so and exits 0.
#[test]
fn settle_reports_missing_numbers() {
    let (code, out, err) = run(&[
        "study", "settle", "--v", "1.5", "--mu", "0.3", "--t-max", "2", "--hold", "1",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("no steady amplitude within 2 s"), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("v,mu,beta,gamma,settling_time,growth_rate,predicted_time,steady_amplitude,note")
    );
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(row[4], "", "{row:?}");
    assert!(row[5].parse::<f64>().unwrap() > 0.0, "{row:?}");
    let (code, out, err) = run(&["study", "settle", "--v", "2.6", "--mu", "0.2", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["settling_time"].is_null());
    assert!(v["growth_rate"].as_f64().unwrap() < 0.0);
    assert!(v["note"].as_str().unwrap().contains("stable"));
}

/// The modes study's JSON has the fields the issue names; a sweep is an array.
#[test]
fn modes_json_fields() {
    let (code, out, err) = run(&[
        "study",
        "modes",
        "--v",
        "0.4",
        "--mu",
        "0.6",
        "--beta",
        "0.3",
        "--gamma",
        "1.0:1.2:2",
        "--transient",
        "10",
        "--window",
        "4",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for r in rows {
        assert!(r["phase_lag_deg"].is_number(), "{r}");
        assert!(r["amplitude_ratio"].as_f64().unwrap() > 0.0, "{r}");
        let mode = r["mode"].as_str().unwrap();
        assert!(["in-phase", "anti-phase", "mixed"].contains(&mode), "{r}");
        assert_eq!(r["linear_modes"].as_array().unwrap().len(), 2);
    }
}
