//! Snapshot of every model's symbolic matrices and constants: a change to a model file or to
//! the engine shows up as a reviewable diff (`cargo insta review`), one file per quantity,
//! `snapshots__<model file stem>_<quantity>.snap`. A new models/*.toml needs no code here: its
//! snapshots are missing, which fails (under `INSTA_UPDATE=no`, as in CI, without writing
//! anything) and otherwise writes them as `.snap.new` for `cargo insta accept`.

use flexarm_codegen::listing::{sections, SECTIONS};
use flexarm_codegen::{Dynamics, Model};
use std::path::{Path, PathBuf};

fn models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../models")
}

/// Stems of models/*.toml, sorted.
fn model_names() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(models_dir())
        .expect("models/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    names
}

#[test]
fn every_model_file_matches_its_snapshots() {
    let names = model_names();
    assert!(!names.is_empty(), "no model file in models/");
    let mut failed = Vec::new();
    for name in &names {
        let path = models_dir().join(format!("{name}.toml"));
        let model = Model::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let dynamics = Dynamics::derive(&model);
        for (quantity, text) in sections(&dynamics) {
            let snapshot = format!("{name}_{quantity}");
            // Every snapshot is asserted, so one run reports (and, outside CI, writes as
            // .snap.new) all that differ or are missing, not just the first.
            let asserted =
                std::panic::catch_unwind(|| insta::assert_snapshot!(snapshot.as_str(), text));
            if asserted.is_err() {
                failed.push(snapshot);
            }
        }
    }
    assert!(
        failed.is_empty(),
        "snapshots differ or are missing: {}; review them with `cargo insta review` \
         (or accept a new model's with `cargo insta accept`)",
        failed.join(", ")
    );
}

/// Every `snapshots__<stem>_<quantity>.snap` belongs to a model file: a removed or renamed
/// model leaves none behind.
#[test]
fn every_snapshot_belongs_to_a_model_file() {
    let names = model_names();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let mut stale: Vec<String> = std::fs::read_dir(&dir)
        .expect("tests/snapshots/")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|file| {
            // Pending .snap.new files are `cargo insta`'s; other prefixes, other test files'.
            let Some(snapshot) = file
                .strip_prefix("snapshots__")
                .and_then(|f| f.strip_suffix(".snap"))
            else {
                return false;
            };
            let model = SECTIONS.iter().find_map(|quantity| {
                snapshot
                    .strip_suffix(quantity)
                    .and_then(|s| s.strip_suffix('_'))
            });
            !model.is_some_and(|m| names.iter().any(|n| n == m))
        })
        .collect();
    stale.sort();
    assert!(
        stale.is_empty(),
        "snapshots of no model file in models/: {}; delete them",
        stale.join(", ")
    );
}
