//! Bad model files: one line naming the file, the field and what is allowed; exit code 2;
//! no panic and no output crate.

use std::process::Command;

const GOOD: &str = r#"
[base]
kind = "free-floating"
mass = 40.0
inertia = 35.0
joint_offset = 2.0

[[links]]
length = 2.0
density = 4.0
flexural_rigidity = 50.0
boundary = "pinned-pinned"
modes = 2
"#;

/// Runs `regenerate --model` on `text` and returns the stderr, asserting exit code 2,
/// a single line, no panic and nothing written.
fn rejected(text: &str) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("arm.toml");
    std::fs::write(&file, text).expect("write model");
    let out_dir = dir.path().join("out");
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["regenerate", "--model"])
        .arg(&file)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .expect("run xtask");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "one line expected: {stderr}"
    );
    assert!(
        stderr.contains(&file.display().to_string()),
        "names the file: {stderr}"
    );
    assert!(!out_dir.exists(), "nothing is written for a bad model");
    stderr
}

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from));
    GOOD.replacen(from, to, 1)
}

#[test]
fn good_model_generates() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("arm.toml");
    std::fs::write(&file, GOOD).expect("write model");
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["regenerate", "--model"])
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .expect("run xtask");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("M0:") && stdout.contains("adds") && stdout.contains("generated in"),
        "{stdout}"
    );
    assert!(dir.path().join("out/src/dynamics.rs").exists());
}

#[test]
fn malformed_toml() {
    let e = rejected(&with("mass = 40.0", "mass = 40.0 kg"));
    assert!(e.contains("invalid TOML") && e.contains(":4:"), "{e}");
}

#[test]
fn unknown_key() {
    let e = rejected(&with("modes = 2", "modes = 2\ncolour = \"red\""));
    assert!(
        e.contains("links[0].colour") && e.contains("expected one of") && e.contains("`density`"),
        "{e}"
    );
}

#[test]
fn unknown_boundary_condition() {
    let e = rejected(&with("pinned-pinned", "free-free"));
    assert!(
        e.contains("links[0].boundary") && e.contains("`clamped-free`") && e.contains("`rigid`"),
        "{e}"
    );
}

#[test]
fn zero_mass() {
    let e = rejected(&with("mass = 40.0", "mass = 0.0"));
    assert!(e.contains("base.mass") && e.contains("> 0"), "{e}");
}

#[test]
fn negative_hub_mass() {
    let e = rejected(&with("modes = 2", "modes = 2\nhub_mass = -1.0"));
    assert!(e.contains("links[0].hub_mass") && e.contains(">= 0"), "{e}");
}

#[test]
fn negative_length() {
    let e = rejected(&with("length = 2.0", "length = -2.0"));
    assert!(e.contains("links[0].length") && e.contains("> 0"), "{e}");
}

#[test]
fn zero_density() {
    let e = rejected(&with("density = 4.0", "density = 0.0"));
    assert!(e.contains("links[0].density") && e.contains("> 0"), "{e}");
}

#[test]
fn negative_flexural_rigidity() {
    let e = rejected(&with(
        "flexural_rigidity = 50.0",
        "flexural_rigidity = -50.0",
    ));
    assert!(
        e.contains("links[0].flexural_rigidity") && e.contains("> 0"),
        "{e}"
    );
}

#[test]
fn too_many_modes() {
    let e = rejected(&with("modes = 2", "modes = 7"));
    assert!(e.contains("links[0].modes") && e.contains("0 to 6"), "{e}");
}

#[test]
fn empty_chain() {
    let text = GOOD
        .split("[[links]]")
        .next()
        .expect("base part")
        .to_string();
    let e = rejected(&text);
    assert!(e.contains("links") && e.contains("empty"), "{e}");
}

#[test]
fn unknown_base_kind() {
    let e = rejected(&with("free-floating", "floating"));
    assert!(
        e.contains("base.kind") && e.contains("`free-floating`") && e.contains("`fixed`"),
        "{e}"
    );
}

#[test]
fn modes_on_a_rigid_link() {
    let e = rejected(
        &with("boundary = \"pinned-pinned\"", "boundary = \"rigid\"")
            .replace("flexural_rigidity = 50.0\n", ""),
    );
    assert!(e.contains("links[0].modes") && e.contains("rigid"), "{e}");
}

#[test]
fn check_names_stale_files() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("arm.toml");
    std::fs::write(&file, GOOD).expect("write model");
    let run = |check: bool| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
        c.args(["regenerate", "--model"])
            .arg(&file)
            .arg("--out")
            .arg(dir.path().join("out"));
        if check {
            c.arg("--check");
        }
        c.output().expect("run xtask")
    };
    assert!(run(false).status.success());
    assert!(run(true).status.success(), "fresh output passes --check");
    let lib = dir.path().join("out/src/dynamics.rs");
    let edited = std::fs::read_to_string(&lib)
        .expect("read")
        .replace("pub const DOF", "pub const  DOF");
    std::fs::write(&lib, edited).expect("edit");
    let out = run(true);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("stale:") && stderr.contains("dynamics.rs"),
        "{stderr}"
    );
    assert!(
        !stderr.contains("Cargo.toml"),
        "only the edited file is stale: {stderr}"
    );
}

#[test]
fn bad_arguments() {
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["regenerate", "--bogus"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--bogus"));
}
