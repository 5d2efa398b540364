//! `flexarm sweep` as a user runs it, on small campaigns of short runs: shards run as separate
//! processes merge to the unsharded output byte for byte; a run's row is the same whichever
//! shard, thread count or order ran it; a killed sweep resumes to the same files; merge
//! refuses a missing or duplicated run and a mixed campaign; a failed run is a row.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The shipped improved W-ANN and ANN runs, shortened, over a payload grid and a stiffness
/// dispersion with sensor noise: 3 payloads × 2 draws × 2 variants = 12 runs.
fn campaign(seed: u64, duration: f64) -> String {
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/improved");
    format!(
        r#"description = "test campaign"
seed = {seed}
samples = 2

[set]
duration = {duration}
"sensors.joint_noise" = 1e-4

[[variants]]
name = "W-ANN"
scenario = "{w}"

[[variants]]
name = "ANN"
scenario = "{a}"

[[axes]]
field = "plant.payload"
values = [0.5, 3.0, 6.0]

[[axes]]
field = "plant.stiffness_scale"
uniform = {{ min = 0.8, max = 1.2 }}
"#,
        w = scenarios.join("w-ann-dm5.toml").display(),
        a = scenarios.join("ann-dm5.toml").display(),
    )
}

fn flexarm(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run flexarm")
}

fn ok(o: &Output) -> String {
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "{stderr}");
    stderr
}

/// The output files of a sweep directory (not its journal), by relative name.
fn outputs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    for name in ["campaign.json", "runs.csv", "summary.json"] {
        files.push((name.to_string(), std::fs::read(dir.join(name)).expect(name)));
    }
    if let Ok(rd) = std::fs::read_dir(dir.join("plots")) {
        let mut plots: Vec<PathBuf> = rd.flatten().map(|e| e.path()).collect();
        plots.sort();
        for p in plots {
            let name = format!("plots/{}", p.file_name().unwrap().to_string_lossy());
            files.push((name, std::fs::read(&p).expect("plot")));
        }
    }
    files
}

/// runs.csv as index → (column, cell) pairs, empty cells dropped.
fn rows(dir: &Path) -> Vec<(usize, Vec<(String, String)>)> {
    let text = std::fs::read_to_string(dir.join("runs.csv")).expect("runs.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    lines
        .map(|l| {
            // No cell of these runs holds a comma (no run fails).
            let cells: Vec<(String, String)> = header
                .iter()
                .zip(l.split(','))
                .filter(|(_, v)| !v.is_empty())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect();
            (cells[0].1.parse().expect("index"), cells)
        })
        .collect()
}

fn setup(seed: u64, duration: f64) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("c.toml"), campaign(seed, duration)).expect("write");
    dir
}

#[test]
fn shards_merge_to_the_unsharded_output_and_rows_do_not_depend_on_who_ran_them() {
    let d = setup(7, 0.3);
    let p = d.path();
    ok(&flexarm(
        p,
        &["sweep", "c.toml", "--out", "whole", "--jobs", "2"],
    ));
    let whole = outputs(&p.join("whole"));
    assert!(
        whole.iter().any(|(n, _)| n.ends_with(".svg")),
        "a whole campaign draws its figures"
    );
    // One thread, the other order of work.
    ok(&flexarm(
        p,
        &["sweep", "c.toml", "--out", "serial", "--jobs", "1"],
    ));
    assert_eq!(outputs(&p.join("serial")), whole);
    let mut shard_dirs = Vec::new();
    for i in 0..3 {
        let dir = format!("shard{i}");
        ok(&flexarm(
            p,
            &[
                "sweep",
                "c.toml",
                "--out",
                &dir,
                "--shard",
                &format!("{i}/3"),
                "--jobs",
                "1",
            ],
        ));
        assert!(
            !p.join(&dir).join("plots").exists(),
            "a shard draws no figures"
        );
        shard_dirs.push(dir);
    }
    // Every shard's row equals the whole run's row of that index, whatever else the shard held.
    let all = rows(&p.join("whole"));
    assert_eq!(all.len(), 12);
    for dir in &shard_dirs {
        for (i, cells) in rows(&p.join(dir)) {
            assert_eq!(i % 3, dir[5..].parse::<usize>().unwrap());
            assert_eq!(cells, all[i].1, "run {i} in {dir}");
        }
    }
    let mut args = vec!["sweep", "merge"];
    args.extend(shard_dirs.iter().map(String::as_str));
    args.extend(["--out", "merged"]);
    ok(&flexarm(p, &args));
    assert_eq!(outputs(&p.join("merged")), whole);
    // The draws are per point: both variants of a point share the stiffness and the seed.
    for pair in all.chunks(2) {
        let get = |r: &[(String, String)], k: &str| {
            r.iter().find(|(c, _)| c == k).map(|(_, v)| v.clone())
        };
        for k in ["plant.payload", "plant.stiffness_scale", "seed"] {
            assert_eq!(get(&pair[0].1, k), get(&pair[1].1, k), "{k}");
        }
    }
}

