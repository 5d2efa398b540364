//! Generation time: model file → derivation → Horner/CSE → formatted Rust.

use flexarm_codegen::{generate, Model};
use std::path::Path;

fn main() {
    divan::main();
}

fn model(path: &str) -> Model {
    Model::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The paper's robot (9 coordinates).
#[divan::bench(sample_count = 20)]
fn paper_model(b: divan::Bencher) {
    let m = model("../models/shen2023.toml");
    b.bench(|| generate(&m, "models/shen2023.toml"));
}

/// Four flexible links with three modes each (19 coordinates).
#[divan::bench(sample_count = 5)]
fn four_links_three_modes(b: divan::Bencher) {
    let m = model("benches/chain4x3.toml");
    b.bench(|| generate(&m, "codegen/benches/chain4x3.toml"));
}

/// The tip mount with foreshortening on link 2 (11 coordinates).
#[divan::bench(sample_count = 5)]
fn tip_mount(b: divan::Bencher) {
    let m = model("../models/tip_mount.toml");
    b.bench(|| generate(&m, "models/tip_mount.toml"));
}

/// The same arm without foreshortening: what the option costs.
#[divan::bench(sample_count = 5)]
fn tip_mount_without_foreshortening(b: divan::Bencher) {
    let mut m = model("../models/tip_mount.toml");
    for link in &mut m.links {
        link.foreshortening = false;
    }
    b.bench(|| generate(&m, "models/tip_mount.toml"));
}
