//! The `simulate` command line: outputs, summary and clean failures.

use crate::cli_common;

fn stickslip(args: &[&str]) -> std::process::Output {
    cli_common::command()
        .args(args)
        .output()
        .expect("binary runs")
}

/// CSV outputs have the promised columns, and the JSON summary agrees with them.
#[test]
fn writes_samples_events_and_summary() {
    let dir = std::env::temp_dir().join(format!("stickslip-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (out, ev) = (dir.join("s.csv"), dir.join("e.csv"));
    let o = stickslip(&[
        "simulate",
        "--v",
        "1.0",
        "--mu",
        "0.3",
        "--t-end",
        "2",
        "--dt",
        "0.01",
        "--rtol",
        "1e-9",
        "--method",
        "dp5",
        "--out",
        out.to_str().unwrap(),
        "--events",
        ev.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let samples = std::fs::read_to_string(&out).unwrap();
    let mut lines = samples.lines();
    assert_eq!(lines.next(), Some("t,x1,dx1,x2,dx2,mode"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 201);
    assert!(rows
        .iter()
        .all(|r| r.ends_with(",stick") || r.ends_with(",slip+") || r.ends_with(",slip-")));
    let events = std::fs::read_to_string(&ev).unwrap();
    assert!(events.starts_with("t,kind,x1,dx1,x2,dx2,dx1_before,dx2_before\n"));
    // Without impacts the last two columns are empty.
    assert!(events.lines().skip(1).all(|l| l.ends_with(",,")));
    assert_eq!(
        summary["events"].as_u64().unwrap() as usize,
        events.lines().count() - 1
    );
    assert_eq!(summary["method"], "dp5");
    assert!(summary["stats"]["accepted_steps"].as_u64().unwrap() > 0);
    std::fs::remove_dir_all(&dir).ok();
}

/// Bad flags and values exit with code 2 and a message, never a panic.
#[test]
fn bad_input_exits_with_code_2() {
    for args in [
        vec!["simulate", "--v", "-1"],
        vec!["simulate", "--mu", "nan"],
        vec!["simulate", "--m1", "0"],
        vec!["simulate", "--x0", "1,2,3"],
        vec!["simulate", "--rtol", "2"],
        vec!["simulate", "--method", "rk4"],
        vec!["simulate", "--dt", "0"],
        vec!["simulate", "--beta", "-0.3"],
        vec!["simulate", "--bogus"],
        vec!["simulate", "--impact-gap", "-1e-3"],
        vec!["simulate", "--impact-gap", "1e-3", "--restitution", "1.5"],
        vec!["simulate", "--impact-gap", "nan"],
        vec!["simulate", "--impact-gap", "1e-3", "--no-striker"],
        vec!["simulate", "--impact-gap", "1e-3", "--x0", "0,0,0.01,0"],
    ] {
        let o = stickslip(&args);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !err.contains("panicked") && !err.is_empty(),
            "{args:?}: {err}"
        );
    }
}

/// With impacts on, the events CSV carries the velocities before each
/// impact and the JSON summary's impact figures agree with those rows.
#[test]
fn impact_events_and_summary() {
    let dir = std::env::temp_dir().join(format!("stickslip-cli-imp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ev = dir.join("e.csv");
    let o = stickslip(&[
        "simulate",
        "--t-end",
        "5",
        "--impact-gap",
        "1.5e-3",
        "--restitution",
        "0.5",
        "--events",
        ev.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let imp = &summary["impacts"];
    let text = std::fs::read_to_string(&ev).unwrap();
    let mut n = 0;
    let mut max_w: f64 = 0.0;
    let mut sum_w = 0.0;
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 8, "{line}");
        if f[1] == "impact" {
            let (u1, u2): (f64, f64) = (f[6].parse().unwrap(), f[7].parse().unwrap());
            n += 1;
            max_w = max_w.max(u2 - u1);
            sum_w += u2 - u1;
        } else {
            assert_eq!((f[6], f[7]), ("", ""), "{line}");
        }
    }
    assert!(n > 0);
    assert_eq!(imp["count"].as_u64().unwrap(), n);
    assert!((imp["per_second"].as_f64().unwrap() - n as f64 / 5.0).abs() < 1e-12);
    assert!((imp["max_velocity"].as_f64().unwrap() - max_w).abs() < 1e-12);
    assert!((imp["mean_velocity"].as_f64().unwrap() - sum_w / n as f64).abs() < 1e-12);
    let (d, p) = (
        imp["dissipated_power"].as_f64().unwrap(),
        imp["delivered_power"].as_f64().unwrap(),
    );
    // r = 0.5: each impact dissipates (1 - r^2) of its blow's energy.
    assert!(p > 0.0 && (d - 0.75 * p).abs() < 1e-9 * p, "{d} {p}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The gap study prints one CSV row per gap (the grazing gap on stderr);
/// bad gaps and restitutions exit with code 2.
#[test]
fn impact_gap_study() {
    let o = stickslip(&["study", "impact", "--gap", "0.03:0.07:3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = text.lines().collect();
    // stdout is plain CSV (issue 18); the grazing gap is on stderr.
    assert!(lines[0].starts_with("gap,regime,"), "{text}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("grazing gap"));
    assert_eq!(lines.len(), 4, "{text}");
    assert!(lines[3].contains("no impacts"), "{text}");
    for args in [
        vec!["study", "impact", "--gap", "-0.01:0.01:3"],
        vec!["study", "impact", "--gap", "0.01:0.02:0"],
        vec![
            "study",
            "impact",
            "--gap",
            "0.01:0.02:3",
            "--restitution",
            "-1",
        ],
        vec!["study", "impact", "--gap", "0.01:0.02:100000"],
        vec!["study", "impact"],
    ] {
        let o = stickslip(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
    }
}
