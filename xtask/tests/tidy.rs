//! Tidy checks, in the manner of rust-analyzer's `tidy` test: rules about the source tree
//! itself that `cargo test` enforces so that they cannot quietly rot.
//!
//! - `docs/architecture.md`'s crate table names every workspace member, and its "depends on"
//!   column lists exactly the `mrdamp-*` crates in that member's `[dependencies]`;
//! - no source file is longer than [`MAX_FILE_LINES`] lines and no crate holds more than
//!   [`MAX_CRATE_SHARE`] of the workspace's source lines;
//! - no crate's top-level modules refer to each other in a circle;
//! - road names are parsed in one place and the run's defaults are numbers in one place;
//! - nothing in the repository reads the `shared` folder that sits beside the developers'
//!   checkout (a fresh clone does not have it);
//! - a package built alone (`cargo run -p mrdamp-cli`, `cargo xtask`, maturin, `cargo xtask
//!   fmu`) resolves the same features as `cargo test --workspace`, so it reuses the tests'
//!   artifacts (`crates/workspace-hack`);
//! - comments and docs describe the code as it is: no issue numbers, branch names, figures
//!   of the machine's load, commit hashes or was/now histories (those belong in commit
//!   messages and issue notes).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // test helpers outside #[test] functions

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The longest source file allowed (lines).
const MAX_FILE_LINES: usize = 600;
/// The largest share of the workspace's source lines one crate may hold.
const MAX_CRATE_SHARE: f64 = 0.25;

fn root() -> PathBuf {
    xtask::root()
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The workspace members (paths relative to the root) from the root `Cargo.toml`.
fn members() -> Vec<String> {
    let text = read(&root().join("Cargo.toml"));
    let start = text.find("members = [").expect("root Cargo.toml lists its members");
    let list = &text[start..start + text[start..].find(']').expect("members list ends")];
    list.lines()
        .filter_map(|l| {
            let l = l.trim();
            l.strip_prefix('"').and_then(|l| l.split('"').next()).map(str::to_string)
        })
        .collect()
}

/// The name a crate goes by in the docs: the folder name (`crates/bouc-wen` → `bouc-wen`).
fn short_name(member: &str) -> String {
    member.rsplit('/').next().unwrap_or(member).to_string()
}

/// The `mrdamp-*` crates in the `[dependencies]` table (not dev- or build-dependencies) of a
/// member's `Cargo.toml`, by short name.
fn internal_dependencies(member: &str) -> BTreeSet<String> {
    let text = read(&root().join(member).join("Cargo.toml"));
    let mut in_deps = false;
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let l = line.trim();
        if l.starts_with('[') {
            in_deps = l == "[dependencies]";
            continue;
        }
        if in_deps && let Some(rest) = l.strip_prefix("mrdamp-") {
            let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '-').collect();
            out.insert(name);
        }
    }
    out
}

/// The rows of the crate table in `docs/architecture.md`: the first table whose header
/// starts with `| crate |`; the crate in backticks in the first cell and the comma-separated
/// crate names of the last cell (`—` for none).
fn documented_crates() -> BTreeMap<String, BTreeSet<String>> {
    let text = read(&root().join("docs/architecture.md"));
    let mut rows = BTreeMap::new();
    let mut in_table = false;
    for line in text.lines() {
        let l = line.trim();
        if l.starts_with("| crate |") {
            in_table = true;
            continue;
        }
        if !in_table {
            continue;
        }
        if !l.starts_with('|') {
            if !rows.is_empty() {
                break;
            }
            continue;
        }
        let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
        if cells.first().is_some_and(|c| c.starts_with("---")) {
            continue;
        }
        let name = cells[0].trim_matches('`').to_string();
        let deps = cells
            .last()
            .copied()
            .unwrap_or("")
            .split(',')
            .map(|d| d.trim().trim_matches('`').to_string())
            .filter(|d| !d.is_empty() && d != "—")
            .collect();
        rows.insert(name, deps);
    }
    rows
}

