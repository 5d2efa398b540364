//! Every class of bad input to `flexarm` listed in `docs/bad-input.md`, one test per row:
//! the exit code (2 for bad input, 1 for a run that fails), one line on stderr that names
//! the file or argument, the field and what is allowed, no panic, and nothing written to
//! the output directory.
//!
//! Each command runs in a fresh temporary directory with relative paths, so the messages are
//! the ones the table shows; the directory holds only the files the test writes before the
//! run (a scenario, a path's CSV file, a file in the way of `--out`), and the run must leave
//! it exactly so. With `BAD_INPUT_TABLE=1` (and `--nocapture`) each test prints
//! its row's message, to refresh the table.

use std::path::Path;
use std::process::{Command, Output};

/// A short open-loop scenario that runs (the base every scenario row edits).
const GOOD: &str = r#"model = "shen2023"
duration = 0.1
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

const ZETA: &str = "0,0,0.1,0.5,-0.3,0.01,0,0.1,0";
const ZETA_DOT: &str = "0,0,0,0.1,0.2,0,0,0,0";

/// Runs `flexarm args` in `dir`.
fn flexarm_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run flexarm")
}

/// Files and directories under `dir`, recursively (to show that nothing was written).
fn tree(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            out.push(e.path().display().to_string());
            if e.path().is_dir() {
                out.extend(tree(&e.path()));
            }
        }
    }
    out.sort();
    out
}

/// Asserts the outcome of one row: `code`, one line beginning with `error: ` that holds
/// every needle, no panic, no stdout, and the directory `dir` exactly as before (`before`).
fn assert_row(row: &str, o: &Output, code: i32, needles: &[&str], dir: &Path, before: &[String]) {
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    if std::env::var_os("BAD_INPUT_TABLE").is_some() {
        eprintln!(
            "ROW\t{row}\t{}\t{}",
            o.status.code().unwrap_or(-1),
            stderr.trim_end()
        );
    }
    assert_eq!(o.status.code(), Some(code), "{row}: {stderr}");
    assert!(!stderr.contains("panicked"), "{row}: {stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{row}: one line expected: {stderr}"
    );
    assert!(stderr.starts_with("error: "), "{row}: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{row}: expected {n:?} in {stderr}");
    }
    assert!(o.stdout.is_empty(), "{row}: nothing on stdout");
    assert_eq!(tree(dir), before, "{row}: nothing is written");
}

/// `flexarm args` in a temporary directory prepared by `setup`; asserts the row.
fn cli_row(row: &str, setup: &dyn Fn(&Path), args: &[&str], code: i32, needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    setup(dir.path());
    let before = tree(dir.path());
    let o = flexarm_in(dir.path(), args);
    assert_row(row, &o, code, needles, dir.path(), &before);
}

/// A run that starts and fails: `flexarm simulate scenario.toml --out out` on `text` exits 1
/// with one error line holding the needles, and writes only out/summary.json, which says
/// `failed` with the same time and reason.
fn failed_run_row(row: &str, text: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("scenario.toml"), text).expect("write scenario");
    let mut before = tree(dir.path());
    let o = flexarm_in(dir.path(), &["simulate", "scenario.toml", "--out", "out"]);
    let out = dir.path().join("out");
    before.extend([
        out.display().to_string(),
        out.join("summary.json").display().to_string(),
    ]);
    before.sort();
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap_or_default();
    let json: serde_json::Value = serde_json::from_str(&summary).expect("summary.json is JSON");
    assert_eq!(json["failed"], true, "{row}: {summary}");
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    let (time, reason) = (
        json["time"].as_f64().expect("time"),
        json["reason"].as_str().expect("reason"),
    );
    assert!(
        stderr.contains(&format!(
            "scenario.toml: t = {time} s: {reason}; wrote out/summary.json (failed)"
        )),
        "{row}: {stderr} against {summary}"
    );
    assert_row(row, &o, 1, needles, dir.path(), &before);
}

/// `flexarm simulate scenario.toml --out out` on `text`; asserts exit code 2 and the needles,
/// the message beginning with the file and its line.
fn scenario_row(row: &str, text: &str, needles: &[&str]) {
    let mut all = vec!["error: scenario.toml:"];
    all.extend_from_slice(needles);
    simulate_row(row, text, &[], &all);
}

/// `flexarm simulate scenario.toml --out out` on `text`, with `files` (name, contents) written
/// beside it first (they are part of the directory the run must leave unchanged); asserts
/// exit code 2 and the needles.
fn simulate_row(row: &str, text: &str, files: &[(&str, &str)], needles: &[&str]) {
    cli_row(
        row,
        &|d| {
            std::fs::write(d.join("scenario.toml"), text).expect("write scenario");
            for (name, contents) in files {
                std::fs::write(d.join(name), contents).expect("write file");
            }
        },
        &["simulate", "scenario.toml", "--out", "out"],
        2,
        needles,
    );
}

/// GOOD with one edit, asserting that the edit applies.
fn good_with(from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from:?} not in the base scenario");
    GOOD.replacen(from, to, 1)
}

/// The paper's W-ANN scenario with one edit, asserting that the edit applies.
fn paper_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper/w-ann-dm5.toml"),
    )
    .expect("paper scenario");
    assert!(text.contains(from), "{from:?} not in w-ann-dm5.toml");
    text.replacen(from, to, 1)
}

/// The paper's W-ANN scenario followed by the desired path `[path]` with body `table`.
fn paper_path(table: &str) -> String {
    format!("{}\n[path]\n{table}\n", paper_with("", ""))
}

/// The `[path]` body that reads `path.csv` beside the scenario.
const CSV_PATH: &str = "kind = \"csv\"\nfile = \"path.csv\"";

/// The paper scenario following `path.csv` holding `csv`; asserts exit code 2 and the needles,
/// the message beginning with the CSV file.
fn csv_row(row: &str, csv: &str, needles: &[&str]) {
    let mut all = vec!["error: path.csv"];
    all.extend_from_slice(needles);
    simulate_row(row, &paper_path(CSV_PATH), &[("path.csv", csv)], &all);
}

fn nothing(_: &Path) {}

// ---------------------------------------------------------------- scenario files

#[test]
fn scenario_missing_file() {
    cli_row(
        "scenario_missing_file",
        &nothing,
        &["simulate", "missing.toml", "--out", "out"],
        2,
        &["missing.toml: <file>: cannot read", "No such file"],
    );
}

#[test]
fn scenario_directory_instead_of_file() {
    cli_row(
        "scenario_directory_instead_of_file",
        &|d| std::fs::create_dir(d.join("scenarios")).expect("mkdir"),
        &["simulate", "scenarios", "--out", "out"],
        2,
        &["scenarios: <file>: cannot read", "directory"],
    );
}

#[test]
fn scenario_not_utf8() {
    cli_row(
        "scenario_not_utf8",
        &|d| std::fs::write(d.join("scenario.toml"), b"model = \"\xff\xfe\"\n").expect("write"),
        &["simulate", "scenario.toml", "--out", "out"],
        2,
        &["scenario.toml: <file>: cannot read", "UTF-8"],
    );
}

#[test]
fn scenario_malformed_toml() {
    scenario_row(
        "scenario_malformed_toml",
        &good_with("duration = 0.1", "duration = 0.1 s"),
        &["scenario.toml:2:", "<toml>: invalid TOML"],
    );
}

#[test]
fn scenario_truncated() {
    let cut = GOOD.find("[integrator]").expect("table") + "[integ".len();
    scenario_row(
        "scenario_truncated",
        &GOOD[..cut],
        &["<toml>: invalid TOML"],
    );
}

#[test]
fn scenario_duplicate_table() {
    scenario_row(
        "scenario_duplicate_table",
        &format!("{GOOD}\n[plant]\npayload = 2.0\n"),
        &["<toml>: invalid TOML", "duplicate"],
    );
}

#[test]
fn scenario_unknown_key() {
    scenario_row(
        "scenario_unknown_key",
        &good_with("payload = 1.5", "payload = 1.5\nmass = 3"),
        &[
            "plant.mass",
            "unknown field",
            "expected one of",
            "`payload`",
            "`stiffness_scale`",
        ],
    );
}

#[test]
fn scenario_missing_required_key() {
    scenario_row(
        "scenario_missing_required_key",
        &good_with("control_rate = 1000.0\n", ""),
        &["scenario.toml:1: control_rate: missing field `control_rate`"],
    );
}

