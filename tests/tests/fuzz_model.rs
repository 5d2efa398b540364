//! Fuzzing of the model-file parser (`Model::from_str`) on a fixed budget: arbitrary bytes
//! and text, TOML-shaped token soup, and structured mutations of the checked-in model files
//! (deleted, duplicated and swapped lines, numbers replaced by NaN, infinities, negatives,
//! huge and tiny values, strings and keys replaced, tables duplicated, truncation). The
//! property: the parser never panics, and every error displays as one line that begins with
//! the file name. Deterministic (fixed ChaCha seed, no persistence), so CI is reproducible.
//!
//! The mutation engine is `flexarm_tests::toml_mutation`, shared with
//! `tests/fuzz_scenarios.rs`; the model files' vocabulary is below.

use flexarm_codegen::model::Model;
use flexarm_tests::toml_mutation::{
    apply_all, arbitrary_text, check, check_single_edits, fuzz, read_sorted, Outcomes, Vocabulary,
};
use flexarm_tests::workspace_root;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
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
    "max_mass",
    "links",
    "base",
    "payload",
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
    "[payload]",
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

/// The checked-in model files (models/*.toml and the benchmark's), sorted.
fn seed_files() -> Vec<(PathBuf, String)> {
    let root = workspace_root();
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("models"))
        .expect("models/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.push(root.join("codegen/benches/chain4x3.toml"));
    read_sorted(files)
}

fn vocabulary() -> Vocabulary {
    Vocabulary::new(KEYS, HEADERS, STRINGS)
}

/// The property (see `toml_mutation::check`) for the model file `text` named `name`.
fn check_model(text: &str, name: &str, seen: &mut Outcomes) -> Result<(), TestCaseError> {
    check(text, FILE, seen, || {
        Model::from_str(text, FILE, name, Path::new(FILE)).map(drop)
    })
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
    fuzz(3000, 1, &arbitrary_text(), |text, seen| {
        check_model(&text, "arm", seen)
    });
}

#[test]
fn toml_shaped_token_soup() {
    let name = prop_oneof![
        8 => Just("arm".to_string()),
        1 => prop::sample::select(vec!["", "Arm", "1arm", "arm-2", "a\nb", "ζ", "arm_2"])
            .prop_map(String::from),
    ];
    let strategy = (vocabulary().toml_text(), name);
    fuzz(3000, 2, &strategy, |(text, name), seen| {
        check_model(&text, &name, seen)
    })
    .assert_varied(0, 10);
}

#[test]
fn mutated_model_files() {
    let seeds = seed_files();
    let strategy = (0..seeds.len(), vocabulary().mutations());
    fuzz(10_000, 3, &strategy, |(seed, mutations), seen| {
        check_model(&apply_all(&seeds[seed].1, &mutations), "arm", seen)
    })
    .assert_varied(200, 15);
}

/// Every single edit of every seed file, exhaustively (`toml_mutation::single_edits`): each
/// line deleted, each number replaced by each of `NUMBERS`, each string by each of
/// `STRINGS`, each table duplicated at the end.
#[test]
fn every_single_edit_of_the_model_files() {
    let (cases, seen) = check_single_edits(&seed_files(), STRINGS, |text, seen| {
        check_model(text, "arm", seen)
    });
    assert!(cases > 4000, "{cases} cases");
    seen.assert_varied(500, 12);
}
