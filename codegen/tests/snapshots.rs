//! Snapshot of every model's symbolic matrices and constants: a change to a model file or to
//! the engine shows up as a reviewable diff (`cargo insta review`), one file per quantity.

use flexarm_codegen::{listing::sections, Dynamics, Model};
use std::path::Path;

fn snapshot(name: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../models")
        .join(format!("{name}.toml"));
    let model = Model::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let dynamics = Dynamics::derive(&model);
    for (quantity, text) in sections(&dynamics) {
        insta::assert_snapshot!(format!("{name}_{quantity}"), text);
    }
}

#[test]
fn shen2023() {
    snapshot("shen2023");
}

#[test]
fn chain3() {
    snapshot("chain3");
}

#[test]
fn chain4() {
    snapshot("chain4");
}

#[test]
fn rigid2() {
    snapshot("rigid2");
}

#[test]
fn every_model_file_has_a_snapshot() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("models/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["chain3", "chain4", "rigid2", "shen2023"],
        "add a snapshot test for a new model"
    );
}