#[test]
fn scenario_wrong_type() {
    scenario_row(
        "scenario_wrong_type",
        &good_with("duration = 0.1", "duration = \"0.1\""),
        &["duration", "invalid type", "expected f64"],
    );
}

#[test]
fn scenario_integer_out_of_range() {
    scenario_row(
        "scenario_integer_out_of_range",
        &good_with(
            "kind = \"rk4\"",
            "kind = \"rk4\"\nsubsteps = 99999999999999999999",
        ),
        &["scenario.toml:11:", "invalid TOML"],
    );
}

#[test]
fn scenario_unknown_enumeration_value() {
    scenario_row(
        "scenario_unknown_enumeration_value",
        &good_with("\"rk4\"", "\"euler\""),
        &[
            "integrator",
            "unknown variant `euler`",
            "`rk4`",
            "`dormand-prince`",
        ],
    );
}

#[test]
fn scenario_nan() {
    scenario_row(
        "scenario_nan",
        &good_with("duration = 0.1", "duration = nan"),
        &["scenario.toml:2: duration", "in (0, 100000]", "got NaN"],
    );
}

#[test]
fn scenario_infinity() {
    scenario_row(
        "scenario_infinity",
        &good_with("control_rate = 1000.0", "control_rate = inf"),
        &[
            "scenario.toml:3: control_rate",
            "in (0, 1000000]",
            "got inf",
        ],
    );
}

#[test]
fn scenario_zero() {
    scenario_row(
        "scenario_zero",
        &good_with("control_rate = 1000.0", "control_rate = 0.0"),
        &["control_rate", "in (0, 1000000]", "got 0"],
    );
}

#[test]
fn scenario_too_large() {
    scenario_row(
        "scenario_too_large",
        &good_with("duration = 0.1", "duration = 1e300"),
        &["duration", "in (0, 100000]", "got 1e300"],
    );
}

#[test]
fn scenario_negative() {
    scenario_row(
        "scenario_negative",
        &good_with("payload = 1.5", "payload = -1.5"),
        &["scenario.toml:7: plant.payload", ">= 0 kg", "got -1.5"],
    );
}

#[test]
fn scenario_duration_not_whole_periods() {
    scenario_row(
        "scenario_duration_not_whole_periods",
        &good_with("duration = 0.1", "duration = 0.1005"),
        &["duration", "whole number of control periods"],
    );
}

#[test]
fn scenario_output_rate_not_dividing() {
    scenario_row(
        "scenario_output_rate_not_dividing",
        &good_with("output_rate = 100.0", "output_rate = 300.0"),
        &["output_rate", "must divide control_rate"],
    );
}

#[test]
fn scenario_damping_out_of_range() {
    scenario_row(
        "scenario_damping_out_of_range",
        &good_with(
            "payload = 1.5",
            "payload = 1.5\ndamping = [0.0, 0.0, 0.0, 11.0]",
        ),
        &["plant.damping[3]", "[0, 10)", "got 11"],
    );
}

#[test]
fn scenario_damping_wrong_count() {
    scenario_row(
        "scenario_damping_wrong_count",
        &good_with("payload = 1.5", "payload = 1.5\ndamping = [0.1]"),
        &["plant.damping", "needs 4 damping ratios", "got 1"],
    );
}

#[test]
fn scenario_single_damping_out_of_range() {
    scenario_row(
        "scenario_single_damping_out_of_range",
        &good_with("payload = 1.5", "payload = 1.5\ndamping = 11.0"),
        &["plant.damping:", "[0, 10)", "got 11"],
    );
}

#[test]
fn scenario_damping_wrong_type() {
    scenario_row(
        "scenario_damping_wrong_type",
        &good_with("payload = 1.5", "payload = 1.5\ndamping = \"high\""),
        &["plant.damping", "expected a number or an array of numbers"],
    );
}

#[test]
fn scenario_torque_limit_not_positive() {
    scenario_row(
        "scenario_torque_limit_not_positive",
        &good_with("payload = 1.5", "payload = 1.5\ntorque_limit = [20.0, 0.0]"),
        &["plant.torque_limit[1]", "in N·m > 0", "got 0"],
    );
}

#[test]
fn scenario_torque_limit_wrong_count() {
    scenario_row(
        "scenario_torque_limit_wrong_count",
        &good_with("payload = 1.5", "payload = 1.5\ntorque_limit = [20.0]"),
        &[
            "plant.torque_limit",
            "needs 2 limits (one per joint of model shen2023), got 1",
        ],
    );
}

#[test]
fn scenario_joint_range_reversed() {
    scenario_row(
        "scenario_joint_range_reversed",
        &good_with(
            "payload = 1.5",
            "payload = 1.5\njoint_range = [[-3.0, 3.0], [1.0, -1.0]]",
        ),
        &[
            "plant.joint_range[1]",
            "joint 2",
            "min < max",
            "got [1, -1]",
        ],
    );
}

#[test]
fn scenario_joint_range_wrong_count() {
    scenario_row(
        "scenario_joint_range_wrong_count",
        &good_with(
            "payload = 1.5",
            "payload = 1.5\njoint_range = [[-3.0, 3.0]]",
        ),
        &[
            "plant.joint_range",
            "needs 2 [min, max] ranges (one per joint of model shen2023), got 1",
        ],
    );
}

#[test]
fn scenario_path_outside_joint_range() {
    scenario_row(
        "scenario_path_outside_joint_range",
        &paper_with(
            "[plant]\n",
            "[plant]\njoint_range = [[-0.5, 0.5], [-3.0, 3.0]]\n",
        ),
        &[
            "path: joint 1 reaches",
            "rad at t = ",
            "outside plant.joint_range [-0.5, 0.5] rad",
        ],
    );
}

#[test]
fn run_joint_leaves_its_range() {
    let text = good_with(
        "payload = 1.5",
        "payload = 1.5\njoint_range = [[-0.01, 0.01], [-3.0, 3.0]]",
    )
    .replace("duration = 0.1", "duration = 1.0");
    failed_run_row(
        "run_joint_leaves_its_range",
        &text,
        &[
            "theta1 = ",
            "left its range [-0.01, 0.01] rad (plant.joint_range)",
        ],
    );
}

#[test]
fn scenario_stiffness_scale_zero() {
    scenario_row(
        "scenario_stiffness_scale_zero",
        &good_with("payload = 1.5", "payload = 1.5\nstiffness_scale = 0.0"),
        &["plant.stiffness_scale:", "(0, 100]", "got 0"],
    );
}

#[test]
fn scenario_stiffness_scale_too_large() {
    scenario_row(
        "scenario_stiffness_scale_too_large",
        &good_with(
            "payload = 1.5",
            "payload = 1.5\nstiffness_scale = [1.0, 200.0]",
        ),
        &["plant.stiffness_scale[1]", "(0, 100]", "got 200"],
    );
}

#[test]
fn scenario_stiffness_scale_wrong_count() {
    scenario_row(
        "scenario_stiffness_scale_wrong_count",
        &good_with("payload = 1.5", "payload = 1.5\nstiffness_scale = [2.0]"),
        &[
            "plant.stiffness_scale",
            "needs 2 factors (one per flexible link of model shen2023)",
            "got 1",
        ],
    );
}

#[test]
fn scenario_tolerance_out_of_range() {
    scenario_row(
        "scenario_tolerance_out_of_range",
        &good_with(
            "kind = \"rk4\"",
            "kind = \"dormand-prince\"\nrtol = 1.0\natol = 1e-12",
        ),
        &["integrator.rtol", "[1e-14, 0.1]", "got 1"],
    );
}

#[test]
fn scenario_substeps_zero() {
    scenario_row(
        "scenario_substeps_zero",
        &good_with("kind = \"rk4\"", "kind = \"rk4\"\nsubsteps = 0"),
        &["integrator.substeps", "from 1 to 10000", "got 0"],
    );
}

#[test]
fn scenario_initial_state_wrong_length() {
    scenario_row(
        "scenario_initial_state_wrong_length",
        &format!("{GOOD}\n[initial]\nzeta = [0.0, 1.0]\n"),
        &["initial.zeta", "needs 9 values", "x0, y0", "got 2"],
    );
}

