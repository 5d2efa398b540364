//! `bench-compile`: generation and release-compile time of the 19-coordinate stress model
//! (four flexible links, three modes each), which the generator must keep under 10 s and
//! 60 s on a 2-core machine.

use std::path::Path;
use std::process::{Command, ExitCode};
use std::time::Instant;
use xtask::single;

const MODEL: &str = "codegen/benches/chain4x3.toml";

/// Runs the measurement and prints the figures.
pub fn run(root: &Path) -> ExitCode {
    let dir = std::env::temp_dir().join(format!("flexarm-bench-compile-{}", std::process::id()));
    // Every file `regenerate --model` writes (its report times the generation), the manifest a
    // workspace of its own so the build does not attach to an enclosing one.
    let generation = match single(&root.join(MODEL), &dir) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let (dof, elapsed) = (generation.models[0].dof, generation.models[0].elapsed);
    let lines = generation
        .files
        .iter()
        .find(|f| f.path.ends_with("src/dynamics.rs"))
        .map_or(0, |f| f.contents.lines().count());
    let result = (|| -> std::io::Result<std::time::Duration> {
        for file in generation.files {
            std::fs::create_dir_all(file.path.parent().unwrap_or(&dir))?;
            let contents = if file.path == dir.join("Cargo.toml") {
                format!("{}\n[workspace]\n", file.contents)
            } else {
                file.contents
            };
            std::fs::write(&file.path, contents)?;
        }
        let start = Instant::now();
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["build", "--release", "--quiet", "--manifest-path"])
            .arg(dir.join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", dir.join("target"))
            .status()?;
        if !status.success() {
            return Err(std::io::Error::other(format!(
                "cargo build failed: {status}"
            )));
        }
        Ok(start.elapsed())
    })();
    let _ = std::fs::remove_dir_all(&dir);
    match result {
        Ok(compile) => {
            say!("{MODEL}: {dof} coordinates");
            say!(
                "  generation: {:.1} ms (this build profile)",
                elapsed.as_secs_f64() * 1e3
            );
            say!(
                "  release compile of the generated crate: {:.1} s",
                compile.as_secs_f64()
            );
            say!("  generated lines: {lines}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}
