//! `regenerate`: model files → generated crates, or a check that the checked-in ones are fresh.

use flexarm_codegen::mode_convergence::{REFERENCE_MODES, TOLERANCE};
use flexarm_input::unusable_out_dir;
use std::path::PathBuf;
use std::process::ExitCode;
use xtask::{printable, workspace_root};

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

/// Runs the task: generates in memory ([`xtask::single`] or [`xtask::workspace`]), reports,
/// then writes the files or, with `--check`, names the stale ones.
pub fn run(opts: &Options) -> ExitCode {
    let generation = match &opts.single {
        Some((model, out)) => {
            if let Some(why) = unusable_out_dir(out) {
                eprintln!(
                    "error: --out {}: {why}; give a directory for the generated crate (created if missing)",
                    printable(&out.display().to_string())
                );
                return ExitCode::from(2);
            }
            xtask::single(model, out)
        }
        None => xtask::workspace(&workspace_root()),
    };
    let generation = match generation {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    for m in &generation.models {
        say!(
            "{}: {} coordinates, generated in {:.1} ms",
            m.source,
            m.dof,
            m.elapsed.as_secs_f64() * 1e3
        );
        for (name, c) in &m.counts {
            say!(
                "  {name:>2}: {:>4} adds, {:>4} muls, {:>2} trig ({} ops after CSE)",
                c.adds,
                c.muls,
                c.trig,
                c.total()
            );
        }
        let rows = m.convergence.rows();
        if !rows.is_empty() {
            say!(
                "  modes at θ = 0 (rad/s, {:.1} ms): this file's vs {} per flexible link",
                m.convergence_elapsed.as_secs_f64() * 1e3,
                REFERENCE_MODES
            );
            for (kind, k, w, r, rel) in &rows {
                let flag = if rel.abs() > TOLERANCE {
                    "  unconverged"
                } else {
                    ""
                };
                say!(
                    "    joints {kind} {:>2}: {w:>12.4} vs {r:>12.4} ({:+.1} %){flag}",
                    k + 1,
                    100.0 * rel
                );
            }
        }
        if let Some(w) = m.convergence_warning() {
            eprintln!("warning: {w}");
        }
    }
    if opts.check {
        let stale = generation.stale();
        if !stale.is_empty() {
            for line in stale.lines() {
                eprintln!("{line}");
            }
            eprintln!("generated code differs from the model files; run `cargo xtask regenerate` and review with `cargo insta review`");
            return ExitCode::from(1);
        }
        return ExitCode::SUCCESS;
    }
    match generation.write() {
        Ok(left) => {
            for dir in left {
                eprintln!("warning: {dir} holds files regenerate did not write; remove it by hand (a workspace member without Cargo.toml breaks the build)");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