#[test]
fn scenario_initial_state_not_finite() {
    scenario_row(
        "scenario_initial_state_not_finite",
        &format!("{GOOD}\n[initial]\nzeta_dot = [0, 0, 0, nan, 0, 0, 0, 0, 0]\n"),
        &["initial.zeta_dot[3]", "finite", "got NaN"],
    );
}

#[test]
fn scenario_wrong_number_of_torques() {
    scenario_row(
        "scenario_wrong_number_of_torques",
        &good_with("amplitude = [2.0, 0.5]", "amplitude = [2.0]")
            .replace("frequency = [1.0, 2.0]", "frequency = [1.0]"),
        &["input.amplitude", "needs 2 values (one per joint)", "got 1"],
    );
}

#[test]
fn scenario_lengths_disagree() {
    scenario_row(
        "scenario_lengths_disagree",
        &good_with(
            "frequency = [1.0, 2.0]",
            "frequency = [1.0, 2.0]\nphase = [0.0]",
        ),
        &["input.phase", "needs 2 values", "got 1"],
    );
}

#[test]
fn scenario_frequency_above_nyquist() {
    scenario_row(
        "scenario_frequency_above_nyquist",
        &good_with("frequency = [1.0, 2.0]", "frequency = [1.0, 600.0]"),
        &[
            "input.frequency[1]",
            "[0, control_rate/2 = 500] Hz",
            "got 600",
        ],
    );
}

#[test]
fn scenario_unknown_model() {
    scenario_row(
        "scenario_unknown_model",
        &good_with("shen2023", "shen2099"),
        &[
            "scenario.toml:1: model",
            "unknown model \"shen2099\"",
            "allowed (models/*.toml, registered by cargo xtask regenerate):",
            "shen2023",
        ],
    );
}

#[test]
fn scenario_controller_sized_for_another_model() {
    scenario_row(
        "scenario_controller_sized_for_another_model",
        &paper_with("model = \"shen2023\"", "model = \"chain3\""),
        &[
            "controller.lambda",
            "needs 3 values (one per joint)",
            "got 2",
        ],
    );
}

#[test]
fn scenario_input_and_controller() {
    scenario_row(
        "scenario_input_and_controller",
        &paper_with("[plant]", "[input]\nkind = \"zero\"\n\n[plant]"),
        &[
            "input",
            "either an open-loop [input] or a [controller], not both",
        ],
    );
}

#[test]
fn scenario_controller_gains_wrong_count() {
    scenario_row(
        "scenario_controller_gains_wrong_count",
        &paper_with("lambda = [5.0, 5.0]", "lambda = [5.0, 5.0, 5.0]"),
        &[
            "controller.lambda",
            "needs 2 values (one per joint)",
            "got 3",
        ],
    );
}

/// The paper's W-ANN scenario on `model` with its gains left to the from-model design.
fn designed_on(model: &str) -> String {
    paper_with("lambda = [5.0, 5.0]\nkv = [10.0, 10.0]\n", "")
        .replacen("model = \"shen2023\"", &format!("model = \"{model}\""), 1)
        .replacen(
            "[controller]\n",
            "[controller]\ndesign = \"from-model\"\n",
            1,
        )
}

#[test]
fn scenario_controller_gains_missing() {
    scenario_row(
        "scenario_controller_gains_missing",
        &paper_with("lambda = [5.0, 5.0]\n", ""),
        &[
            "controller.lambda",
            "is required",
            "design = \"from-model\"",
        ],
    );
}

#[test]
fn scenario_design_rate_too_low() {
    scenario_row(
        "scenario_design_rate_too_low",
        &designed_on("shen2023_ei100"),
        &[
            "control_rate",
            "from-model design",
            "at least",
            "set control_rate = ",
        ],
    );
}

#[test]
fn scenario_design_without_modes() {
    scenario_row(
        "scenario_design_without_modes",
        &designed_on("rigid2").replacen(
            "[controller.lqr]\nenabled = true",
            "[controller.lqr]\nenabled = false",
            1,
        ),
        &["controller.design", "no modes"],
    );
}

#[test]
fn scenario_controller_gain_negative() {
    scenario_row(
        "scenario_controller_gain_negative",
        &paper_with("kv = [10.0, 10.0]", "kv = [10.0, -10.0]"),
        &["controller.kv[1]", "> 0", "got -10"],
    );
}

#[test]
fn scenario_td_below_sample_period() {
    scenario_row(
        "scenario_td_below_sample_period",
        &paper_with("control_rate = 2500.0", "control_rate = 20.0")
            .replace("output_rate = 100.0", "output_rate = 20.0"),
        &["controller.td", "joint 1", "control_rate = 20 Hz"],
    );
}

#[test]
fn scenario_estimator_setting_out_of_range() {
    scenario_row(
        "scenario_estimator_setting_out_of_range",
        &paper_with("forgetting = 1.0", "forgetting = 1.5"),
        &["controller.estimator.forgetting", "[0.5, 1]", "got 1.5"],
    );
}

#[test]
fn scenario_lqr_weight_zero() {
    scenario_row(
        "scenario_lqr_weight_zero",
        &paper_with("r = [100.0, 10.0]", "r = [100.0, 0.0]"),
        &["controller.lqr.r", "needs 2 finite values > 0"],
    );
}

#[test]
fn scenario_network_units_zero() {
    scenario_row(
        "scenario_network_units_zero",
        &paper_with("units = 25", "units = 0"),
        &["controller.network.units", "from 1 to 10000", "got 0"],
    );
}

// ---------------------------------------------------------------- a run that fails

#[test]
fn run_diverges() {
    let text = good_with("control_rate = 1000.0", "control_rate = 20.0")
        .replace("output_rate = 100.0", "output_rate = 20.0")
        .replace("duration = 0.1", "duration = 5.0")
        .replace(
            "kind = \"sinusoid\"\namplitude = [2.0, 0.5]\nfrequency = [1.0, 2.0]",
            "kind = \"constant\"\ntorque = [300.0, 300.0]",
        );
    failed_run_row("run_diverges", &text, &["error: scenario.toml: t = "]);
}

#[test]
fn run_momentum_drifts() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(root.join("scenarios/paper/w-ann-dm5.toml"))
        .expect("w-ann-dm5.toml")
        .replace("control_rate = 2500.0", "control_rate = 1000.0");
    assert!(text.contains("control_rate = 1000.0"));
    failed_run_row(
        "run_momentum_drifts",
        &text,
        &[
            "error: scenario.toml: t = ",
            "the momentum",
            "of its scale",
            "over the run (more than 1e-5): the integration is not accurate (a loop that diverges, or steps too long for the fastest mode): raise control_rate or the integrator's substeps",
        ],
    );
}

/// fixed2 vibrating freely, RK4 past its stability limit on the fastest mode: no work is
/// done and the energy grows, so the run fails naming it.
#[test]
fn run_energy_grows() {
    let text = "model = \"fixed2\"\nduration = 2.0\ncontrol_rate = 118.0\noutput_rate = 2.0\n\
                [plant]\npayload = 0.0\n[integrator]\nkind = \"rk4\"\n\
                [initial]\nzeta = [0.2, -0.1, 0.01, 0.005, -0.002]\n\
                [input]\nkind = \"constant\"\ntorque = [0.0, 0.0]\n";
    failed_run_row(
        "run_energy_grows",
        text,
        &[
            "error: scenario.toml: t = ",
            "the energy grew by",
            "J beyond the work done on the arm",
            "(more than 1e-4): the integration is not accurate",
        ],
    );
}

#[test]
fn scenario_output_rate_nan() {
    scenario_row(
        "scenario_output_rate_nan",
        &good_with("output_rate = 100.0", "output_rate = nan"),
        &["scenario.toml:4:", "output_rate", "not above control_rate"],
    );
}

#[test]
fn scenario_output_rate_above_control_rate() {
    scenario_row(
        "scenario_output_rate_above_control_rate",
        &good_with("output_rate = 100.0", "output_rate = 2000.0"),
        &["output_rate", "in (0, 1000]", "got 2000"],
    );
}

#[test]
fn scenario_run_too_large() {
    scenario_row(
        "scenario_run_too_large",
        &good_with("duration = 0.1", "duration = 100000.0")
            .replace("control_rate = 1000.0", "control_rate = 1000000.0")
            .replace("output_rate = 100.0", "output_rate = 1000000.0"),
        &["duration", "at most 1000000000 samples and 2000000 rows"],
    );
}

