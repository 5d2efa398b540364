//! What the improved profile (scenarios/improved/) achieves, held as regressions: the payload
//! within 2 % in under 0.5 s at ΔM = 5, and the LQR halving (at least) link 2's first-mode
//! vibration at ΔM = 5. The 2-s settling claims it misses are reported by `flexarm reproduce`.

use flexarm::closed_loop::run_closed;
use flexarm::models::Shen2023;
use flexarm::reproduce::{metrics, RunMetrics};
use flexarm::scenario::Scenario;
use flexarm_tests::workspace_root;

fn run(name: &str, duration: Option<f64>) -> RunMetrics {
    let path = workspace_root().join(format!("scenarios/improved/{name}.toml"));
    let mut sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    if let Some(d) = duration {
        sc.samples = (d * sc.control_rate).round() as usize;
        sc.duration = sc.samples as f64 / sc.control_rate;
    }
    let o = run_closed::<Shen2023, 9, 6, 2, 4, 8, 12>(&sc, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    metrics(&o.csv, sc.payload, 0.0).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn payload_estimate_settles_within_half_a_second_at_dm5() {
    let m = run("w-ann-dm5", Some(1.0));
    let t = m.mass_settle_s.expect("the estimate settles");
    assert!(t < 0.5, "settles at {t} s");
    assert!(m.mass_overshoot < 0.05, "overshoot {}", m.mass_overshoot);
}

#[test]
fn lqr_at_least_halves_link_2_first_mode_vibration_at_dm5() {
    let (on, off) = std::thread::scope(|s| {
        let on = s.spawn(|| run("w-ann-dm5", None));
        let off = s.spawn(|| run("lqr-off-dm5", None));
        (on.join().expect("run"), off.join().expect("run"))
    });
    let (on, off) = (on.rms_mode1_after_2s[1], off.rms_mode1_after_2s[1]);
    assert!(off >= 2.0 * on, "LQR off {off} m, on {on} m");
}

/// The improved w-ann-dm5 file with `from` replaced by `to`, as a scenario's controller settings.
fn settings_with(from: &str, to: &str) -> Result<(), String> {
    let path = workspace_root().join("scenarios/improved/w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("scenario");
    assert!(text.contains(from), "{from}");
    let sc =
        Scenario::from_str(&text.replace(from, to), "edited.toml").map_err(|e| e.to_string())?;
    sc.controller_settings::<2>(4)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn startup_and_lqr_kind_are_validated() {
    assert_eq!(
        settings_with("kind = \"blend\"", "kind = \"blend\""),
        Ok(())
    );
    let shaped = settings_with(
        "kind = \"blend\"\nduration = 1.5",
        "kind = \"shaped\"\nduration = 1.5\nmodes = 5",
    )
    .expect_err("5 modes of 4");
    assert!(
        shaped.contains("controller.startup.modes") && shaped.contains("from 1 to 4"),
        "{shaped}"
    );
    let short = settings_with("duration = 1.5", "duration = 0.0").expect_err("zero duration");
    assert!(short.contains("controller.startup.duration"), "{short}");
    let q = settings_with("1000.0, 1000.0, 1.0, 1.0]", "1000.0]").expect_err("short Q");
    assert!(
        q.contains("controller.lqr.q") && q.contains("needs 12"),
        "{q}"
    );
    let kind = settings_with("kind = \"reference\"", "kind = \"modal\"").expect_err("bad kind");
    assert!(
        kind.contains("controller.lqr.kind") || kind.contains("unknown variant"),
        "{kind}"
    );
}
