//! Fuzzing of the scenario-file parser (`Scenario::from_str`, then, for files that parse,
//! `check_model` and `controller_settings` against the model they name) on a fixed budget:
//! arbitrary bytes and text, TOML-shaped token soup, and structured mutations of the shipped
//! scenarios (`scenarios/*/*.toml`: open-loop, paper, …): deleted, duplicated
//! and swapped lines, numbers replaced by NaN, infinities, negatives, huge and tiny values,
//! strings and keys replaced, tables duplicated, truncation. The property: nothing panics,
//! and every error displays as one line that begins with the file name. Deterministic (fixed
//! ChaCha seed, no persistence), so CI is reproducible. Nothing is simulated.
//!
//! The mutation engine is a copy of the one in `codegen/tests/fuzz_model.rs` (the runtime
//! must not depend on codegen, not even for tests); keep the two in step. Keys, table
//! headers and strings come from the shipped scenarios themselves, plus near misses.

use flexarm::model::GeneratedModel;
use flexarm::scenario::Scenario;
use flexarm::with_model;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The file name errors must begin with.
const FILE: &str = "fuzz/scenario.toml";

/// Near misses and awkward keys, beside those of the shipped scenarios.
const EXTRA_KEYS: &[&str] = &[
    "Model",
    "payload ",
    "\"payload\"",
    "plant.payload",
    "controller.kind",
    "'kind'",
    "\"a\\nb\"",
    "startup_blend",
    "mass",
];

/// Headers beside those of the shipped scenarios.
const EXTRA_HEADERS: &[&str] = &[
    "[[plant]]",
    "[input.extra]",
    "[controller.td.more]",
    "[controller.startup]",
    "[initial]",
    "[input]",
    "[",
    "[[",
    "[]",
    "[ plant ]",
];

/// Strings beside those of the shipped scenarios: every enumeration value and awkward text.
const EXTRA_STRINGS: &[&str] = &[
    "rk4",
    "dormand-prince",
    "euler",
    "zero",
    "constant",
    "sinusoid",
    "none",
    "paper",
    "composite",
    "computed-torque",
    "td",
    "measured",
    "wrlsm",
    "momentum",
    "frozen",
    "eq8",
    "blend",
    "shaped",
    "shen2023",
    "chain3",
    "chain4",
    "rigid2",
    "shen2099",
    "",
    " ",
    "\\n",
    "\\u0000",
    "\\t\\r",
    "\\\"",
    "\\\\",
    "\\u2028",
    "ünïcödé ζ θ̇",
    "a\nb",
];

/// Replacements for numbers: non-finite, signed zeros, extremes, integers out of range,
/// other TOML number syntaxes, other types, and broken literals.
const NUMBERS: &[&str] = &[
    "nan",
    "+nan",
    "-nan",
    "inf",
    "+inf",
    "-inf",
    "0",
    "0.0",
    "-0.0",
    "-1",
    "-1.0",
    "-1e-300",
    "1e308",
    "1.7976931348623157e308",
    "-1.7976931348623157e308",
    "1e-320",
    "5e-324",
    "1e300",
    "1e-300",
    "1e1000",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551616",
    "0x7fffffff",
    "0o777",
    "0b101",
    "1_000",
    "1__0",
    "3.",
    ".5",
    "1e",
    "2.5",
    "7",
    "9",
    "100000",
    "\"2\"",
    "true",
    "[]",
    "[1, 2]",
    "{}",
    "1979-05-27",
    "1979-05-27T07:32:00Z",
    "",
];

/// One edit of a file's text.
#[derive(Clone, Debug)]
enum Mutation {
    DeleteLine(usize),
    DuplicateLine(usize, usize),
    SwapLines(usize, usize),
    ReplaceNumber(usize, usize, String),
    ReplaceString(usize, String),
    RenameKey(usize, String),
    DuplicateTable(usize, usize),
    InsertLine(usize, String),
    Truncate(usize),
}

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(NUMBERS).prop_map(String::from),
        1 => any::<f64>().prop_map(|f| format!("{f:?}")),
        1 => any::<i64>().prop_map(|i| i.to_string()),
        1 => (-20i64..20).prop_map(|i| i.to_string()),
        1 => (-1e7f64..1e7).prop_map(|f| format!("{f:e}")),
    ]
}

