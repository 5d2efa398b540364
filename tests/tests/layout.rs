//! The runtime's layout holds what ARCHITECTURE.md says: the library `flexarm` carries no CLI,
//! plotting or progress-bar crate and no dependency outside its allowed list, and its modules
//! depend downwards only (no import cycle).

use flexarm_tests::workspace_root;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The runtime's modules, lowest first: each may name only modules before it.
const LAYERS: [&str; 7] = [
    "numerics", "model", "dynamics", "control", "sim", "scenario", "catalog",
];

/// Every dependency the library may have, and why: a new one is a decision, made here.
const LIBRARY_DEPENDENCIES: [(&str, &str); 8] = [
    (
        "flexarm-input",
        "reading model and scenario files with located errors",
    ),
    ("serde", "the scenario schema and the run outputs"),
    ("serde_json", "summary.json and the trajectory files"),
    ("thiserror", "the typed errors"),
    (
        "nalgebra",
        "fixed-size linear algebra in the control loop (no allocation per step)",
    ),
    (
        "faer",
        "design-time eigendecompositions (dynamics::modal_analysis); default features off: \
         no rayon threads, rand, npy or sparse code in a flight library",
    ),
    (
        "rand_chacha",
        "the seeded, portable noise stream of sim::sensors (the same numbers on every platform)",
    ),
    (
        "rand_distr",
        "Gaussian sensor noise (sim::sensors), on that stream",
    ),
];

#[test]
fn the_library_links_no_cli_plotting_or_progress_crate() {
    let manifest = std::fs::read_to_string(workspace_root().join("runtime/Cargo.toml"))
        .expect("runtime/Cargo.toml");
    let manifest: toml::Table = manifest.parse().expect("TOML");
    let deps = manifest["dependencies"].as_table().expect("[dependencies]");
    for banned in ["clap", "plotters", "indicatif", "image"] {
        assert!(
            !deps.contains_key(banned),
            "runtime/Cargo.toml depends on {banned}"
        );
    }
    let allowed: BTreeSet<&str> = LIBRARY_DEPENDENCIES.iter().map(|(name, _)| *name).collect();
    let actual: BTreeSet<&str> = deps.keys().map(String::as_str).collect();
    assert_eq!(
        actual, allowed,
        "runtime/Cargo.toml's [dependencies] differ from the allowed list (with reasons) here"
    );
    // faer's entry, in the library's manifest or (`workspace = true`) the workspace's.
    let mut faer = deps["faer"].as_table().expect("faer = { … }").clone();
    if faer.get("workspace").and_then(toml::Value::as_bool) == Some(true) {
        let root =
            std::fs::read_to_string(workspace_root().join("Cargo.toml")).expect("Cargo.toml");
        let root: toml::Table = root.parse().expect("TOML");
        faer = root["workspace"]["dependencies"]["faer"]
            .as_table()
            .expect("[workspace.dependencies] faer = { … }")
            .clone();
    }
    assert_eq!(
        faer.get("default-features").and_then(toml::Value::as_bool),
        Some(false),
        "faer's default features (rayon, rand, npy, sparse) stay off"
    );
    assert!(
        faer.get("features").is_none(),
        "faer needs no feature: {faer:?}"
    );
}

/// The Rust files of `path`: the file itself, or every one below the directory.
fn sources(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        for entry in std::fs::read_dir(path).expect("dir").flatten() {
            sources(&entry.path(), out);
        }
    } else if path.is_file() && path.extension().is_some_and(|e| e == "rs") {
        out.push(path.to_path_buf());
    }
}

/// The `crate::<module>` names in `text` (comments included: a doc link is a dependency too;
/// `$crate::` in macros is not a use).
fn references(text: &str, out: &mut BTreeSet<String>) {
    for (i, _) in text.match_indices("crate::") {
        let name: String = text[i + "crate::".len()..]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !text[..i].ends_with('$') && !name.is_empty() {
            out.insert(name);
        }
    }
}

