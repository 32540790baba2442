//! The README's worked examples, run: every `$ …` line of a ```` ```console ```` block of
//! README.md runs in `sh` with the built `mrdamp` first on `PATH`, in one scratch directory
//! holding copies of the repository's `fixtures/` and `examples/` (as a user at the repository
//! root has them), in README order, so that earlier examples make the files later ones read.
//!
//! The rules (also stated at the top of the README's "Worked examples"):
//! - the lines after a command, up to the next `$` line or the end of the block, are what it
//!   prints, standard output and error together (`2>&1`), trailing whitespace ignored; no
//!   lines shown means it prints nothing;
//! - `…` stands for omitted text: on a line of its own any number of lines, inside a line any
//!   characters of that line;
//! - the command exits 2 if its shown output has a line starting with `error:`, else 0;
//! - a block preceded by `<!-- readme-test: skip (REASON) -->` is not run, one preceded by
//!   `<!-- readme-test: slow (REASON) -->` only with `MRDAMP_README_SLOW=1` (the reason is
//!   required; keep such blocks few).

use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

/// One `$` line of the README and what it shows.
#[derive(Debug)]
struct Example {
    /// README line number (1-based) of the `$`.
    line: usize,
    /// The shell command (continuation lines joined).
    command: String,
    /// The shown output lines.
    expected: Vec<String>,
}

/// A ```` ```console ```` block: its examples, and the marker before it, if any.
#[derive(Debug)]
struct Block {
    line: usize,
    marker: Option<Marker>,
    examples: Vec<Example>,
}

/// `<!-- readme-test: KIND (REASON) -->` before a block.
#[derive(Debug, PartialEq)]
struct Marker {
    /// Never run.
    skip: bool,
    reason: String,
}

const MARKER: &str = "<!-- readme-test:";
const ELLIPSIS: &str = "…";

/// The console blocks of `text`.
fn blocks(text: &str) -> Vec<Block> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let fence = lines[i].trim_start();
        if !fence.starts_with("```") {
            i += 1;
            continue;
        }
        let info = fence.trim_start_matches('`').trim();
        let start = i;
        i += 1;
        let body_start = i;
        while i < lines.len() && !lines[i].trim_start().starts_with("```") {
            i += 1;
        }
        let body = &lines[body_start..i.min(lines.len())];
        i += 1;
        if info != "console" {
            continue;
        }
        let before = lines[..start].iter().rev().find(|l| !l.trim().is_empty());
        let marker = before.filter(|l| l.trim_start().starts_with(MARKER)).map(|l| {
            let rest = l.trim().trim_start_matches(MARKER).trim_end_matches("-->").trim();
            let (kind, reason) = rest.split_once(' ').unwrap_or((rest, ""));
            let reason = reason.trim().trim_start_matches('(').trim_end_matches(')').trim();
            assert!(matches!(kind, "skip" | "slow"), "README line {start}: `skip` or `slow` expected: {l}");
            assert!(!reason.is_empty(), "README line {start}: a {kind} marker needs a reason: {l}");
            Marker { skip: kind == "skip", reason: reason.to_string() }
        });
        out.push(Block { line: start + 1, marker, examples: examples(body, body_start) });
    }
    out
}

/// The `$` lines of a block body starting at README index `first`.
fn examples(body: &[&str], first: usize) -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut j = 0;
    while j < body.len() {
        let l = body[j];
        if let Some(cmd) = l.strip_prefix("$ ") {
            let line = first + j + 1;
            let mut command = cmd.to_string();
            while command.ends_with('\\') && j + 1 < body.len() {
                command.pop();
                j += 1;
                command.push(' ');
                command.push_str(body[j].trim_start());
            }
            out.push(Example { line, command, expected: Vec::new() });
        } else if let Some(last) = out.last_mut() {
            last.expected.push(l.trim_end().to_string());
        } else {
            panic!("README line {}: a console block must start with a `$` line: {l}", first + j + 1);
        }
        j += 1;
    }
    out
}

/// Whether `actual` matches the `pattern` line (`…` = any characters).
fn line_matches(pattern: &str, actual: &str) -> bool {
    let mut parts = pattern.split(ELLIPSIS);
    let first = parts.next().unwrap_or("");
    let Some(mut rest) = actual.strip_prefix(first) else { return false };
    let parts: Vec<&str> = parts.collect();
    let Some((last, middle)) = parts.split_last() else { return rest.is_empty() };
    for p in middle {
        match rest.find(p) {
            Some(k) => rest = &rest[k + p.len()..],
            None => return false,
        }
    }
    rest.len() >= last.len() && rest.ends_with(last)
}

/// Whether the `actual` lines match the `expected` ones (a line `…` = any lines).
fn matches(expected: &[String], actual: &[String]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((e, rest)) if e.trim() == ELLIPSIS => (0..=actual.len()).any(|k| matches(rest, &actual[k..])),
        Some((e, rest)) => {
            actual.split_first().is_some_and(|(a, more)| line_matches(e, a) && matches(rest, more))
        }
    }
}

