//! Bad model files and bad `cargo xtask` arguments, one test per row of
//! `docs/bad-input.md`: exit code 2, one line on stderr naming the file (or argument), the
//! field and what is allowed, no panic, and no output crate.
//!
//! Each command runs in a fresh temporary directory with relative paths, so the messages are
//! the ones the table shows. With `BAD_INPUT_TABLE=1` (and `--nocapture`) each test prints
//! its row's message, to refresh the table.

use std::path::Path;
use std::process::{Command, Output};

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

/// Runs `xtask args` in `dir`.
fn xtask_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run xtask")
}

/// Runs `xtask args` in `dir`, in all-models mode on the workspace root `dir`.
fn xtask_at_root(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
        .current_dir(dir)
        .env(xtask::ROOT_ENV, dir)
        .args(args)
        .output()
        .expect("run xtask")
}

/// Files and directories under `dir`, recursively, with the contents of files.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            out.push((
                p.display().to_string(),
                std::fs::read(&p).unwrap_or_default(),
            ));
            if p.is_dir() {
                out.extend(tree(&p));
            }
        }
    }
    out.sort();
    out
}

/// Asserts one row: `code`, one line beginning with `error: ` that holds every needle, no
/// panic, and the directory exactly as before (nothing written).
fn assert_row(
    row: &str,
    o: &Output,
    code: i32,
    needles: &[&str],
    dir: &Path,
    before: &[(String, Vec<u8>)],
) {
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    if std::env::var_os("BAD_INPUT_TABLE").is_some() {
        eprintln!(
            "ROW\t{row}\t{}\t{}",
            o.status.code().unwrap_or(-1),
            stderr.trim_end()
        );
    }
    assert_eq!(o.status.code(), Some(code), "{row}: {stderr}");
    assert!(!stderr.contains("panicked"), "{row}: {stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{row}: one line expected: {stderr}"
    );
    assert!(stderr.starts_with("error: "), "{row}: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{row}: expected {n:?} in {stderr}");
    }
    assert!(tree(dir) == before, "{row}: nothing is written");
}

/// `xtask args` in a temporary directory prepared by `setup`; asserts the row.
fn cli_row(row: &str, setup: &dyn Fn(&Path), args: &[&str], code: i32, needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    setup(dir.path());
    let before = tree(dir.path());
    let o = xtask_in(dir.path(), args);
    assert_row(row, &o, code, needles, dir.path(), &before);
}

/// `regenerate --model arm.toml --out out` on `text`: exit code 2, the message begins with
/// the file, and holds the needles.
fn model_row(row: &str, text: &str, needles: &[&str]) {
    let mut all = vec!["error: arm.toml"];
    all.extend_from_slice(needles);
    cli_row(
        row,
        &|d| std::fs::write(d.join("arm.toml"), text).expect("write model"),
        &["regenerate", "--model", "arm.toml", "--out", "out"],
        2,
        &all,
    );
}

/// `regenerate` (all models) on a workspace root holding `files` (path, contents) beside a
/// valid `models/arm.toml`: exit code 2, the message holds the needles, nothing is written.
fn workspace_row(row: &str, files: &[(&str, &str)], needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(dir.path().join("models")).expect("mkdir");
    std::fs::write(dir.path().join("models/arm.toml"), GOOD).expect("write model");
    for (path, contents) in files {
        let path = dir.path().join(path);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::write(path, contents).expect("write");
    }
    let before = tree(dir.path());
    let o = xtask_at_root(dir.path(), &["regenerate"]);
    assert_row(row, &o, 2, needles, dir.path(), &before);
}

fn with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from:?} not in the base model");
    GOOD.replacen(from, to, 1)
}

fn good_model(d: &Path) {
    std::fs::write(d.join("arm.toml"), GOOD).expect("write model");
}

fn nothing(_: &Path) {}

