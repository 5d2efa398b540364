//! The `flexarm` command line.
//!
//! Exit codes: 0 success, 1 a run that failed (divergence, singular matrix, output error),
//! 2 bad input (clap's usage errors included).

use clap::{Parser, Subcommand};
use flexarm::scenario::Scenario;
use flexarm::simulate::{self, SimError};
use flexarm::{eval, models, with_model};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "flexarm",
    version,
    about = "Flexible space manipulator dynamics and control"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print M0, Cm, H0, CH and K of a model at one state as JSON.
    Eval {
        /// Model name: shen2023, chain3, chain4 or rigid2.
        #[arg(long)]
        model: String,
        /// Generalized coordinates ζ, comma-separated, in the model's order.
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true
        )]
        zeta: Vec<f64>,
        /// Generalized velocities ζ̇, comma-separated.
        #[arg(
            long = "zeta-dot",
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true
        )]
        zeta_dot: Vec<f64>,
    },
    /// Run every profile of the paper reproduction (scenarios/paper, scenarios/improved):
    /// per-run outputs, DIR/summary.json and DIR/report.md.
    Reproduce {
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// Directory holding the profile directories.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        /// Cap every run's simulated duration (s), for quick looks.
        #[arg(long)]
        duration: Option<f64>,
    },
    /// Simulate a scenario file; writes DIR/trajectory.csv and DIR/summary.json.
    Simulate {
        /// Scenario file (TOML), e.g. scenarios/open-loop/sinusoid.toml.
        scenario: PathBuf,
        /// Output directory (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
}

fn simulate(path: &std::path::Path, out: &std::path::Path) -> ExitCode {
    let scenario = match Scenario::from_file(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(scenario.samples as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let result = simulate::run_scenario(&scenario, &mut progress);
    bar.finish_and_clear();
    let outcome = match result {
        Err(SimError::Input(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            return ExitCode::from(1);
        }
        Ok(o) => o,
    };
    if let Err(e) = simulate::write_outputs(out, &outcome) {
        eprintln!("error: {e}");
        return ExitCode::from(1);
    }
    let s = &outcome.summary;
    eprintln!(
        "{}: {} s simulated in {:.2} s ({} right-hand sides); max |px| {:.1e}, |py| {:.1e}, |l0| {:.1e}",
        path.display(),
        s.duration,
        s.wall_s,
        s.evaluations,
        s.max_abs_px,
        s.max_abs_py,
        s.max_abs_l0
    );
    ExitCode::SUCCESS
}

fn reproduce(
    scenarios: &std::path::Path,
    out: &std::path::Path,
    duration: Option<f64>,
) -> ExitCode {
    if let Some(d) = duration {
        if !(d.is_finite() && d > 0.0) {
            eprintln!("error: --duration: must be a time in s > 0, got {d}");
            return ExitCode::from(2);
        }
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let start = std::time::Instant::now();
    match flexarm::reproduce::reproduce(scenarios, &["paper", "improved"], out, threads, duration) {
        Ok(all) => {
            let runs: usize = all.values().map(|p| p.len()).sum();
            eprintln!(
                "{runs} runs in {:.2} s; see {}/report.md",
                start.elapsed().as_secs_f64(),
                out.display()
            );
            ExitCode::SUCCESS
        }
        Err(SimError::Input(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Simulate { scenario, out } => simulate(&scenario, &out),
        Command::Reproduce {
            out,
            scenarios,
            duration,
        } => reproduce(&scenarios, &out, duration),
        Command::Eval {
            model,
            zeta,
            zeta_dot,
        } => {
            let result = with_model!(model.as_str(), |M, N| eval::evaluate::<M, N>(
                &zeta, &zeta_dot
            ));
            match result {
                None => {
                    eprintln!(
                        "error: --model: unknown model {model:?}; allowed: {}",
                        models::NAMES.join(", ")
                    );
                    ExitCode::from(2)
                }
                Some(Err(e)) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
                Some(Ok(ev)) => match serde_json::to_string(&ev) {
                    Ok(json) => {
                        println!("{json}");
                        ExitCode::SUCCESS
                    }
                    Err(e) => {
                        eprintln!("error: cannot serialise the result: {e}");
                        ExitCode::from(1)
                    }
                },
            }
        }
    }
}
