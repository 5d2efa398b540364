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

/// Every workspace member's directory and parsed manifest (`models/*` expanded).
fn members() -> Vec<(PathBuf, toml::Table)> {
    let root = workspace_root();
    let manifest: toml::Table = std::fs::read_to_string(root.join("Cargo.toml"))
        .expect("Cargo.toml")
        .parse()
        .expect("TOML");
    let mut dirs = Vec::new();
    for m in manifest["workspace"]["members"]
        .as_array()
        .expect("members")
    {
        let m = m.as_str().expect("a path");
        match m.strip_suffix("/*") {
            Some(parent) => {
                for e in std::fs::read_dir(root.join(parent)).expect("dir").flatten() {
                    if e.path().join("Cargo.toml").is_file() {
                        dirs.push(e.path());
                    }
                }
            }
            None => dirs.push(root.join(m)),
        }
    }
    dirs.sort();
    dirs.into_iter()
        .map(|d| {
            let text = std::fs::read_to_string(d.join("Cargo.toml")).expect("Cargo.toml");
            (d, text.parse().expect("TOML"))
        })
        .collect()
}

/// `key = false` in `table`.
fn off(table: Option<&toml::Value>, key: &str) -> bool {
    table
        .and_then(|t| t.get(key))
        .and_then(toml::Value::as_bool)
        == Some(false)
}

/// Whether `text`'s doc comments open a code block that rustdoc would run (its fence has no
/// language, or `rust` or a rustdoc attribute; `text` and other languages are not run).
fn has_doc_example(text: &str) -> bool {
    let mut open = false;
    for line in text.lines() {
        let doc = line.trim_start();
        let Some(fence) = doc
            .strip_prefix("///")
            .or_else(|| doc.strip_prefix("//!"))
            .map(str::trim)
            .and_then(|d| d.strip_prefix("```"))
        else {
            continue;
        };
        if open {
            open = false;
            continue;
        }
        open = true;
        let runs = fence.is_empty()
            || fence.split(',').map(str::trim).any(|w| {
                matches!(
                    w,
                    "rust"
                        | "no_run"
                        | "should_panic"
                        | "compile_fail"
                        | "edition2021"
                        | "edition2024"
                )
            });
        if runs {
            return true;
        }
    }
    false
}

/// A target that cargo does not test (`test = false`, `doctest = false`, `autotests = false`)
/// has nothing that would have run: no `#[test]` or `#[cfg(test)]`, no runnable doc example,
/// and every file of `tests/` is a module of a declared test binary. A test written there
/// would otherwise pass by never running.
#[test]
fn targets_cargo_does_not_test_have_no_tests() {
    let members = members();
    assert!(members.len() > 10, "{} members", members.len());
    for (dir, manifest) in &members {
        let name = dir.display();
        let bins: Vec<&toml::Value> = manifest
            .get("bin")
            .and_then(toml::Value::as_array)
            .map(|b| b.iter().collect())
            .unwrap_or_default();
        let bin_paths: Vec<PathBuf> = bins
            .iter()
            .filter_map(|b| b.get("path").and_then(toml::Value::as_str))
            .map(|p| dir.join(p))
            .collect();
        let mut lib_sources = Vec::new();
        sources(&dir.join("src"), &mut lib_sources);
        lib_sources.retain(|f| !bin_paths.contains(f) && !f.ends_with("src/main.rs"));
        let lib = manifest.get("lib");
        for f in &lib_sources {
            let text = std::fs::read_to_string(f).expect("source");
            if off(lib, "test") {
                assert!(
                    !text.contains("#[test]") && !text.contains("#[cfg(test)]"),
                    "{} has tests, but {name}'s [lib] has test = false",
                    f.display()
                );
            }
            if off(lib, "doctest") {
                assert!(
                    !has_doc_example(&text),
                    "{} has a doc example, but {name}'s [lib] has doctest = false",
                    f.display()
                );
            }
        }
        for (bin, path) in bins.iter().zip(&bin_paths) {
            if off(Some(bin), "test") {
                let text = std::fs::read_to_string(path).expect("bin source");
                assert!(
                    !text.contains("#[test]") && !text.contains("#[cfg(test)]"),
                    "{} has tests, but its [[bin]] has test = false",
                    path.display()
                );
            }
        }
        if off(manifest.get("package"), "autotests") {
            let mains: Vec<String> = manifest
                .get("test")
                .and_then(toml::Value::as_array)
                .expect("autotests = false declares its [[test]] binaries")
                .iter()
                .map(|t| {
                    let path = t["path"].as_str().expect("[[test]] path");
                    std::fs::read_to_string(dir.join(path)).expect("test main")
                })
                .collect();
            for e in std::fs::read_dir(dir.join("tests"))
                .expect("tests/")
                .flatten()
            {
                let path = e.path();
                let Some(stem) = path
                    .extension()
                    .is_some_and(|x| x == "rs")
                    .then(|| path.file_stem().and_then(|s| s.to_str()))
                    .flatten()
                else {
                    continue;
                };
                let declared = format!("mod {stem};");
                assert!(
                    stem == "main" || mains.iter().any(|m| m.contains(&declared)),
                    "{} is in no test binary of {name} (autotests = false): add `{declared}`",
                    path.display()
                );
            }
        }
    }
}