#[test]
fn good_model_generates() {
    let dir = tempfile::tempdir().expect("temp dir");
    good_model(dir.path());
    let out = xtask_in(
        dir.path(),
        &["regenerate", "--model", "arm.toml", "--out", "out"],
    );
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

/// The bounds of every field, together, still generate (no overflow in the derived
/// constants): a shortest and a longest flexible link with the most modes, the heaviest
/// base, hubs and rated payload.
#[test]
fn extreme_allowed_values_generate() {
    let text = r#"
[base]
kind = "free-floating"
mass = 1e9
inertia = 1e12
joint_offset = 1e3

[[links]]
length = 1e-3
density = 1e6
flexural_rigidity = 1e12
boundary = "pinned-pinned"
modes = 6
hub_mass = 1e9

[[links]]
length = 1e3
density = 1e6
flexural_rigidity = 1e12
boundary = "clamped-free"
modes = 6
hub_mass = 1e9

[payload]
max_mass = 1e9
"#;
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("arm.toml"), text).expect("write model");
    let out = xtask_in(
        dir.path(),
        &["regenerate", "--model", "arm.toml", "--out", "out"],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let code = std::fs::read_to_string(dir.path().join("out/src/dynamics.rs")).expect("dynamics");
    assert!(
        !code.contains("inf") && !code.contains("NaN"),
        "finite constants only"
    );
}

/// A report that cannot be printed (closed pipe, full disk) does not stop the generation:
/// exit 0, the crate written, no panic.
#[test]
fn unwritable_stdout_still_generates() {
    let full = Path::new("/dev/full");
    if !full.exists() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    good_model(dir.path());
    let o = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .current_dir(dir.path())
        .args(["regenerate", "--model", "arm.toml", "--out", "out"])
        .stdout(std::fs::File::create(full).expect("open /dev/full"))
        .output()
        .expect("run xtask");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.success() && !stderr.contains("panicked"),
        "{stderr}"
    );
    assert!(dir.path().join("out/src/dynamics.rs").exists());
}

// ---------------------------------------------------------------- model files

#[test]
fn model_missing_file() {
    cli_row(
        "model_missing_file",
        &nothing,
        &["regenerate", "--model", "arm.toml", "--out", "out"],
        2,
        &["arm.toml: <file>: cannot read", "No such file"],
    );
}

#[test]
fn model_directory_instead_of_file() {
    cli_row(
        "model_directory_instead_of_file",
        &|d| std::fs::create_dir(d.join("models")).expect("mkdir"),
        &["regenerate", "--model", "models", "--out", "out"],
        2,
        &["models: <file>: cannot read", "directory"],
    );
}

#[test]
fn model_not_utf8() {
    cli_row(
        "model_not_utf8",
        &|d| std::fs::write(d.join("arm.toml"), b"description = \"\xff\"\n").expect("write"),
        &["regenerate", "--model", "arm.toml", "--out", "out"],
        2,
        &["arm.toml: <file>: cannot read", "UTF-8"],
    );
}

#[test]
fn model_bad_file_name() {
    cli_row(
        "model_bad_file_name",
        &|d| std::fs::write(d.join("My-Arm.toml"), GOOD).expect("write"),
        &["regenerate", "--model", "My-Arm.toml", "--out", "out"],
        2,
        &[
            "My-Arm.toml: <file name>",
            "\"My-Arm\"",
            "lowercase letters, digits and '_'",
        ],
    );
}

#[test]
fn malformed_toml() {
    model_row(
        "malformed_toml",
        &with("mass = 40.0", "mass = 40.0 kg"),
        &["arm.toml:4:", "<toml>: invalid TOML"],
    );
}

#[test]
fn truncated_file() {
    let cut = GOOD.find("[[links]]").expect("links") + "[[li".len();
    model_row("truncated_file", &GOOD[..cut], &["<toml>: invalid TOML"]);
}

#[test]
fn duplicate_table() {
    model_row(
        "duplicate_table",
        &format!("{GOOD}\n[base]\nkind = \"fixed\"\n"),
        &["<toml>: invalid TOML: invalid table header; duplicate key `base`"],
    );
}

#[test]
fn unknown_key() {
    model_row(
        "unknown_key",
        &with("modes = 2", "modes = 2\ncolour = \"red\""),
        &[
            "arm.toml:14: links[0].colour",
            "expected one of",
            "`density`",
        ],
    );
}

#[test]
fn missing_required_key() {
    model_row(
        "missing_required_key",
        &with("joint_offset = 2.0\n", ""),
        &["arm.toml:2: base.joint_offset: missing field `joint_offset`"],
    );
}

#[test]
fn wrong_type() {
    model_row(
        "wrong_type",
        &with("modes = 2", "modes = 2.5"),
        &[
            "arm.toml:13: links[0].modes",
            "invalid type",
            "expected i64",
        ],
    );
}

#[test]
fn unknown_boundary_condition() {
    model_row(
        "unknown_boundary_condition",
        &with("pinned-pinned", "free-free"),
        &["links[0].boundary", "`clamped-free`", "`rigid`"],
    );
}