#[test]
fn a_killed_sweep_resumes_to_the_same_files() {
    let d = setup(11, 1.0);
    let p = d.path();
    ok(&flexarm(
        p,
        &["sweep", "c.toml", "--out", "whole", "--jobs", "2"],
    ));
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .current_dir(p)
        .args(["sweep", "c.toml", "--out", "cut", "--jobs", "1"])
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("start flexarm");
    let journal = p.join("cut/journal.jsonl");
    let lines = || {
        std::fs::read_to_string(&journal)
            .map(|t| t.matches('\n').count())
            .unwrap_or(0)
    };
    let start = std::time::Instant::now();
    while lines() < 3 && start.elapsed().as_secs() < 300 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().expect("kill");
    child.wait().expect("reap");
    let done = lines();
    assert!((3..12).contains(&done), "killed after {done} of 12 runs");
    assert!(
        !p.join("cut/runs.csv").exists(),
        "nothing final before the end"
    );
    // A write cut mid-line by the kill: dropped on resumption.
    let mut j = std::fs::OpenOptions::new()
        .append(true)
        .open(&journal)
        .unwrap();
    std::io::Write::write_all(&mut j, b"{\"index\":11,\"cells\":[[\"ind").unwrap();
    drop(j);
    let stderr = ok(&flexarm(
        p,
        &["sweep", "c.toml", "--out", "cut", "--jobs", "2"],
    ));
    assert!(
        stderr.contains(&format!("({done} from the journal)")),
        "{stderr}"
    );
    assert_eq!(outputs(&p.join("cut")), outputs(&p.join("whole")));
    // A finished sweep run again redoes nothing and writes the same files.
    let stderr = ok(&flexarm(p, &["sweep", "c.toml", "--out", "cut"]));
    assert!(stderr.contains("(12 from the journal)"), "{stderr}");
    assert_eq!(outputs(&p.join("cut")), outputs(&p.join("whole")));
}

#[test]
fn merge_refuses_missing_duplicated_and_mixed_shards() {
    let d = setup(3, 0.1);
    let p = d.path();
    std::fs::write(p.join("other.toml"), campaign(4, 0.1)).expect("write");
    for i in 0..2 {
        let shard = format!("{i}/2");
        ok(&flexarm(
            p,
            &[
                "sweep",
                "c.toml",
                "--out",
                &format!("s{i}"),
                "--shard",
                &shard,
            ],
        ));
    }
    ok(&flexarm(
        p,
        &["sweep", "other.toml", "--out", "o1", "--shard", "1/2"],
    ));
    let refused = |args: &[&str], needle: &str| {
        let o = flexarm(p, args);
        let stderr = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(needle), "{needle:?} in {stderr}");
        assert!(!p.join("m").exists(), "nothing written: {stderr}");
    };
    refused(
        &["sweep", "merge", "s0", "--out", "m"],
        "6 of the campaign's 12 runs are in none of the shards (indices 1, 3, 5, 7, 9, 11)",
    );
    refused(
        &["sweep", "merge", "s0", "s1", "s1", "--out", "m"],
        "is in both s1 and s1",
    );
    refused(
        &["sweep", "merge", "s0", "o1", "--out", "m"],
        "shards of different campaigns do not merge",
    );
    // The same directory cannot take another campaign's or shard's runs either.
    let o = flexarm(p, &["sweep", "other.toml", "--out", "s0", "--shard", "0/2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("give another --out"));
    ok(&flexarm(p, &["sweep", "merge", "s0", "s1", "--out", "m"]));
}

#[test]
fn a_run_that_fails_is_a_row_with_its_error() {
    let d = tempfile::tempdir().expect("temp dir");
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/improved");
    // Gains far past the sampled loop's limit (Kv·T = 400) make the loop diverge.
    let text = format!(
        r#"[set]
duration = 2.0

[[variants]]
name = "W-ANN"
scenario = "{}"

[[axes]]
field = "controller.kv"
values = [400.0, 4.0e5]
"#,
        scenarios.join("w-ann-dm5.toml").display()
    );
    std::fs::write(d.path().join("c.toml"), text).expect("write");
    let stderr = ok(&flexarm(
        d.path(),
        &["sweep", "c.toml", "--out", "out", "--keep-trajectories"],
    ));
    assert!(stderr.contains("1 failed"), "{stderr}");
    // The run that finished keeps its trajectory; the one that diverged has none.
    let kept = d.path().join("out/runs/0000000");
    assert!(kept.join("trajectory.csv").is_file() && kept.join("summary.json").is_file());
    assert!(!d.path().join("out/runs/0000001").exists());
    let csv = std::fs::read_to_string(d.path().join("out/runs.csv")).expect("runs.csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[1].contains(",ok,"), "{}", lines[1]);
    assert!(lines[2].contains(",failed,"), "{}", lines[2]);
    assert!(
        lines[2].contains("t = "),
        "the error says when: {}",
        lines[2]
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["failures"], 1);
    assert_eq!(summary["variants"][0]["axes"][0]["bins"][1]["failures"], 1);
}
