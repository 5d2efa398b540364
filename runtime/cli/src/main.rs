//! The `flexarm` command line.
//!
//! Exit codes: 0 success, 1 a run that failed (divergence, singular matrix, output error),
//! 2 bad input (clap's usage errors included), each with one line on stderr.

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};
use flexarm::catalog::AnyModel;
use flexarm::input::unusable_out_dir;
use flexarm::model::evaluation::Evaluation;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::SimError;
use flexarm::sim::output::{write_failure, write_outputs, FailedSummary};
use flexarm_cli::modes::ModesError;
use flexarm_cli::reproduce::{self, ReproduceError, PROFILES};
use flexarm_cli::sweep::campaign::Campaign;
use flexarm_cli::sweep::manifest::Shard;
use flexarm_cli::sweep::{merge, runner, SweepError};
use std::io::{IsTerminal, Write as _};
use std::path::{Path, PathBuf};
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
    /// Print M0, Cm, H0, CH, K and the payload point with its Jacobian of a model at one state
    /// as JSON (and M, H at --payload).
    Eval {
        /// A registered model (models/*.toml, registered by `cargo xtask regenerate`).
        #[arg(long, help = model_help())]
        model: String,
        /// Generalized coordinates ζ, comma-separated, in the model's order.
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true,
            value_parser = number
        )]
        zeta: Vec<f64>,
        /// Generalized velocities ζ̇, comma-separated.
        #[arg(
            long = "zeta-dot",
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true,
            value_parser = number
        )]
        zeta_dot: Vec<f64>,
        /// Payload mass (kg): also print M = M0 + m·Cm and H = H0 + m·CH.
        #[arg(long, allow_hyphen_values = true, value_parser = number)]
        payload: Option<f64>,
    },
    /// Print a model's joints-held and joints-free modes at one configuration (q = 0): their
    /// frequencies, each link's share of their strain energy, and the mode-count convergence
    /// check at θ = 0 (docs/model.md §1.8).
    Modes {
        /// A registered model (models/*.toml, registered by `cargo xtask regenerate`).
        #[arg(long, help = model_help())]
        model: String,
        /// Joint angles θ (rad), comma-separated, joint 1 first [default: all 0].
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_parser = number
        )]
        theta: Option<Vec<f64>>,
        /// Payload mass (kg) at the payload point.
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = number)]
        payload: f64,
        /// Print the report as JSON (every mode's shape and joint motion included).
        #[arg(long)]
        json: bool,
    },
    /// Run every profile of the paper reproduction (scenarios/paper, scenarios/improved,
    /// scenarios/capture, scenarios/stiffness): per-run outputs, DIR/summary.json and
    /// DIR/report.md.
    Reproduce {
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// Directory holding the profile directories.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        /// Cap every run's simulated duration (s), for quick looks.
        #[arg(long, allow_hyphen_values = true, value_parser = number)]
        duration: Option<f64>,
    },
    /// Run a campaign (campaigns/*.toml: grids and Monte-Carlo dispersions of scenario fields,
    /// per variant) on all cores: DIR/runs.csv (one row per run), DIR/summary.json
    /// (percentiles per variant and axis bin), DIR/plots/; resumes an interrupted sweep.
    Sweep(SweepArgs),
    /// Simulate a scenario file; writes DIR/trajectory.csv and DIR/summary.json.
    Simulate {
        /// Scenario file (TOML), e.g. scenarios/open-loop/sinusoid.toml.
        scenario: PathBuf,
        /// Output directory (created if missing) [default: results/<scenario file stem>].
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// Campaign file (TOML), e.g. campaigns/payload.toml.
    #[arg(required = true)]
    campaign: Option<PathBuf>,
    /// Output directory (created if missing; an interrupted sweep into it resumes).
    #[arg(long, required = true)]
    out: Option<PathBuf>,
    /// Run only shard I of N (0 ≤ I < N: runs whose index ≡ I mod N), e.g. an array job's
    /// task; join the shards with `flexarm sweep merge`.
    #[arg(long, default_value = "0/1", value_parser = shard)]
    shard: Shard,
    /// Worker threads [default: every core].
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    jobs: Option<u16>,
    /// Also write every run's trajectory.csv and summary.json under DIR/runs/<index>/.
    #[arg(long)]
    keep_trajectories: bool,
}