#[test]
fn scenario_initial_rate_out_of_range() {
    scenario_row(
        "scenario_initial_rate_out_of_range",
        &good_with(
            "[integrator]",
            "[initial]\nzeta_dot = [1e300, 0, 0, 0, 0, 0, 0, 0, 0]\n\n[integrator]",
        ),
        &["initial.zeta_dot[0]", "within ±1e6"],
    );
}

#[test]
fn scenario_frozen_estimator_setting_out_of_range() {
    scenario_row(
        "scenario_frozen_estimator_setting_out_of_range",
        &paper_with("kind = \"wrlsm\"", "kind = \"frozen\"")
            .replace("forgetting = 1.0", "forgetting = 7.0"),
        &[
            "controller.estimator.forgetting",
            "must be in [0.5, 1]",
            "got 7",
        ],
    );
}

#[test]
fn scenario_frozen_estimator_row_weights() {
    scenario_row(
        "scenario_frozen_estimator_row_weights",
        &paper_with("kind = \"wrlsm\"", "kind = \"frozen\"\nrow_weights = [1.0]"),
        &[
            "controller.estimator.row_weights",
            "not used by kind = \"frozen\"",
        ],
    );
}

#[test]
fn scenario_disabled_network_setting_out_of_range() {
    scenario_row(
        "scenario_disabled_network_setting_out_of_range",
        &paper_with("enabled = true\nunits = 25", "enabled = false\nunits = 0"),
        &["controller.network.units", "from 1 to 10000", "got 0"],
    );
}

#[test]
fn scenario_startup_unknown_kind() {
    scenario_row(
        "scenario_startup_unknown_kind",
        &paper_with(
            "[controller.td]",
            "[controller.startup]\nkind = \"shaped\"\nduration = 1.5\n\n[controller.td]",
        ),
        &[
            "controller.startup.kind",
            "unknown variant `shaped`",
            "`none` or `blend`",
        ],
    );
}

#[test]
fn scenario_lqr_on_rigid_model() {
    scenario_row(
        "scenario_lqr_on_rigid_model",
        &paper_with("model = \"shen2023\"", "model = \"rigid2\""),
        &[
            "controller.lqr.enabled",
            "model rigid2 has none (all-rigid links)",
            "set enabled = false or remove [controller.lqr]",
        ],
    );
}

#[test]
fn scenario_momentum_estimator_on_fixed_base() {
    scenario_row(
        "scenario_momentum_estimator_on_fixed_base",
        &paper_with("model = \"shen2023\"", "model = \"fixed2\"")
            .replace("kind = \"wrlsm\"", "kind = \"momentum\""),
        &[
            "controller.estimator.kind",
            "model fixed2 has a fixed base",
            "use \"wrlsm\"",
        ],
    );
}

/// The paper's W-ANN scenario followed by a `[sensors]` table with body `table`.
fn paper_sensors(table: &str) -> String {
    format!("{}\n[sensors]\n{table}\n", paper_with("", ""))
}

#[test]
fn scenario_sensors_on_open_loop() {
    scenario_row(
        "scenario_sensors_on_open_loop",
        &format!("{GOOD}\n[sensors]\njoint_noise = 1e-3\n"),
        &[
            "sensors:",
            "sensors feed a controller; this scenario is open-loop",
        ],
    );
}

#[test]
fn scenario_sensors_unknown_key() {
    scenario_row(
        "scenario_sensors_unknown_key",
        &paper_sensors("joint_nois = 1e-3"),
        &["sensors.joint_nois", "unknown field", "`joint_noise`"],
    );
}

#[test]
fn scenario_sensors_negative_seed() {
    scenario_row(
        "scenario_sensors_negative_seed",
        &paper_sensors("seed = -1"),
        &["sensors.seed", "expected u64"],
    );
}

#[test]
fn scenario_sensors_negative_noise() {
    scenario_row(
        "scenario_sensors_negative_noise",
        &paper_sensors("joint_noise = -1e-3"),
        &["sensors.joint_noise", "[0, 1] rad", "got -0.001"],
    );
}

#[test]
fn scenario_sensors_resolution_nan() {
    scenario_row(
        "scenario_sensors_resolution_nan",
        &paper_sensors("mode_resolution = nan"),
        &[
            "sensors.mode_resolution",
            "a quantum in [0, 1] m",
            "got NaN",
        ],
    );
}

#[test]
fn scenario_sensors_noise_too_large() {
    scenario_row(
        "scenario_sensors_noise_too_large",
        &paper_sensors("joint_rate_noise = 1e3"),
        &["sensors.joint_rate_noise", "[0, 100] rad/s", "got 1000"],
    );
}

#[test]
fn scenario_sensors_delay_out_of_range() {
    scenario_row(
        "scenario_sensors_delay_out_of_range",
        &paper_sensors("delay = 20000"),
        &[
            "sensors.delay",
            "from 0 to 10000 control samples",
            "got 20000",
        ],
    );
}

#[test]
fn scenario_sensors_delay_not_an_integer() {
    scenario_row(
        "scenario_sensors_delay_not_an_integer",
        &paper_sensors("delay = 1.5"),
        &["sensors.delay", "invalid type", "expected i64"],
    );
}

#[test]
fn scenario_sensors_delay_past_the_run() {
    scenario_row(
        "scenario_sensors_delay_past_the_run",
        &paper_sensors("delay = 5").replace("duration = 10.0", "duration = 0.002"),
        &[
            "sensors.delay",
            "below the run's 5 control samples",
            "got 5",
        ],
    );
}

#[test]
fn scenario_sensors_base_on_fixed_base() {
    scenario_row(
        "scenario_sensors_base_on_fixed_base",
        &paper_sensors("base_angle_noise = 1e-3")
            .replace("model = \"shen2023\"", "model = \"fixed2\""),
        &[
            "sensors.base_angle_noise",
            "model fixed2 has a fixed base",
            "remove it or set 0",
        ],
    );
}

/// GOOD followed by `[[events]]` tables.
fn good_events(events: &str) -> String {
    format!("{GOOD}\n{events}")
}

const CAPTURE: &str =
    "[[events]]\nt = 0.05\nkind = \"capture\"\nmass = 5.0\nvelocity = [0.1, 0.0]\n";

#[test]
fn scenario_event_time_outside_run() {
    scenario_row(
        "scenario_event_time_outside_run",
        &good_events(&CAPTURE.replace("t = 0.05", "t = 5.0")),
        &["events[0].t", "0 < t < duration = 0.1 s", "got 5"],
    );
}

#[test]
fn scenario_event_between_samples() {
    scenario_row(
        "scenario_event_between_samples",
        &good_events(&CAPTURE.replace("t = 0.05", "t = 0.0505")),
        &[
            "events[0].t",
            "must be on a control sample",
            "the nearest are 0.05 and 0.051 s",
        ],
    );
}

#[test]
fn scenario_events_out_of_order() {
    scenario_row(
        "scenario_events_out_of_order",
        &good_events(&format!(
            "{CAPTURE}[[events]]\nt = 0.03\nkind = \"set-payload\"\nmass = 2.0\n"
        )),
        &[
            "events[1].t",
            "later than the event before it (t = 0.05 s)",
            "got 0.03",
        ],
    );
}

#[test]
fn scenario_event_unknown_kind() {
    scenario_row(
        "scenario_event_unknown_kind",
        &good_events(&CAPTURE.replace("\"capture\"", "\"grab\"")),
        &["events", "grab", "capture", "release", "set-payload"],
    );
}

#[test]
fn scenario_event_missing_field() {
    scenario_row(
        "scenario_event_missing_field",
        &good_events(&CAPTURE.replace("velocity = [0.1, 0.0]\n", "")),
        &["events", "velocity"],
    );
}

#[test]
fn scenario_event_negative_mass() {
    scenario_row(
        "scenario_event_negative_mass",
        &good_events(&CAPTURE.replace("mass = 5.0", "mass = -1.0")),
        &["events[0].mass", "finite mass >= 0 kg", "got -1"],
    );
}

#[test]
fn scenario_event_velocity_length() {
    scenario_row(
        "scenario_event_velocity_length",
        &good_events(&CAPTURE.replace("[0.1, 0.0]", "[0.1]")),
        &["events[0].velocity", "needs 2 values", "got 1"],
    );
}

