//! `lyapunov --json` writes its times as the grid values they are (0.05,
//! not 0.050000000000000044), as every swept value of the CLI is.

use crate::cli_common::run;

#[test]
fn running_times_are_shortest_round_trip_grid_values() {
    let (code, out, err) = run(&[
        "lyapunov",
        "--json",
        "--v",
        "1",
        "--mu",
        "0.3",
        "--transient",
        "1",
        "--time",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    let running = json["running"].as_array().unwrap();
    assert!(running.len() >= 50, "{}", running.len());
    // Re-orthonormalised every 0.05 s: each t is k * 0.05 to the digit.
    for r in running {
        let t = r["t"].as_f64().unwrap();
        let k = (t / 0.05).round();
        let want: f64 = format!("{}", k * 5.0 / 100.0).parse().unwrap();
        assert_eq!(t, want, "t = {t}");
        assert!(format!("{t}").len() <= 4, "t = {t}");
    }
    assert_eq!(json["time"].as_f64(), Some(3.0));
    // The text itself: no noise digits anywhere in a time.
    for line in out
        .lines()
        .filter(|l| l.contains("\"t\"") || l.contains("\"time\""))
    {
        assert!(line.trim().len() <= 16, "{line}");
    }
}