#[test]
fn architecture_crate_table_matches_the_manifests() {
    let documented = documented_crates();
    let mut problems = Vec::new();
    let names: BTreeSet<String> = members().iter().map(|m| short_name(m)).collect();
    for member in members() {
        let name = short_name(&member);
        let actual = internal_dependencies(&member);
        match documented.get(&name) {
            None => problems.push(format!("`{name}` is a workspace member but not in the crate table")),
            Some(doc) if *doc != actual => problems.push(format!(
                "`{name}`: the table says it depends on {doc:?}, its Cargo.toml on {actual:?}"
            )),
            Some(_) => {}
        }
    }
    for name in documented.keys().filter(|n| !names.contains(*n)) {
        problems.push(format!("`{name}` is in the crate table but not a workspace member"));
    }
    assert!(problems.is_empty(), "docs/architecture.md is out of step:\n  {}", problems.join("\n  "));
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "target") {
                rust_files(&p, out);
            }
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

fn line_count(path: &Path) -> usize {
    read(path).lines().count()
}

#[test]
fn files_and_crates_stay_small() {
    let mut per_crate = BTreeMap::new();
    let mut problems = Vec::new();
    for member in members() {
        let mut files = Vec::new();
        rust_files(&root().join(&member), &mut files);
        let mut total = 0;
        for f in &files {
            let n = line_count(f);
            total += n;
            if f.components().any(|c| c.as_os_str() == "src") && n > MAX_FILE_LINES {
                problems.push(format!("{} has {n} lines (at most {MAX_FILE_LINES})", f.display()));
            }
        }
        per_crate.insert(short_name(&member), total);
    }
    let all: usize = per_crate.values().sum();
    for (name, n) in &per_crate {
        let share = *n as f64 / all as f64;
        if share > MAX_CRATE_SHARE {
            problems.push(format!("`{name}` holds {:.1} % of {all} source lines", 100.0 * share));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The names of the run's defaults: each is defined once, as a number, in the crate that owns
/// it (`RoadSpec`'s road defaults in `mrdamp-road`, `SimConfig`'s engine defaults in
/// `mrdamp-sim`); every other place refers to that definition.
const DEFAULT_NAMES: [&str; 9] = [
    "DEFAULT_SEED",
    "DEFAULT_SPEED",
    "DEFAULT_DURATION",
    "BUMP_DURATION",
    "ROAD_DURATION",
    "ROAD_SPEED",
    "DEFAULT_DT",
    "DEFAULT_SUBSTEPS",
    "DURATION",
];

/// The places in `text` (a Rust file's library code) that parse a road name or define a
/// run default as a number: the problems of [`one_road_grammar_and_one_defaults_table`].
fn second_homes(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    for line in library_code(text).lines() {
        let l = line.trim();
        let parses_a_name =
            ["strip_prefix(", "starts_with(", "trim_start_matches(", "split_once(", "startswith("]
                .iter()
                .any(|call| ["\"csv:\"", "\"iso8608:\""].iter().any(|p| l.contains(&format!("{call}{p}"))));
        let road_from_str = l.contains("FromStr for Road") || l.contains("FromStr for mrdamp_road::Road");
        let defines_a_default = l.contains("const ")
            && DEFAULT_NAMES.iter().any(|n| l.contains(&format!("const {n}:")))
            && l.split('=').nth(1).is_some_and(|v| v.trim().starts_with(|c: char| c.is_ascii_digit()));
        if parses_a_name || road_from_str || defines_a_default {
            found.push(l.to_string());
        }
    }
    found
}

/// The file of the one default scenario (`impl Default for Scenario`: plant, road,
/// suspension and the thesis parameters a run starts from).
const DEFAULT_SCENARIO_HOME: &str = "crates/scenario/src/resolve.rs";

/// Whether `text` (a Rust file's library code) defines a default scenario.
fn defines_a_default_scenario(text: &str) -> bool {
    library_code(text).lines().any(|l| {
        let l = l.trim();
        [
            "impl Default for Scenario",
            "impl Default for crate::Scenario",
            "impl Default for mrdamp_scenario::Scenario",
        ]
        .iter()
        .any(|p| l.strip_prefix(p).is_some_and(|rest| rest.is_empty() || rest.starts_with([' ', '{'])))
    })
}

/// One road grammar and one table of defaults: road names (`csv:PATH`, `iso8608:…`) are
/// parsed only by `mrdamp_road::RoadName`, the run's defaults (seed, speeds, durations,
/// sample interval, sub-steps) are numbers only where they are owned (`RoadSpec`,
/// `SimConfig`), and the default scenario is defined once ([`DEFAULT_SCENARIO_HOME`]).
#[test]
fn one_road_grammar_and_one_defaults_table() {
    let homes = [root().join("crates/road/src/spec.rs"), root().join("crates/sim/src/config.rs")];
    let mut files = Vec::new();
    for member in members() {
        rust_files(&root().join(&member).join("src"), &mut files);
    }
    assert!(files.len() > 100, "{} files: the walk missed the sources", files.len());
    let mut problems = Vec::new();
    for f in files.iter().filter(|f| !homes.contains(f)) {
        problems.extend(second_homes(&read(f)).into_iter().map(|l| format!("{}: {l}", f.display())));
    }
    let python = root().join("crates/python/python/mrdamp");
    for f in fs::read_dir(&python).unwrap().flatten().map(|e| e.path()) {
        if f.extension().is_some_and(|e| e == "py") {
            problems.extend(second_homes(&read(&f)).into_iter().map(|l| format!("{}: {l}", f.display())));
        }
    }
    let default_scenarios: Vec<&PathBuf> =
        files.iter().filter(|f| defines_a_default_scenario(&read(f))).collect();
    if default_scenarios != [&root().join(DEFAULT_SCENARIO_HOME)] {
        problems.push(format!(
            "the default scenario is defined in {default_scenarios:?}, not once in {DEFAULT_SCENARIO_HOME}"
        ));
    }
    let in_homes: Vec<String> = homes.iter().flat_map(|f| second_homes(&read(f))).collect();
    assert!(in_homes.iter().any(|l| l.contains("strip_prefix(\"csv:\")")), "the grammar moved: {in_homes:?}");
    assert!(problems.is_empty(), "a second road parser or defaults table:\n  {}", problems.join("\n  "));
}

#[test]
fn second_homes_are_found() {
    let copy = "fn f(t: &str) {\n    if let Some(p) = t.strip_prefix(\"iso8608:\") {}\n}\nconst DEFAULT_SEED: u64 = 1;\n\
                impl FromStr for RoadSpec {}\n// t.strip_prefix(\"csv:\") in a comment\nconst DEFAULT_SEED: u64 = RoadSpec::DEFAULT_SEED;\n";
    assert_eq!(second_homes(copy).len(), 3, "{:?}", second_homes(copy));
    assert!(defines_a_default_scenario("impl Default for Scenario {\n    fn default() -> Self {}\n}"));
    assert!(!defines_a_default_scenario("// impl Default for Scenario\nimpl Default for ScenarioPatch {}"));
}

/// The code of a source file that the library is built from: without comment lines (a doc
/// link is no dependency) and without what follows `#[cfg(test)]` (unit tests may use any
/// sibling module).
fn library_code(text: &str) -> String {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    code.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n")
}

/// The top-level modules of a crate's `src/` (files `NAME.rs` and folders `NAME/`), each with
/// the library code of every file that belongs to it.
fn top_level_modules(src: &Path) -> BTreeMap<String, String> {
    let mut modules: BTreeMap<String, String> = BTreeMap::new();
    let mut files = Vec::new();
    rust_files(src, &mut files);
    for f in files {
        let rel = f.strip_prefix(src).unwrap_or(&f);
        let first = rel.components().next().map(|c| c.as_os_str().to_string_lossy().to_string());
        let Some(first) = first else { continue };
        let name = first.trim_end_matches(".rs").to_string();
        if name == "lib" || name == "main" {
            continue;
        }
        modules.entry(name).or_default().push_str(&library_code(&read(&f)));
    }
    modules
}

/// A circle in the graph `edges`, as the list of its nodes, if there is one.
fn find_cycle(edges: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        edges: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(n) {
            Some(1) => {
                let start = path.iter().position(|p| p == n).unwrap_or(0);
                let mut cycle = path[start..].to_vec();
                cycle.push(n.to_string());
                return Some(cycle);
            }
            Some(2) => return None,
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        for m in edges.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, edges, state, path) {
                return Some(c);
            }
        }
        path.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    edges.keys().find_map(|n| visit(n, edges, &mut state, &mut Vec::new()))
}

#[test]
fn no_module_circle_in_any_crate() {
    let mut problems = Vec::new();
    for member in members() {
        let modules = top_level_modules(&root().join(&member).join("src"));
        let edges: BTreeMap<String, BTreeSet<String>> = modules
            .iter()
            .map(|(name, text)| {
                let uses = modules
                    .keys()
                    .filter(|other| *other != name)
                    .filter(|other| {
                        text.contains(&format!("crate::{other}::"))
                            || text.contains(&format!("crate::{other};"))
                            || text.contains(&format!("crate::{other}}}"))
                            || text.contains(&format!("crate::{other},"))
                    })
                    .cloned()
                    .collect();
                (name.clone(), uses)
            })
            .collect();
        if let Some(cycle) = find_cycle(&edges) {
            problems.push(format!("{member}: {}", cycle.join(" → ")));
        }
    }
    assert!(problems.is_empty(), "module circles:\n  {}", problems.join("\n  "));
}

#[test]
fn the_cycle_finder_finds_cycles() {
    let g = |pairs: &[(&str, &str)]| {
        let mut e: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in pairs {
            e.entry((*a).into()).or_default().insert((*b).into());
            e.entry((*b).into()).or_default();
        }
        e
    };
    assert!(find_cycle(&g(&[("a", "b"), ("b", "c")])).is_none());
    let c = find_cycle(&g(&[("a", "b"), ("b", "c"), ("c", "a")])).unwrap();
    assert_eq!(c.first(), c.last());
}

/// Every file of the checkout (not `target`, `.git` or Python caches), sorted.
fn checkout_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "target" && n != ".git" && n != "__pycache__") {
                checkout_files(&p, out);
            }
        } else {
            out.push(p);
        }
    }
}