#[test]
fn scenario_event_release_more_than_carried() {
    scenario_row(
        "scenario_event_release_more_than_carried",
        &good_events("[[events]]\nt = 0.05\nkind = \"release\"\nremaining = 2.0\n"),
        &["events[0].remaining", "below the 1.5 kg carried", "got 2"],
    );
}

#[test]
fn scenario_event_above_max_payload() {
    scenario_row(
        "scenario_event_above_max_payload",
        &good_events(&CAPTURE.replace("mass = 5.0", "mass = 50.0")),
        &["events[0].mass", "payload of 51.5 kg", "max_mass = 20 kg"],
    );
}

#[test]
fn scenario_payload_above_max_payload() {
    scenario_row(
        "scenario_payload_above_max_payload",
        &good_with("payload = 1.5", "payload = 25.0"),
        &["plant.payload", "max_mass = 20 kg", "got 25"],
    );
}

#[test]
fn scenario_estimator_window_without_momentum_change() {
    scenario_row(
        "scenario_estimator_window_without_momentum_change",
        &paper_with("kind = \"wrlsm\"", "kind = \"wrlsm\"\nwindow = 0.1"),
        &["controller.estimator.window", "\"momentum-change\" only"],
    );
}

#[test]
fn scenario_detection_threshold_out_of_range() {
    scenario_row(
        "scenario_detection_threshold_out_of_range",
        &paper_with(
            "kind = \"wrlsm\"",
            "kind = \"wrlsm\"\ndetection = { drift = 0.25, threshold = -1.0 }",
        ),
        &["controller.estimator.detection.threshold", "got -1"],
    );
}

#[test]
fn scenario_zero_momentum_on_fixed_base() {
    scenario_row(
        "scenario_zero_momentum_on_fixed_base",
        &good_with("model = \"shen2023\"", "model = \"fixed2\"").replace(
            "[integrator]",
            "[initial]\nzero_momentum = true\n\n[integrator]",
        ),
        &[
            "initial.zero_momentum",
            "needs a free-floating base",
            "fixed2",
        ],
    );
}

// ---------------------------------------------------------------- desired paths

#[test]
fn path_in_open_loop_scenario() {
    scenario_row(
        "path_in_open_loop_scenario",
        &format!("{GOOD}\n[path]\nkind = \"paper\"\n"),
        &["scenario.toml:17: path:", "[controller]", "open-loop"],
    );
}

#[test]
fn path_unknown_kind() {
    scenario_row(
        "path_unknown_kind",
        &paper_path("kind = \"spline\""),
        &[
            "path.kind",
            "unknown variant `spline`",
            "`paper`",
            "`sinusoid`",
            "`points`",
            "`csv`",
        ],
    );
}

#[test]
fn path_sinusoid_wrong_count() {
    scenario_row(
        "path_sinusoid_wrong_count",
        &paper_path("kind = \"sinusoid\"\namplitude = [0.5]\nfrequency = [0.1, 0.2]"),
        &["path.amplitude", "needs 2 values (one per joint)", "got 1"],
    );
}

#[test]
fn path_sinusoid_amplitude_not_finite() {
    scenario_row(
        "path_sinusoid_amplitude_not_finite",
        &paper_path("kind = \"sinusoid\"\namplitude = [nan, 0.5]\nfrequency = [0.1, 0.2]"),
        &["path.amplitude[0]", "finite angle", "got NaN"],
    );
}

#[test]
fn path_sinusoid_negative_frequency() {
    scenario_row(
        "path_sinusoid_negative_frequency",
        &paper_path("kind = \"sinusoid\"\namplitude = [0.5, 0.5]\nfrequency = [0.1, -0.2]"),
        &["path.frequency[1]", "[0, 1e6] Hz", "got -0.2"],
    );
}

#[test]
fn path_points_too_few() {
    scenario_row(
        "path_points_too_few",
        &paper_path("kind = \"points\"\ntimes = [0.0]\npositions = [[0.0, 0.0]]"),
        &["path.times", "at least 2 via-points", "got 1"],
    );
}

#[test]
fn path_points_times_not_increasing() {
    scenario_row(
        "path_points_times_not_increasing",
        &paper_path(
            "kind = \"points\"\ntimes = [0.0, 2.0, 2.0]\npositions = [[0.0, 0.0], [1.0, 1.0], [0.5, 0.5]]",
        ),
        &["path.times[2]", "after path.times[1] = 2", "increase strictly"],
    );
}

#[test]
fn path_points_row_wrong_length() {
    scenario_row(
        "path_points_row_wrong_length",
        &paper_path("kind = \"points\"\ntimes = [0.0, 2.0]\npositions = [[0.0, 0.0], [1.0]]"),
        &[
            "path.positions[1]",
            "needs 2 values (one per joint)",
            "got 1",
        ],
    );
}

#[test]
fn path_points_position_not_finite() {
    scenario_row(
        "path_points_position_not_finite",
        &paper_path("kind = \"points\"\ntimes = [0.0, 2.0]\npositions = [[0.0, 0.0], [inf, 1.0]]"),
        &["path.positions[1][0]", "finite angle", "got inf"],
    );
}

#[test]
fn path_points_unknown_segments() {
    scenario_row(
        "path_points_unknown_segments",
        &paper_path(
            "kind = \"points\"\ntimes = [0.0, 2.0]\npositions = [[0.0, 0.0], [1.0, 1.0]]\nsegments = \"cubic\"",
        ),
        &[
            "path.segments",
            "\"quintic\" or \"minimum-jerk\"",
            "got \"cubic\"",
        ],
    );
}

#[test]
fn path_csv_missing_file() {
    scenario_row(
        "path_csv_missing_file",
        &paper_path(CSV_PATH),
        &["path.file", "cannot read path.csv", "No such file"],
    );
}

#[test]
fn path_csv_header_not_t() {
    csv_row(
        "path_csv_header_not_t",
        "time,theta1,theta2\n0,0,0\n1,1,1\n",
        &[
            ":1: <header>",
            "first column must be named t",
            "got \"time\"",
        ],
    );
}

#[test]
fn path_csv_wrong_column_count() {
    csv_row(
        "path_csv_wrong_column_count",
        "t,theta1\n0,0\n1,1\n",
        &[
            ":1: <header>",
            "needs 3 columns (t and one per joint)",
            "got 2",
        ],
    );
}

#[test]
fn path_csv_row_wrong_cell_count() {
    csv_row(
        "path_csv_row_wrong_cell_count",
        "t,theta1,theta2\n0,0,0\n1,1\n",
        &[":3: <row>", "needs 3 cells", "as the header", "got 2"],
    );
}

#[test]
fn path_csv_not_a_number() {
    csv_row(
        "path_csv_not_a_number",
        "t,theta1,theta2\n0,0,0\n1,one,1\n",
        &[":3: theta1", "must be a number", "got \"one\""],
    );
}

#[test]
fn path_csv_t_not_increasing() {
    csv_row(
        "path_csv_t_not_increasing",
        "t,theta1,theta2\n0,0,0\n1,1,1\n0.5,0,0\n",
        &[
            ":4: t",
            "after the previous row's t = 1",
            "increase strictly",
        ],
    );
}

#[test]
fn path_csv_too_few_rows() {
    csv_row(
        "path_csv_too_few_rows",
        "t,theta1,theta2\n0,0,0\n",
        &[": <csv>", "at least 2 rows after the header", "got 1"],
    );
}

// ---------------------------------------------------------------- command line

fn good_scenario(d: &Path) {
    std::fs::write(d.join("scenario.toml"), GOOD).expect("write scenario");
}

#[test]
fn cli_no_command() {
    cli_row(
        "cli_no_command",
        &nothing,
        &[],
        2,
        &[
            "no command given",
            "allowed commands: eval, modes, reproduce, simulate, sweep",
        ],
    );
}

#[test]
fn cli_unknown_command() {
    cli_row(
        "cli_unknown_command",
        &nothing,
        &["simulat", "scenario.toml"],
        2,
        &[
            "unrecognized subcommand 'simulat'",
            "simulate",
            "allowed commands: eval, modes, reproduce, simulate, sweep",
        ],
    );
}

