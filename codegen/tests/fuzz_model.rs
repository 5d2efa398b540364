//! Fuzzing of the model-file parser (`Model::from_str`) on a fixed budget: arbitrary bytes
//! and text, TOML-shaped token soup, and structured mutations of the checked-in model files
//! (deleted, duplicated and swapped lines, numbers replaced by NaN, infinities, negatives,
//! huge and tiny values, strings and keys replaced, tables duplicated, truncation). The
//! property: the parser never panics, and every error displays as one line that begins with
//! the file name. Deterministic (fixed ChaCha seed, no persistence), so CI is reproducible.
//!
//! The mutation engine is duplicated in `runtime/tests/fuzz_parsers.rs` (the runtime must
//! not depend on codegen, not even for tests); keep the two in step.

use flexarm_codegen::model::Model;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// The file name errors must begin with.
const FILE: &str = "fuzz/arm.toml";

/// Keys of the schema (and a few near misses), for renamed keys and inserted lines.
const KEYS: &[&str] = &[
    "description",
    "kind",
    "mass",
    "inertia",
    "joint_offset",
    "length",
    "density",
    "flexural_rigidity",
    "boundary",
    "modes",
    "hub_mass",
    "links",
    "base",
    "Mass",
    "modes ",
    "\"mass\"",
    "base.mass",
    "links.length",
    "'hub_mass'",
    "\"a\\nb\"",
];

/// Table headers, valid and not.
const HEADERS: &[&str] = &[
    "[base]",
    "[[links]]",
    "[links]",
    "[[base]]",
    "[base.extra]",
    "[links.0]",
    "[[links.modes]]",
    "[",
    "[[",
    "[]",
    "[\"base\"]",
    "[ base ]",
];

/// Strings: every enumeration value of models and scenarios, and awkward text.
const STRINGS: &[&str] = &[
    "pinned-pinned",
    "clamped-free",
    "rigid",
    "free-floating",
    "fixed",
    "free-free",
    "Rigid",
    "",
    " ",
    "rk4",
    "shen2023",
    "\\n",
    "\\u0000",
    "\\t\\r",
    "\\\"",
    "\\\\",
    "\\u2028",
    "\\u202E",
    "ünïcödé ζ θ̇",
    "a\nb",
    "x */ y",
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
        3 => prop::sample::select(STRINGS).prop_map(|s| format!("\"{s}\"")),
        1 => prop::sample::select(STRINGS).prop_map(|s| format!("'{s}'")),
        1 => prop::sample::select(STRINGS).prop_map(|s| format!("\"\"\"{s}\"\"\"")),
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
        4 => prop::sample::select(KEYS).prop_map(String::from),
        1 => "[a-z_]{1,10}",
    ]
}

/// A line that looks like TOML: a header, `key = value`, a comment or noise.
fn toml_line() -> impl Strategy<Value = String> {
    prop_oneof![
        2 => prop::sample::select(HEADERS).prop_map(String::from),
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

/// The checked-in model files (models/*.toml and the benchmark's), sorted.
fn seed_files() -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("models"))
        .expect("models/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.push(root.join("codegen/benches/chain4x3.toml"));
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("read seed model");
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

/// The property: no panic; an error is one line beginning with the file name.
fn check(text: &str, name: &str, seen: &RefCell<Outcomes>) -> Result<(), TestCaseError> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        Model::from_str(text, FILE, name, Path::new(FILE))
    }));
    let mut seen = seen.borrow_mut();
    if let Ok(r) = &result {
        match r {
            Ok(_) => seen.accepted += 1,
            Err(e) => {
                // Indices folded, so the count is of distinct fields.
                let field: String = e.field.chars().filter(|c| !c.is_ascii_digit()).collect();
                *seen.fields.entry(field).or_default() += 1;
            }
        }
    }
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
        Ok(Ok(_)) => Ok(()),
        Ok(Err(e)) => {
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
        if let Err(e) = Model::from_str(&text, FILE, "arm", &path) {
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
    runner(3000, 1)
        .run(&strategy, |text| check(&text, "arm", &seen))
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn toml_shaped_token_soup() {
    let name = prop_oneof![
        8 => Just("arm".to_string()),
        1 => prop::sample::select(vec!["", "Arm", "1arm", "arm-2", "a\nb", "ζ", "arm_2"])
            .prop_map(String::from),
    ];
    let strategy = (prop::collection::vec(toml_line(), 0..30), name);
    let seen = RefCell::new(Outcomes::default());
    runner(3000, 2)
        .run(&strategy, |(lines, name)| {
            check(&lines.join("\n"), &name, &seen)
        })
        .unwrap_or_else(|e| panic!("{e}"));
    seen.borrow().assert_varied(0, 10);
}

#[test]
fn mutated_model_files() {
    let seeds = seed_files();
    let strategy = (0..seeds.len(), prop::collection::vec(mutation(), 1..4));
    let seen = RefCell::new(Outcomes::default());
    runner(10_000, 3)
        .run(&strategy, |(seed, mutations)| {
            let mut text = seeds[seed].1.clone();
            for m in &mutations {
                text = apply(&text, m);
            }
            check(&text, "arm", &seen)
        })
        .unwrap_or_else(|e| panic!("{e}"));
    seen.borrow().assert_varied(200, 15);
}

/// Every single edit of every seed file, exhaustively: each line deleted, each number
/// replaced by each of `NUMBERS`, each string by each of `STRINGS`, each table duplicated
/// at the end.
#[test]
fn every_single_edit_of_the_model_files() {
    let seen = RefCell::new(Outcomes::default());
    let mut cases = 0;
    for (_, text) in seed_files() {
        let lines: Vec<&str> = text.lines().collect();
        let mut variants = Vec::new();
        for (j, line) in lines.iter().enumerate() {
            variants.push(apply(&text, &Mutation::DeleteLine(j)));
            for (s, e) in numbers_in(line) {
                for n in NUMBERS {
                    let mut edited: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
                    edited[j].replace_range(s..e, n);
                    variants.push(edited.join("\n"));
                }
            }
            if line.contains('=') && line.matches('"').count() >= 2 {
                for st in STRINGS {
                    let mut edited: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
                    let s = line.find('"').unwrap_or(0);
                    let e = line[s + 1..].find('"').map_or(line.len(), |p| s + 2 + p);
                    edited[j].replace_range(s..e, &format!("\"{st}\""));
                    variants.push(edited.join("\n"));
                }
            }
            if line.trim_start().starts_with('[') {
                variants.push(apply(
                    &text,
                    &Mutation::DuplicateTable(
                        lines[..j]
                            .iter()
                            .filter(|l| l.trim_start().starts_with('['))
                            .count(),
                        lines.len(),
                    ),
                ));
            }
        }
        for v in &variants {
            cases += 1;
            if let Err(e) = check(v, "arm", &seen) {
                panic!("{e}");
            }
        }
    }
    if std::env::var_os("FUZZ_VERBOSE").is_some() {
        eprintln!("{cases} cases");
    }
    assert!(cases > 4000, "{cases} cases");
    seen.borrow().assert_varied(500, 12);
}
