#![cfg(feature = "app")]
//! proptest over command-line values at their edges (NaN, inf, 1e308, 0,
//! negative, empty, garbage, huge grids and times, unknown flags) for the
//! main subcommands: every case ends within its budget with exit code 0
//! (a result), 1 (a run that failed, with a message) or 2 (refused input,
//! with a message); never a panic (101), an abort (134), a signal or a hang.

use crate::cli_common;
use std::path::PathBuf;
use std::process::Stdio;
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestRunner};

/// Wall-clock budget of one case (a refused value takes milliseconds; the
/// slowest accepted cases, a small classification or a render, a few seconds).
const BUDGET: Duration = Duration::from_secs(30);

/// Number-like edge values.
const NUMBERS: &[&str] = &[
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "0",
    "-0",
    "-1",
    "",
    "abc",
    "0x10",
    "99999999999999999999",
    "1e5",
    "0.5",
    "2",
];

/// Range-like edge values (A:B:N) for grids and sweeps.
const RANGES: &[&str] = &[
    "0:3:100000",
    "0:1:0",
    "1:1:1",
    "nan:1:3",
    "0:inf:3",
    "1e308:1e308:2",
    "-1:1:2",
    "0:1:-1",
    "0:1:99999999999999999999",
    "",
    "abc",
    "0.5:1:2",
    "1:0.5:2",
    "0.5",
    "::",
];

/// A subcommand, its fixed arguments, and the flags fuzzed with numbers
/// and with ranges.
struct Sub {
    args: &'static [&'static str],
    numbers: &'static [&'static str],
    ranges: &'static [&'static str],
}

const SUBS: &[Sub] = &[
    Sub {
        args: &["simulate", "--json"],
        numbers: &[
            "--v",
            "--mu",
            "--t-end",
            "--dt",
            "--rtol",
            "--atol",
            "--beta",
            "--gamma",
            "--c1",
            "--vcr",
            "--impact-gap",
            "--restitution",
        ],
        ranges: &[],
    },
    Sub {
        args: &["classify", "--json"],
        numbers: &[
            "--v", "--mu", "--beta", "--gamma", "--m1", "--k1", "--c2", "--vcr", "--g",
        ],
        ranges: &[],
    },
    Sub {
        args: &["orbit"],
        numbers: &["--v", "--mu", "--beta", "--gamma"],
        ranges: &[],
    },
    Sub {
        args: &["map", "--out", "@/map.csv"],
        numbers: &["--beta", "--gamma"],
        ranges: &["--v", "--mu"],
    },
    Sub {
        args: &["hopf"],
        numbers: &["--beta", "--gamma"],
        ranges: &["--v"],
    },
    Sub {
        args: &["curves", "--out", "@/curves.csv"],
        numbers: &["--beta", "--gamma"],
        ranges: &[],
    },
    Sub {
        args: &["render", "--size", "64x64", "--out", "@/r.png"],
        numbers: &["--t", "--frames", "--fps"],
        ranges: &["--size"],
    },
    Sub {
        args: &["study", "settle"],
        numbers: &[
            "--perturbation",
            "--fraction",
            "--t-max",
            "--hold",
            "--v",
            "--mu",
        ],
        ranges: &["--gamma", "--beta"],
    },
    Sub {
        args: &["study", "spectrum"],
        numbers: &["--peaks", "--steps", "--span", "--v", "--mu"],
        ranges: &["--gamma"],
    },
];

/// One case: a subcommand and up to two (flag, value) pairs, perhaps an
/// unknown flag.
#[derive(Debug, Clone)]
struct Case {
    sub: usize,
    pairs: Vec<(String, String)>,
}

