//! The docs stay true: README.md and docs/*.md against the binary.
//!
//! `scripts/gen-docs.sh` writes each marked command's real output below
//! its marker (`<!-- run: ... -->` or `<!-- check: ... -->`). Here every
//! marker must carry its block, every `check` command is run again and
//! must print its block, and every command the pages quote must parse. And
//! the help: one short line per command in the lists, the detail in each
//! command's own `--help`.

use std::path::{Path, PathBuf};
use std::process::Stdio;

use crate::cli_common::command;

/// The pages: README.md and every docs/*.md.
fn pages() -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths = vec![root.join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .expect("docs/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    assert!(docs.len() >= 7, "docs/ has a page per job: {docs:?}");
    paths.extend(docs);
    paths
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect()
}

/// One marked command: whether the test runs it again, the command, and
/// the block below it (None when there is none).
struct Marker {
    check: bool,
    cmd: String,
    block: Option<Vec<String>>,
}

/// The markers of a page, each with the ```text block right below it.
fn markers(text: &str) -> Vec<Marker> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(body) = line
            .strip_prefix("<!-- ")
            .and_then(|l| l.strip_suffix(" -->"))
        else {
            continue;
        };
        let (check, cmd) = if let Some(c) = body.strip_prefix("check: ") {
            (true, c)
        } else if let Some(c) = body.strip_prefix("run: ") {
            (false, c)
        } else {
            continue;
        };
        let block = (lines.get(i + 1) == Some(&"```text")).then(|| {
            lines[i + 2..]
                .iter()
                .take_while(|l| **l != "```")
                .map(|l| l.to_string())
                .collect()
        });
        out.push(Marker {
            check,
            cmd: cmd.to_string(),
            block,
        });
    }
    out
}

/// What gen-docs.sh writes for a command: `$ CMD`, stdout, stderr without
/// the progress lines (those redrawn with a carriage return), and the
/// exit code when it is not 0.
fn expected_block(cmd: &str, code: i32, stdout: &str, stderr: &str) -> Vec<String> {
    let mut block = vec![format!("$ {cmd}")];
    block.extend(stdout.lines().map(str::to_string));
    if !stderr.is_empty() {
        let stderr = stderr.strip_suffix('\n').unwrap_or(stderr);
        for line in stderr.split('\n') {
            match line.split_once('\r') {
                Some(("", _)) => {}
                Some((before, _)) => block.push(before.to_string()),
                None => block.push(line.to_string()),
            }
        }
    }
    if code != 0 {
        block.push(format!("[exit {code}]"));
    }
    block
}

/// A folder of its own for the commands of one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stickslip-docs-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every marker carries the block gen-docs.sh writes for it, opening with
/// its own command: a marker added or edited without running the script
/// fails here.
#[test]
fn every_marked_command_has_its_output_below_it() {
    let mut count = 0;
    for (path, text) in pages() {
        for m in markers(&text) {
            count += 1;
            let block = m.block.unwrap_or_else(|| {
                panic!(
                    "{}: `{}` has no output block: run bash scripts/gen-docs.sh",
                    path.display(),
                    m.cmd
                )
            });
            assert_eq!(
                block.first().map(String::as_str),
                Some(format!("$ {}", m.cmd).as_str()),
                "{}: the block below `{}` is another command's: run bash scripts/gen-docs.sh",
                path.display(),
                m.cmd
            );
            if m.check {
                assert!(
                    !m.cmd
                        .contains(['|', '&', ';', '<', '>', '\'', '"', '$', '`']),
                    "{}: a check command is plain (no shell): `{}`",
                    path.display(),
                    m.cmd
                );
            }
        }
    }
    assert!(count >= 40, "only {count} marked commands in the docs");
}