#[derive(Subcommand)]
enum SweepCommand {
    /// Join the shard directories of one campaign into its whole result (runs.csv,
    /// summary.json, plots/); refused unless every run is in exactly one shard and all share
    /// the campaign's hash.
    Merge {
        /// The shards' --out directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory for the whole campaign.
        #[arg(long)]
        out: PathBuf,
    },
}

/// `--shard I/N`.
fn shard(s: &str) -> Result<Shard, String> {
    Shard::parse(s)
}

/// `--model`'s help: the registered models, from the registry `cargo xtask regenerate` writes.
fn model_help() -> String {
    format!(
        "Model name, one of the registered models (models/*.toml): {}",
        flexarm_registry::NAMES.join(", ")
    )
}

/// The registered model named by a scenario or `--model`.
fn find_model(name: &str) -> Result<&'static dyn AnyModel, String> {
    flexarm_registry::find(name).ok_or_else(|| flexarm_registry::unknown(name))
}

/// A number argument (NaN and infinities pass here and are rejected with the argument's
/// meaning by the command).
fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse()
        .map_err(|_| "not a number; give decimal numbers such as 0.5 or -1e-3".to_string())
}

/// Bad command-line input: one line naming the argument and what is allowed, exit code 2.
fn bad_argument(arg: &str, value: &Path, why: &str, allowed: &str) -> ExitCode {
    eprintln!("error: {arg} {}: {why}; {allowed}", value.display());
    ExitCode::from(2)
}

/// clap's error (usage, unknown argument, invalid value) as one line: what is wrong, its
/// tips and the usage of the command concerned.
fn one_line_usage_error(e: &clap::Error) -> String {
    let allowed = "allowed commands: eval, modes, reproduce, simulate, sweep (flexarm --help)";
    if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        // A bare `flexarm`: clap would print the whole help.
        return format!("no command given; {allowed}");
    }
    let rendered = e.render().to_string();
    let mut lines = rendered.lines();
    let mut message = lines
        .next()
        .unwrap_or_default()
        .trim()
        .trim_start_matches("error: ")
        .to_string();
    let (mut listed, mut tips, mut usage) = (Vec::new(), Vec::new(), None);
    for line in lines.map(str::trim) {
        if line.is_empty() || line.starts_with("For more information") {
            continue;
        }
        if let Some(u) = line.strip_prefix("Usage: ") {
            usage = Some(u.to_string());
        } else if line.starts_with("tip:") {
            tips.push(line.to_string());
        } else {
            listed.push(line.to_string());
        }
    }
    if !listed.is_empty() {
        message = format!("{} {}", message, listed.join(", "));
    }
    for t in tips {
        message = format!("{message}; {t}");
    }
    // The command, when the first argument names one (there are no global options).
    let named = std::env::args()
        .nth(1)
        .filter(|a| ["eval", "modes", "reproduce", "simulate", "sweep"].contains(&a.as_str()));
    match (e.kind(), named, usage) {
        (ErrorKind::InvalidSubcommand | ErrorKind::MissingSubcommand, _, _) => {
            format!("{message}; {allowed}")
        }
        (_, _, Some(u)) if u != "flexarm <COMMAND>" => format!("{message}; usage: {u}"),
        (_, Some(sub), _) => {
            let mut cli = Cli::command();
            cli.build();
            match cli.find_subcommand_mut(&sub) {
                Some(c) => {
                    // A command with subcommands has one usage line per form.
                    let u = c.render_usage().to_string();
                    let forms: Vec<&str> = u.lines().map(str::trim).collect();
                    format!(
                        "{message}; {}",
                        forms.join(" or ").replacen("Usage: ", "usage: ", 1)
                    )
                }
                None => message,
            }
        }
        _ => {
            format!("{message}; usage: flexarm eval|modes|reproduce|simulate|sweep ... (flexarm --help)")
        }
    }
}

