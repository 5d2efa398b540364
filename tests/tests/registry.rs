//! The registry is what the physics tests iterate over: it must hold exactly the model files
//! under `models/`, and `for_each_model!` (and [`for_every_model`] on top of it) must visit each
//! of them exactly once, so that a new model file is checked by regenerating alone.

use flexarm::GeneratedModel;
use flexarm_tests::{for_every_model, workspace_root, ModelCheck};
use std::collections::BTreeSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Mutex;

/// Stems of `models/*.toml`, sorted.
fn model_file_stems() -> Vec<String> {
    let dir = workspace_root().join("models");
    let mut stems: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    stems.sort();
    stems
}

#[test]
fn names_are_the_model_files() {
    let stems = model_file_stems();
    assert!(!stems.is_empty(), "no models/*.toml");
    assert_eq!(
        flexarm_registry::NAMES,
        stems,
        "registry out of date with models/*.toml: run `cargo xtask regenerate`"
    );
    let listed: Vec<&str> = flexarm_registry::MODELS.iter().map(|m| m.name()).collect();
    assert_eq!(listed, flexarm_registry::NAMES, "MODELS against NAMES");
    for name in flexarm_registry::NAMES {
        assert_eq!(flexarm_registry::find(name).map(|m| m.name()), Some(*name));
    }
}

/// `NAME` of the type the macro passes, for the name it passes with it.
fn type_name<M: GeneratedModel<N>, const N: usize>(_model: M) -> &'static str {
    M::NAME
}

#[test]
fn for_each_model_visits_each_model_once() {
    let mut visited = Vec::new();
    macro_rules! visit {
        ($model:path, $name:literal) => {
            assert_eq!(type_name($model), $name, "type and name passed together");
            visited.push($name);
        };
    }
    flexarm_registry::for_each_model!(visit);
    assert_eq!(visited, flexarm_registry::NAMES, "in name order, each once");
    assert_eq!(
        visited.iter().collect::<BTreeSet<_>>().len(),
        visited.len(),
        "no model twice"
    );
}

/// Records the models it is run on; fails on the one named `fail`, if any.
struct Record<'a> {
    seen: &'a Mutex<Vec<&'static str>>,
    fail: Option<&'static str>,
}

impl ModelCheck for Record<'_> {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        assert_eq!(M::NAME, name);
        self.seen.lock().unwrap().push(name);
        if self.fail == Some(name) {
            panic!("deliberate failure of {name}");
        }
    }
}

#[test]
fn for_every_model_runs_each_model_once() {
    let seen = Mutex::new(Vec::new());
    let visited = for_every_model(&Record {
        seen: &seen,
        fail: None,
    });
    assert_eq!(visited, flexarm_registry::NAMES);
    assert_eq!(*seen.lock().unwrap(), flexarm_registry::NAMES);
}

/// A failing model does not stop the others, and the final panic names it.
#[test]
fn for_every_model_reports_a_failing_model_and_runs_the_rest() {
    let first = flexarm_registry::NAMES[0];
    let seen = Mutex::new(Vec::new());
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        for_every_model(&Record {
            seen: &seen,
            fail: Some(first),
        })
    }));
    let message = match outcome {
        Ok(_) => panic!("a failing model went unreported"),
        Err(payload) => payload
            .downcast_ref::<String>()
            .cloned()
            .unwrap_or_default(),
    };
    assert!(
        message.contains(&format!("failed for [{first:?}]")),
        "{message}"
    );
    assert_eq!(*seen.lock().unwrap(), flexarm_registry::NAMES);
}