#[test]
fn cli_unknown_flag() {
    cli_row(
        "cli_unknown_flag",
        &good_scenario,
        &["simulate", "scenario.toml", "--out", "out", "--fast"],
        2,
        &[
            "unexpected argument '--fast'",
            "usage: flexarm simulate --out <OUT> <SCENARIO>",
        ],
    );
}

#[test]
fn cli_missing_argument() {
    cli_row(
        "cli_missing_argument",
        &good_scenario,
        &["simulate"],
        2,
        &[
            "required arguments were not provided: <SCENARIO>",
            "usage: flexarm simulate",
        ],
    );
}

#[test]
fn cli_extra_argument() {
    cli_row(
        "cli_extra_argument",
        &good_scenario,
        &["simulate", "scenario.toml", "other.toml", "--out", "out"],
        2,
        &[
            "unexpected argument 'other.toml'",
            "usage: flexarm simulate",
        ],
    );
}

#[test]
fn cli_out_is_a_file() {
    cli_row(
        "cli_out_is_a_file",
        &|d| {
            good_scenario(d);
            std::fs::write(d.join("out"), "keep").expect("write");
        },
        &["simulate", "scenario.toml", "--out", "out"],
        2,
        &[
            "--out out: exists and is not a directory",
            "give a directory",
        ],
    );
}

#[test]
fn cli_out_below_a_file() {
    cli_row(
        "cli_out_below_a_file",
        &|d| {
            good_scenario(d);
            std::fs::write(d.join("file"), "keep").expect("write");
        },
        &["simulate", "scenario.toml", "--out", "file/out"],
        2,
        &[
            "--out file/out: file is not a directory",
            "give a directory",
        ],
    );
}

#[test]
fn cli_eval_unknown_model() {
    cli_row(
        "cli_eval_unknown_model",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2024",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &[
            "--model: unknown model \"shen2024\"",
            "allowed (models/*.toml, registered by cargo xtask regenerate):",
            "shen2023",
        ],
    );
}

#[test]
fn cli_eval_wrong_count() {
    cli_row(
        "cli_eval_wrong_count",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "0,0,0",
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &[
            "--zeta: model shen2023 needs 9 comma-separated numbers",
            "q22",
            "got 3",
        ],
    );
}

#[test]
fn cli_eval_not_a_number() {
    cli_row(
        "cli_eval_not_a_number",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "0,0,x,0,0,0,0,0,0",
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &[
            "invalid value 'x' for '--zeta",
            "not a number",
            "such as 0.5",
            "usage: flexarm eval",
        ],
    );
}

#[test]
fn cli_eval_empty_value() {
    cli_row(
        "cli_eval_empty_value",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            "0,,0",
        ],
        2,
        &["invalid value '' for '--zeta-dot", "not a number"],
    );
}

#[test]
fn cli_eval_nan() {
    cli_row(
        "cli_eval_nan",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "0,0,0,nan,0,0,0,0,0",
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &["--zeta: value 4 (theta1) must be finite, got NaN"],
    );
}

#[test]
fn cli_eval_infinity() {
    cli_row(
        "cli_eval_infinity",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            "0,0,0,0,0,0,0,0,-inf",
        ],
        2,
        &["--zeta-dot: value 9 (q22) must be finite, got -inf"],
    );
}

#[test]
fn cli_eval_literal_overflows() {
    cli_row(
        "cli_eval_literal_overflows",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "1e309,0,0,0,0,0,0,0,0",
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &["--zeta: value 1 (x0) must be finite, got inf"],
    );
}

#[test]
fn cli_eval_matrices_overflow() {
    cli_row(
        "cli_eval_matrices_overflow",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "0,0,0,0,0,1e300,0,0,0",
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &[
            "--zeta: the matrices overflow at this state",
            "give smaller values",
        ],
    );
}

#[test]
fn cli_eval_repeated_argument() {
    cli_row(
        "cli_eval_repeated_argument",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--model",
            "chain3",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
        ],
        2,
        &[
            "'--model <MODEL>' cannot be used multiple times",
            "usage: flexarm eval",
        ],
    );
}

#[test]
fn cli_eval_negative_payload() {
    cli_row(
        "cli_eval_negative_payload",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
            "--payload",
            "-1",
        ],
        2,
        &["--payload: must be a finite mass >= 0 kg, got -1"],
    );
}

#[test]
fn cli_modes_wrong_count() {
    cli_row(
        "cli_modes_wrong_count",
        &nothing,
        &["modes", "--model", "shen2023", "--theta", "0.1"],
        2,
        &["--theta: shen2023 has 2 joints, got 1 angle; give 2 comma-separated angles in rad"],
    );
}

#[test]
fn cli_modes_nan_angle() {
    cli_row(
        "cli_modes_nan_angle",
        &nothing,
        &["modes", "--model", "shen2023", "--theta", "0,nan"],
        2,
        &["--theta: joint 2 angle is NaN; give finite angles in rad"],
    );
}

#[test]
fn cli_modes_negative_payload() {
    cli_row(
        "cli_modes_negative_payload",
        &nothing,
        &["modes", "--model", "shen2023", "--payload", "-1"],
        2,
        &["--payload: must be a finite mass >= 0 kg and at most the model's max_mass = 20 kg, got -1"],
    );
}

#[test]
fn cli_modes_payload_above_the_limit() {
    cli_row(
        "cli_modes_payload_above_the_limit",
        &nothing,
        &["modes", "--model", "shen2023", "--payload", "25"],
        2,
        &["--payload: must be a finite mass >= 0 kg and at most the model's max_mass = 20 kg, got 25"],
    );
}

#[test]
fn cli_modes_rigid_model() {
    cli_row(
        "cli_modes_rigid_model",
        &nothing,
        &["modes", "--model", "rigid2"],
        2,
        &["--model: rigid2 has no modal coordinates (every link rigid): it has no modes to report"],
    );
}

#[test]
fn cli_eval_nan_payload() {
    cli_row(
        "cli_eval_nan_payload",
        &nothing,
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
            "--payload",
            "NaN",
        ],
        2,
        &["--payload: must be a finite mass >= 0 kg, got NaN"],
    );
}

#[test]
fn cli_default_out_below_a_file() {
    cli_row(
        "cli_default_out_below_a_file",
        &|d| {
            good_scenario(d);
            std::fs::write(d.join("results"), "keep").expect("write");
        },
        &["simulate", "scenario.toml"],
        2,
        &[
            "--out (default) results/scenario: results is not a directory",
            "give --out DIR",
        ],
    );
}

/// A scenarios directory with a `paper/` profile holding `text` as `w-ann-dm5.toml` and the
/// other shipped paper runs unchanged.
fn profile_with(d: &Path, text: &str) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper");
    let dst = d.join("scenarios/paper");
    std::fs::create_dir_all(&dst).expect("mkdir");
    for e in std::fs::read_dir(&src).expect("paper/").flatten() {
        std::fs::copy(e.path(), dst.join(e.file_name())).expect("copy");
    }
    std::fs::write(dst.join("w-ann-dm5.toml"), text).expect("write");
}

#[test]
fn cli_reproduce_bad_run_writes_nothing() {
    let text = paper_with("lambda = [5.0, 5.0]", "lambda = [5.0, 5.0, 5.0]");
    cli_row(
        "cli_reproduce_bad_run_writes_nothing",
        &|d| profile_with(d, &text),
        &[
            "reproduce",
            "--scenarios",
            "scenarios",
            "--out",
            "out",
            "--duration",
            "0.01",
        ],
        2,
        &["w-ann-dm5.toml", "controller.lambda", "needs 2 values"],
    );
}

#[test]
fn cli_reproduce_open_loop_run() {
    cli_row(
        "cli_reproduce_open_loop_run",
        &|d| profile_with(d, GOOD),
        &[
            "reproduce",
            "--scenarios",
            "scenarios",
            "--out",
            "out",
            "--duration",
            "0.01",
        ],
        2,
        &["w-ann-dm5.toml", "controller", "closed-loop runs"],
    );
}

#[test]
fn cli_reproduce_duration_below_one_period() {
    cli_row(
        "cli_reproduce_duration_below_one_period",
        &|d| profile_with(d, &paper_with("", "")),
        &[
            "reproduce",
            "--scenarios",
            "scenarios",
            "--duration",
            "1e-9",
            "--out",
            "out",
        ],
        2,
        &["duration", "shorter than one control period"],
    );
}