#[test]
fn runtime_modules_depend_downwards_only() {
    let src = workspace_root().join("runtime/src");
    for (level, module) in LAYERS.iter().enumerate() {
        let mut files = Vec::new();
        sources(&src.join(module), &mut files);
        sources(&src.join(format!("{module}.rs")), &mut files);
        assert!(!files.is_empty(), "no module {module}");
        let mut used = BTreeSet::new();
        for f in &files {
            references(&std::fs::read_to_string(f).expect("source"), &mut used);
        }
        for name in used {
            if let Some(other) = LAYERS.iter().position(|m| *m == name) {
                assert!(
                    other <= level,
                    "runtime module {module} uses crate::{name}, which sits above it ({LAYERS:?})"
                );
            }
        }
    }
}

/// The crates a Python binding brings; only `flexarm-python` may reach them.
const PYTHON_CRATES: [&str; 6] = [
    "pyo3",
    "pyo3-build-config",
    "pyo3-ffi",
    "pyo3-macros",
    "numpy",
    "ndarray",
];

/// Every package `root` reaches in Cargo.lock (itself included).
fn locked_closure(lock: &toml::Table, root: &str) -> BTreeSet<String> {
    let packages = lock["package"].as_array().expect("[[package]]");
    let deps_of = |name: &str| -> Vec<String> {
        packages
            .iter()
            .filter(|p| p["name"].as_str() == Some(name))
            .flat_map(|p| {
                p.get("dependencies")
                    .and_then(toml::Value::as_array)
                    .cloned()
                    .unwrap_or_default()
            })
            // "name" or "name version" when two versions are locked.
            .filter_map(|d| {
                d.as_str()
                    .map(|s| s.split(' ').next().unwrap_or(s).to_string())
            })
            .collect()
    };
    let mut seen = BTreeSet::new();
    let mut todo = vec![root.to_string()];
    while let Some(name) = todo.pop() {
        if seen.insert(name.clone()) {
            todo.extend(deps_of(&name));
        }
    }
    seen
}

#[test]
fn the_python_bindings_stay_in_their_crate() {
    let lock = std::fs::read_to_string(workspace_root().join("Cargo.lock")).expect("Cargo.lock");
    let lock: toml::Table = lock.parse().expect("TOML");
    let python = locked_closure(&lock, "flexarm-python");
    for krate in ["pyo3", "numpy"] {
        assert!(python.contains(krate), "flexarm-python binds with {krate}");
    }
    for library in [
        "flexarm",
        "flexarm-input",
        "flexarm-registry",
        "flexarm-cli",
        "flexarm-codegen",
    ] {
        let reached = locked_closure(&lock, library);
        assert!(reached.len() > 1, "{library} is in Cargo.lock");
        for krate in PYTHON_CRATES.iter().chain(&["flexarm-python"]) {
            assert!(
                !reached.contains(*krate),
                "{library} reaches {krate}: the bindings must add nothing to a library's tree"
            );
        }
    }
    // And `cargo test --workspace` needs no Python: PyO3 and NumPy are optional, behind the
    // `python` feature that only maturin (pyproject.toml) turns on.
    let manifest = std::fs::read_to_string(workspace_root().join("runtime/python/Cargo.toml"))
        .expect("runtime/python/Cargo.toml");
    let manifest: toml::Table = manifest.parse().expect("TOML");
    for krate in ["pyo3", "numpy"] {
        assert_eq!(
            manifest["dependencies"][krate]["optional"].as_bool(),
            Some(true),
            "{krate} is optional"
        );
    }
    let features = manifest["features"].as_table().expect("[features]");
    assert!(!features.contains_key("default"), "no default features");
    let pyproject = std::fs::read_to_string(workspace_root().join("runtime/python/pyproject.toml"))
        .expect("pyproject.toml");
    let pyproject: toml::Table = pyproject.parse().expect("TOML");
    assert_eq!(
        pyproject["tool"]["maturin"]["features"].as_array(),
        Some(&vec![toml::Value::from("python")]),
        "maturin builds with the python feature"
    );
}
