//! `flexarm reproduce` gives byte-identical trajectories, summaries and figures whatever the
//! number of worker threads (runs are independent and written by name, not by finishing order).

use flexarm::scenario::Scenario;
use flexarm_cli::reproduce::reproduce;
use flexarm_tests::workspace_root;
use std::path::Path;

/// Every file under `dir`, as (relative path, contents), sorted; summary.json files with their
/// `wall_s` entries removed.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, Vec<u8>)>) {
        for e in std::fs::read_dir(dir).expect("dir").flatten() {
            let path = e.path();
            if path.is_dir() {
                walk(root, &path, out);
                continue;
            }
            let rel = path
                .strip_prefix(root)
                .expect("prefix")
                .display()
                .to_string();
            let mut bytes = std::fs::read(&path).expect("file");
            if rel.ends_with("summary.json") {
                let text = String::from_utf8(bytes).expect("utf-8");
                bytes = text
                    .lines()
                    .filter(|l| !l.contains("\"wall_s\""))
                    .collect::<Vec<_>>()
                    .join("\n")
                    .into_bytes();
            }
            out.push((rel, bytes));
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scenarios = workspace_root().join("scenarios");
    let mut outputs = Vec::new();
    for threads in [1, 2, 5] {
        let out = dir.path().join(format!("t{threads}"));
        reproduce(&scenarios, &["paper", "improved"], &out, threads, Some(0.2))
            .unwrap_or_else(|e| panic!("{threads} threads: {e}"));
        outputs.push(files(&out));
    }
    assert!(outputs[0].len() > 40, "{} files", outputs[0].len());
    for other in &outputs[1..] {
        assert_eq!(outputs[0].len(), other.len());
        for (a, b) in outputs[0].iter().zip(other) {
            assert_eq!(a.0, b.0);
            assert!(a.1 == b.1, "{} differs with the thread count", a.0);
        }
    }
}

/// The capture profile's runs, cut 0.25 s after their last payload event (both events and
/// what follows each are in the files; `capture_profile` holds the full-length figures).
fn just_after_the_last_event(scenarios: &Path) -> f64 {
    let mut last = 0.0f64;
    for e in std::fs::read_dir(scenarios.join("capture")).expect("scenarios/capture") {
        let sc = Scenario::from_file(&e.expect("entry").path()).unwrap_or_else(|e| panic!("{e}"));
        for event in &sc.run.events {
            last = last.max(event.sample as f64 / sc.run.control_rate);
        }
    }
    assert!(last > 0.0, "the capture profile has payload events");
    last + 0.25
}

/// The capture profile through both payload events: byte-identical on one and two threads,
/// and on a rerun.
#[test]
fn capture_profile_results_repeat_exactly() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scenarios = workspace_root().join("scenarios");
    let duration = just_after_the_last_event(&scenarios);
    let mut outputs = Vec::new();
    for (i, threads) in [1, 2, 2].into_iter().enumerate() {
        let out = dir.path().join(format!("run{i}"));
        reproduce(&scenarios, &["capture"], &out, threads, Some(duration))
            .unwrap_or_else(|e| panic!("{threads} threads: {e}"));
        outputs.push(files(&out));
    }
    assert!(
        outputs[0].len() >= 4 * 2 + 6 + 2,
        "{} files",
        outputs[0].len()
    );
    for other in &outputs[1..] {
        assert_eq!(outputs[0].len(), other.len());
        for (a, b) in outputs[0].iter().zip(other) {
            assert_eq!(a.0, b.0);
            assert!(a.1 == b.1, "{} differs between runs", a.0);
        }
    }
}