#[test]
fn cli_reproduce_negative_duration() {
    cli_row(
        "cli_reproduce_negative_duration",
        &nothing,
        &["reproduce", "--duration", "-1", "--out", "out"],
        2,
        &["--duration: must be a time in s > 0, got -1"],
    );
}

#[test]
fn cli_reproduce_nan_duration() {
    cli_row(
        "cli_reproduce_nan_duration",
        &nothing,
        &["reproduce", "--duration", "NaN", "--out", "out"],
        2,
        &["--duration: must be a time in s > 0, got NaN"],
    );
}

#[test]
fn cli_reproduce_duration_not_a_number() {
    cli_row(
        "cli_reproduce_duration_not_a_number",
        &nothing,
        &["reproduce", "--duration", "2s", "--out", "out"],
        2,
        &[
            "invalid value '2s' for '--duration",
            "not a number",
            "usage: flexarm reproduce",
        ],
    );
}

#[test]
fn cli_reproduce_missing_scenarios() {
    cli_row(
        "cli_reproduce_missing_scenarios",
        &nothing,
        &["reproduce", "--scenarios", "nowhere", "--out", "out"],
        2,
        &[
            "--scenarios nowhere: not a directory",
            "profile directories paper/, improved/ and capture/",
        ],
    );
}

#[test]
fn cli_reproduce_no_profiles() {
    cli_row(
        "cli_reproduce_no_profiles",
        &|d| std::fs::create_dir_all(d.join("empty/other")).expect("mkdir"),
        &["reproduce", "--scenarios", "empty", "--out", "out"],
        2,
        &["--scenarios empty: no scenario file (*.toml) in its paper/, improved/ or capture/"],
    );
}

fn paper_profile(d: &Path) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper");
    let dst = d.join("profiles/paper");
    std::fs::create_dir_all(&dst).expect("mkdir");
    for e in std::fs::read_dir(src).expect("scenarios/paper").flatten() {
        std::fs::copy(e.path(), dst.join(e.file_name())).expect("copy scenario");
    }
}

#[test]
fn cli_reproduce_out_is_a_file() {
    cli_row(
        "cli_reproduce_out_is_a_file",
        &|d| {
            paper_profile(d);
            std::fs::write(d.join("results"), "keep").expect("write");
        },
        &[
            "reproduce",
            "--scenarios",
            "profiles",
            "--out",
            "results",
            "--duration",
            "0.01",
        ],
        2,
        &[
            "--out results: exists and is not a directory",
            "give a directory",
        ],
    );
}

#[test]
fn cli_reproduce_bad_scenario() {
    cli_row(
        "cli_reproduce_bad_scenario",
        &|d| {
            paper_profile(d);
            let f = d.join("profiles/paper/w-ann-dm5.toml");
            let text = std::fs::read_to_string(&f).expect("read");
            assert!(text.contains("payload = 6.0"));
            std::fs::write(&f, text.replacen("payload = 6.0", "payload = -6.0", 1)).expect("write");
        },
        &[
            "reproduce",
            "--scenarios",
            "profiles",
            "--out",
            "results",
            "--duration",
            "0.01",
        ],
        2,
        &[
            "error: profiles/paper/w-ann-dm5.toml:",
            "plant.payload",
            ">= 0 kg",
        ],
    );
}

#[test]
fn cli_eval_stdout_unwritable() {
    // /dev/full fails every write, as a closed pipe (`flexarm eval … | head -c0`) does.
    let full = Path::new("/dev/full");
    if !full.exists() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let o = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .current_dir(dir.path())
        .args([
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
        ])
        .stdout(std::fs::File::create(full).expect("open /dev/full"))
        .output()
        .expect("run flexarm");
    assert_row(
        "cli_eval_stdout_unwritable",
        &o,
        1,
        &["cannot write the result to stdout"],
        dir.path(),
        &[],
    );
}

/// A campaign over the paper's W-ANN scenario (written beside it as `scenario.toml`): a
/// payload grid, which each row edits.
const CAMPAIGN: &str = r#"description = "bad-input base"
seed = 1

[[variants]]
name = "W-ANN"
scenario = "scenario.toml"

[[axes]]
field = "plant.payload"
values = [1.0, 6.0]
"#;

/// The base campaign with one edit, asserting that the edit applies.
fn campaign_with(from: &str, to: &str) -> String {
    assert!(CAMPAIGN.contains(from), "{from:?} not in the base campaign");
    CAMPAIGN.replacen(from, to, 1)
}

/// `flexarm sweep campaign.toml --out out` on `text` beside the paper's W-ANN scenario
/// (`scenario` replaces it when given); asserts exit code 2 and the needles.
fn campaign_row(row: &str, text: &str, scenario: Option<&str>, needles: &[&str]) {
    let scenario = scenario.map_or_else(|| paper_with("", ""), str::to_string);
    cli_row(
        row,
        &|d| {
            std::fs::write(d.join("campaign.toml"), text).expect("write campaign");
            std::fs::write(d.join("scenario.toml"), &scenario).expect("write scenario");
        },
        &["sweep", "campaign.toml", "--out", "out"],
        2,
        needles,
    );
}

#[test]
fn campaign_missing_file() {
    cli_row(
        "campaign_missing_file",
        &nothing,
        &["sweep", "campaign.toml", "--out", "out"],
        2,
        &["campaign.toml: <file>: cannot read"],
    );
}

#[test]
fn campaign_unknown_key() {
    campaign_row(
        "campaign_unknown_key",
        &campaign_with("seed = 1", "seed = 1\nruns = 5"),
        None,
        &["campaign.toml:3: runs: unknown field `runs`"],
    );
}

#[test]
fn campaign_no_variants() {
    campaign_row(
        "campaign_no_variants",
        "variants = []\n",
        None,
        &["variants: needs at least one [[variants]]"],
    );
}

#[test]
fn campaign_duplicate_variant_name() {
    campaign_row(
        "campaign_duplicate_variant_name",
        &campaign_with(
            "[[axes]]",
            "[[variants]]\nname = \"W-ANN\"\nscenario = \"scenario.toml\"\n\n[[axes]]",
        ),
        None,
        &["variants[1].name", "names an earlier variant too"],
    );
}

#[test]
fn campaign_variant_without_scenario() {
    campaign_row(
        "campaign_variant_without_scenario",
        &campaign_with("scenario = \"scenario.toml\"\n", ""),
        None,
        &["variants[0].scenario: is needed"],
    );
}

#[test]
fn campaign_scenario_missing() {
    campaign_row(
        "campaign_scenario_missing",
        &campaign_with("scenario.toml", "nowhere.toml"),
        None,
        &["variants[0].scenario: cannot read scenario nowhere.toml"],
    );
}

#[test]
fn campaign_scenario_invalid() {
    campaign_row(
        "campaign_scenario_invalid",
        CAMPAIGN,
        Some(&paper_with("payload = 6.0", "payload = -6.0")),
        &[
            "variants[0].scenario: the scenario is invalid: scenario.toml:",
            "plant.payload",
        ],
    );
}

#[test]
fn campaign_open_loop_scenario() {
    campaign_row(
        "campaign_open_loop_scenario",
        CAMPAIGN,
        Some(GOOD),
        &[
            "variants[0]",
            "is open-loop; a campaign compares closed-loop runs",
        ],
    );
}

#[test]
fn campaign_unknown_field_path() {
    campaign_row(
        "campaign_unknown_field_path",
        &campaign_with("field = \"plant.payload\"", "field = \"plant.paylod\""),
        None,
        &[
            "axes[0].field",
            "plant.paylod = 1",
            "unknown field `paylod`",
        ],
    );
}

#[test]
fn campaign_malformed_field_path() {
    campaign_row(
        "campaign_malformed_field_path",
        &campaign_with("field = \"plant.payload\"", "field = \"plant..payload\""),
        None,
        &["axes[0].field", "is not a scenario field path"],
    );
}

#[test]
fn campaign_axis_value_refused() {
    campaign_row(
        "campaign_axis_value_refused",
        &campaign_with("values = [1.0, 6.0]", "values = [1.0, 60.0]"),
        None,
        &["axes[0].field", "plant.payload = 60", "max_mass"],
    );
}