fn trimmed(lines: &[String]) -> Vec<String> {
    let mut v: Vec<String> = lines.iter().map(|l| l.trim_end().to_string()).collect();
    while v.last().is_some_and(String::is_empty) {
        v.pop();
    }
    v
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), &dest).unwrap();
        }
    }
}

#[test]
fn every_worked_example_prints_what_the_readme_shows() {
    let root = crate::common::repo();
    let text = std::fs::read_to_string(root.join("README.md")).unwrap();
    let scratch = tempfile::Builder::new().prefix("mrdamp-readme.").tempdir().unwrap();
    let work = scratch.path().join("mrdamp");
    for dir in ["fixtures", "examples"] {
        copy_dir(&root.join(dir), &work.join(dir));
    }
    let bin = scratch.path().join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_mrdamp"), bin.join("mrdamp")).unwrap();
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());

    let (mut failures, mut report, mut ran) = (String::new(), String::new(), 0);
    let all = Instant::now();
    let slow = std::env::var_os("MRDAMP_README_SLOW").is_some_and(|v| v == "1");
    for block in blocks(&text) {
        if let Some(m) = &block.marker
            && (m.skip || !slow)
        {
            writeln!(report, "README:{}: not run ({})", block.line, m.reason).unwrap();
            continue;
        }
        for ex in &block.examples {
            let t0 = Instant::now();
            let out = Command::new("sh")
                .arg("-c")
                .arg(format!("exec 2>&1\n{}", ex.command))
                .current_dir(&work)
                .env("PATH", &path)
                .env_remove("CARGO_TARGET_DIR")
                .stdin(Stdio::null())
                .output()
                .unwrap();
            ran += 1;
            let actual: Vec<String> =
                String::from_utf8_lossy(&out.stdout).lines().map(String::from).collect();
            let (actual, expected) = (trimmed(&actual), trimmed(&ex.expected));
            let code = if expected.iter().any(|l| l.starts_with("error:")) { 2 } else { 0 };
            writeln!(report, "README:{}: {:.2} s  $ {}", ex.line, t0.elapsed().as_secs_f64(), ex.command)
                .unwrap();
            if out.status.code() != Some(code) || !matches(&expected, &actual) {
                writeln!(
                    failures,
                    "\nREADME line {}: $ {}\nexit code {:?} (expected {code}); it prints:\n{}\n--- the README shows:\n{}\n",
                    ex.line,
                    ex.command,
                    out.status.code(),
                    actual.join("\n"),
                    expected.join("\n")
                )
                .unwrap();
            }
        }
    }
    eprintln!("{report}{ran} README commands in {:.1} s", all.elapsed().as_secs_f64());
    assert!(ran > 0, "no worked example found in README.md");
    assert!(failures.is_empty(), "README examples that do not print what it shows:{failures}");
}

#[test]
fn every_subcommand_has_a_worked_example() {
    let text = std::fs::read_to_string(crate::common::repo().join("README.md")).unwrap();
    let mut used = std::collections::BTreeSet::new();
    for ex in blocks(&text).iter().flat_map(|b| &b.examples) {
        let words: Vec<&str> = ex.command.split_whitespace().collect();
        for w in words.windows(2).filter(|w| w[0] == "mrdamp") {
            used.insert(w[1].to_string());
        }
    }
    let all = crate::common::subcommands();
    assert!(!all.is_empty(), "no subcommand found in mrdamp --help");
    let missing: Vec<&String> = all.iter().filter(|c| !used.contains(*c)).collect();
    assert!(missing.is_empty(), "subcommands with no `$ mrdamp …` example in README.md: {missing:?}");
}

#[test]
fn the_matching_rules_hold() {
    let v = |s: &[&str]| s.iter().map(|l| l.to_string()).collect::<Vec<_>>();
    assert!(matches(&v(&["a", "…", "d"]), &v(&["a", "b", "c", "d"])));
    assert!(matches(&v(&["a", "…", "b"]), &v(&["a", "b"])));
    assert!(!matches(&v(&["a", "…", "d"]), &v(&["a", "b", "c"])));
    assert!(!matches(&v(&["a"]), &v(&["a", "b"])));
    assert!(!matches(&v(&[]), &v(&["a"])));
    assert!(line_matches("wrote … files to x", "wrote 12 files to x"));
    assert!(line_matches("{ … }", "{ a }"));
    assert!(!line_matches("wrote … files", "wrote 12 lines"));
    assert!(!line_matches("ab…ba", "aba"));
    let b =
        blocks("x\n<!-- readme-test: skip (slow) -->\n```console\n$ a \\\n  b\nout\n```\n```sh\n$ c\n```\n");
    assert_eq!(b.len(), 1);
    assert_eq!(b[0].marker, Some(Marker { skip: true, reason: "slow".into() }));
    assert_eq!(b[0].examples[0].command, "a  b");
    assert_eq!(b[0].examples[0].expected, ["out"]);
}