fn string_value() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => prop::sample::select(vocabulary().strings.clone()).prop_map(|s| format!("\"{s}\"")),
        1 => prop::sample::select(vocabulary().strings.clone()).prop_map(|s| format!("'{s}'")),
        1 => prop::sample::select(vocabulary().strings.clone())
            .prop_map(|s| format!("\"\"\"{s}\"\"\"")),
        1 => "\\PC{0,12}".prop_map(|s| format!("\"{s}\"")),
        1 => any::<String>().prop_map(|s| format!("{s:?}")),
    ]
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => number(),
        2 => string_value(),
        1 => prop::collection::vec(number(), 0..6).prop_map(|v| format!("[{}]", v.join(", "))),
        1 => Just("true".to_string()),
        1 => Just("{ kind = \"rigid\" }".to_string()),
    ]
}

fn key() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(vocabulary().keys.clone()),
        1 => "[a-z_]{1,10}",
    ]
}

/// A line that looks like TOML: a header, `key = value`, a comment or noise.
fn toml_line() -> impl Strategy<Value = String> {
    prop_oneof![
        2 => prop::sample::select(vocabulary().headers.clone()),
        6 => (key(), value()).prop_map(|(k, v)| format!("{k} = {v}")),
        1 => Just("# comment".to_string()),
        1 => Just(String::new()),
        1 => "\\PC{0,20}",
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let i = || any::<usize>();
    prop_oneof![
        2 => i().prop_map(Mutation::DeleteLine),
        1 => (i(), i()).prop_map(|(a, b)| Mutation::DuplicateLine(a, b)),
        1 => (i(), i()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        5 => (i(), i(), number()).prop_map(|(l, k, n)| Mutation::ReplaceNumber(l, k, n)),
        2 => (i(), string_value()).prop_map(|(l, s)| Mutation::ReplaceString(l, s)),
        2 => (i(), key()).prop_map(|(l, k)| Mutation::RenameKey(l, k)),
        2 => (i(), i()).prop_map(|(t, at)| Mutation::DuplicateTable(t, at)),
        2 => (i(), toml_line()).prop_map(|(at, l)| Mutation::InsertLine(at, l)),
        1 => i().prop_map(Mutation::Truncate),
    ]
}

/// Byte ranges of the number literals in the value part (after `=`) of a line.
fn numbers_in(line: &str) -> Vec<(usize, usize)> {
    let Some(eq) = line.find('=') else {
        return Vec::new();
    };
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut i = eq + 1;
    while i < b.len() {
        if b[i] == b'#' || b[i] == b'"' {
            break;
        }
        let starts = b[i].is_ascii_digit()
            || ((b[i] == b'-' || b[i] == b'+') && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        if starts {
            let s = i;
            i += 1;
            while i < b.len()
                && (b[i].is_ascii_alphanumeric() || matches!(b[i], b'.' | b'_' | b'+' | b'-'))
            {
                i += 1;
            }
            out.push((s, i));
        } else {
            i += 1;
        }
    }
    out
}

/// Applies one mutation; indices wrap around the file's lines (or bytes).
fn apply(text: &str, m: &Mutation) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    let n = lines.len();
    match m {
        Mutation::DeleteLine(i) => {
            lines.remove(i % n);
        }
        Mutation::DuplicateLine(a, b) => {
            let l = lines[a % n].clone();
            lines.insert(b % (n + 1), l);
        }
        Mutation::SwapLines(a, b) => lines.swap(a % n, b % n),
        Mutation::ReplaceNumber(l, k, with) => {
            // The k-th number among the lines from l on that hold one.
            let holders: Vec<usize> = (0..n)
                .filter(|&j| !numbers_in(&lines[j]).is_empty())
                .collect();
            if let Some(&j) = holders.get(l % holders.len().max(1)) {
                let spans = numbers_in(&lines[j]);
                let (s, e) = spans[k % spans.len()];
                lines[j].replace_range(s..e, with);
            }
        }
        Mutation::ReplaceString(l, with) => {
            let holders: Vec<usize> = (0..n)
                .filter(|&j| lines[j].contains('=') && lines[j].matches('"').count() >= 2)
                .collect();
            if let Some(&j) = holders.get(l % holders.len().max(1)) {
                let line = &lines[j];
                let s = line.find('"').unwrap_or(0);
                let e = line[s + 1..].find('"').map_or(line.len(), |p| s + 2 + p);
                lines[j].replace_range(s..e, with);
            }
        }
        Mutation::RenameKey(l, with) => {
            let holders: Vec<usize> = (0..n).filter(|&j| lines[j].contains('=')).collect();
            if let Some(&j) = holders.get(l % holders.len().max(1)) {
                let eq = lines[j].find('=').unwrap_or(0);
                lines[j].replace_range(..eq, &format!("{with} "));
            }
        }
        Mutation::DuplicateTable(t, at) => {
            let headers: Vec<usize> = (0..n)
                .filter(|&j| lines[j].trim_start().starts_with('['))
                .collect();
            if let Some(&h) = headers.get(t % headers.len().max(1)) {
                let end = (h + 1..n)
                    .find(|&j| lines[j].trim_start().starts_with('['))
                    .unwrap_or(n);
                let block: Vec<String> = lines[h..end].to_vec();
                let at = at % (n + 1);
                lines.splice(at..at, block);
            }
        }
        Mutation::InsertLine(at, l) => lines.insert(at % (n + 1), l.clone()),
        Mutation::Truncate(i) => {
            let mut cut = i % (text.len() + 1);
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            return text[..cut].to_string();
        }
    }
    lines.join("\n") + "\n"
}

/// Keys, headers and strings to draw from.
struct Vocabulary {
    keys: Vec<String>,
    headers: Vec<String>,
    strings: Vec<String>,
}

/// The vocabulary of the shipped scenarios, plus the extras above.
fn vocabulary() -> &'static Vocabulary {
    static V: OnceLock<Vocabulary> = OnceLock::new();
    V.get_or_init(|| {
        let (mut keys, mut headers, mut strings) =
            (BTreeSet::new(), BTreeSet::new(), BTreeSet::new());
        for (_, text) in seed_files() {
            for line in text.lines().map(str::trim) {
                if line.starts_with('[') {
                    headers.insert(line.split('#').next().unwrap_or(line).trim().to_string());
                } else if let Some((k, v)) = line.split_once('=') {
                    keys.insert(k.trim().to_string());
                    let mut parts = v.split('"');
                    if let (Some(_), Some(s), Some(_)) = (parts.next(), parts.next(), parts.next())
                    {
                        strings.insert(s.to_string());
                    }
                }
            }
        }
        keys.extend(EXTRA_KEYS.iter().map(|s| s.to_string()));
        headers.extend(EXTRA_HEADERS.iter().map(|s| s.to_string()));
        strings.extend(EXTRA_STRINGS.iter().map(|s| s.to_string()));
        Vocabulary {
            keys: keys.into_iter().collect(),
            headers: headers.into_iter().collect(),
            strings: strings.into_iter().collect(),
        }
    })
}

/// The shipped scenarios (every directory under `scenarios/`: open-loop, paper, …), sorted.
fn seed_files() -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&root)
        .expect("scenarios/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|d| d.is_dir())
        .flat_map(|d| std::fs::read_dir(d).expect("scenario directory"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("read seed scenario");
            (p, text)
        })
        .collect()
}

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
}