#[test]
fn campaign_axis_value_wrong_type() {
    campaign_row(
        "campaign_axis_value_wrong_type",
        &campaign_with("values = [1.0, 6.0]", "values = [1.0, \"heavy\"]"),
        None,
        &["axes[0].field", "plant.payload = heavy", "invalid type"],
    );
}

#[test]
fn campaign_axis_two_kinds() {
    campaign_row(
        "campaign_axis_two_kinds",
        &campaign_with(
            "values = [1.0, 6.0]",
            "values = [1.0, 6.0]\nuniform = { min = 1.0, max = 2.0 }",
        ),
        None,
        &["axes[0]: needs exactly one of", "got values, uniform"],
    );
}

#[test]
fn campaign_axis_no_kind() {
    campaign_row(
        "campaign_axis_no_kind",
        &campaign_with("values = [1.0, 6.0]\n", ""),
        None,
        &["axes[0]: needs exactly one of", "got none"],
    );
}

#[test]
fn campaign_axis_duplicate_value() {
    campaign_row(
        "campaign_axis_duplicate_value",
        &campaign_with("values = [1.0, 6.0]", "values = [1.0, 1.0]"),
        None,
        &["axes[0].values: has a value twice"],
    );
}

#[test]
fn campaign_logspace_not_positive() {
    campaign_row(
        "campaign_logspace_not_positive",
        &campaign_with(
            "values = [1.0, 6.0]",
            "logspace = { from = 0.0, to = 6.0, count = 3 }",
        ),
        None,
        &["axes[0].logspace: spans positive values", "not exponents"],
    );
}

#[test]
fn campaign_linspace_one_value() {
    campaign_row(
        "campaign_linspace_one_value",
        &campaign_with(
            "values = [1.0, 6.0]",
            "linspace = { from = 1.0, to = 6.0, count = 1 }",
        ),
        None,
        &["axes[0].linspace.count: must be a whole number of values from 2 to 100000, got 1"],
    );
}

#[test]
fn campaign_random_bounds_reversed() {
    campaign_row(
        "campaign_random_bounds_reversed",
        &campaign_with("values = [1.0, 6.0]", "uniform = { min = 6.0, max = 1.0 }")
            .replace("seed = 1", "seed = 1\nsamples = 4"),
        None,
        &["axes[0].uniform.max: must be above min = 6, got 1"],
    );
}

#[test]
fn campaign_normal_mean_outside_bounds() {
    campaign_row(
        "campaign_normal_mean_outside_bounds",
        &campaign_with(
            "values = [1.0, 6.0]",
            "normal = { mean = 8.0, std = 1.0, min = 1.0, max = 6.0 }",
        )
        .replace("seed = 1", "seed = 1\nsamples = 4"),
        None,
        &["axes[0].normal.mean: must lie within [min, max] = [1, 6], got 8"],
    );
}

#[test]
fn campaign_samples_without_random_axes() {
    campaign_row(
        "campaign_samples_without_random_axes",
        &campaign_with("seed = 1", "seed = 1\nsamples = 10"),
        None,
        &["samples: counts the draws of random axes, and this campaign has none"],
    );
}

#[test]
fn campaign_random_axis_without_samples() {
    campaign_row(
        "campaign_random_axis_without_samples",
        &campaign_with("values = [1.0, 6.0]", "uniform = { min = 1.0, max = 6.0 }"),
        None,
        &["samples: is needed: the campaign has random axes"],
    );
}

#[test]
fn campaign_too_many_runs() {
    campaign_row(
        "campaign_too_many_runs",
        &(campaign_with("values = [1.0, 6.0]", "linspace = { from = 1.0, to = 6.0, count = 5000 }")
            + "\n[[axes]]\nfield = \"plant.damping\"\nlinspace = { from = 0.0, to = 0.1, count = 5000 }\n"),
        None,
        &["axes: give more than 10000000 runs (25000000 grid points"],
    );
}

#[test]
fn campaign_duplicate_axis_field() {
    campaign_row(
        "campaign_duplicate_axis_field",
        &(CAMPAIGN.to_string() + "\n[[axes]]\nfield = \"plant.payload\"\nvalues = [2.0]\n"),
        None,
        &["axes[1].field: plant.payload is the field of an earlier axis too"],
    );
}

#[test]
fn campaign_unknown_plot_metric() {
    campaign_row(
        "campaign_unknown_plot_metric",
        &campaign_with("seed = 1", "seed = 1\nplots = [\"settling\"]"),
        None,
        &["plots[0]: unknown metric \"settling\"; allowed: track_settle_s"],
    );
}

#[test]
fn campaign_set_missing_element() {
    campaign_row(
        "campaign_set_missing_element",
        &campaign_with("seed = 1", "seed = 1\n\n[set]\n\"controller.kv[5]\" = 1.0"),
        None,
        &["set: controller.kv[5]", "has 2 elements, no index 5"],
    );
}

/// The base campaign and its scenario in `d`.
fn good_campaign(d: &Path) {
    std::fs::write(d.join("campaign.toml"), CAMPAIGN).expect("write campaign");
    std::fs::write(d.join("scenario.toml"), paper_with("", "")).expect("write scenario");
}

#[test]
fn cli_sweep_shard_out_of_range() {
    cli_row(
        "cli_sweep_shard_out_of_range",
        &good_campaign,
        &["sweep", "campaign.toml", "--out", "out", "--shard", "3/3"],
        2,
        &[
            "--shard",
            "the shard index counts from 0 and must be below the shard count",
        ],
    );
}

#[test]
fn cli_sweep_shard_malformed() {
    cli_row(
        "cli_sweep_shard_malformed",
        &good_campaign,
        &["sweep", "campaign.toml", "--out", "out", "--shard", "half"],
        2,
        &["--shard", "is not I/N", "usage: flexarm sweep"],
    );
}

#[test]
fn cli_sweep_jobs_zero() {
    cli_row(
        "cli_sweep_jobs_zero",
        &good_campaign,
        &["sweep", "campaign.toml", "--out", "out", "--jobs", "0"],
        2,
        &["--jobs", "0 is not in 1..=65535"],
    );
}

#[test]
fn cli_sweep_without_out() {
    cli_row(
        "cli_sweep_without_out",
        &good_campaign,
        &["sweep", "campaign.toml"],
        2,
        &["--out <OUT>", "usage: flexarm sweep"],
    );
}

#[test]
fn cli_sweep_out_of_another_campaign() {
    cli_row(
        "cli_sweep_out_of_another_campaign",
        &|d| {
            good_campaign(d);
            std::fs::create_dir_all(d.join("out")).expect("mkdir");
            std::fs::write(
                d.join("out/campaign.json"),
                r#"{"campaign":"other.toml","description":"","hash":"0123456789abcdef","flexarm":"0.1.0","seed":1,"samples":1,"runs":2,"variants":["x"],"axes":[],"plots":[],"duration":1.0,"shard":{"index":0,"count":1},"shard_runs":2}"#,
            )
            .expect("write");
        },
        &["sweep", "campaign.toml", "--out", "out"],
        2,
        &[
            "--out out: holds shard 0/1 of campaign other.toml (hash 0123456789abcdef)",
            "give another --out",
        ],
    );
}

#[test]
fn cli_sweep_merge_not_a_sweep() {
    cli_row(
        "cli_sweep_merge_not_a_sweep",
        &|d| std::fs::create_dir_all(d.join("shard0")).expect("mkdir"),
        &["sweep", "merge", "shard0", "--out", "merged"],
        2,
        &[
            "shard0/campaign.json: cannot read",
            "a sweep directory has the campaign.json",
        ],
    );
}

/// Test names of `source` (functions right after `#[test]`).
fn tests_in(source: &str) -> Vec<String> {
    source
        .split("#[test]\nfn ")
        .skip(1)
        .filter_map(|s| s.split('(').next().map(str::to_string))
        .collect()
}

/// The table in docs/bad-input.md and these tests stay one to one.
#[test]
fn every_test_has_its_row_in_the_table() {
    let doc = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/bad-input.md"),
    )
    .expect("docs/bad-input.md");
    for name in tests_in(include_str!("bad_input.rs")) {
        if name == "every_test_has_its_row_in_the_table" {
            continue;
        }
        let row = format!("`runtime/cli/tests/bad_input.rs`: `{name}` |");
        assert!(
            doc.contains(&row),
            "docs/bad-input.md has no row for {name}"
        );
    }
}