/// No file of the repository — source, manifest, script, test, doc or data — names the
/// `shared` folder beside the developers' checkout: a fresh clone has none.
#[test]
fn nothing_reads_the_folder_beside_the_repository() {
    let needle = ["..", "shared"].join("/");
    let mut files = Vec::new();
    checkout_files(&root(), &mut files);
    assert!(files.len() > 100, "{} files: the walk missed the checkout", files.len());
    let problems: Vec<String> = files
        .iter()
        .filter(|f| fs::read(f).is_ok_and(|b| b.windows(needle.len()).any(|w| w == needle.as_bytes())))
        .map(|f| f.display().to_string())
        .collect();
    assert!(problems.is_empty(), "these files refer to {needle}: {}", problems.join(", "));
}

/// Each package's features, by `name version`, from `cargo tree` with the given selection and
/// edge kinds.
fn resolved_features(selection: &[&str], edges: &str) -> BTreeMap<String, BTreeSet<String>> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = std::process::Command::new(cargo)
        .current_dir(root())
        .args(["tree", "--locked", "--prefix", "none", "--format", "{p}|{f}", "-e", edges])
        .args(selection)
        .output()
        .expect("cargo tree runs");
    assert!(out.status.success(), "cargo tree {selection:?}: {}", String::from_utf8_lossy(&out.stderr));
    let mut features: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let Some((package, list)) = line.split_once('|') else { continue };
        if package.contains(" feature ") {
            continue;
        }
        let name = package.split(" (").next().unwrap_or(package).trim().to_string();
        let entry = features.entry(name).or_default();
        entry.extend(
            list.split(',').map(|f| f.replace("(*)", "").trim().to_string()).filter(|f| !f.is_empty()),
        );
    }
    features
}

