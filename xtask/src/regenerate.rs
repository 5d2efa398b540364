//! `regenerate`: model files → generated crates, or a check that the checked-in ones are fresh.

use flexarm_codegen::{generate, Model};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Parsed command line of `regenerate`.
pub struct Options {
    check: bool,
    single: Option<(PathBuf, PathBuf)>,
}

impl Options {
    /// Parses the arguments after `regenerate`.
    pub fn parse(args: &[String]) -> Result<Options, String> {
        let mut check = false;
        let mut model = None;
        let mut out = None;
        let mut it = args.iter();
        while let Some(a) = it.next() {
            match a.as_str() {
                "--check" => check = true,
                "--model" => {
                    model = Some(PathBuf::from(
                        it.next()
                            .filter(|v| !v.is_empty())
                            .ok_or("--model needs a path to a model file")?,
                    ))
                }
                "--out" => {
                    out = Some(PathBuf::from(
                        it.next()
                            .filter(|v| !v.is_empty())
                            .ok_or("--out needs a directory for the generated crate")?,
                    ))
                }
                other => {
                    return Err(format!(
                        "unknown argument {other:?}; allowed: --check, --model PATH, --out DIR"
                    ))
                }
            }
        }
        let single = match (model, out) {
            (Some(m), Some(o)) => Some((m, o)),
            (None, None) => None,
            (Some(_), None) => return Err("--model needs --out DIR as well".into()),
            (None, Some(_)) => return Err("--out needs --model PATH as well".into()),
        };
        Ok(Options { check, single })
    }
}

/// Workspace root (the parent of this crate's directory).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

/// Why `dir` cannot hold a generated crate without even trying: it, or the nearest of its
/// ancestors that exists, is not a directory.
fn unusable_out_dir(dir: &Path) -> Option<String> {
    let existing = dir.ancestors().find(|a| a.exists())?;
    if existing.is_dir() {
        None
    } else if existing == dir {
        Some("exists and is not a directory".into())
    } else {
        Some(format!("{} is not a directory", existing.display()))
    }
}

/// `s` with control characters and bidirectional overrides escaped, for the model path
/// written into the generated files' header comments.
fn printable(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() || matches!(c, '\u{2028}' | '\u{2029}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}') {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// Runs the task.
pub fn run(opts: &Options) -> ExitCode {
    if let Some((_, out)) = &opts.single {
        if let Some(why) = unusable_out_dir(out) {
            eprintln!(
                "error: --out {}: {why}; give a directory for the generated crate (created if missing)",
                printable(&out.display().to_string())
            );
            return ExitCode::from(2);
        }
    }
    let jobs: Vec<(PathBuf, String, PathBuf)> = match &opts.single {
        Some((model, out)) => vec![(
            model.clone(),
            printable(&model.display().to_string()),
            out.clone(),
        )],
        None => {
            let root = workspace_root();
            let models = root.join("models");
            let mut files: Vec<PathBuf> = match std::fs::read_dir(&models) {
                Ok(rd) => rd
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                    .collect(),
                Err(e) => {
                    eprintln!("error: cannot list {}: {e}", models.display());
                    return ExitCode::from(2);
                }
            };
            files.sort();
            files
                .into_iter()
                .map(|f| {
                    let stem = f
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or_default()
                        .to_string();
                    (f.clone(), format!("models/{stem}.toml"), models.join(&stem))
                })
                .collect()
        }
    };
    let mut stale = Vec::new();
    for (path, source, out) in &jobs {
        let model = match Model::from_file(path) {
            Ok(m) => m,
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        };
        let start = Instant::now();
        let (_, krate) = generate(&model, source);
        let elapsed = start.elapsed();
        say!(
            "{source}: {} coordinates, generated in {:.1} ms",
            model.dof(),
            elapsed.as_secs_f64() * 1e3
        );
        for (name, c) in &krate.counts {
            say!(
                "  {name:>2}: {:>4} adds, {:>4} muls, {:>2} trig ({} ops after CSE)",
                c.adds,
                c.muls,
                c.trig,
                c.total()
            );
        }
        for (file, contents) in [
            (out.join("Cargo.toml"), &krate.cargo_toml),
            (out.join("src/lib.rs"), &krate.lib_rs),
            (out.join("src/dynamics.rs"), &krate.dynamics_rs),
        ] {
            match ensure_file_contents(&file, contents, opts.check) {
                Ok(true) => {}
                Ok(false) => stale.push(file),
                Err(e) => {
                    eprintln!("error: cannot write {}: {e}", file.display());
                    return ExitCode::from(2);
                }
            }
        }
    }
    if !stale.is_empty() {
        for f in &stale {
            eprintln!("stale: {}", f.display());
        }
        eprintln!("generated code differs from the model files; run `cargo xtask regenerate` and review with `cargo insta review`");
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}

/// Writes `contents` unless the file already holds it; in check mode only compares.
/// Returns whether the file is (now) up to date.
fn ensure_file_contents(path: &Path, contents: &str, check: bool) -> std::io::Result<bool> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == contents) {
        return Ok(true);
    }
    if check {
        return Ok(false);
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, contents)?;
    std::fs::rename(&tmp, path)?;
    Ok(true)
}