fn simulate(path: &Path, out: Option<&Path>) -> ExitCode {
    let scenario = match Scenario::from_file(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let default_out;
    let defaulted = out.is_none();
    let out = match out {
        Some(o) => o,
        None => {
            let stem = path.file_stem().unwrap_or_default();
            default_out = Path::new("results").join(stem);
            &default_out
        }
    };
    if let Some(why) = unusable_out_dir(out) {
        let (arg, allowed) = if defaulted {
            ("--out (default)", "give --out DIR, a directory for trajectory.csv and summary.json (created if missing)")
        } else {
            (
                "--out",
                "give a directory for trajectory.csv and summary.json (created if missing)",
            )
        };
        return bad_argument(arg, out, &why, allowed);
    }
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(scenario.run.samples as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let result = flexarm_registry::run_scenario(&scenario, &mut progress);
    bar.finish_and_clear();
    let outcome = match result {
        Err(e @ (SimError::Input(_) | SimError::Mismatch { .. })) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        Err(e) => {
            // A failed run still writes its summary, with the reason.
            let written = match FailedSummary::of(&scenario.run.label, &scenario.model, &e) {
                Some(failed) => match write_failure(out, &failed) {
                    Ok(()) => format!("; wrote {} (failed)", out.join("summary.json").display()),
                    Err(e) => format!("; {e}"),
                },
                None => String::new(),
            };
            eprintln!("error: {}: {e}{written}", path.display());
            return ExitCode::from(1);
        }
        Ok(o) => o,
    };
    if let Err(e) = write_outputs(out, &outcome) {
        eprintln!("error: {e}");
        return ExitCode::from(1);
    }
    let s = &outcome.summary;
    let momenta = match (s.max_abs_px, s.max_abs_py, s.max_abs_l0) {
        (Some(px), Some(py), Some(l0)) => {
            format!("; max |px| {px:.1e}, |py| {py:.1e}, |l0| {l0:.1e}")
        }
        _ => String::new(),
    };
    eprintln!(
        "{}: {} s simulated in {:.2} s ({} right-hand sides){momenta}; wrote {}",
        path.display(),
        s.duration,
        s.wall_s,
        s.evaluations,
        out.display()
    );
    if let Some(w) = s
        .design
        .as_ref()
        .and_then(|d| d.mode_convergence.warning.as_ref())
    {
        eprintln!("warning: {}: {w}", path.display());
    }
    if let Some(v) = s.vibration.as_ref().filter(|v| !v.valid) {
        let worst = v.peak_deflection_ratio.iter().copied().fold(0.0, f64::max);
        eprintln!(
            "warning: {}: a link deflected by {:.1} % of its length (peak |w|/l {worst:.3} > {}): outside the small-deflection model's validity (docs/model.md §10); summary.json has valid = false",
            path.display(),
            100.0 * worst,
            v.validity_limit
        );
    }
    ExitCode::SUCCESS
}

fn reproduce(scenarios: &Path, out: &Path, duration: Option<f64>) -> ExitCode {
    if let Some(d) = duration {
        if !(d.is_finite() && d > 0.0) {
            eprintln!("error: --duration: must be a time in s > 0, got {d}");
            return ExitCode::from(2);
        }
    }
    let allowed =
        "give the directory holding the profile directories paper/, improved/ and capture/ of scenario files";
    if !scenarios.is_dir() {
        return bad_argument("--scenarios", scenarios, "not a directory", allowed);
    }
    let runs: usize = PROFILES
        .iter()
        .map(|p| scenarios.join(p))
        .filter(|d| d.is_dir())
        .map(|d| reproduce::profile_runs(&d).map_or(0, |r| r.len()))
        .sum();
    if runs == 0 {
        return bad_argument(
            "--scenarios",
            scenarios,
            "no scenario file (*.toml) in its paper/, improved/ or capture/",
            allowed,
        );
    }
    if let Some(why) = unusable_out_dir(out) {
        return bad_argument(
            "--out",
            out,
            &why,
            "give a directory for the results (created if missing)",
        );
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let start = std::time::Instant::now();
    match reproduce::reproduce(scenarios, &PROFILES, out, threads, duration) {
        Ok(all) => {
            let runs: usize = all.values().map(|p| p.len()).sum();
            eprintln!(
                "{runs} runs in {:.2} s; see {}/report.md",
                start.elapsed().as_secs_f64(),
                out.display()
            );
            ExitCode::SUCCESS
        }
        Err(e @ ReproduceError::Input(_)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

/// The exit code of a sweep's or a merge's error, with its line on stderr.
fn sweep_failed(e: &SweepError) -> ExitCode {
    eprintln!("error: {e}");
    match e {
        SweepError::Input(_) | SweepError::Refused(_) => ExitCode::from(2),
        SweepError::Output(_) | SweepError::Plot(_) | SweepError::Interrupted(_) => {
            ExitCode::from(1)
        }
    }
}

fn sweep(args: SweepArgs) -> ExitCode {
    if let Some(SweepCommand::Merge { dirs, out }) = args.command {
        if let Some(why) = unusable_out_dir(&out) {
            return bad_argument(
                "--out",
                &out,
                &why,
                "give a directory for the merged results (created if missing)",
            );
        }
        return match merge::merge(&dirs, &out) {
            Ok((runs, figures)) => {
                eprintln!(
                    "merged {} shards: {runs} runs, {} figures; wrote {}",
                    dirs.len(),
                    figures.len(),
                    out.display()
                );
                ExitCode::SUCCESS
            }
            Err(e) => sweep_failed(&e),
        };
    }
    let (Some(path), Some(out)) = (args.campaign, args.out) else {
        eprintln!("error: flexarm sweep needs CAMPAIGN and --out DIR; usage: flexarm sweep CAMPAIGN --out DIR [--shard I/N] [--jobs K]");
        return ExitCode::from(2);
    };
    if let Some(why) = unusable_out_dir(&out) {
        return bad_argument(
            "--out",
            &out,
            &why,
            "give a directory for runs.csv, summary.json and plots/ (created if missing)",
        );
    }
    let campaign = match Campaign::from_file(&path) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let jobs = args.jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        usize::from,
    );
    let options = runner::Options {
        out: out.clone(),
        shard: args.shard,
        jobs,
        keep_trajectories: args.keep_trajectories,
        progress: std::io::stderr().is_terminal(),
        stop: None,
    };
    let start = std::time::Instant::now();
    match runner::sweep(&campaign, &options) {
        Ok(f) => {
            let resumed = if f.resumed > 0 {
                format!(" ({} from the journal)", f.resumed)
            } else {
                String::new()
            };
            eprintln!(
                "{}: {} runs{resumed} of shard {} in {:.1} s on {jobs} threads, {} failed; wrote {}",
                path.display(),
                f.runs,
                args.shard,
                start.elapsed().as_secs_f64(),
                f.failures,
                out.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => sweep_failed(&e),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("error: {}", one_line_usage_error(&e));
            return ExitCode::from(2);
        }
    };
    match cli.command {
        Command::Simulate { scenario, out } => simulate(&scenario, out.as_deref()),
        Command::Sweep(args) => sweep(args),
        Command::Reproduce {
            out,
            scenarios,
            duration,
        } => reproduce(&scenarios, &out, duration),
        Command::Modes {
            model,
            theta,
            payload,
            json,
        } => modes(&model, theta.as_deref(), payload, json),
        Command::Eval {
            model,
            zeta,
            zeta_dot,
            payload,
        } => {
            let model = match find_model(&model) {
                Ok(m) => m,
                Err(why) => {
                    eprintln!("error: --model: {why}");
                    return ExitCode::from(2);
                }
            };
            match model.evaluate(&zeta, &zeta_dot, payload) {
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
                Ok(ev) => {
                    if let Some((arg, what)) = overflow(&ev) {
                        eprintln!(
                            "error: {arg}: the matrices overflow at this state ({what}); give smaller values"
                        );
                        return ExitCode::from(2);
                    }
                    match serde_json::to_string(&ev) {
                        Ok(json) => {
                            // Not println!, which panics on a closed pipe.
                            let mut stdout = std::io::stdout().lock();
                            match writeln!(stdout, "{json}").and_then(|()| stdout.flush()) {
                                Ok(()) => ExitCode::SUCCESS,
                                Err(e) => {
                                    eprintln!("error: cannot write the result to stdout: {e}");
                                    ExitCode::from(1)
                                }
                            }
                        }
                        Err(e) => {
                            eprintln!("error: cannot serialise the result: {e}");
                            ExitCode::from(1)
                        }
                    }
                }
            }
        }
    }
}

fn modes(model: &str, theta: Option<&[f64]>, payload: f64, json: bool) -> ExitCode {
    let model = match find_model(model) {
        Ok(m) => m,
        Err(why) => {
            eprintln!("error: --model: {why}");
            return ExitCode::from(2);
        }
    };
    let report = match flexarm_cli::modes::report(model, theta, payload) {
        Ok(r) => r,
        Err(e @ ModesError::Argument { .. }) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("error: {}: {e}", model.name());
            return ExitCode::from(1);
        }
    };
    let text = if json {
        match flexarm::sim::output::to_json(&report) {
            Ok(j) => j + "\n",
            Err(e) => {
                eprintln!("error: cannot serialise the result: {e}");
                return ExitCode::from(1);
            }
        }
    } else {
        report.table()
    };
    // Not print!, which panics on a closed pipe.
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        eprintln!("error: cannot write the result to stdout: {e}");
        return ExitCode::from(1);
    }
    let c = &report.convergence;
    let off = c.unconverged().count();
    if off > 0 {
        eprintln!(
            "warning: {}: {off} of its {} retained frequencies are more than {} % off their value with {} modes per flexible link: raise `modes` on its links to trust them",
            report.model,
            c.rows.len(),
            100.0 * c.tolerance,
            c.reference_modes_per_link
        );
    }
    ExitCode::SUCCESS
}

/// The first non-finite matrix entry of an evaluation, with the argument that caused it:
/// M0, Cm, r_p, J_p and the link deflections depend on ζ only, H0, CH on ζ and ζ̇.
fn overflow(ev: &Evaluation) -> Option<(&'static str, String)> {
    let matrices = [
        ("M0", &ev.m0, "--zeta"),
        ("Cm", &ev.cm, "--zeta"),
        ("payload_jacobian", &ev.payload_jacobian, "--zeta"),
        ("H0", &ev.h0, "--zeta, --zeta-dot"),
        ("CH", &ev.ch, "--zeta, --zeta-dot"),
    ];
    let at_payload = [
        ("M", ev.m.as_ref(), "--zeta, --payload"),
        ("H", ev.h.as_ref(), "--zeta, --zeta-dot, --payload"),
    ];
    let matrices = matrices.into_iter().chain(
        at_payload
            .into_iter()
            .filter_map(|(n, m, a)| Some((n, m?, a))),
    );
    for (name, m, arg) in matrices {
        for (i, row) in m.iter().enumerate() {
            if let Some(j) = row.iter().position(|x| !x.is_finite()) {
                return Some((arg, format!("{name}[{i}][{j}] = {}", row[j])));
            }
        }
    }
    let rp = &ev.payload_position;
    if let Some(i) = rp.iter().position(|x| !x.is_finite()) {
        return Some(("--zeta", format!("payload_position[{i}] = {}", rp[i])));
    }
    let peaks = &ev.link_deflection;
    peaks
        .iter()
        .position(|p| !(p.deflection.is_finite() && p.x.is_finite()))
        .map(|i| {
            let what = format!("link_deflection[{i}].deflection = {}", peaks[i].deflection);
            ("--zeta", what)
        })
}