/// What the cases of one run came to: accepted files, and errors by field.
#[derive(Default)]
struct Outcomes {
    accepted: usize,
    fields: BTreeMap<String, usize>,
}

impl Outcomes {
    /// Guards against a degenerate generator: some files pass, and the errors reach the
    /// validation of many fields, not only the TOML syntax.
    fn assert_varied(&self, min_accepted: usize, min_fields: usize) {
        if std::env::var_os("FUZZ_VERBOSE").is_some() {
            eprintln!("{} accepted, error fields {:?}", self.accepted, self.fields);
        }
        assert!(
            self.accepted >= min_accepted && self.fields.len() >= min_fields,
            "{} accepted, error fields {:?}",
            self.accepted,
            self.fields
        );
    }
}

/// Parses and, when that succeeds, checks the scenario against its model and builds the
/// controller settings, as `flexarm simulate` does before running.
fn load(text: &str) -> Result<(), flexarm::input_file::InputError> {
    let sc = Scenario::from_str(text, FILE)?;
    let checked = with_model!(sc.model.as_str(), |M, N| {
        let modes = M::STIFFNESS.iter().filter(|&&k| k > 0.0).count();
        let joints = M::COORDINATES
            .iter()
            .filter(|c| c.starts_with("theta") && **c != "theta0")
            .count();
        sc.check_model(N, joints, modes, &M::COORDINATES)
    });
    match checked {
        Some(r) => r?,
        None => return Ok(()),
    }
    if sc.model == "shen2023" {
        sc.controller_settings::<2>(4)?;
    }
    Ok(())
}

