//! Project tasks: `cargo xtask regenerate [--check] [--model PATH --out DIR]` and
//! `cargo xtask bench-compile`.
//!
//! Exit codes: 0 success, 1 stale generated files (with `--check`), 2 bad input.
//!
//! Without `--model`, `regenerate` writes `models/<name>/` for every `models/<name>.toml` and
//! the registry crate's `runtime/registry/Cargo.toml` and `src/generated.rs` (the workspace
//! root is this crate's parent, or `XTASK_WORKSPACE_ROOT`); `--model PATH --out DIR` writes one
//! crate and leaves the registry alone. The generation itself is the `xtask` library.

/// `println!` that ignores a closed stdout (`cargo xtask regenerate | head`): the report is
/// for people, the generated files are what counts, and `println!` would panic.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod bench_compile;
mod regenerate;

use std::process::ExitCode;

const USAGE: &str =
    "usage: cargo xtask regenerate [--check] [--model PATH --out DIR], or cargo xtask bench-compile";

const HELP: &str = "\
Project tasks of the flexarm workspace.

Usage: cargo xtask <TASK> [OPTIONS]

Tasks:
  regenerate      models/*.toml -> models/<name>/ crates and the runtime/registry crate
  bench-compile   time the generation and release compile of a 19-coordinate stress model

Run `cargo xtask <TASK> --help` for a task's options.";

const REGENERATE_HELP: &str = "\
Generate the dynamics crates from model files.

Usage: cargo xtask regenerate [--check] [--model PATH --out DIR]

Without --model: every models/<name>.toml becomes models/<name>/ (crate flexarm-model-<name>)
and runtime/registry (the models by name, what `flexarm --model` accepts) is rewritten, so a
new model file needs nothing else; a crate whose model file is gone is removed.

Options:
  --check         write nothing; exit 1 naming every stale generated file
  --model PATH    generate one model file ...
  --out DIR       ... into DIR (created if missing); the registry is left alone
  -h, --help      print this help";

const BENCH_COMPILE_HELP: &str = "\
Time the generation and release compile of codegen/benches/chain4x3.toml (four flexible links,
three modes each: 19 coordinates) in a workspace of its own.

Usage: cargo xtask bench-compile";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let help = |text: &str| {
        say!("{text}");
        ExitCode::SUCCESS
    };
    let asks_help = |a: Option<&String>| a.is_some_and(|a| a == "--help" || a == "-h");
    // Bad arguments: one line (what is wrong; the usage), exit code 2.
    let bad = |message: String| {
        eprintln!("error: {message}; {USAGE}");
        ExitCode::from(2)
    };
    match args.first().map(String::as_str) {
        Some("--help" | "-h" | "help") => help(HELP),
        Some("regenerate") if asks_help(args.get(1)) => help(REGENERATE_HELP),
        Some("bench-compile") if asks_help(args.get(1)) => help(BENCH_COMPILE_HELP),
        Some("regenerate") => match regenerate::Options::parse(&args[1..]) {
            Ok(opts) => regenerate::run(&opts),
            Err(message) => bad(message),
        },
        Some("bench-compile") => match args.get(1) {
            None => bench_compile::run(&xtask::workspace_root()),
            Some(extra) => bad(format!("bench-compile takes no arguments, got {extra:?}")),
        },
        Some(other) => bad(format!(
            "unknown task {other:?}; allowed: regenerate, bench-compile"
        )),
        None => bad("no task given; allowed: regenerate, bench-compile".into()),
    }
}
