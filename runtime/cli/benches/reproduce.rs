//! `flexarm reproduce` end to end on two threads, with the figures, summary.json and report.md
//! written to a temporary directory: the paper and improved profiles' 10 s runs (target
//! < 10 s), with the capture profile (target: it adds at most 30 %), and with the stiffness
//! study as well (target: it adds at most 3 s).

use std::path::Path;

fn main() {
    divan::main();
}

fn reproduce(profiles: &'static [&'static str]) -> impl FnMut() -> usize {
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let out = tempfile::tempdir().expect("temp dir");
    move || {
        flexarm_cli::reproduce::reproduce(&scenarios, profiles, out.path(), 2, None)
            .expect("runs")
            .len()
    }
}

#[divan::bench(sample_count = 10)]
fn reproduce_paper_and_improved(b: divan::Bencher) {
    b.bench_local(reproduce(&["paper", "improved"]));
}

#[divan::bench(sample_count = 10)]
fn reproduce_with_capture(b: divan::Bencher) {
    b.bench_local(reproduce(&["paper", "improved", "capture"]));
}

#[divan::bench(sample_count = 10)]
fn reproduce_with_stiffness_study(b: divan::Bencher) {
    b.bench_local(reproduce(&["paper", "improved", "capture", "stiffness"]));
}
