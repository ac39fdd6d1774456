//! The fuzz of issue 18 as a property test: hostile-but-fair command
//! lines over every subcommand, each value known to be valid or bad.
//! Unlike tests/app_cli_fuzz.rs (any exit 0, 1 or 2 without a panic), it
//! checks the answer: a command line with a bad value must be refused
//! with exit code 2 and a message; one of valid values (small workloads,
//! the hard-but-valid edges included) must answer with exit code 0, some
//! output, and no NaN or inf in it. No case may panic or outlive its
//! budget.

use crate::cli_common;
use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestRunner};

/// Wall-clock budget of one case: every workload here takes well under a
/// second on a quiet machine; the margin is for a loaded CI runner.
const BUDGET: Duration = Duration::from_secs(20);

/// Values of one kind of flag: those the command must take and those it
/// must refuse (exit code 2).
struct Kind {
    valid: &'static [&'static str],
    bad: &'static [&'static str],
}

/// Belt speed: 0 (belt at rest) and -0 are valid edges.
const V: Kind = Kind {
    valid: &["0", "-0", "0.5", "2.5", "1e-6"],
    bad: &["nan", "inf", "-inf", "1e308", "abc", ""],
};
const MU: Kind = Kind {
    valid: &["0", "0.3", "0.9"],
    bad: &["nan", "inf", "1e308", "-1", "abc"],
};
/// Positive ratios and physical constants (beta, gamma, m1, k1).
const POSITIVE: Kind = Kind {
    valid: &["0.3", "1", "1.5"],
    bad: &["0", "-1", "-0", "nan", "inf", "abc", "1e308"],
};
/// A sweep A:B:N (both directions, one point).
const RANGE: Kind = Kind {
    valid: &["0.5:2.5:3", "2.5:0.5:2", "1:1:1", "0.01:0.05:5"],
    bad: &[
        "1:2:0",
        "0:1:100000000",
        "nan:1:3",
        "0:inf:3",
        "1:2",
        "a:b:c",
        "1e308:-1e308:3",
    ],
};
const T_END: Kind = Kind {
    valid: &["0", "0.05", "0.3"],
    bad: &["-1", "nan", "inf", "1e308", "abc"],
};
const X0: Kind = Kind {
    valid: &["0,0,0,0", "0.01,0,0,0", "-0.02,0.1,0,0"],
    bad: &["nan,0,0,0", "1,2,3", "inf,0,0,0", "a,b,c,d"],
};
/// A box A:B of one parameter (optimize's --within).
const BOUNDS: Kind = Kind {
    valid: &["0.04:0.06", "0.05:0.052"],
    bad: &[
        "0.06:0.04",
        "0.05:0.05",
        "-1:0.05",
        "nan:0.05",
        "0.05",
        "0.04:0.06,0.5:1",
    ],
};
/// An output file (`@` is the case's scratch folder).
const FILE: Kind = Kind {
    valid: &["@/out.csv"],
    bad: &["/proc/x.csv", "@", "@/no/such/x.csv", ""],
};

/// A subcommand: fixed arguments and the fuzzed flags (kind, default
/// value when the case leaves it out: None leaves it out).
struct Sub {
    args: &'static [&'static str],
    flags: &'static [(&'static str, &'static Kind, Option<&'static str>)],
    /// Non-finite text the command documents (lyapunov's `"-inf"`: a
    /// stick phase collapses a direction), not counted as NaN or inf.
    documented: &'static [&'static str],
}