/// Every `check` command prints today what its page shows.
#[test]
fn checked_commands_print_what_the_docs_show() {
    let dir = scratch("check");
    let mut checked = 0;
    for (path, text) in pages() {
        for m in markers(&text).into_iter().filter(|m| m.check) {
            let words: Vec<&str> = m.cmd.split_whitespace().collect();
            assert_eq!(words[0], "stickslip", "{}: `{}`", path.display(), m.cmd);
            if !cfg!(feature = "app") && words.get(1) == Some(&"render") {
                continue;
            }
            let out = command()
                .args(&words[1..])
                .current_dir(&dir)
                .stdin(Stdio::null())
                .output()
                .expect("the stickslip binary runs");
            let got = expected_block(
                &m.cmd,
                out.status.code().unwrap_or(-1),
                &String::from_utf8_lossy(&out.stdout),
                &String::from_utf8_lossy(&out.stderr),
            );
            let shown = m.block.clone().unwrap_or_default();
            assert_eq!(
                got,
                shown,
                "{}: `{}` prints something else now: run bash scripts/gen-docs.sh and look at the diff",
                path.display(),
                m.cmd
            );
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} checked commands in the docs");
    std::fs::remove_dir_all(&dir).ok();
}

/// The stickslip commands of one line of shell: its `|`, `&&` and `;`
/// parts that start with `stickslip`, as words, without redirections.
fn stickslip_parts(line: &str) -> Vec<Vec<String>> {
    line.split("&&")
        .flat_map(|p| p.split(['|', ';']))
        .filter_map(|part| {
            let words: Vec<String> = part
                .split_whitespace()
                .take_while(|w| !w.starts_with('>') && !w.starts_with("2>"))
                .map(str::to_string)
                .collect();
            (words.first().map(String::as_str) == Some("stickslip")).then_some(words)
        })
        .collect()
}

/// The commands a page quotes: its markers' (but those shown refused, with
/// an exit code), and the `stickslip` lines of its other code blocks
/// (continued lines joined).
fn quoted_commands(text: &str) -> Vec<Vec<String>> {
    let mut cmds = Vec::new();
    for m in markers(text) {
        let refused = m
            .block
            .as_ref()
            .and_then(|b| b.last())
            .is_some_and(|l| l.starts_with("[exit "));
        if !refused {
            cmds.extend(stickslip_parts(&m.cmd));
        }
    }
    let mut fence: Option<bool> = None; // Some(generated?) inside a block
    let mut after_marker = false;
    let mut pending = String::new();
    for line in text.lines() {
        if line.starts_with("```") {
            fence = match fence {
                Some(_) => None,
                None => Some(after_marker && line == "```text"),
            };
            after_marker = false;
            continue;
        }
        after_marker = line.starts_with("<!-- run: ") || line.starts_with("<!-- check: ");
        if fence != Some(false) {
            continue;
        }
        let line = line.strip_prefix("$ ").unwrap_or(line);
        if pending.is_empty() && !line.starts_with("stickslip ") {
            continue;
        }
        pending.push_str(line.trim_end_matches('\\'));
        pending.push(' ');
        if !line.ends_with('\\') {
            cmds.extend(stickslip_parts(&pending));
            pending.clear();
        }
    }
    cmds
}

/// Every command the pages quote parses: its flags exist and their values
/// read (clap checks them all before it answers the `--help` put last).
#[test]
fn every_command_the_docs_quote_parses() {
    let dir = scratch("parse");
    let mut parsed = 0;
    for (path, text) in pages() {
        for words in quoted_commands(&text) {
            let app_only = words.get(1).is_none_or(|w| w.starts_with("--")) || words[1] == "render";
            if !cfg!(feature = "app") && app_only {
                continue;
            }
            assert!(
                !words.iter().any(|w| w.contains(['"', '\'', '$'])),
                "{}: quote commands without shell quoting or variables: {words:?}",
                path.display()
            );
            let out = command()
                .args(&words[1..])
                .arg("--help")
                .current_dir(&dir)
                .stdin(Stdio::null())
                .output()
                .expect("the stickslip binary runs");
            assert_eq!(
                out.status.code(),
                Some(0),
                "{}: `{}` does not parse: {}",
                path.display(),
                words.join(" "),
                String::from_utf8_lossy(&out.stderr)
            );
            parsed += 1;
        }
    }
    assert!(parsed >= 40, "only {parsed} commands quoted in the docs");
    std::fs::remove_dir_all(&dir).ok();
}

/// The README and the docs link to files that exist (pages, pictures,
/// scripts), relative to the page.
#[test]
fn the_docs_link_to_files_that_exist() {
    for (path, text) in pages() {
        let base = path.parent().unwrap();
        for piece in text.split("](").skip(1) {
            let target = piece.split(')').next().unwrap();
            let file = target.split('#').next().unwrap();
            if file.is_empty() || file.contains("://") {
                continue;
            }
            assert!(
                base.join(file).exists(),
                "{}: the link {target} leads nowhere",
                path.display()
            );
        }
    }
}

/// The command list of `stickslip ARGS --help`: (name, about) per line,
/// without `help` itself.
fn command_list(args: &[&str]) -> Vec<(String, String)> {
    let out = command().args(args).arg("--help").output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let help = String::from_utf8_lossy(&out.stdout).into_owned();
    let list: Vec<&str> = help
        .lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| !l.is_empty())
        .collect();
    assert!(!list.is_empty(), "{args:?}: no command list in\n{help}");
    list.iter()
        .map(|line| {
            assert!(
                line.chars().count() < 100,
                "{args:?}: a command's line is {} characters (one short line each, the detail in its own --help):\n{line}",
                line.chars().count()
            );
            let rest = line
                .strip_prefix("  ")
                .filter(|r| !r.starts_with(' '))
                .unwrap_or_else(|| panic!("{args:?}: not a command's line of its own: {line:?}"));
            let (name, about) = rest.split_once(' ').unwrap_or((rest, ""));
            let about = about.trim();
            assert!(!about.is_empty(), "{args:?}: `{name}` has no line of help");
            (name.to_string(), about.to_string())
        })
        .filter(|(name, _)| name != "help")
        .collect()
}

/// `stickslip --help` (and `study --help`) lists each command on one line
/// under 100 characters; each command's own `--help` opens with that line
/// and goes on with the detail.
#[test]
fn help_gives_one_line_per_command_and_the_detail_in_its_own_help() {
    let top = command_list(&[]);
    assert!(top.len() >= 14, "{top:?}");
    let study = command_list(&["study"]);
    assert!(study.len() >= 6, "{study:?}");
    let all = top.iter().map(|(n, a)| (vec![n.clone()], a)).chain(
        study
            .iter()
            .map(|(n, a)| (vec!["study".into(), n.clone()], a)),
    );
    for (cmd, about) in all {
        let out = command().args(&cmd).arg("--help").output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{cmd:?}");
        let help = String::from_utf8_lossy(&out.stdout).into_owned();
        let first = help.lines().next().unwrap_or_default();
        assert!(
            first.starts_with(about.as_str()) && first.chars().count() < 100,
            "{cmd:?} --help opens with {first:?}, not its short line {about:?}"
        );
        let before_usage: Vec<&str> = help
            .lines()
            .take_while(|l| !l.starts_with("Usage:"))
            .filter(|l| !l.is_empty())
            .collect();
        assert!(
            before_usage.len() >= 2,
            "{cmd:?} --help gives no detail beyond its line:\n{help}"
        );
    }
}
