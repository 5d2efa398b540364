//! `flexarm simulate`: the files and their columns, clear errors for bad scenarios (exit 2),
//! a failed run (exit 1) that leaves only a summary saying so.

use std::path::Path;
use std::process::{Command, Output};

fn flexarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .output()
        .expect("run flexarm")
}

fn scenario(dir: &Path, text: &str) -> String {
    let path = dir.join("scenario.toml");
    std::fs::write(&path, text).expect("write scenario");
    path.display().to_string()
}

const GOOD: &str = r#"
model = "shen2023"
duration = 0.5
control_rate = 1000.0
output_rate = 100.0
[plant]
payload = 1.5
[integrator]
kind = "rk4"
[input]
kind = "sinusoid"
amplitude = [2.0, 0.5]
frequency = [1.0, 2.0]
"#;

#[test]
fn writes_trajectory_and_summary() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sc = scenario(dir.path(), GOOD);
    let out = dir.path().join("out");
    let o = flexarm(&["simulate", &sc, "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).expect("trajectory.csv");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some(
            "t,x0,y0,theta0,theta1,theta2,q11,q12,q21,q22,x0_dot,y0_dot,theta0_dot,theta1_dot,theta2_dot,\
q11_dot,q12_dot,q21_dot,q22_dot,tau1,tau2,energy,px,py,l0,payload"
        )
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 51, "0 to 0.5 s at 100 Hz");
    for r in &rows {
        let values: Vec<f64> = r.split(',').map(|v| v.parse().expect("number")).collect();
        assert_eq!(values.len(), 26);
        assert!(values.iter().all(|v| v.is_finite()));
    }
    let last: Vec<f64> = rows[50]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert_eq!(last[0], 0.5);
    // RK4 at 1 kHz: momenta well inside the 1e-6 every scenario must keep.
    assert!(
        last[22].abs() < 1e-6 && last[23].abs() < 1e-6 && last[24].abs() < 1e-6,
        "momenta {last:?}"
    );
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json"),
    )
    .expect("JSON");
    for key in [
        "scenario",
        "model",
        "samples",
        "rows",
        "evaluations",
        "max_abs_px",
        "max_abs_py",
        "max_abs_l0",
        "energy_initial",
        "wall_s",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(summary["rows"], 51);
    assert_eq!(summary["evaluations"], 2000);
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .expect("out")
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

fn rejected(text: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    let sc = scenario(dir.path(), text);
    let out = dir.path().join("out");
    let o = flexarm(&["simulate", &sc, "--out", out.to_str().expect("utf-8")]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("scenario.toml:"),
        "names the file and line: {stderr}"
    );
    for n in needles {
        assert!(stderr.contains(n), "expected {n:?} in {stderr}");
    }
    assert!(!out.join("trajectory.csv").exists());
}

#[test]
fn unknown_key() {
    rejected(
        &GOOD.replace("payload = 1.5", "payload = 1.5\nmass = 3"),
        &["plant.mass", "unknown field", "`payload`"],
    );
}

#[test]
fn negative_payload() {
    rejected(
        &GOOD.replace("payload = 1.5", "payload = -1.5"),
        &["plant.payload", ">= 0"],
    );
}

#[test]
fn wrong_number_of_torques() {
    rejected(
        &GOOD
            .replace("amplitude = [2.0, 0.5]", "amplitude = [2.0]")
            .replace("frequency = [1.0, 2.0]", "frequency = [1.0]"),
        &["input.amplitude", "needs 2"],
    );
}

#[test]
fn unknown_model() {
    rejected(
        &GOOD.replace("shen2023", "shen2099"),
        &[
            "model",
            "registered by cargo xtask regenerate): chain3, chain4,",
        ],
    );
}

#[test]
fn unknown_integrator() {
    rejected(
        &GOOD.replace("\"rk4\"", "\"euler\""),
        &["integrator", "`rk4`", "`dormand-prince`"],
    );
}

#[test]
fn duration_not_a_whole_number_of_samples() {
    rejected(
        &GOOD.replace("duration = 0.5", "duration = 0.5005"),
        &["duration", "whole number"],
    );
}

#[test]
fn initial_state_of_the_wrong_length() {
    rejected(
        &format!("{GOOD}[initial]\nzeta = [0.0, 1.0]\n"),
        &["initial.zeta", "needs 9"],
    );
}

#[test]
fn non_finite_values() {
    rejected(
        &format!("{GOOD}[initial]\nzeta_dot = [0.0, 0.0, 0.0, nan, 0.0, 0.0, 0.0, 0.0, 0.0]\n"),
        &["initial.zeta_dot[3]", "finite"],
    );
}

/// A diverging run exits 1 and writes only a summary that says it failed; a trajectory an
/// earlier run left in the directory goes.
#[test]
fn diverging_run_writes_only_its_failure() {
    let dir = tempfile::tempdir().expect("temp dir");
    let text = GOOD
        .replace("control_rate = 1000.0", "control_rate = 20.0")
        .replace("output_rate = 100.0", "output_rate = 20.0")
        .replace("duration = 0.5", "duration = 5.0")
        .replace(
            "kind = \"sinusoid\"\namplitude = [2.0, 0.5]\nfrequency = [1.0, 2.0]",
            "kind = \"constant\"\ntorque = [300.0, 300.0]",
        );
    let sc = scenario(dir.path(), &text);
    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).expect("out");
    std::fs::write(out.join("trajectory.csv"), "t\n0\n").expect("an earlier trajectory");
    let o = flexarm(&["simulate", &sc, "--out", out.to_str().expect("utf-8")]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("t = ") && !stderr.contains("panicked"),
        "{stderr}"
    );
    assert!(!out.join("trajectory.csv").exists());
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("summary.json"))
            .expect("JSON");
    assert_eq!(summary["failed"], true);
    assert_eq!(summary["model"], "shen2023");
    let reason = summary["reason"].as_str().expect("reason");
    assert!(stderr.contains(reason), "{stderr} / {reason}");
    assert!(summary["time"].as_f64().is_some_and(|t| t > 0.0 && t < 5.0));
}

