//! `flexarm reproduce` end to end: both profiles' fourteen 10 s runs on two threads, with the
//! figures, summary.json and report.md written to a temporary directory (target < 10 s).

use std::path::Path;

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 3)]
fn reproduce_both_profiles(b: divan::Bencher) {
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let out = tempfile::tempdir().expect("temp dir");
    b.bench(|| {
        flexarm_cli::reproduce::reproduce(&scenarios, &["paper", "improved"], out.path(), 2, None)
            .expect("runs")
            .len()
    });
}
