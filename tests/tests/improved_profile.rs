//! The improved profile (scenarios/improved/) against the reproduction issue's acceptance: the
//! payload within 2 % in under 0.5 s at ΔM = 5; W-ANN and ANN settled (0.01 rad) within 2 s at
//! ΔM = 0.5; at ΔM = 5 W-ANN no later than ANN, and within 3 s. The vibration claims it misses
//! are reported by `flexarm reproduce`.

use flexarm::catalog::AnyModel;
use flexarm::scenario::Scenario;
use flexarm_cli::metrics::{metrics, RunMetrics};
use flexarm_registry::{run_scenario, Shen2023};
use flexarm_tests::workspace_root;

fn run(name: &str, duration: Option<f64>) -> RunMetrics {
    let path = workspace_root().join(format!("scenarios/improved/{name}.toml"));
    let mut sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    if let Some(d) = duration {
        sc.run.shorten((d * sc.run.control_rate).round() as usize);
    }
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
    metrics(&o.trajectory, sc.run.payload, 0.0).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The four W-ANN and ANN runs at full length, two at a time.
fn tracking_runs() -> [RunMetrics; 4] {
    let names = ["w-ann-dm0.5", "ann-dm0.5", "w-ann-dm5", "ann-dm5"];
    std::thread::scope(|s| {
        let first: Vec<_> = names[..2]
            .iter()
            .map(|n| s.spawn(move || run(n, None)))
            .collect();
        let mut out: Vec<RunMetrics> = first.into_iter().map(|h| h.join().expect("run")).collect();
        let second: Vec<_> = names[2..]
            .iter()
            .map(|n| s.spawn(move || run(n, None)))
            .collect();
        out.extend(second.into_iter().map(|h| h.join().expect("run")));
        out.try_into().expect("four runs")
    })
}

/// The later joint's settling time (infinite if a joint never settles).
fn settled(m: &RunMetrics) -> f64 {
    m.track_settle_s
        .iter()
        .map(|t| t.unwrap_or(f64::INFINITY))
        .fold(0.0, f64::max)
}

#[test]
fn payload_estimate_settles_within_half_a_second_at_dm5() {
    let m = run("w-ann-dm5", Some(1.0));
    let t = m.mass_settle_s.expect("the estimate settles");
    assert!(t < 0.5, "settles at {t} s");
    assert!(m.mass_overshoot < 0.05, "overshoot {}", m.mass_overshoot);
}

#[test]
fn tracking_settles_as_the_acceptance_asks() {
    let [w_small, a_small, w_large, a_large] = tracking_runs();
    // ΔM = 0.5: both W-ANN and ANN within 0.01 rad from before 2 s to the end.
    assert!(
        settled(&w_small) < 2.0,
        "W-ANN ΔM = 0.5: {:?}",
        w_small.track_settle_s
    );
    assert!(
        settled(&a_small) < 2.0,
        "ANN ΔM = 0.5: {:?}",
        a_small.track_settle_s
    );
    // ΔM = 5: W-ANN no later than ANN, and within 3 s.
    assert!(
        settled(&w_large) <= settled(&a_large),
        "{:?} vs {:?}",
        w_large.track_settle_s,
        a_large.track_settle_s
    );
    assert!(
        settled(&w_large) < 3.0,
        "W-ANN ΔM = 5: {:?}",
        w_large.track_settle_s
    );
}

/// The improved w-ann-dm5 file with `from` replaced by `to`, as a run configuration.
fn settings_with(from: &str, to: &str) -> Result<(), String> {
    let path = workspace_root().join("scenarios/improved/w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("scenario");
    assert!(text.contains(from), "{from}");
    let sc =
        Scenario::from_str(&text.replace(from, to), "edited.toml").map_err(|e| e.to_string())?;
    sc.run_config(&Shen2023.shape(), Shen2023.coordinates(), &Shen2023)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn startup_and_lqr_are_validated() {
    assert_eq!(
        settings_with("kind = \"blend\"", "kind = \"blend\""),
        Ok(())
    );
    let shaped =
        settings_with("kind = \"blend\"", "kind = \"shaped\"").expect_err("no shaped start-up");
    assert!(
        shaped.contains("controller.startup") && shaped.contains("unknown variant"),
        "{shaped}"
    );
    let short = settings_with("duration = 1.5", "duration = 0.0").expect_err("zero duration");
    assert!(short.contains("controller.startup.duration"), "{short}");
    let q = settings_with("10.0, 10.0, 10.0]", "10.0]").expect_err("short Q");
    assert!(
        q.contains("controller.lqr.q") && q.contains("needs 8"),
        "{q}"
    );
    let kind = settings_with(
        "manifold = \"eq8\"",
        "manifold = \"eq8\"\nkind = \"reference\"",
    )
    .expect_err("no LQR kinds");
    assert!(kind.contains("controller.lqr.kind"), "{kind}");
}
