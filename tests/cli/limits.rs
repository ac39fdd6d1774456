//! The command line at its edges: a grid too large for memory is refused
//! before anything is allocated, and figures that do not exist print as
//! "none" with their unit elsewhere.

use std::time::{Duration, Instant};

use crate::cli_common::run;

/// `map --v 0:3:100000 --mu 0:1:100000` (10^10 cells) used to abort on
/// allocation (exit 134); it is refused with exit code 2 and a hint at once.
#[test]
fn huge_map_is_refused_up_front() {
    let start = Instant::now();
    let (code, _, err) = run(&[
        "map",
        "--v",
        "0:3:100000",
        "--mu",
        "0:1:100000",
        "--out",
        "/dev/null",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("10000000000 cells"), "{err}");
    assert!(err.contains("--tile"), "{err}");
    assert!(start.elapsed() < Duration::from_secs(10));
    // One run holds at most 1024 x 1024 cells: one row and column more is
    // refused.
    let (code, _, err) = run(&[
        "map",
        "--v",
        "0:3:1025",
        "--mu",
        "0:1:1024",
        "--out",
        "/dev/null",
        "--tile",
        "1/1",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("1049600 cells"), "{err}");
}

/// At an equilibrium (point I) there is no period: `classify` says "none",
/// not `period  s`, and gives min y with its unit.
#[test]
fn classify_prints_none_for_a_missing_period() {
    let (code, out, err) = run(&["classify", "--v", "2.45", "--mu", "0.2"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("period none,"), "{out}");
    assert!(!out.contains("period  s"), "{out}");
    assert!(out.contains("m/s"), "{out}");
}