/// The property: no panic; an error is one line beginning with the file name.
fn check(text: &str, seen: &RefCell<Outcomes>) -> Result<(), TestCaseError> {
    let result = catch_unwind(AssertUnwindSafe(|| load(text)));
    let mut seen = seen.borrow_mut();
    match result {
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(TestCaseError::fail(format!(
                "panicked ({what}) on {text:?}"
            )))
        }
        Ok(Ok(())) => {
            seen.accepted += 1;
            Ok(())
        }
        Ok(Err(e)) => {
            // Indices folded, so the count is of distinct fields.
            let field: String = e.field.chars().filter(|c| !c.is_ascii_digit()).collect();
            *seen.fields.entry(field).or_default() += 1;
            let shown = e.to_string();
            prop_assert!(
                !shown.contains(['\n', '\r', '\u{b}', '\u{c}', '\u{85}', '\u{2028}', '\u{2029}']),
                "not one line: {shown:?}"
            );
            prop_assert!(
                shown.starts_with(FILE),
                "does not begin with the file: {shown:?}"
            );
            Ok(())
        }
    }
}

#[test]
fn seed_files_are_valid() {
    for (path, text) in seed_files() {
        if let Err(e) = load(&text) {
            panic!("{}: {e}", path.display());
        }
    }
}

#[test]
fn arbitrary_bytes_and_text() {
    let strategy = prop_oneof![
        prop::collection::vec(any::<u8>(), 0..400)
            .prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
        any::<String>(),
        prop::collection::vec(
            prop::sample::select(vec![
                '[', ']', '=', '"', '\'', '\n', '#', '.', ',', '{', '}', 'a', '1', ' ', '\\'
            ]),
            0..80
        )
        .prop_map(|c| c.into_iter().collect::<String>()),
    ];
    let seen = RefCell::new(Outcomes::default());
    runner(3000, 11)
        .run(&strategy, |text| check(&text, &seen))
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn toml_shaped_token_soup() {
    let strategy = prop::collection::vec(toml_line(), 0..30);
    let seen = RefCell::new(Outcomes::default());
    runner(3000, 12)
        .run(&strategy, |lines| check(&lines.join("\n"), &seen))
        .unwrap_or_else(|e| panic!("{e}"));
    seen.borrow().assert_varied(0, 10);
}

#[test]
fn mutated_scenario_files() {
    let seeds = seed_files();
    let strategy = (0..seeds.len(), prop::collection::vec(mutation(), 1..4));
    let seen = RefCell::new(Outcomes::default());
    runner(10_000, 13)
        .run(&strategy, |(seed, mutations)| {
            let mut text = seeds[seed].1.clone();
            for m in &mutations {
                text = apply(&text, m);
            }
            check(&text, &seen)
        })
        .unwrap_or_else(|e| panic!("{e}"));
    seen.borrow().assert_varied(300, 30);
}

/// Every single edit of every shipped scenario, exhaustively: each line deleted, each
/// number replaced by each of `NUMBERS`, each string by each of `EXTRA_STRINGS` (every
/// enumeration value and awkward text), each table duplicated at the end.
#[test]
fn every_single_edit_of_the_scenario_files() {
    let seen = RefCell::new(Outcomes::default());
    let mut cases = 0;
    for (_, text) in seed_files() {
        let lines: Vec<&str> = text.lines().collect();
        let edited = |j: usize, s: usize, e: usize, with: &str| {
            let mut l: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            l[j].replace_range(s..e, with);
            l.join("\n")
        };
        let mut variants = Vec::new();
        for (j, line) in lines.iter().enumerate() {
            variants.push(apply(&text, &Mutation::DeleteLine(j)));
            for (s, e) in numbers_in(line) {
                for n in NUMBERS {
                    variants.push(edited(j, s, e, n));
                }
            }
            if line.contains('=') && line.matches('"').count() >= 2 {
                let s = line.find('"').unwrap_or(0);
                let e = line[s + 1..].find('"').map_or(line.len(), |p| s + 2 + p);
                for st in EXTRA_STRINGS {
                    variants.push(edited(j, s, e, &format!("\"{st}\"")));
                }
            }
            if line.trim_start().starts_with('[') {
                let t = lines[..j]
                    .iter()
                    .filter(|l| l.trim_start().starts_with('['))
                    .count();
                variants.push(apply(&text, &Mutation::DuplicateTable(t, lines.len())));
            }
        }
        for v in &variants {
            cases += 1;
            if let Err(e) = check(v, &seen) {
                panic!("{e}");
            }
        }
    }
    if std::env::var_os("FUZZ_VERBOSE").is_some() {
        eprintln!("{cases} cases");
    }
    assert!(cases > 10_000, "{cases} cases");
    seen.borrow().assert_varied(1000, 30);
}