#[test]
fn feature_union() {
    let workspace = resolved_features(&["--workspace"], "normal,build,dev,features");
    // (package, the edges its lone build follows): run and built packages leave out their
    // dev-dependencies, `cargo run --example` takes them.
    let entry_points = [
        ("mrdamp-cli", "normal,build,features"),
        ("xtask", "normal,build,features"),
        ("mrdamp-python", "normal,build,features"),
        ("mrdamp-fmu", "normal,build,features"),
        ("mrdamp-examples", "normal,build,dev,features"),
    ];
    let mut differences = Vec::new();
    for (package, edges) in entry_points {
        for (name, alone) in resolved_features(&["-p", package], edges) {
            let all = &workspace[&name];
            if *all != alone {
                let missing: Vec<_> = all.difference(&alone).collect();
                differences.push(format!("{package}: {name} lacks {missing:?}"));
            }
        }
    }
    assert!(
        differences.is_empty(),
        "built alone, these packages resolve other features than `cargo test --workspace` and \
         would recompile the tree; add the features to crates/workspace-hack/Cargo.toml:\n{}",
        differences.join("\n")
    );
}

/// The generated report: `cargo xtask reproduce-tables` writes it from `crates/report` (its
/// fixed text is `crates/report/src/discussion.md`), so the rule reads those sources instead.
const GENERATED: &[&str] = &["docs/reproduction.md"];

