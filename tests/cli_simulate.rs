//! The `simulate` command line: outputs, summary and clean failures.

use std::process::Command;

fn stickslip(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_stickslip"))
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
    assert!(events.starts_with("t,kind,x1,dx1,x2,dx2\n"));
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
