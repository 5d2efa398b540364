//! Fuzzing of the scenario-file parser (`Scenario::from_str`, then, for files that parse,
//! `check_model` and `controller_settings` against the model they name) on a fixed budget:
//! arbitrary bytes and text, TOML-shaped token soup, and structured mutations of the shipped
//! scenarios (`scenarios/*/*.toml`: open-loop, paper, …): deleted, duplicated
//! and swapped lines, numbers replaced by NaN, infinities, negatives, huge and tiny values,
//! strings and keys replaced, tables duplicated, truncation. The property: nothing panics,
//! and every error displays as one line that begins with the file name. Deterministic (fixed
//! ChaCha seed, no persistence), so CI is reproducible. Nothing is simulated.
//!
//! The mutation engine is `flexarm_tests::toml_mutation`, shared with `tests/fuzz_model.rs`.
//! Keys, table headers and strings come from the shipped scenarios themselves, plus near
//! misses.

use flexarm::catalog::AnyModel;
use flexarm::control::design::{Design, DesignError, DesignRequest, Designer};
use flexarm::input::InputError;
use flexarm::scenario::Scenario;
use flexarm_tests::toml_mutation::{
    apply_all, arbitrary_text, check, check_single_edits, fuzz, read_sorted, Outcomes, Vocabulary,
};
use flexarm_tests::workspace_root;
use proptest::test_runner::TestCaseError;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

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
    "[path]",
    "[[path.points]]",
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
    "points",
    "csv",
    "quintic",
    "minimum-jerk",
    "shen2023",
    "chain3",
    "chain4",
    "rigid2",
    "fixed2",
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

/// The shipped scenarios (every directory under `scenarios/`: open-loop, paper, …), sorted.
fn seed_files() -> Vec<(PathBuf, String)> {
    let root = workspace_root().join("scenarios");
    let files: Vec<PathBuf> = std::fs::read_dir(&root)
        .expect("scenarios/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|d| d.is_dir())
        .flat_map(|d| std::fs::read_dir(d).expect("scenario directory"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    read_sorted(files)
}

/// The vocabulary of the shipped scenarios, plus the extras above.
fn vocabulary() -> Vocabulary {
    let seeds = seed_files();
    Vocabulary::harvested(
        seeds.iter().map(|(_, text)| text.as_str()),
        EXTRA_KEYS,
        EXTRA_HEADERS,
        EXTRA_STRINGS,
    )
}

/// A registered model's from-model design, each (model, request) designed once: most edits
/// leave the path, payload, duration and rate alone, and the design (modal analyses and CARE
/// solves along the path) is a function of the model and the request, whose `Debug` text
/// prints every f64 exactly. Failures are not kept: they are designed again.
struct MemoisedDesigner(&'static dyn AnyModel);

impl Designer for MemoisedDesigner {
    fn design(&self, request: &DesignRequest) -> Result<Design, DesignError> {
        static DESIGNS: OnceLock<Mutex<HashMap<String, Design>>> = OnceLock::new();
        let designs = DESIGNS.get_or_init(Default::default);
        let key = format!("{} {request:?}", self.0.name());
        if let Some(design) = designs.lock().expect("designs").get(&key) {
            return Ok(design.clone());
        }
        let design = self.0.design(request)?;
        designs.lock().expect("designs").insert(key, design.clone());
        Ok(design)
    }
}

/// Parses and, when that succeeds, checks the scenario against its model and builds the
/// controller settings, as `flexarm simulate` does before running.
fn load(text: &str) -> Result<(), InputError> {
    let sc = Scenario::from_str(text, FILE)?;
    if let Some(model) = flexarm_registry::find(&sc.model) {
        sc.run_config(
            &model.shape(),
            model.coordinates(),
            &MemoisedDesigner(model),
        )?;
    }
    Ok(())
}

/// The property (see `toml_mutation::check`) for the scenario file `text`.
fn check_scenario(text: &str, seen: &mut Outcomes) -> Result<(), TestCaseError> {
    check(text, FILE, seen, || load(text))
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
    fuzz(3000, 11, &arbitrary_text(), |text, seen| {
        check_scenario(&text, seen)
    });
}

#[test]
fn toml_shaped_token_soup() {
    fuzz(3000, 12, &vocabulary().toml_text(), |text, seen| {
        check_scenario(&text, seen)
    })
    .assert_varied(0, 10);
}

#[test]
fn mutated_scenario_files() {
    let seeds = seed_files();
    let strategy = (0..seeds.len(), vocabulary().mutations());
    fuzz(10_000, 13, &strategy, |(seed, mutations), seen| {
        check_scenario(&apply_all(&seeds[seed].1, &mutations), seen)
    })
    .assert_varied(300, 30);
}

/// Every single edit of every shipped scenario, exhaustively (`toml_mutation::single_edits`):
/// each line deleted, each number replaced by each of `NUMBERS`, each string by each of
/// `EXTRA_STRINGS` (every enumeration value and awkward text), each table duplicated at the
/// end.
#[test]
fn every_single_edit_of_the_scenario_files() {
    let (cases, seen) = check_single_edits(&seed_files(), EXTRA_STRINGS, check_scenario);
    assert!(cases > 10_000, "{cases} cases");
    seen.assert_varied(1000, 30);
}
