//! The paper's composite controller on the full plant: the shipped faithful scenarios run
//! 10 s stable at both payloads (bounded torques, momenta below 1e-6), deterministically;
//! every variant of the architecture runs; the controller's columns are in the trajectory.

use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm_registry::run_scenario;
use flexarm_tests::workspace_root;

fn scenario(rel: &str) -> Scenario {
    Scenario::from_file(&workspace_root().join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

fn run(sc: &Scenario) -> Outcome {
    run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{}: {e}", sc.file))
}

/// Largest |dτ/dt| over the second half, in N·m/s, from rows at the control rate.
fn torque_rate(o: &Outcome, rate: f64) -> f64 {
    let column = |name| -> Vec<f64> { o.trajectory.column(name).expect("torque column").collect() };
    let (tau1, tau2) = (column("tau1"), column("tau2"));
    let half = tau1.len() / 2;
    (half + 1..tau1.len()).fold(0.0, |m, i| {
        m.max(
            (tau1[i] - tau1[i - 1])
                .abs()
                .max((tau2[i] - tau2[i - 1]).abs())
                * rate,
        )
    })
}

#[test]
fn paper_scenarios_are_stable_for_10_s_at_both_payloads() {
    for name in ["w-ann-dm5", "w-ann-dm0.5"] {
        let mut sc = scenario(&format!("scenarios/paper/{name}.toml"));
        sc.run.output_every = 1;
        let o = run(&sc);
        let s = &o.summary;
        assert!(
            s.max_abs_momentum().expect("free-floating") < 1e-6,
            "{name}: {s:?}"
        );
        assert!(
            s.max_abs_tau.iter().all(|&t| t < 500.0),
            "{name}: torques {:?}",
            s.max_abs_tau
        );
        // A sampled loop that has gone unstable chatters at 1e4–1e6 N·m/s (2.25 kHz, W-ANN, ΔM = 5);
        // a stable one moves its torque at tens of N·m/s once the start-up is over.
        let rate = torque_rate(&o, sc.run.control_rate);
        assert!(
            rate < 1000.0,
            "{name}: torque changes at {rate} N·m/s in the second half"
        );
    }
}

#[test]
fn the_loop_is_unstable_below_the_chosen_rate() {
    let mut sc = scenario("scenarios/paper/w-ann-dm5.toml");
    sc.run.control_rate = 2000.0;
    sc.run.samples = 20_000;
    sc.run.output_every = 1;
    let o = run(&sc);
    let rate = torque_rate(&o, sc.run.control_rate);
    assert!(
        rate > 1e4,
        "at 2 kHz the paper's law should chatter, torque rate {rate}"
    );
}

#[test]
fn closed_loop_runs_are_deterministic() {
    let mut sc = scenario("scenarios/paper/w-ann-dm0.5.toml");
    sc.run.samples = 2500;
    sc.run.duration = 1.0;
    let (a, b) = (run(&sc), run(&sc));
    assert_eq!(a.trajectory.to_csv(), b.trajectory.to_csv());
}

#[test]
fn trajectory_has_the_controller_columns() {
    let mut sc = scenario("scenarios/paper/w-ann-dm5.toml");
    sc.run.samples = 250;
    sc.run.duration = 0.1;
    let o = run(&sc);
    let csv = o.trajectory.to_csv();
    let header = csv.lines().next().expect("header");
    assert!(header.ends_with(
        ",l0,payload,theta1_d,theta2_d,theta1_r,theta2_r,e1,e2,s1,s2,m_hat,f_hat1,f_hat2,f1,f2,tau_slow1,tau_slow2,tau_fast1,tau_fast2,w1,w2,q11_residual,q12_residual,q21_residual,q22_residual,ep"
    ));
    let first: Vec<f64> = csv
        .lines()
        .nth(1)
        .expect("row")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    let col = |name: &str| header.split(',').position(|h| h == name).expect("column");
    assert_eq!(first[col("theta1_d")], 1.0);
    assert_eq!(first[col("e1")], -1.0);
    assert_eq!(first[col("m_hat")], 1.0);
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().expect("number"))
            .collect();
        assert!(v.iter().all(|x| x.is_finite()));
        let total = v[col("tau1")];
        assert!(
            (total - v[col("tau_slow1")] - v[col("tau_fast1")]).abs() < 1e-9 * total.abs().max(1.0)
        );
    }
}