/// Lines the comment rule lets through, as `(path, text the line contains)`: none today.
const HISTORY_EXCEPTIONS: &[(&str, &str)] = &[];

/// The files of the repository (relative paths) whose comments and prose the comment rule
/// reads: every tracked Rust source (benches, tests and examples included), Markdown doc,
/// TOML manifest, Python file and `.ci/run`; not fixture data, lock files, `target/` or the
/// [`GENERATED`] report. Tracked means listed by `git ls-files`; without git, every file of
/// the checkout.
fn prose_files() -> Vec<String> {
    let root = root();
    let listed = std::process::Command::new("git")
        .current_dir(&root)
        .args(["ls-files", "-z"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).split('\0').map(str::to_string).collect::<Vec<_>>());
    let files = listed.unwrap_or_else(|| {
        let mut all = Vec::new();
        checkout_files(&root, &mut all);
        all.iter()
            .filter_map(|f| f.strip_prefix(&root).ok())
            .map(|f| f.to_string_lossy().replace('\\', "/"))
            .collect()
    });
    files
        .into_iter()
        .filter(|f| {
            let prose =
                f == ".ci/run" || [".rs", ".md", ".toml", ".py", ".pyi"].iter().any(|e| f.ends_with(e));
            prose
                && !f.starts_with("fixtures/")
                && !f.split('/').any(|c| c == "target")
                && !GENERATED.contains(&f.as_str())
        })
        .collect()
}