#[test]
fn unknown_base_kind() {
    model_row(
        "unknown_base_kind",
        &with("free-floating", "floating"),
        &["base.kind", "`free-floating`", "`fixed`"],
    );
}

#[test]
fn zero_mass() {
    model_row(
        "zero_mass",
        &with("mass = 40.0", "mass = 0.0"),
        &["arm.toml:4: base.mass", "> 0 and <= 1e9 (kg)", "got 0.0"],
    );
}

#[test]
fn nan_mass() {
    model_row(
        "nan_mass",
        &with("mass = 40.0", "mass = nan"),
        &["base.mass", "finite number > 0", "got NaN"],
    );
}

#[test]
fn infinite_inertia() {
    model_row(
        "infinite_inertia",
        &with("inertia = 35.0", "inertia = inf"),
        &["base.inertia", "<= 1e12 (kg·m²)", "got inf"],
    );
}

#[test]
fn huge_joint_offset() {
    model_row(
        "huge_joint_offset",
        &with("joint_offset = 2.0", "joint_offset = 1e300"),
        &["base.joint_offset", ">= 0 and <= 1e3 (m)", "got 1e300"],
    );
}

#[test]
fn negative_hub_mass() {
    model_row(
        "negative_hub_mass",
        &with("modes = 2", "modes = 2\nhub_mass = -1.0"),
        &["links[0].hub_mass", ">= 0 and <= 1e9 (kg)", "got -1.0"],
    );
}

#[test]
fn negative_length() {
    model_row(
        "negative_length",
        &with("length = 2.0", "length = -2.0"),
        &["links[0].length", ">= 1e-3 and <= 1e3 (m)", "got -2.0"],
    );
}

#[test]
fn too_short_length() {
    model_row(
        "too_short_length",
        &with("length = 2.0", "length = 1e-300"),
        &["links[0].length", ">= 1e-3", "got 1e-300"],
    );
}

#[test]
fn too_long_length() {
    model_row(
        "too_long_length",
        &with("length = 2.0", "length = 1e200"),
        &["links[0].length", "<= 1e3 (m)", "got 1e200"],
    );
}

#[test]
fn zero_density() {
    model_row(
        "zero_density",
        &with("density = 4.0", "density = 0.0"),
        &["links[0].density", "> 0 and <= 1e6 (kg/m)"],
    );
}

#[test]
fn negative_flexural_rigidity() {
    model_row(
        "negative_flexural_rigidity",
        &with("flexural_rigidity = 50.0", "flexural_rigidity = -50.0"),
        &["links[0].flexural_rigidity", "> 0 and <= 1e12 (N·m²)"],
    );
}

#[test]
fn huge_flexural_rigidity() {
    model_row(
        "huge_flexural_rigidity",
        &with("flexural_rigidity = 50.0", "flexural_rigidity = 1e300"),
        &["links[0].flexural_rigidity", "<= 1e12", "got 1e300"],
    );
}

#[test]
fn too_many_modes() {
    model_row(
        "too_many_modes",
        &with("modes = 2", "modes = 7"),
        &["links[0].modes", "integer from 0 to 6", "got 7"],
    );
}

#[test]
fn negative_modes() {
    model_row(
        "negative_modes",
        &with("modes = 2", "modes = -1"),
        &["links[0].modes", "integer from 0 to 6", "got -1"],
    );
}

#[test]
fn flexible_link_without_modes() {
    model_row(
        "flexible_link_without_modes",
        &with("modes = 2\n", ""),
        &[
            "arm.toml:8: links[0].modes",
            "required for a flexible link (0 to 6)",
        ],
    );
}

#[test]
fn empty_chain() {
    let text = GOOD
        .split("[[links]]")
        .next()
        .expect("base part")
        .to_string();
    model_row(
        "empty_chain",
        &text,
        &["links", "empty", "1 to 8 [[links]] tables"],
    );
}

#[test]
fn too_many_links() {
    let link = &GOOD[GOOD.find("[[links]]").expect("links")..];
    let text = format!("{GOOD}{}", link.repeat(8));
    model_row(
        "too_many_links",
        &text,
        &["links", "9 links; at most 8 are allowed"],
    );
}

#[test]
fn modes_on_a_rigid_link() {
    model_row(
        "modes_on_a_rigid_link",
        &with("boundary = \"pinned-pinned\"", "boundary = \"rigid\"")
            .replace("flexural_rigidity = 50.0\n", ""),
        &[
            "links[0].modes",
            "a rigid link has no modes; use 0 or remove it",
        ],
    );
}