/// Every variant the scenario language offers runs for 1 s on the paper model.
#[test]
fn variants_run() {
    let base = std::fs::read_to_string(workspace_root().join("scenarios/paper/w-ann-dm5.toml"))
        .expect("read");
    let base = base.replace("duration = 10.0", "duration = 1.0");
    let ct = {
        let head = base.split("[controller]").next().expect("head").to_string();
        head + "[controller]\nkind = \"computed-torque\"\nnominal_payload = 1.0\nlambda = [5.0, 5.0]\nkv = [10.0, 10.0]\nrates = \"measured\"\n"
    };
    let variants = [
        ("ann", base.replace("kind = \"wrlsm\"", "kind = \"frozen\"")),
        (
            "momentum",
            base.replace("kind = \"wrlsm\"", "kind = \"momentum\""),
        ),
        (
            "lqr-off",
            base.replace(
                "[controller.lqr]\nenabled = true",
                "[controller.lqr]\nenabled = false",
            ),
        ),
        (
            "network-off",
            base.replace(
                "[controller.network]\nenabled = true",
                "[controller.network]\nenabled = false",
            ),
        ),
        (
            "boundary-layer",
            base.replace("boundary_layer = 0.0", "boundary_layer = 0.05"),
        ),
        (
            "manifold-zero",
            base.replace("manifold = \"eq8\"", "manifold = \"zero\""),
        ),
        (
            "td-rates",
            base.replace("rates = \"measured\"", "rates = \"td\""),
        ),
        ("computed-torque", ct),
    ];
    for (name, text) in variants {
        assert_ne!(
            text, base,
            "{name}: the replacement must change the scenario"
        );
        let sc =
            Scenario::from_str(&text, &format!("{name}.toml")).unwrap_or_else(|e| panic!("{e}"));
        let o = run(&sc);
        let tr = &o.trajectory;
        let last = tr.row(tr.rows() - 1);
        let at = |n: &str| last[tr.columns().iter().position(|h| h == n).expect("column")];
        if matches!(name, "ann" | "computed-torque") {
            assert_eq!(at("m_hat"), 1.0, "{name}");
        }
        if matches!(name, "lqr-off" | "computed-torque") {
            assert_eq!((at("tau_fast1"), at("tau_fast2")), (0.0, 0.0), "{name}");
        }
        if matches!(name, "network-off" | "computed-torque") {
            assert_eq!((at("f_hat1"), at("f_hat2")), (0.0, 0.0), "{name}");
        }
        assert!(last.iter().all(|v| v.is_finite()), "{name}");
    }
}

#[test]
fn summary_counts_the_estimators_updates() {
    let mut sc = scenario("scenarios/paper/w-ann-dm5.toml");
    sc.run.samples = 1000;
    sc.run.duration = 0.4;
    let c = run(&sc).summary.controller_counters;
    let get = |k: &str| *c.get(k).unwrap_or_else(|| panic!("{k} in {c:?}"));
    assert_eq!(
        get("estimator_updates")
            + get("estimator_skipped_low_excitation")
            + get("estimator_skipped_non_finite"),
        1001,
        "one estimator sample per control sample: {c:?}"
    );
    assert_eq!(get("estimator_skipped_non_finite"), 0);
    let mut frozen = scenario("scenarios/paper/ann-dm5.toml");
    frozen.run.samples = 25;
    frozen.run.duration = 0.01;
    assert!(run(&frozen).summary.controller_counters.is_empty());
}