const SUBS: &[Sub] = &[
    Sub {
        args: &["simulate", "--json"],
        flags: &[
            ("--v", &V, None),
            ("--mu", &MU, None),
            ("--beta", &POSITIVE, None),
            ("--t-end", &T_END, Some("0.2")),
            ("--x0", &X0, None),
            ("--out", &FILE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["equilibrium", "--json"],
        flags: &[
            ("--v", &V, None),
            ("--mu", &MU, None),
            ("--gamma", &POSITIVE, None),
            ("--m1", &POSITIVE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["classify", "--json"],
        flags: &[
            ("--v", &V, None),
            ("--mu", &MU, None),
            ("--beta", &POSITIVE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["orbit", "--json"],
        flags: &[("--v", &V, None), ("--mu", &MU, None)],
        documented: &[],
    },
    Sub {
        args: &["hopf"],
        flags: &[
            ("--v", &RANGE, Some("0.5:2.5:3")),
            ("--gamma", &POSITIVE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["map"],
        flags: &[
            ("--v", &RANGE, Some("0.5:2.5:2")),
            ("--mu", &RANGE, Some("0.2:0.4:2")),
            ("--out", &FILE, Some("@/out.csv")),
            ("--beta", &POSITIVE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["curves"],
        flags: &[
            ("--out", &FILE, Some("@/out.csv")),
            ("--beta", &POSITIVE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &[
            "diagram",
            "--param",
            "v",
            "--transient",
            "1",
            "--points",
            "3",
        ],
        flags: &[
            ("--range", &RANGE, Some("1:2:2")),
            ("--mu", &MU, None),
            ("--out", &FILE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["lyapunov", "--json", "--transient", "1", "--time", "2"],
        flags: &[("--v", &V, None), ("--mu", &MU, None)],
        documented: &["\"-inf\""],
    },
    Sub {
        args: &[
            "optimize", "--vary", "gap", "--scan", "3", "--tol", "0.01", "--starts", "0",
        ],
        flags: &[
            ("--within", &BOUNDS, Some("0.04:0.06")),
            ("--v", &V, None),
            ("--mu", &MU, None),
        ],
        documented: &[],
    },
    Sub {
        args: &[
            "design",
            "--x",
            "gap",
            "0.04:0.06:2",
            "--y",
            "gamma",
            "0.7:0.8:2",
            "--transient",
            "5",
        ],
        flags: &[
            ("--v", &V, None),
            ("--mu", &MU, None),
            ("--out", &FILE, None),
        ],
        documented: &[],
    },
    Sub {
        args: &["study", "spectrum", "--transient", "1", "--window", "2"],
        flags: &[
            ("--v", &V, None),
            ("--mu", &MU, None),
            ("--gamma", &POSITIVE, None),
        ],
        documented: &[],
    },
];

/// One case: a subcommand, the flags it sets (index into its flags, the
/// value, whether the value is bad) and perhaps an unknown flag.
#[derive(Debug, Clone)]
struct Case {
    sub: usize,
    set: Vec<(usize, String, bool)>,
    unknown: bool,
}

impl Case {
    fn bad(&self) -> bool {
        self.unknown || self.set.iter().any(|(_, _, bad)| *bad)
    }
}

fn case() -> impl Strategy<Value = Case> {
    (0..SUBS.len()).prop_flat_map(|sub| {
        let n = SUBS[sub].flags.len();
        // Each flag set or not; a set flag's value valid (2 in 3) or bad.
        let one = (0..n, any::<bool>(), any::<bool>(), 0usize..64).prop_map(
            move |(k, valid_a, valid_b, pick)| {
                let kind = SUBS[sub].flags[k].1;
                let bad = !(valid_a || valid_b) || kind.valid.is_empty();
                let list = if bad { kind.bad } else { kind.valid };
                (k, list[pick % list.len()].to_string(), bad)
            },
        );
        (
            proptest::collection::vec(one, 0..=2),
            proptest::bool::weighted(0.1),
        )
            .prop_map(move |(mut set, unknown)| {
                set.sort_by_key(|s| s.0);
                set.dedup_by_key(|s| s.0);
                Case { sub, set, unknown }
            })
    })
}

/// The case's command line (`@` made the scratch folder).
fn command_line(c: &Case, dir: &Path) -> Vec<String> {
    let sub = &SUBS[c.sub];
    let fix = |a: &str| a.replace('@', &dir.display().to_string());
    let mut args: Vec<String> = sub.args.iter().map(|a| fix(a)).collect();
    for (k, (flag, _, default)) in sub.flags.iter().enumerate() {
        let value = match c.set.iter().find(|s| s.0 == k) {
            Some((_, v, _)) => v.as_str(),
            None => match default {
                Some(d) => d,
                None => continue,
            },
        };
        // `--flag=value`, so that `-1` and `` are values, not flags.
        args.push(format!("{flag}={}", fix(value)));
    }
    if c.unknown {
        args.extend(["--frobnicate".into(), "1".into()]);
    }
    args
}

/// Runs `args` in `dir` within [`BUDGET`]: (exit code, stdout, stderr).
fn run(args: &[String], dir: &Path) -> (Option<i32>, String, String) {
    let (out_path, err_path) = (dir.join("stdout"), dir.join("stderr"));
    let mut child = cli_common::command()
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > BUDGET {
            let _ = child.kill();
            let _ = child.wait();
            panic!("stickslip {args:?} ran past {BUDGET:?}");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let read = |p: &Path| std::fs::read_to_string(p).unwrap_or_default();
    (status.code(), read(&out_path), read(&err_path))
}

/// The first NaN or infinity written as a number in `text`, if any.
fn non_finite(text: &str) -> Option<&str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.'))
        .find(|w| matches!(w.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"))
}

/// What is wrong with the outcome of case `c`, if anything; Ok(true)
/// when a valid line was answered (exit code 0).
fn judge(c: &Case, args: &[String], dir: &Path) -> Result<bool, String> {
    let (code, out, err) = run(args, dir);
    if code == Some(101) || err.contains("panicked") {
        return Err(format!("panicked: {err}"));
    }
    if c.bad() {
        if code != Some(2) || err.trim().is_empty() {
            return Err(format!(
                "bad input gave exit {code:?} (want 2, a message): {err}"
            ));
        }
        return Ok(false);
    }
    if code != Some(0) {
        // A valid point may have no such object (no cycle for a belt at
        // rest, no slipping equilibrium at v = 0): a refusal of that input
        // in words, exit 2 (README: exit codes), never a parser's refusal
        // of a valid value.
        let parser = ["invalid value", "unexpected argument", "cannot be used"];
        if code != Some(2) || !err.starts_with("error: ") || parser.iter().any(|p| err.contains(p))
        {
            return Err(format!("valid input gave exit {code:?}: {err}"));
        }
        return Ok(false);
    }
    // The answer: stdout and the file `--out` names, if any.
    let mut answer = out + &std::fs::read_to_string(dir.join("out.csv")).unwrap_or_default();
    for d in SUBS[c.sub].documented {
        answer = answer.replace(d, "");
    }
    if answer.trim().is_empty() {
        return Err("exit 0 with an empty answer".into());
    }
    if let Some(w) = non_finite(&answer) {
        return Err(format!("exit 0 with `{w}` in the answer:\n{answer}"));
    }
    Ok(true)
}

/// 56 cases from a fixed seed (the same in CI every time), each command
/// line judged as above; valid lines answered and bad lines must occur,
/// and most valid lines must have an answer.
#[test]
fn every_command_answers_or_refuses() {
    let config = ProptestConfig {
        cases: 56,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(0x1818_f022),
        max_shrink_iters: 64,
        ..ProptestConfig::default()
    };
    let dir = std::env::temp_dir().join(format!("stickslip-fuzz-props-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // (valid lines answered, valid lines without an answer, bad lines)
    let seen = std::cell::Cell::new((0usize, 0usize, 0usize));
    let result = TestRunner::new(config).run(&case(), |c| {
        let _ = std::fs::remove_file(dir.join("out.csv"));
        let args = command_line(&c, &dir);
        let answered = judge(&c, &args, &dir)
            .map_err(|why| TestCaseError::fail(format!("{args:?}: {why}")))?;
        let (a, n, b) = seen.get();
        seen.set(match (c.bad(), answered) {
            (true, _) => (a, n, b + 1),
            (false, true) => (a + 1, n, b),
            (false, false) => (a, n + 1, b),
        });
        Ok(())
    });
    std::fs::remove_dir_all(&dir).ok();
    if let Err(e) = result {
        panic!("{e}");
    }
    let (answered, none, bad) = seen.get();
    eprintln!("valid lines: {answered} answered, {none} without an answer; {bad} bad lines");
    assert!(
        answered >= 10 && answered > none && bad >= 10,
        "{answered}, {none}, {bad}"
    );
}

/// The finder of non-finite numbers sees NaN and inf as numbers only.
#[test]
fn non_finite_sees_numbers_only() {
    assert_eq!(non_finite("v,mu\n0.5,NaN\n"), Some("NaN"));
    assert_eq!(non_finite("{\"x\": -inf}"), Some("inf"));
    assert_eq!(non_finite("information, infinite loop, nano, null"), None);
}
