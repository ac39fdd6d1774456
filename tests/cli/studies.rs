//! `stickslip study ...` and `stickslip figures`: outputs and bad input.

use crate::cli_common::run;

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
        (
            &["study", "spectrum", "--span", "0"],
            "--span must be positive",
        ),
        (
            &["study", "lobes", "--symmetry-tol", "inf"],
            "--symmetry-tol",
        ),
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // Refused before the sweep is computed (a 1e6 s window would take
    // minutes per point).
    for (study, swept) in [("spectrum", "--gamma"), ("modulation", "--v")] {
        let args = [
            "study",
            study,
            swept,
            "1:2:3",
            "--window",
            "1e6",
            "--png",
            "/tmp/x.png",
        ];
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains("--png draws a single parameter point"),
            "{err}"
        );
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
        // The scenes' stick-slip point: at mu 0.6 gamma 1.2 decays to the
        // equilibrium, which the study now refuses (tests/cli_exit_codes.rs).
        "1.0",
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

/// `spectrum --continue gamma` honours --out (the branch as CSV) and --png
/// (a non-empty PNG), and reports the doubling on stderr; --json prints
/// the scan with its period-doubling intervals.
#[test]
fn spectrum_continue_writes_out_and_png() {
    let dir = std::env::temp_dir().join(format!("stickslip-cont-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, png) = (dir.join("branch.csv"), dir.join("branch.png"));
    let base = [
        "study",
        "spectrum",
        "--v",
        "0.45",
        "--mu",
        "0.95",
        "--beta",
        "0.4",
        "--gamma",
        "1.2",
        "--continue",
        "gamma",
        "--down",
        "--steps",
        "3",
    ];
    let mut args = base.to_vec();
    args.extend([
        "--out",
        csv.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
    ]);
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("passes through -1"), "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("lambda,period,most_negative_multiplier,largest_modulus,segments,crossed")
    );
    assert_eq!(lines.clone().count(), 3, "{text}");
    assert!(lines.any(|l| l.ends_with(",period-doubling")), "{text}");
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    let mut args = base.to_vec();
    args.push("--json");
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["param"], "Gamma");
    assert!(!v["period_doublings"].as_array().unwrap().is_empty(), "{v}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `figures --only 3` and `curves --png` draw Fig. 3 with the same
/// function from the same curves: the files are byte for byte the same.
#[test]
fn figures_fig3_is_curves_png() {
    let dir = std::env::temp_dir().join(format!("stickslip-fig3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let curves = dir.join("curves.png");
    let (code, _, err) = run(&["figures", "--out", dir.to_str().unwrap(), "--only", "3"]);
    assert_eq!(code, 0, "{err}");
    let csv = dir.join("curves.csv");
    let (code, _, err) = run(&[
        "curves",
        "--png",
        curves.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let a = std::fs::read(dir.join("fig3.png")).unwrap();
    let b = std::fs::read(&curves).unwrap();
    assert!(a.len() > 10_000);
    assert!(
        a == b,
        "fig3.png ({} bytes) differs from curves --png ({} bytes)",
        a.len(),
        b.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A settle sweep through v = 0 (no slipping equilibrium for a belt at
/// rest): that point is a row with its note, the others are answered, and
/// the sweep exits 0.
#[test]
fn settle_sweep_keeps_the_points_that_answer() {
    let (code, out, err) = run(&["study", "settle", "--v", "0:1:3"]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(rows.len(), 3, "{out}");
    assert!(rows[0].contains("belt at rest"), "{}", rows[0]);
    for r in &rows[1..] {
        let f: Vec<&str> = r.split(',').collect();
        assert!(f[5].parse::<f64>().is_ok(), "{r}");
    }
}

/// `--steps` and `--down` set the continuation: without `--continue` they
/// are refused, named; `--continue` does not take the impacts.
#[test]
fn continuation_flags_need_continue() {
    for (args, says) in [
        (
            &["study", "spectrum", "--steps", "5"][..],
            "--steps sets the continuation and needs --continue",
        ),
        (&["study", "spectrum", "--down"], "--down sets"),
        (
            &["study", "spectrum", "--steps", "5", "--down"],
            "--steps and --down set",
        ),
        (
            &[
                "study",
                "spectrum",
                "--continue",
                "mu",
                "--impact-gap",
                "0.03",
            ],
            "--impact-gap",
        ),
        (
            &["study", "spectrum", "--continue", "mu", "--steps", "0"],
            "--steps must lie in 1..=2000",
        ),
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.is_empty(), "{out}");
    }
}

/// `--continue gamma --steps 200` from the default point: the branch up to
/// where it ended is the CSV (exit 0), and stderr names the parameter as
/// the user writes it and says where and why the branch ended. At v 2.5,
/// mu 0.2 there is no cycle: it says the attractor is the stable
/// equilibrium, at which point, and prints no branch.
#[test]
fn continuation_says_where_it_ended() {
    let (code, out, err) = run(&["study", "spectrum", "--continue", "gamma", "--steps", "200"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("continuing the cycle in gamma (--continue gamma, 200 steps)"),
        "{err}"
    );
    assert!(!err.contains("Gamma"), "{err}");
    assert!(
        err.contains("the branch ended after ") && err.contains(" of 200 points, at gamma = "),
        "{err}"
    );
    let rows = out.lines().count() - 1;
    assert!(rows > 1 && rows < 200, "{out}");
    let (code, out, err) = run(&[
        "study",
        "spectrum",
        "--v",
        "2.5",
        "--mu",
        "0.2",
        "--continue",
        "mu",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--continue mu at v = 2.5, mu = 0.2") && err.contains("stable equilibrium"),
        "{err}"
    );
    assert!(out.is_empty(), "{out}");
}

/// The studies take the impact flags of `classify`. At the impact-regime
/// point the spectrum study's period is classify's impact-1 period within
/// 1e-5 s (tests/analysis_studies_effects.rs says why), with one impact
/// per period; settle, modes, lobes and modulation answer with them too.
#[test]
fn studies_take_the_impact_flags() {
    let imp = [
        "--v",
        "1",
        "--mu",
        "0.3",
        "--impact-gap",
        "0.03",
        "--restitution",
        "0.5",
    ];
    let json = |args: &[&str]| -> serde_json::Value {
        let (code, out, err) = run(&[args, &imp[..], &["--json"]].concat());
        assert_eq!(code, 0, "{args:?}: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let c = json(&["classify"]);
    assert_eq!(c["regime"], "impact-1", "{c}");
    let s = json(&["study", "spectrum"]);
    assert_eq!(s["period"], "period-1", "{s}");
    assert_eq!(s["impacts_per_period"], 1, "{s}");
    let (ts, tc) = (
        s["period_s"].as_f64().unwrap(),
        c["period"].as_f64().unwrap(),
    );
    assert!((ts - tc).abs() < 1e-5, "{ts} vs {tc}");
    for study in ["settle", "modes", "lobes", "modulation"] {
        let r = json(&["study", study]);
        assert_eq!(r["v"], 1.0, "{study}: {r}");
    }
    let l = json(&["study", "lobes"]);
    assert_eq!(l["period"], "period-1", "{l}");
}

/// Where the motion is periodic, the impact rate is impacts per period over
/// the period (not the count over the window, which holds a whole number
/// of impacts but not of periods): at v 1.5, mu 0.4, gap 30 mm the rate
/// times the period is the one impact per period to rounding, and the rate
/// is 1 / (classify's shot period) to the 1e-5 s the two periods agree to.
#[test]
fn impact_rate_is_impacts_per_period_over_the_period() {
    let at = [
        "--v",
        "1.5",
        "--mu",
        "0.4",
        "--impact-gap",
        "0.03",
        "--json",
    ];
    let json = |cmd: &[&str]| -> serde_json::Value {
        let (code, out, err) = run(&[cmd, &at[..]].concat());
        assert_eq!(code, 0, "{cmd:?}: {err}");
        serde_json::from_str(&out).unwrap()
    };
    let s = json(&["study", "spectrum"]);
    let (rate, period, k) = (
        s["impacts_per_second"].as_f64().unwrap(),
        s["period_s"].as_f64().unwrap(),
        s["impacts_per_period"].as_f64().unwrap(),
    );
    assert_eq!(k, 1.0, "{s}");
    assert!(
        (rate * period - k).abs() < 1e-12,
        "{rate} /s x {period} s vs {k}: {s}"
    );
    let c = json(&["classify"]);
    let shot = c["period"].as_f64().unwrap();
    assert!(
        (rate - 1.0 / shot).abs() < 1e-5 / shot.powi(2),
        "{rate} vs 1/{shot}"
    );
}

/// `study modulation` at v 0.5, mu 0.5, beta 0.3, gamma 6 (a 3.47 Hz
/// carrier): a window shorter than 10 carrier periods is refused naming
/// --window, before the run where even the fastest mode does not fit
/// (0.1 s) and after it otherwise (0.5 s and 1 s, which read a 6.15 Hz
/// and a 3.25 Hz carrier, or depths of 4-5 % at a modulation frequency
/// above the carrier); a --span beyond the window is refused naming
/// --span; the default 20 s window reads the carrier and no modulation.
#[test]
fn modulation_refuses_windows_too_short_for_the_carrier() {
    let at = [
        "study",
        "modulation",
        "--v",
        "0.5",
        "--mu",
        "0.5",
        "--beta",
        "0.3",
        "--gamma",
        "6",
        "--json",
    ];
    for (extra, flag) in [
        (&["--window", "0.1"][..], "--window"),
        (&["--window", "0.5"], "--window"),
        (&["--window", "1"], "--window"),
        (&["--span", "1e308"], "--span"),
        (&["--window", "5", "--span", "6"], "--span"),
    ] {
        let (code, out, err) = run(&[&at[..], extra].concat());
        assert_eq!(code, 2, "{extra:?}: {out} {err}");
        assert!(err.contains(flag), "{extra:?}: {err}");
    }
    let (code, out, err) = run(&at);
    assert_eq!(code, 0, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    let carrier = r["carrier_hz"].as_f64().unwrap();
    assert!((carrier - 3.47).abs() < 0.01, "{r}");
    assert!(r["mod_freq_hz"].is_null(), "{r}");
}
