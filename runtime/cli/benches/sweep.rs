//! `flexarm sweep` on the shipped dispersion campaign (1,000 runs of 10 s: target < 2 min on
//! 2 cores), its 40-run subset on one and on two threads (parallel efficiency t₁/(2·t₂),
//! target ≥ 85 %), and the process's peak resident memory after the 40-run subset and after
//! the 1,000 runs (target: independent of the run count).

use flexarm_cli::sweep::campaign::Campaign;
use flexarm_cli::sweep::manifest::Shard;
use flexarm_cli::sweep::runner::{sweep, Options};
use std::path::Path;

/// The dispersion campaign with `samples` draws per variant.
fn dispersion(samples: usize) -> Campaign {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../campaigns");
    let file = dir.join("dispersion.toml");
    let text = std::fs::read_to_string(&file).expect("campaigns/dispersion.toml");
    assert!(text.contains("samples = 500"));
    let text = text.replacen("samples = 500", &format!("samples = {samples}"), 1);
    Campaign::from_str(&text, &file.display().to_string(), &dir).expect("a valid campaign")
}

/// Runs a campaign into a fresh directory on `jobs` threads; returns the runs.
fn run(campaign: &Campaign, jobs: usize) -> usize {
    let out = tempfile::tempdir().expect("temp dir");
    let options = Options {
        out: out.path().to_path_buf(),
        shard: Shard::ALL,
        jobs,
        keep_trajectories: false,
        progress: false,
        stop: None,
    };
    let f = sweep(campaign, &options).expect("the sweep runs");
    assert_eq!(f.failures, 0);
    f.runs
}

/// Peak resident set size of this process (MiB), from /proc.
fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb: f64 = status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()?;
    Some(kb / 1024.0)
}

fn main() {
    run(&dispersion(20), 2);
    let small = peak_rss_mib();
    divan::main();
    if let (Some(a), Some(b)) = (small, peak_rss_mib()) {
        println!("peak RSS: {a:.1} MiB after the 40-run subset, {b:.1} MiB after every benchmark (the 1,000-run dispersion included)");
    }
}

#[divan::bench(sample_count = 1)]
fn dispersion_1000_runs_2_threads(b: divan::Bencher) {
    let c = dispersion(500);
    b.bench_local(|| run(&c, 2));
}

#[divan::bench(sample_count = 3, args = [1, 2])]
fn dispersion_40_runs(b: divan::Bencher, threads: usize) {
    let c = dispersion(20);
    b.bench_local(|| run(&c, threads));
}