/// Whether `c` continues a word (so a match next to it is no match).
fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The byte offsets of `word` in `line` where it stands as a word of its own (the characters
/// around it are no letters, digits or `_`). `line` and `word` in lower case.
fn word_starts<'a>(line: &'a str, word: &'a str) -> impl Iterator<Item = usize> + 'a {
    line.match_indices(word).map(|(i, _)| i).filter(move |&i| {
        let before = line[..i].chars().next_back().is_none_or(|c| !is_word_char(c));
        let after = line[i + word.len()..].chars().next().is_none_or(|c| !is_word_char(c));
        before && after
    })
}

/// The word that ends right before byte offset `i` of `line`, spaces skipped; none when
/// punctuation stands between.
fn previous_word(line: &str, i: usize) -> Option<&str> {
    let head = line[..i].trim_end();
    let start =
        head.char_indices().rev().find(|(_, c)| !is_word_char(*c)).map_or(0, |(j, c)| j + c.len_utf8());
    (start < head.len()).then(|| &head[start..])
}

/// The runs of ASCII letters and digits of `line`, with their byte offsets.
fn ascii_words(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices().chain([(line.len(), ' ')]) {
        match (start, c.is_ascii_alphanumeric()) {
            (None, true) => start = Some(i),
            (Some(s), false) => {
                out.push((s, &line[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    out
}

/// Words after which `used to` is the passive participle, not a past habit (`is used to cut`).
const NOT_HABIT: &[&str] = &[
    "is", "are", "was", "were", "be", "been", "being", "get", "gets", "got", "and", "or", "also", "only",
    "not",
];

/// Words beside which a hex number names a commit.
const COMMIT_WORDS: &[&str] =
    &["main", "master", "commit", "commits", "committed", "rev", "revision", "head"];

/// Which form of history the line holds, if any: the rule of
/// [`comments_describe_the_code_as_it_is`]. Written out by hand (the workspace has no regex
/// dependency); as case-insensitive regular expressions, with `\b` a word boundary:
///
/// | form | pattern |
/// |---|---|
/// | issue reference | `\bissues?[ \t-]*#?\s*[0-9]`, `\bissue[ \t-]+targets?\b` |
/// | branch name | `\bon\s+branch\b`, `\bbranch(es)?\s+[`'"]`, `[(,]\s*branch\s+[a-z0-9][a-z0-9_./-]*\s*\)` |
/// | machine load | `\bload\s+average`, `\bload\s*[≈~=]\s*[0-9]`, `\bat\s+load\s+[0-9]`, `[,(;]\s*load\s+[0-9]` |
/// | commit hash | `\b(main\|master\|commits?\|committed\|rev\|revision\|head)[\s:@(`]*[0-9a-f]{7,40}\b`, the hex with a digit |
/// | was/now history | `\((?:was\|were\|formerly)\b`, `\bpreviously\b`, `\b(?:was\|were\|before)\b[^;]{0,80},\s*now\b` (no `. ` between), `\bearlier\s+(figures?\|versions?\|measurements?)\b`, `\bused\s+to\b` after a word not in [`NOT_HABIT`] |
///
/// A hex number beside no such word is no commit (`0x9e37…`, a digest, `1.41e-2`), and the
/// physics is spared: `the seat was on the body`, `the pre-yield branch makes`, `load-cell
/// noise`, `, used to choose`.
fn history_form(line: &str) -> Option<&'static str> {
    let l = line.to_lowercase();
    let starts_digit = |s: &str| s.chars().next().is_some_and(|c| c.is_ascii_digit());

    for word in ["issue", "issues"] {
        for i in word_starts(&l, word) {
            let r = l[i + word.len()..].trim_start_matches([' ', '\t', '-']);
            if starts_digit(r.strip_prefix('#').unwrap_or(r).trim_start()) {
                return Some("an issue reference");
            }
            if word == "issue" && word_starts(r, "target").chain(word_starts(r, "targets")).next() == Some(0)
            {
                return Some("an issue reference");
            }
        }
    }

    for word in ["branch", "branches"] {
        for i in word_starts(&l, word) {
            if word == "branch" && previous_word(&l, i) == Some("on") {
                return Some("a branch name");
            }
            let r = &l[i + word.len()..];
            let name = r.trim_start();
            if name.len() == r.len() {
                continue;
            }
            if name.starts_with(['`', '\'', '"']) {
                return Some("a branch name");
            }
            let n =
                name.find(|c: char| !(c.is_ascii_alphanumeric() || "_./-".contains(c))).unwrap_or(name.len());
            let in_brackets =
                l[..i].trim_end().ends_with(['(', ',']) && name[n..].trim_start().starts_with(')');
            if word == "branch" && n > 0 && in_brackets {
                return Some("a branch name");
            }
        }
    }

    for i in word_starts(&l, "load") {
        let r = &l[i + "load".len()..];
        let after = r.trim_start();
        let spaced = after.len() < r.len();
        if spaced && after.starts_with("average") {
            return Some("a machine load");
        }
        if let Some(v) = after.strip_prefix(['≈', '~', '='])
            && starts_digit(v.trim_start())
        {
            return Some("a machine load");
        }
        let after_at = previous_word(&l, i) == Some("at");
        let after_mark = l[..i].trim_end().ends_with([',', '(', ';']);
        if spaced && starts_digit(after) && (after_at || after_mark) {
            return Some("a machine load");
        }
    }

    for (i, token) in ascii_words(&l) {
        let hex = (7..=40).contains(&token.len())
            && token.chars().all(|c| c.is_ascii_hexdigit())
            && token.chars().any(|c| c.is_ascii_digit());
        let head = l[..i].trim_end_matches([' ', '\t', ':', '@', '(', '`']);
        let word = head.rsplit(|c: char| !is_word_char(c)).next().unwrap_or("");
        if hex && COMMIT_WORDS.contains(&word) {
            return Some("a commit hash");
        }
    }

    for word in ["was", "were", "formerly"] {
        if word_starts(&l, word).any(|i| l[..i].ends_with('(')) {
            return Some("a was/now history");
        }
    }
    // Spelled in two, so that this line passes the rule.
    if word_starts(&l, concat!("previous", "ly")).next().is_some() {
        return Some("a was/now history");
    }
    for now in word_starts(&l, "now") {
        let Some(head) = l[..now].trim_end().strip_suffix(',') else { continue };
        let from = (head.len().saturating_sub(80)..).find(|&j| head.is_char_boundary(j)).unwrap_or(0);
        let window = &head[from..];
        let window = window.rfind(';').map_or(window, |j| &window[j + 1..]);
        let window = window.rfind(". ").map_or(window, |j| &window[j + 2..]);
        if ["was", "were", "before"].iter().any(|w| word_starts(window, w).next().is_some()) {
            return Some("a was/now history");
        }
    }
    for what in ["figure", "figures", "version", "versions", "measurement", "measurements"] {
        if word_starts(&l, what).any(|i| previous_word(&l, i) == Some("earlier")) {
            return Some("a was/now history");
        }
    }
    for i in word_starts(&l, "used") {
        let then_to = l[i + "used".len()..].trim_start();
        let habit =
            then_to.len() < l.len() - i - "used".len() && word_starts(then_to, "to").next() == Some(0);
        if habit && previous_word(&l, i).is_some_and(|w| !NOT_HABIT.contains(&w)) {
            return Some("a was/now history");
        }
    }
    None
}

/// The project's standard for comments and docs: they explain the code as it is. History —
/// issue numbers, branch names, the machine's load, commit hashes, "was … now …" — belongs
/// in commit messages and issue notes; a measured figure is stated with the command that
/// gives it (`docs/architecture.md`, section Performance). The forms looked for are those
/// of [`history_form`]; each hit is listed as `path:line: text`.
#[test]
fn comments_describe_the_code_as_it_is() {
    let files = prose_files();
    assert!(files.len() > 100, "{} files: the listing missed the checkout", files.len());
    let mut hits = Vec::new();
    for rel in &files {
        let Ok(text) = fs::read_to_string(root().join(rel)) else { continue };
        for (n, line) in text.lines().enumerate() {
            let excepted = HISTORY_EXCEPTIONS.iter().any(|(p, t)| p == rel && line.contains(t));
            if !excepted && history_form(line).is_some() {
                hits.push(format!("{rel}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "comments and docs describe the code as it is; these lines name an issue, a branch, \
         the machine's load, a commit or a was/now history (history belongs in commit messages):\n{}",
        hits.join("\n")
    );
}

/// The rule finds each form and spares the physics and the numbers around it. The planted
/// lines are written with `¦` inside so that this file does not trip the rule itself.
#[test]
fn the_history_rule_finds_each_form() {
    let planted = [
        ("//! LM benchmarks (iss¦ue 4 item 8).", "an issue reference"),
        ("// Is¦sue 5 (\"≈ 5 Ω\").", "an issue reference"),
        ("see iss¦ue #14", "an issue reference"),
        ("//! Iss¦ue-6 targets", "an issue reference"),
        ("(see iss¦ues 4 and 5)", "an issue reference"),
        ("//! Iss¦ue target: a 5 s quarter car", "an issue reference"),
        ("FMUs (bra¦nch fmu): self-contained", "a branch name"),
        ("the changes on bra¦nch `fullcar`", "a branch name"),
        ("measured o¦n branch main", "a branch name"),
        ("measured at lo¦ad 1.7 with nothing else running", "a machine load"),
        ("taken while others compiled, at lo¦ad ≈ 5", "a machine load"),
        ("upper bounds, lo¦ad average 4–7", "a machine load"),
        ("both on an idle machine, lo¦ad 1.5)", "a machine load"),
        ("| before (ma¦in 56d6599) | 107.5 k |", "a commit hash"),
        ("recorded at com¦mit 7057c31", "a commit hash"),
        ("at most 100 000 runs (wa¦s 10⁷)", "a was/now history"),
        ("≈ 24 B a sample were kept before: 314 MB at 10 000 s, n¦ow 9 MB", "a was/now history"),
        ("the step was 2.5 µs, n¦ow 1.1 µs", "a was/now history"),
        ("it previ¦ously allocated", "a was/now history"),
        ("the file us¦ed to appear within 0.1 s", "a was/now history"),
        ("(earl¦ier figures, 70.9 k)", "a was/now history"),
    ];
    for (line, form) in planted {
        let line = line.replace('¦', "");
        assert_eq!(history_form(&line), Some(form), "{line}");
    }
    let spared = [
        "the seat was on the body when the quarter car ran",
        "the damper's stiff pre-yield branch make the wheel ring",
        "so that the branches alternate; the hysteresis branches exactly",
        "no issue numbers, branch names, commit hashes",
        "load-cell noise 0.5 % of 2500 N; a stuck load cell; the load 2 kN",
        "| sws | 6.763329e-2 | 1.075427e-2 | 3.413947e-2 |",
        "const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15; // main loop",
        "sha256 3f5a9c0e1b7d2468ace13579bdf02468ace13579bdf02468ace13579bdf0246 of the main file",
        "seed 20240517 of the main stream, 1234567 samples",
        "(m/s), used to choose a stable sub-step; the bound is used to cut",
        "Zero initial conditions, as before a new run; now the record starts",
        "the issue's targets; reissue 5 commands",
        "the header was read. Each row, now that the columns are known, is checked",
    ];
    for line in spared {
        assert_eq!(history_form(line), None, "{line}");
    }
}