#[test]
fn rigidity_on_a_rigid_link() {
    model_row(
        "rigidity_on_a_rigid_link",
        &with("boundary = \"pinned-pinned\"", "boundary = \"rigid\"").replace("modes = 2\n", ""),
        &[
            "links[0].flexural_rigidity",
            "not used by a rigid link; remove it",
        ],
    );
}

#[test]
fn next_frame_on_the_last_link() {
    model_row(
        "next_frame_on_the_last_link",
        &with("modes = 2\n", "modes = 2\nnext_frame = \"undeflected\"\n"),
        &[
            "links[0].next_frame",
            "the last link has no next joint; remove it",
        ],
    );
}

#[test]
fn tip_tangent_on_a_pinned_link() {
    let text = with("modes = 2\n", "modes = 2\nnext_frame = \"tip-tangent\"\n")
        + "\n[[links]]\nlength = 1.0\ndensity = 1.0\nboundary = \"rigid\"\n";
    model_row(
        "tip_tangent_on_a_pinned_link",
        &text,
        &[
            "links[0].next_frame",
            "\"tip-tangent\" needs a clamped-free link",
        ],
    );
}

#[test]
fn foreshortening_without_modes() {
    model_row(
        "foreshortening_without_modes",
        &with("modes = 2\n", "modes = 0\nforeshortening = true\n"),
        &[
            "links[0].foreshortening",
            "needs a flexible link with modes",
        ],
    );
}

#[test]
fn mass_on_a_fixed_base() {
    model_row(
        "mass_on_a_fixed_base",
        &with("free-floating", "fixed"),
        &[
            "arm.toml:4: base.mass",
            "not used by a fixed base; remove it",
        ],
    );
}

#[test]
fn free_floating_base_without_mass() {
    model_row(
        "free_floating_base_without_mass",
        &with("mass = 40.0\n", ""),
        &[
            "arm.toml:2: base.mass",
            "required for a free-floating base (kg, > 0)",
        ],
    );
}

#[test]
fn multi_line_description() {
    model_row(
        "multi_line_description",
        &format!("description = \"\"\"two\nlines\"\"\"\n{GOOD}"),
        &[
            "arm.toml:1: description",
            "one line of text without control characters",
            "U+000A",
        ],
    );
}

/// The valid model with a `[payload]` table of `body` after it.
fn with_payload(body: &str) -> String {
    format!("{GOOD}\n[payload]\n{body}\n")
}

#[test]
fn zero_max_payload() {
    model_row(
        "zero_max_payload",
        &with_payload("max_mass = 0.0"),
        &[
            "arm.toml:16: payload.max_mass",
            "> 0 and <= 1e9 (kg)",
            "got 0.0",
        ],
    );
}

#[test]
fn infinite_max_payload() {
    model_row(
        "infinite_max_payload",
        &with_payload("max_mass = inf"),
        &["arm.toml:16: payload.max_mass", "finite number", "got inf"],
    );
}

#[test]
fn negative_max_payload() {
    model_row(
        "negative_max_payload",
        &with_payload("max_mass = -6.0"),
        &["arm.toml:16: payload.max_mass", "> 0", "got -6.0"],
    );
}

#[test]
fn payload_table_without_max_mass() {
    model_row(
        "payload_table_without_max_mass",
        &with_payload(""),
        &["arm.toml:15: payload.max_mass: missing field `max_mass`"],
    );
}

#[test]
fn unknown_payload_key() {
    model_row(
        "unknown_payload_key",
        &with_payload("mass = 6.0"),
        &[
            "arm.toml:16: payload.mass",
            "unknown field `mass`",
            "`max_mass`",
        ],
    );
}

// ---------------------------------------------------------------- model file names (all models)

#[test]
fn registry_bad_file_name() {
    workspace_row(
        "registry_bad_file_name",
        &[("models/My-Arm.toml", GOOD)],
        &[
            "error: models/My-Arm.toml: <file name>",
            "\"My-Arm\"",
            "lowercase letters, digits and '_'",
        ],
    );
}

#[test]
fn registry_reserved_name() {
    workspace_row(
        "registry_reserved_name",
        &[("models/registry.toml", GOOD)],
        &[
            "error: models/registry.toml: <file name>",
            "\"registry\" is reserved",
            "rename the file",
        ],
    );
}

#[test]
fn registry_type_name_keyword() {
    workspace_row(
        "registry_type_name_keyword",
        &[("models/self.toml", GOOD)],
        &[
            "error: models/self.toml: <file name>",
            "type name Self, a Rust keyword",
        ],
    );
}

