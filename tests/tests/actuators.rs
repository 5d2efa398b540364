//! Actuators and joint ranges of the true plant (`[plant] torque_limit`, `joint_range`):
//! the applied torque saturates at the limit and the time spent there is counted; a limit
//! the loop never reaches changes nothing; a joint that reaches its range fails the run.

use flexarm::scenario::Scenario;
use flexarm::sim::engine::{Failure, Outcome, SimError};
use flexarm_registry::run_scenario;
use flexarm_tests::workspace_root;

/// The improved W-ANN ΔM = 5 run with `extra` added to its `[plant]` table.
fn improved(extra: &str) -> Result<Outcome, SimError> {
    let path = workspace_root().join("scenarios/improved/w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("w-ann-dm5.toml");
    let text = text.replacen("[plant]\n", &format!("[plant]\n{extra}\n"), 1);
    let file = path.display().to_string();
    let sc = Scenario::from_str(&text, &file).unwrap_or_else(|e| panic!("{e}"));
    run_scenario(&sc, &mut |_, _| {})
}

#[test]
fn the_applied_torque_saturates_at_the_limit() {
    let limit = [20.0, 5.0];
    let o = improved("torque_limit = [20.0, 5.0]").unwrap_or_else(|e| panic!("{e}"));
    let s = &o.summary;
    for (j, l) in limit.iter().enumerate() {
        let column = format!("tau{}", j + 1);
        let peak = o
            .trajectory
            .column(&column)
            .expect("a torque column")
            .fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(peak <= *l, "{column}: {peak} above {l}");
        assert_eq!(s.max_abs_tau[j], *l, "the loop asks for more than {l}");
    }
    let saturated = s.saturated_s.as_ref().expect("recorded with a limit");
    assert!(
        saturated.iter().all(|&t| t > 0.0 && t <= s.duration),
        "{saturated:?}"
    );
}

#[test]
fn a_limit_never_reached_changes_nothing() {
    let free = improved("").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(free.summary.saturated_s, None);
    let above: Vec<String> = free
        .summary
        .max_abs_tau
        .iter()
        .map(|t| format!("{}", 2.0 * t))
        .collect();
    let limited = improved(&format!("torque_limit = [{}]", above.join(", ")))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(limited.trajectory.to_csv(), free.trajectory.to_csv());
    assert_eq!(limited.summary.saturated_s, Some(vec![0.0, 0.0]));
}

#[test]
fn a_joint_reaching_its_range_fails_the_run() {
    let text = r#"
model = "shen2023"
duration = 2.0
control_rate = 1000.0
output_rate = 100.0
[plant]
payload = 1.0
joint_range = [[-0.2, 0.2], [-3.0, 3.0]]
[integrator]
kind = "rk4"
[input]
kind = "constant"
torque = [2.0, 0.0]
"#;
    let sc = Scenario::from_str(text, "range.toml").expect("valid scenario");
    match run_scenario(&sc, &mut |_, _| {}) {
        Err(SimError::Failed {
            time,
            failure: Failure::JointRange {
                joint, angle, max, ..
            },
        }) => {
            assert_eq!(joint, 1);
            assert!(angle > max && max == 0.2, "{angle}");
            assert!(time > 0.0 && time < 2.0);
        }
        Err(e) => panic!("another failure: {e}"),
        Ok(_) => panic!("2 N·m for 2 s turns joint 1 past 0.2 rad"),
    }
}

/// The controller knows the limit: the estimator regresses on the clamped torque the plant
/// received, so with the torques held at their limits for part of the run the payload
/// estimate still converges to the true mass (6 kg).
#[test]
fn the_estimate_converges_with_saturated_torques() {
    let free = improved("").unwrap_or_else(|e| panic!("{e}"));
    let limits: Vec<String> = free
        .summary
        .max_abs_tau
        .iter()
        .map(|t| format!("{}", 0.6 * t))
        .collect();
    let o = improved(&format!("torque_limit = [{}]", limits.join(", ")))
        .unwrap_or_else(|e| panic!("{e}"));
    let saturated = o.summary.saturated_s.clone().expect("recorded");
    assert!(saturated.iter().any(|&t| t > 0.05), "{saturated:?}");
    let m_hat = o
        .trajectory
        .column("m_hat")
        .expect("the estimate's column")
        .last()
        .expect("rows");
    assert!((m_hat - 6.0).abs() < 0.02 * 6.0, "m̂ = {m_hat}");
}