#[test]
fn closed_loop_scenario_through_the_binary() {
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/w-ann-dm5.toml"),
    )
    .expect("paper scenario")
    .replace("duration = 10.0", "duration = 0.2");
    let sc = scenario(dir.path(), &text);
    let out = dir.path().join("out");
    let o = flexarm(&["simulate", &sc, "--out", out.to_str().expect("utf-8")]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).expect("trajectory.csv");
    let header = csv.lines().next().expect("header");
    assert!(
        header.contains(",m_hat,")
            && header.contains(",tau_fast2,w1,w2,q11_residual,")
            && header.ends_with(",q22_residual,ep"),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 1 + 21);
}

#[test]
fn open_loop_input_and_controller_are_exclusive() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/w-ann-dm5.toml"),
    )
    .expect("paper scenario");
    rejected(
        &format!("{text}\n[input]\nkind = \"zero\"\n"),
        &["input", "not both"],
    );
}

#[test]
fn td_filter_factor_below_the_sample_period_is_rejected() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/w-ann-dm5.toml"),
    )
    .expect("paper scenario")
    .replace("control_rate = 2500.0", "control_rate = 20.0")
    .replace("output_rate = 100.0", "output_rate = 20.0");
    rejected(&text, &["controller.td", "joint 1"]);
}

/// A from-model design on frequencies that are not converged in the mode count says so on
/// stderr and in summary.json, and the run still succeeds.
#[test]
fn an_unconverged_design_warns_and_records_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sc =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/stiffness/ei100-w-dm5.toml");
    let out = dir.path().join("out");
    let o = flexarm(&[
        "simulate",
        sc.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(
        stderr.contains("warning:")
            && stderr
                .contains("the from-model design used unconverged frequencies (joints-free mode 4"),
        "{stderr}"
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("summary.json"))
            .expect("JSON");
    let c = &summary["design"]["mode_convergence"];
    assert_eq!(c["converged"], false, "{c}");
    assert_eq!(c["highest_free"]["joints"], "free");
    assert_eq!(c["highest_free"]["mode"], 4);
    assert_eq!(c["reference_modes_per_link"], 6);
}