#[test]
fn registry_type_name_in_prelude() {
    workspace_row(
        "registry_type_name_in_prelude",
        &[("models/option.toml", GOOD)],
        &[
            "error: models/option.toml: <file name>",
            "type name Option, a name of Rust's prelude",
        ],
    );
}

#[test]
fn registry_type_name_taken_by_lib_rs() {
    workspace_row(
        "registry_type_name_taken_by_lib_rs",
        &[
            ("models/scenario.toml", GOOD),
            (
                "runtime/registry/src/lib.rs",
                "mod generated;\npub use generated::*;\nuse flexarm::scenario::Scenario;\n",
            ),
        ],
        &[
            "error: models/scenario.toml: <file name>",
            "type name Scenario, already used by runtime/registry/src/lib.rs",
        ],
    );
}

#[test]
fn registry_type_names_collide() {
    workspace_row(
        "registry_type_names_collide",
        &[("models/my_arm.toml", GOOD), ("models/my__arm.toml", GOOD)],
        &[
            "error: models/my_arm.toml: <file name>",
            "type name MyArm, also the type name of models/my__arm.toml",
        ],
    );
}

/// All-models mode on a workspace of its own: both models' crates and the registry are
/// written, `--check` then passes, a stale registry file is named (exit 1), and the crate of
/// a removed model file is stale and then removed.
#[test]
fn all_models_write_the_registry() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    std::fs::create_dir_all(root.join("models")).expect("mkdir");
    for name in ["arm", "b_arm"] {
        std::fs::write(root.join(format!("models/{name}.toml")), GOOD).expect("write model");
    }
    let run = |args: &[&str]| {
        let o = xtask_at_root(root, args);
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    assert_eq!(run(&["regenerate"]), (Some(0), String::new()));
    for file in ["Cargo.toml", "src/lib.rs", "src/dynamics.rs"] {
        assert!(root.join("models/arm").join(file).is_file(), "{file}");
        assert!(root.join("models/b_arm").join(file).is_file(), "{file}");
    }
    let manifest =
        std::fs::read_to_string(root.join("runtime/registry/Cargo.toml")).expect("registry");
    assert!(manifest.ends_with(
        "flexarm = { path = \"..\" }\n\
         flexarm-model-arm = { path = \"../../models/arm\" }\n\
         flexarm-model-b_arm = { path = \"../../models/b_arm\" }\n"
    ));
    let generated =
        std::fs::read_to_string(root.join("runtime/registry/src/generated.rs")).expect("registry");
    assert!(generated.contains(
        "    Arm => flexarm_model_arm, \"arm\";\n    BArm => flexarm_model_b_arm, \"b_arm\";\n"
    ));
    assert_eq!(run(&["regenerate", "--check"]), (Some(0), String::new()));

    std::fs::write(root.join("runtime/registry/src/generated.rs"), "edited").expect("edit");
    let (code, stderr) = run(&["regenerate", "--check"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.starts_with("stale: runtime/registry/src/generated.rs\n")
            && stderr.lines().count() == 2,
        "{stderr}"
    );

    std::fs::remove_file(root.join("models/b_arm.toml")).expect("remove model");
    let (code, stderr) = run(&["regenerate", "--check"]);
    assert_eq!(code, Some(1), "{stderr}");
    for stale in [
        "stale: runtime/registry/Cargo.toml",
        "stale: runtime/registry/src/generated.rs",
        "stale: models/b_arm/ (its model file is gone",
    ] {
        assert!(stderr.contains(stale), "{stale}: {stderr}");
    }
    assert_eq!(run(&["regenerate"]), (Some(0), String::new()));
    assert!(
        !root.join("models/b_arm").exists(),
        "the orphaned crate is removed"
    );
    assert!(
        !std::fs::read_to_string(root.join("runtime/registry/Cargo.toml"))
            .expect("registry")
            .contains("b_arm")
    );
    assert_eq!(run(&["regenerate", "--check"]), (Some(0), String::new()));
}

/// `--model PATH --out DIR` writes one crate and leaves the registry and models/ alone.
#[test]
fn single_model_leaves_the_registry_alone() {
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path();
    std::fs::create_dir_all(root.join("models")).expect("mkdir");
    std::fs::write(root.join("models/arm.toml"), GOOD).expect("write model");
    std::fs::write(root.join("other.toml"), GOOD).expect("write model");
    let before = tree(root);
    let o = xtask_at_root(
        root,
        &["regenerate", "--model", "other.toml", "--out", "out"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let after: Vec<_> = tree(root)
        .into_iter()
        .filter(|(p, _)| !p.contains("/out"))
        .collect();
    assert!(after == before, "only out/ is written");
    assert!(root.join("out/src/dynamics.rs").is_file());
}

// ---------------------------------------------------------------- xtask arguments

#[test]
fn cli_no_task() {
    cli_row(
        "cli_no_task",
        &nothing,
        &[],
        2,
        &[
            "no task given; allowed: regenerate, bench-compile",
            "usage: cargo xtask",
        ],
    );
}

#[test]
fn cli_unknown_task() {
    cli_row(
        "cli_unknown_task",
        &nothing,
        &["regen"],
        2,
        &["unknown task \"regen\"; allowed: regenerate, bench-compile"],
    );
}

#[test]
fn cli_task_takes_no_arguments() {
    cli_row(
        "cli_task_takes_no_arguments",
        &nothing,
        &["bench-compile", "--release"],
        2,
        &["bench-compile takes no arguments, got \"--release\""],
    );
}

#[test]
fn bad_arguments() {
    cli_row(
        "bad_arguments",
        &nothing,
        &["regenerate", "--bogus"],
        2,
        &["unknown argument \"--bogus\"; allowed: --check, --model PATH, --out DIR"],
    );
}

#[test]
fn cli_missing_value() {
    cli_row(
        "cli_missing_value",
        &nothing,
        &["regenerate", "--model"],
        2,
        &["--model needs a path to a model file"],
    );
}

#[test]
fn cli_empty_value() {
    cli_row(
        "cli_empty_value",
        &good_model,
        &["regenerate", "--model", "arm.toml", "--out", ""],
        2,
        &["--out needs a directory for the generated crate"],
    );
}

#[test]
fn cli_model_without_out() {
    cli_row(
        "cli_model_without_out",
        &good_model,
        &["regenerate", "--model", "arm.toml"],
        2,
        &["--model needs --out DIR as well"],
    );
}

#[test]
fn cli_out_without_model() {
    cli_row(
        "cli_out_without_model",
        &nothing,
        &["regenerate", "--out", "out"],
        2,
        &["--out needs --model PATH as well"],
    );
}

#[test]
fn cli_out_is_a_file() {
    cli_row(
        "cli_out_is_a_file",
        &|d| {
            good_model(d);
            std::fs::write(d.join("out"), "keep").expect("write");
        },
        &["regenerate", "--model", "arm.toml", "--out", "out"],
        2,
        &[
            "--out out: exists and is not a directory",
            "give a directory",
        ],
    );
}

#[test]
fn cli_out_below_a_file() {
    cli_row(
        "cli_out_below_a_file",
        &|d| {
            good_model(d);
            std::fs::write(d.join("file"), "keep").expect("write");
        },
        &[
            "regenerate",
            "--model",
            "arm.toml",
            "--out",
            "file/out",
            "--check",
        ],
        2,
        &[
            "--out file/out: file is not a directory",
            "give a directory",
        ],
    );
}

#[test]
fn check_names_stale_files() {
    let dir = tempfile::tempdir().expect("temp dir");
    good_model(dir.path());
    let run = |check: bool| {
        let mut args = vec!["regenerate", "--model", "arm.toml", "--out", "out"];
        if check {
            args.push("--check");
        }
        xtask_in(dir.path(), &args)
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

/// Test names of `source` (functions right after `#[test]`).
fn tests_in(source: &str) -> Vec<String> {
    source
        .split("#[test]\nfn ")
        .skip(1)
        .filter_map(|s| s.split('(').next().map(str::to_string))
        .collect()
}

/// The table in docs/bad-input.md and these tests stay one to one (the tests of what works
/// are not rows).
#[test]
fn every_test_has_its_row_in_the_table() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/bad-input.md"))
            .expect("docs/bad-input.md");
    let not_rows = [
        "every_test_has_its_row_in_the_table",
        "good_model_generates",
        "extreme_allowed_values_generate",
        "unwritable_stdout_still_generates",
        "check_names_stale_files",
        "all_models_write_the_registry",
        "single_model_leaves_the_registry_alone",
    ];
    for name in tests_in(include_str!("bad_models.rs")) {
        if not_rows.contains(&name.as_str()) {
            continue;
        }
        let row = format!("`xtask/tests/bad_models.rs`: `{name}` |");
        assert!(
            doc.contains(&row),
            "docs/bad-input.md has no row for {name}"
        );
    }
}
