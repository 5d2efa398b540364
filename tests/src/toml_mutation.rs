//! The TOML mutation engine of the parser fuzz tests (`tests/fuzz_model.rs` for model files,
//! `tests/fuzz_scenarios.rs` for scenario files): strategies for TOML-shaped lines and for
//! edits of a valid file (deleted, duplicated and swapped lines, numbers replaced by NaN,
//! infinities, negatives, huge and tiny values, strings and keys replaced, tables duplicated,
//! truncation), every single edit of a file, and the property every parser must keep: no
//! panic, and an error is one line that begins with the file name. What differs between the
//! parsers is a parameter: the [`Vocabulary`] of keys, table headers and strings, the file
//! name errors begin with, and the loader. Runs are deterministic (fixed ChaCha seed, no
//! persistence), so CI is reproducible.

use flexarm::input::InputError;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// Replacements for numbers: non-finite, signed zeros, extremes, integers out of range,
/// other TOML number syntaxes, other types, and broken literals.
pub const NUMBERS: &[&str] = &[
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
pub enum Mutation {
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

/// Keys, table headers and strings (unquoted) that fuzzed files draw from.
#[derive(Clone, Debug)]
pub struct Vocabulary {
    pub keys: Vec<String>,
    pub headers: Vec<String>,
    pub strings: Vec<String>,
}

fn owned(words: &[&str]) -> Vec<String> {
    words.iter().map(|s| s.to_string()).collect()
}

impl Vocabulary {
    /// The lists as given, in their order.
    pub fn new(keys: &[&str], headers: &[&str], strings: &[&str]) -> Self {
        Vocabulary {
            keys: owned(keys),
            headers: owned(headers),
            strings: owned(strings),
        }
    }

    /// The keys, table headers and first quoted strings of the lines of `texts`, with the
    /// extras; each list sorted and without repeats.
    pub fn harvested<'a>(
        texts: impl IntoIterator<Item = &'a str>,
        extra_keys: &[&str],
        extra_headers: &[&str],
        extra_strings: &[&str],
    ) -> Self {
        let (mut keys, mut headers, mut strings) =
            (BTreeSet::new(), BTreeSet::new(), BTreeSet::new());
        for text in texts {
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
        keys.extend(owned(extra_keys));
        headers.extend(owned(extra_headers));
        strings.extend(owned(extra_strings));
        Vocabulary {
            keys: keys.into_iter().collect(),
            headers: headers.into_iter().collect(),
            strings: strings.into_iter().collect(),
        }
    }

    /// A string of the vocabulary in each TOML quoting, or arbitrary text.
    pub fn string_value(&self) -> impl Strategy<Value = String> {
        let strings = || prop::sample::select(self.strings.clone());
        prop_oneof![
            3 => strings().prop_map(|s| format!("\"{s}\"")),
            1 => strings().prop_map(|s| format!("'{s}'")),
            1 => strings().prop_map(|s| format!("\"\"\"{s}\"\"\"")),
            1 => "\\PC{0,12}".prop_map(|s| format!("\"{s}\"")),
            1 => any::<String>().prop_map(|s| format!("{s:?}")),
        ]
    }

    /// A value: a number, a string, an array, a boolean or an inline table.
    pub fn value(&self) -> impl Strategy<Value = String> {
        prop_oneof![
            3 => number(),
            2 => self.string_value(),
            1 => prop::collection::vec(number(), 0..6).prop_map(|v| format!("[{}]", v.join(", "))),
            1 => Just("true".to_string()),
            1 => Just("{ kind = \"rigid\" }".to_string()),
        ]
    }

    /// A key of the vocabulary, or a made-up one.
    pub fn key(&self) -> impl Strategy<Value = String> {
        prop_oneof![
            4 => prop::sample::select(self.keys.clone()),
            1 => "[a-z_]{1,10}",
        ]
    }

    /// A line that looks like TOML: a header, `key = value`, a comment or noise.
    pub fn toml_line(&self) -> impl Strategy<Value = String> {
        prop_oneof![
            2 => prop::sample::select(self.headers.clone()),
            6 => (self.key(), self.value()).prop_map(|(k, v)| format!("{k} = {v}")),
            1 => Just("# comment".to_string()),
            1 => Just(String::new()),
            1 => "\\PC{0,20}",
        ]
    }

    /// TOML-shaped token soup: up to 29 lines of [`Vocabulary::toml_line`].
    pub fn toml_text(&self) -> impl Strategy<Value = String> {
        prop::collection::vec(self.toml_line(), 0..30).prop_map(|lines| lines.join("\n"))
    }

    /// One edit, with indices that [`apply`] wraps around the file.
    pub fn mutation(&self) -> impl Strategy<Value = Mutation> {
        let i = || any::<usize>();
        prop_oneof![
            2 => i().prop_map(Mutation::DeleteLine),
            1 => (i(), i()).prop_map(|(a, b)| Mutation::DuplicateLine(a, b)),
            1 => (i(), i()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
            5 => (i(), i(), number()).prop_map(|(l, k, n)| Mutation::ReplaceNumber(l, k, n)),
            2 => (i(), self.string_value()).prop_map(|(l, s)| Mutation::ReplaceString(l, s)),
            2 => (i(), self.key()).prop_map(|(l, k)| Mutation::RenameKey(l, k)),
            2 => (i(), i()).prop_map(|(t, at)| Mutation::DuplicateTable(t, at)),
            2 => (i(), self.toml_line()).prop_map(|(at, l)| Mutation::InsertLine(at, l)),
            1 => i().prop_map(Mutation::Truncate),
        ]
    }

    /// A chain of one to three edits, for [`apply_all`].
    pub fn mutations(&self) -> impl Strategy<Value = Vec<Mutation>> {
        prop::collection::vec(self.mutation(), 1..4)
    }
}

/// A number literal: one of [`NUMBERS`], or any float or integer.
pub fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(NUMBERS).prop_map(String::from),
        1 => any::<f64>().prop_map(|f| format!("{f:?}")),
        1 => any::<i64>().prop_map(|i| i.to_string()),
        1 => (-20i64..20).prop_map(|i| i.to_string()),
        1 => (-1e7f64..1e7).prop_map(|f| format!("{f:e}")),
    ]
}

/// Arbitrary bytes (as lossy UTF-8), arbitrary text, or a soup of TOML punctuation.
pub fn arbitrary_text() -> impl Strategy<Value = String> {
    prop_oneof![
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
    ]
}

/// Byte ranges of the number literals in the value part (after `=`) of a line.
pub fn numbers_in(line: &str) -> Vec<(usize, usize)> {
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

/// Whether a line holds a `key = "string"` whose string [`Mutation::ReplaceString`] replaces.
fn holds_string(line: &str) -> bool {
    line.contains('=') && line.matches('"').count() >= 2
}

/// Byte range of the first quoted string of a line, quotes included.
fn string_span(line: &str) -> (usize, usize) {
    let s = line.find('"').unwrap_or(0);
    let e = line[s + 1..].find('"').map_or(line.len(), |p| s + 2 + p);
    (s, e)
}

fn is_header(line: &str) -> bool {
    line.trim_start().starts_with('[')
}

/// Applies one mutation; indices wrap around the file's lines (or bytes).
pub fn apply(text: &str, m: &Mutation) -> String {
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
            let holders: Vec<usize> = (0..n).filter(|&j| holds_string(&lines[j])).collect();
            if let Some(&j) = holders.get(l % holders.len().max(1)) {
                let (s, e) = string_span(&lines[j]);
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
            let headers: Vec<usize> = (0..n).filter(|&j| is_header(&lines[j])).collect();
            if let Some(&h) = headers.get(t % headers.len().max(1)) {
                let end = (h + 1..n).find(|&j| is_header(&lines[j])).unwrap_or(n);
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

/// Applies the mutations in turn.
pub fn apply_all(text: &str, mutations: &[Mutation]) -> String {
    mutations.iter().fold(text.to_string(), |t, m| apply(&t, m))
}

/// Every single edit of `text`, line by line: the line deleted, each of its numbers replaced
/// by each of [`NUMBERS`], its string (if any) by each of `strings` (quoted), and, for a
/// header, its table duplicated at the end.
pub fn single_edits(text: &str, strings: &[&str]) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let edited = |j: usize, s: usize, e: usize, with: &str| {
        let mut l: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        l[j].replace_range(s..e, with);
        l.join("\n")
    };
    let mut variants = Vec::new();
    for (j, line) in lines.iter().enumerate() {
        variants.push(apply(text, &Mutation::DeleteLine(j)));
        for (s, e) in numbers_in(line) {
            for n in NUMBERS {
                variants.push(edited(j, s, e, n));
            }
        }
        if holds_string(line) {
            let (s, e) = string_span(line);
            for st in strings {
                variants.push(edited(j, s, e, &format!("\"{st}\"")));
            }
        }
        if is_header(line) {
            let t = lines[..j].iter().filter(|l| is_header(l)).count();
            variants.push(apply(text, &Mutation::DuplicateTable(t, lines.len())));
        }
    }
    variants
}

/// Runs `test` on every single edit ([`single_edits`] with `strings`) of every seed text,
/// and panics on the first failure; returns how many edits there were and what they came to.
pub fn check_single_edits(
    seeds: &[(PathBuf, String)],
    strings: &[&str],
    test: impl Fn(&str, &mut Outcomes) -> Result<(), TestCaseError>,
) -> (usize, Outcomes) {
    let mut seen = Outcomes::default();
    let mut cases = 0;
    for (_, text) in seeds {
        for v in single_edits(text, strings) {
            cases += 1;
            if let Err(e) = test(&v, &mut seen) {
                panic!("{e}");
            }
        }
    }
    if std::env::var_os("FUZZ_VERBOSE").is_some() {
        eprintln!("{cases} cases");
    }
    (cases, seen)
}

/// The files, sorted by path, with their text: the seeds of a fuzz test.
pub fn read_sorted(mut files: Vec<PathBuf>) -> Vec<(PathBuf, String)> {
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text =
                std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (p, text)
        })
        .collect()
}

/// What the cases of one run came to: accepted files, and errors by field.
#[derive(Default)]
pub struct Outcomes {
    pub accepted: usize,
    pub fields: BTreeMap<String, usize>,
}

impl Outcomes {
    /// Guards against a degenerate generator: some files pass, and the errors reach the
    /// validation of many fields, not only the TOML syntax.
    pub fn assert_varied(&self, min_accepted: usize, min_fields: usize) {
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

/// The property, on the outcome of `load` for `text`: no panic; an error is one line
/// beginning with `file`. The outcome is counted in `seen`.
pub fn check(
    text: &str,
    file: &str,
    seen: &mut Outcomes,
    load: impl FnOnce() -> Result<(), InputError>,
) -> Result<(), TestCaseError> {
    match catch_unwind(AssertUnwindSafe(load)) {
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
                shown.starts_with(file),
                "does not begin with the file: {shown:?}"
            );
            Ok(())
        }
    }
}

/// Runs `test` on `cases` values of `strategy`, drawn from a ChaCha generator seeded with
/// `seed` and without failure persistence, and panics on a failure (after shrinking); returns
/// what the cases came to.
pub fn fuzz<S: Strategy>(
    cases: u32,
    seed: u8,
    strategy: &S,
    test: impl Fn(S::Value, &mut Outcomes) -> Result<(), TestCaseError>,
) -> Outcomes {
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    };
    let seen = RefCell::new(Outcomes::default());
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
    .run(strategy, |value| test(value, &mut seen.borrow_mut()))
    .unwrap_or_else(|e| panic!("{e}"));
    seen.into_inner()
}