fn case() -> impl Strategy<Value = Case> {
    (0..SUBS.len()).prop_flat_map(|sub| {
        let s = &SUBS[sub];
        let mut flags: Vec<(&'static str, bool)> = s.numbers.iter().map(|f| (*f, false)).collect();
        flags.extend(s.ranges.iter().map(|f| (*f, true)));
        flags.push(("--no-such-flag", false));
        let pair = (
            proptest::sample::select(flags),
            0..NUMBERS.len().max(RANGES.len()),
        )
            .prop_map(|((flag, range), k)| {
                let value = if range {
                    RANGES[k % RANGES.len()]
                } else {
                    NUMBERS[k % NUMBERS.len()]
                };
                (flag.to_string(), value.to_string())
            });
        proptest::collection::vec(pair, 1..=2).prop_map(move |mut pairs| {
            pairs.dedup_by(|a, b| a.0 == b.0);
            Case { sub, pairs }
        })
    })
}

/// A folder of the test's own (`tag`): the tests run in parallel and each
/// removes its folder at the end.
fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-cli-fuzz-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the case with its budget: (exit code, stderr); a hang is killed and fails.
fn run(c: &Case, dir: &std::path::Path) -> (Option<i32>, String) {
    let sub = &SUBS[c.sub];
    let fix = |a: &str| a.replace('@', &dir.display().to_string());
    let mut args: Vec<String> = sub.args.iter().map(|a| fix(a)).collect();
    // Required grid flags get a small default unless the case sets them.
    for (flag, default) in [("--v", "0.5:1:2"), ("--mu", "0.3:0.4:2")] {
        let needed = matches!(sub.args[0], "map") || (sub.args[0] == "hopf" && flag == "--v");
        if needed && !c.pairs.iter().any(|(f, _)| f == flag) {
            args.extend([flag.to_string(), default.to_string()]);
        }
    }
    for (f, v) in &c.pairs {
        args.push(f.clone());
        args.push(v.clone());
    }
    // One file per run: cases of parallel tests must not share one.
    static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let err_path = dir.join(format!("stderr-{}-{n}", c.sub));
    let mut child = cli_common::command()
        .args(&args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let err = std::fs::read_to_string(&err_path).unwrap_or_default();
            return (status.code(), err);
        }
        if start.elapsed() > BUDGET {
            let _ = child.kill();
            let _ = child.wait();
            panic!("stickslip {args:?} ran past {BUDGET:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// 64 cases from a fixed seed (the same cases in CI every time); every
/// kind of outcome must occur, so the values reach past the parsers.
#[test]
fn edge_values_end_cleanly() {
    let config = ProptestConfig {
        cases: 64,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(0x5717_c5e1),
        ..ProptestConfig::default()
    };
    let dir = scratch("edges");
    let seen = std::cell::RefCell::new([0usize; 3]);
    let mut runner = TestRunner::new(config);
    let result = runner.run(&case(), |c| {
        let (code, err) = run(&c, &dir);
        prop_assert!(
            matches!(code, Some(0..=2)),
            "{c:?}: exit {code:?} (101 panic, 134 abort, None signal)\n{err}"
        );
        if code != Some(0) {
            prop_assert!(
                err.contains("error"),
                "{c:?}: exit {code:?} without a message"
            );
        }
        prop_assert!(!err.contains("panicked"), "{c:?}: {err}");
        if let Some(k) = code {
            seen.borrow_mut()[k as usize] += 1;
        }
        Ok(())
    });
    std::fs::remove_dir_all(&dir).ok();
    if let Err(e) = result {
        panic!("{e}");
    }
    let [ok, failed, refused] = *seen.borrow();
    eprintln!("exit 0: {ok}, exit 1: {failed}, exit 2: {refused}");
    assert!(
        ok >= 3 && refused >= 3,
        "0: {ok}, 1: {failed}, 2: {refused}"
    );
}

/// Found by this fuzzing: valid but extreme parameters made the explicit
/// integrators crawl (a damping rate c2/m2 of 1e306 /s, or a friction law as
/// steep as 1/vcr = 1e300 s/m), running far past their budget. The model's
/// validation now bounds the fastest rate (`Params::fastest_rate`), so each
/// is refused at once with exit code 2 and the reason.
#[test]
fn extreme_rates_end_within_budget() {
    let dir = scratch("extreme");
    for (sub, flag, value) in [
        (1, "--c2", "1e308"),
        (1, "--vcr", "1e-300"),
        (0, "--vcr", "1e-300"),
    ] {
        let c = Case {
            sub,
            pairs: vec![(flag.into(), value.into())],
        };
        let (code, err) = run(&c, &dir);
        assert_eq!(code, Some(2), "{c:?}: {err}");
        assert!(err.contains("too stiff"), "{c:?}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
