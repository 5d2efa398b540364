//! The capture profile (scenarios/capture/) against the varying-load issue's acceptance: W-ANN
//! with change detection re-identifies the payload within 0.5 s of the capture and of the
//! release and recovers tracking (0.01 rad) within 2 s; without the change test the same
//! estimator does not; the frozen estimate never follows; and the system's momentum is kept
//! across both events.

use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm_cli::metrics::{event_metrics, EventMetrics};
use flexarm_registry::run_scenario;
use flexarm_tests::workspace_root;

fn run(name: &str) -> (Outcome, Vec<EventMetrics>) {
    let path = workspace_root().join(format!("scenarios/capture/{name}.toml"));
    let sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
    let m = event_metrics(&o.trajectory, &o.summary).unwrap_or_else(|e| panic!("{name}: {e}"));
    (o, m)
}

/// The profile's four runs, two at a time.
fn runs() -> Vec<(&'static str, Outcome, Vec<EventMetrics>)> {
    let names = ["w-ann", "w-ann-no-detection", "ann", "computed-torque"];
    let mut out = Vec::new();
    for pair in names.chunks(2) {
        std::thread::scope(|s| {
            let handles: Vec<_> = pair.iter().map(|&n| (n, s.spawn(move || run(n)))).collect();
            for (n, h) in handles {
                let (o, m) = h.join().expect("run");
                out.push((n, o, m));
            }
        });
    }
    out
}

#[test]
fn the_capture_profile_meets_its_acceptance() {
    let all = runs();
    for (name, o, m) in &all {
        let s = &o.summary;
        assert_eq!(m.len(), 2, "{name}: a capture and a release");
        assert_eq!(
            (m[0].kind.as_str(), m[0].t, m[0].payload),
            ("capture", 3.0, 6.0)
        );
        assert_eq!(
            (m[1].kind.as_str(), m[1].t, m[1].payload),
            ("release", 7.0, 1.0)
        );
        for e in m {
            assert!(
                e.momentum_error.expect("free-floating") < 1e-9,
                "{name}: {e:?}"
            );
        }
        assert!(m[0].energy_loss > 0.0, "{name}: a capture dissipates");
        assert!(
            s.max_momentum_drift.expect("free-floating") < 1e-6,
            "{name}: arm + target + released mass keep the momentum: {s:?}"
        );
    }
    let get = |n: &str| &all.iter().find(|(name, ..)| *name == n).expect("run").2;
    let w = get("w-ann");
    for e in w {
        let detect = e
            .detect_delay_s
            .expect("the change test fires after each event");
        let reid = e.reidentify_s.expect("re-identified");
        let recover = e.recover_s.expect("recovered");
        assert!(detect < 0.05, "{e:?}");
        assert!(reid <= 0.5, "{e:?}");
        assert!(recover <= 2.0, "{e:?}");
    }
    let (_, o, _) = all.iter().find(|(n, ..)| *n == "w-ann").expect("w-ann");
    assert_eq!(
        o.summary.controller_counters["estimator_change_detections"],
        2
    );
    assert_eq!(o.summary.controller_marks["change_detections"].len(), 2);
    // Without the test the plain WRLSM averages over the whole run: not within 2 % of 6 kg
    // before the release.
    let plain = get("w-ann-no-detection");
    assert!(plain[0].reidentify_s.is_none(), "{:?}", plain[0]);
    assert!(plain.iter().all(|e| e.detect_delay_s.is_none()));
    // The frozen estimate stays at 1 kg: wrong while the target is held, right after.
    let ann = get("ann");
    assert!(ann[0].reidentify_s.is_none() && ann[1].reidentify_s == Some(0.0));
}

/// A set-payload (no momentum exchange) is found the same way: the estimator test input.
#[test]
fn a_set_payload_is_detected_and_reidentified() {
    let path = workspace_root().join("scenarios/capture/w-ann.toml");
    let text = std::fs::read_to_string(&path).expect("w-ann.toml");
    let start = text.find("[[events]]").expect("events");
    let end = text.find("[controller]").expect("controller");
    let edited = format!(
        "{}[[events]]\nt = 3.0\nkind = \"set-payload\"\nmass = 3.0\n\n{}",
        &text[..start],
        &text[end..]
    );
    let sc = Scenario::from_str(&edited, "set-payload.toml").unwrap_or_else(|e| panic!("{e}"));
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let m = event_metrics(&o.trajectory, &o.summary).expect("metrics");
    assert_eq!(m.len(), 1);
    assert_eq!(
        m[0].momentum_error, None,
        "a set-payload exchanges no momentum with anything"
    );
    assert!(m[0].detect_delay_s.expect("detected") < 0.05, "{:?}", m[0]);
    assert!(
        m[0].reidentify_s.expect("re-identified") <= 0.5,
        "{:?}",
        m[0]
    );
    assert!(o.summary.max_momentum_drift.expect("free-floating") < 1e-6);
}
