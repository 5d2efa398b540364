//! `cargo xtask regenerate`'s mode-count check (docs/model.md §1.8): one warning per model
//! naming exactly the retained frequencies more than the tolerance off the 6-mode reference,
//! and none for a model that is converged.

use flexarm_codegen::mode_convergence::TOLERANCE;
use std::path::Path;

fn report(dir: &Path, name: &str, text: &str) -> xtask::ModelReport {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("write model");
    let g = xtask::single(&path, &dir.join(name)).unwrap_or_else(|e| panic!("{e}"));
    g.models.into_iter().next().expect("one model")
}

const ONE_LINK: &str = r#"
[base]
kind = "fixed"
joint_offset = 0.0

[[links]]
length = 1.0
density = 2.0
flexural_rigidity = 50.0
boundary = "clamped-free"
modes = MODES
"#;

#[test]
fn the_warning_names_every_unconverged_frequency_and_only_those() {
    let dir = tempfile::tempdir().expect("temp dir");
    let m = report(
        dir.path(),
        "tip_mount",
        &std::fs::read_to_string(xtask::workspace_root().join("models/tip_mount.toml"))
            .expect("tip_mount.toml"),
    );
    let rows = m.convergence.rows();
    let off = |kind: &str| -> Vec<String> {
        rows.iter()
            .filter(|r| r.0 == kind && r.4.abs() > TOLERANCE)
            .map(|r| (r.1 + 1).to_string())
            .collect()
    };
    let (held, free) = (off("held"), off("free"));
    assert!(!held.is_empty() && !free.is_empty(), "{rows:?}");
    let w = m
        .convergence_warning()
        .expect("tip_mount's upper modes are unconverged");
    let count = held.len() + free.len();
    assert!(
        w.contains(&format!(
            "{count} of its {} retained frequencies",
            rows.len()
        )),
        "{w}"
    );
    assert!(
        w.contains(&format!(
            "joints-held {}; joints-free {};",
            held.join(", "),
            free.join(", ")
        )),
        "{w}"
    );
    assert!(w.starts_with(&format!("{}:", m.source)), "{w}");
}

#[test]
fn a_converged_model_gets_no_warning() {
    let dir = tempfile::tempdir().expect("temp dir");
    // A lone cantilever with the reference's six modes is its own reference.
    let six = report(dir.path(), "six", &ONE_LINK.replace("MODES", "6"));
    assert!(six.convergence.rows().iter().all(|r| r.4 == 0.0));
    assert_eq!(six.convergence_warning(), None);
    // With two, its exact eigenfunctions give the lowest two held (clamped) modes exactly;
    // the free modes (hub turning) they only approximate, from above.
    let two = report(dir.path(), "two", &ONE_LINK.replace("MODES", "2"));
    let rows = two.convergence.rows();
    let held: Vec<f64> = rows.iter().filter(|r| r.0 == "held").map(|r| r.4).collect();
    assert!(held.iter().all(|e| e.abs() < 1e-9), "{rows:?}");
    let free: Vec<f64> = rows.iter().filter(|r| r.0 == "free").map(|r| r.4).collect();
    assert!(free.iter().all(|e| *e > 1e-9), "{rows:?}");
}

/// Rayleigh–Ritz: a basis inside the reference's gives every frequency from above
/// (docs/model.md §1.8), on every shipped model.
#[test]
fn truncated_frequencies_are_never_below_the_reference() {
    let g = xtask::workspace(&xtask::workspace_root()).unwrap_or_else(|e| panic!("{e}"));
    for m in &g.models {
        for r in m.convergence.rows() {
            assert!(r.4 >= -1e-9, "{}: {r:?}", m.source);
        }
    }
}
