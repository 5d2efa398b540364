//! The closed-loop examples on arms other than the paper's (scenarios/examples/), and the
//! controller's all-rigid (`rigid2`) and fixed-base (`fixed2`) paths.
//!
//! "Tracks" is judged with `flexarm_cli::metrics` on the typed trajectory: every joint within
//! 0.01 rad of the path from a time to the end of the run (`track_settle_s`; the examples start
//! on the path at rest and never leave the band, so that time is 0), the largest |e| over the
//! whole run and over its last 2 s, and the payload estimate within 2 % of the true payload
//! from a time to the end (`mass_settle_s`). Free-floating runs also keep |px|, |py|, |l0|
//! below 1e-6 (the plant conserves momentum; more is integration error). Thresholds sit a
//! little above the figures measured when they were set, given beside each.

use flexarm::catalog::AnyModel;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm_cli::metrics::{metrics, RunMetrics};
use flexarm_registry::{run_scenario, Fixed2, Rigid2};
use flexarm_tests::workspace_root;

/// What a test needs of one run.
struct Run {
    metrics: RunMetrics,
    outcome: Outcome,
}

impl Run {
    /// Per joint, the largest |e| over the whole run (rad).
    fn max_abs_error(&self) -> Vec<f64> {
        let tr = &self.outcome.trajectory;
        (1..=self.metrics.track_settle_s.len())
            .map(|j| {
                tr.column(&format!("e{j}"))
                    .expect("a closed-loop column")
                    .fold(0.0, |m, e| f64::max(m, e.abs()))
            })
            .collect()
    }
}

fn run(sc: &Scenario) -> Run {
    let outcome = run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let metrics =
        metrics(&outcome.trajectory, sc.run.payload, 0.0).unwrap_or_else(|e| panic!("{e}"));
    Run { metrics, outcome }
}

fn example(name: &str) -> Run {
    let path = workspace_root().join(format!("scenarios/examples/{name}.toml"));
    run(&Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}")))
}

/// Each value of `got` below the same entry of `limit`.
fn below(what: &str, got: &[f64], limit: &[f64]) {
    assert_eq!(got.len(), limit.len(), "{what}: {got:?}");
    for (i, (g, l)) in got.iter().zip(limit).enumerate() {
        assert!(g < l, "{what}[{i}] = {g:e}, limit {l:e} (all: {got:?})");
    }
}

/// Every joint inside the 0.01 rad band for the whole run.
fn never_leaves_the_band(m: &RunMetrics) {
    assert!(
        m.track_settle_s.iter().all(|t| *t == Some(0.0)),
        "{:?}",
        m.track_settle_s
    );
}

/// The payload estimate within 2 % before `by` s, overshooting by less than `overshoot`
/// (relative).
fn finds_the_payload(m: &RunMetrics, by: f64, overshoot: f64) {
    let t = m.mass_settle_s.expect("the estimate settles");
    assert!(t < by, "m̂ within 2 % from {t} s");
    assert!(
        m.mass_overshoot < overshoot,
        "overshoot {}",
        m.mass_overshoot
    );
}

fn momentum_below_1e_6(o: &Outcome) {
    let p = o.summary.max_abs_momentum().expect("free-floating");
    assert!(p < 1e-6, "max |px|, |py|, |l0| = {p:e}");
}

/// Every link's peak deflection within the small-deflection model's validity (docs/model.md
/// §10): an example's figures mean nothing past it.
fn inside_the_model_validity(o: &Outcome) {
    let v = o.summary.vibration.as_ref().expect("closed-loop figures");
    assert!(v.valid, "peak |w|/l {:?}", v.peak_deflection_ratio);
}

/// chain3-w-ann: every joint within 0.01 rad of the path for the whole 18 s (max |e| 1.1e-4,
/// 8.5e-5, 3.0e-4 rad; over the last 2 s 2.3e-6, 1.8e-6, 4.9e-6 rad); m̂ within 2 % of 2 kg
/// from 0.31 s, no overshoot; momenta 5.6e-10; torques 0.77, 0.63, 0.29 N·m RMS (2.1, 1.9,
/// 0.85 N·m at most); first-mode RMS after 2 s 5.2e-3, 4.7e-5, 1.5e-3 m; link 1's peak
/// deflection 2.0 % of its length. (The earlier 1.5 s segments, set for the motor on link 1's
/// undeflected frame, bend it by 15 % on the tip mount: see the file's `[path]`.)
#[test]
fn chain3_example_tracks_its_path_and_finds_its_payload() {
    let r = example("chain3-w-ann");
    let m = &r.metrics;
    never_leaves_the_band(m);
    below("max |e|", &r.max_abs_error(), &[2.5e-4, 2e-4, 5e-4]);
    below(
        "max |e| last 2 s",
        &m.max_abs_error_last_2s,
        &[7e-6, 5e-6, 1e-5],
    );
    finds_the_payload(m, 0.45, 0.01);
    momentum_below_1e_6(&r.outcome);
    inside_the_model_validity(&r.outcome);
    below("RMS τ", &m.rms_tau, &[1.1, 0.9, 0.45]);
    below("max |τ|", &r.outcome.summary.max_abs_tau, &[3.0, 2.6, 1.2]);
    below(
        "first-mode RMS",
        &m.rms_mode1_after_2s,
        &[7.5e-3, 1e-4, 2.5e-3],
    );
}

/// chain4-w-ann: every joint within 0.01 rad of the path for the whole 18 s (max |e| 3.2e-6,
/// 3.0e-5, 3.3e-5, 1.9e-4 rad; over the last 2 s 1.9e-7, 1.8e-6, 1.6e-6, 1.8e-6 rad); m̂
/// within 2 % of 1.2 kg from 0.64 s, no overshoot; momenta 5.0e-11; torques 0.90, 0.89, 0.51,
/// 0.18 N·m RMS (2.0, 1.7, 1.2, 0.39 N·m at most); first-mode RMS after 2 s (links 2–4; link
/// 1 is rigid) 6.2e-3, 2.4e-5, 9.2e-4 m; link 2's peak deflection 1.9 % of its length (18 %
/// along the earlier 1.5 s segments: see the file's `[path]`).
#[test]
fn chain4_example_tracks_its_path_and_finds_its_payload() {
    let r = example("chain4-w-ann");
    let m = &r.metrics;
    never_leaves_the_band(m);
    below("max |e|", &r.max_abs_error(), &[1e-5, 7e-5, 7e-5, 3e-4]);
    below(
        "max |e| last 2 s",
        &m.max_abs_error_last_2s,
        &[1e-6, 5e-6, 5e-6, 5e-6],
    );
    finds_the_payload(m, 0.9, 0.01);
    momentum_below_1e_6(&r.outcome);
    inside_the_model_validity(&r.outcome);
    below("RMS τ", &m.rms_tau, &[1.2, 1.2, 0.7, 0.27]);
    below(
        "max |τ|",
        &r.outcome.summary.max_abs_tau,
        &[2.6, 2.3, 1.6, 0.6],
    );
    below(
        "first-mode RMS",
        &m.rms_mode1_after_2s,
        &[8.5e-3, 8e-5, 1.3e-3],
    );
}

/// A closed loop on the all-rigid `rigid2` along three via-points, with the momentum
/// estimator (true 3 kg, nominal 1 kg) and the paper's network; `lqr` is the
/// `[controller.lqr]` table's `enabled` value.
fn rigid2(lqr: bool) -> String {
    format!(
        r#"
model = "rigid2"
duration = 8.0
control_rate = 1000.0
[plant]
payload = 3.0
[integrator]
kind = "rk4"
substeps = 2
[controller]
kind = "composite"
nominal_payload = 1.0
inverse_dynamics = "{{ID}}"
lambda = [20.0, 20.0]
kv = [200.0, 200.0]
boundary_layer = 0.2
rates = "measured"
[controller.estimator]
kind = "momentum"
[controller.network]
enabled = true
[controller.lqr]
enabled = {lqr}
[path]
kind = "points"
times = [0.0, 2.0, 4.0, 6.0]
positions = [[0.0, 0.0], [0.8, -0.6], [0.3, 0.7], [0.5, 0.2]]
"#
    )
}

/// The all-rigid path: with the LQR disabled the loop tracks with either inverse dynamics
/// (one model on rigid links, M̄rr = S; Kv an acceleration gain in the full law, a torque
/// gain in the slow one): within 0.01 rad throughout, max |e| 3.5e-7 rad (full) and 4.7e-6 rad
/// (slow), m̂ within 2 % from 0.30 s, momenta 1e-12.
#[test]
fn rigid2_tracks_with_the_lqr_disabled() {
    for (id, max_e) in [("full", 1e-6), ("slow", 2e-5)] {
        let text = rigid2(false).replace("{ID}", id);
        let sc = Scenario::from_str(&text, "rigid2.toml").unwrap_or_else(|e| panic!("{e}"));
        let r = run(&sc);
        never_leaves_the_band(&r.metrics);
        below(&format!("{id}: max |e|"), &r.max_abs_error(), &[max_e; 2]);
        finds_the_payload(&r.metrics, 0.4, 0.01);
        momentum_below_1e_6(&r.outcome);
        assert!(r.metrics.rms_mode1_after_2s.is_empty(), "no flexible link");
    }
}

/// Enabling the LQR on an all-rigid model is refused before the run, naming the field.
#[test]
fn rigid2_refuses_the_lqr() {
    let text = rigid2(true).replace("{ID}", "full");
    let sc = Scenario::from_str(&text, "rigid2.toml").expect("parses");
    let e = sc
        .run_config(&Rigid2.shape(), Rigid2.coordinates(), &Rigid2)
        .expect_err("no modes for the LQR");
    assert_eq!(e.field, "controller.lqr.enabled", "{e}");
    assert!(e.message.contains("rigid2"), "{e}");
    assert!(run_scenario(&sc, &mut |_, _| {}).is_err());
}

/// `fixed2` released from bent links and moving joints with no torque: T + V stays within
/// 1e-8 of its initial value (relative; measured 1.7e-10 with rtol 1e-10), and a fixed base
/// reports no momenta.
#[test]
fn fixed2_open_loop_conserves_energy() {
    let text = r#"
model = "fixed2"
duration = 5.0
control_rate = 100.0
[plant]
payload = 1.0
[integrator]
kind = "dormand-prince"
rtol = 1e-10
atol = 1e-12
[initial]
zeta = [0.3, -0.4, 0.02, 0.01, -0.002]
zeta_dot = [0.2, -0.3, 0.0, 0.0, 0.0]
"#;
    let sc = Scenario::from_str(text, "fixed2-free.toml").unwrap_or_else(|e| panic!("{e}"));
    let s = run_scenario(&sc, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{e}"))
        .summary;
    assert!(s.energy_initial > 0.1, "{s:?}");
    let drift = s.max_abs_energy_change / s.energy_initial;
    assert!(drift < 1e-8, "relative energy change {drift:e}");
    assert_eq!(s.max_abs_momentum(), None);
}

/// A closed loop on the fixed-base `fixed2` along four via-points (true payload 1 kg), the
/// payload from `estimator` (the `[controller.estimator]` table's body); the paper's network.
///
/// Via-points every 4 s: 1.5 periods of the first held-joint mode, 2.4 rad/s at 1 kg with
/// joint 2 on link 1's deflected tip (3.9 rad/s on the undeflected mount, where 2.5 s did the
/// same). The earlier 2.5 s segments bend link 1 by 10.6 % of its length on the tip mount,
/// past the model's validity (first-mode RMS 3.2e-2 m), 4 s by 2.9 %.
///
/// The WRLSM regresses on accelerations from the tracking differentiators, whose lag is about
/// 4·h0·ω on a mode of ω (two stages, docs/model.md §4.2); link 2's held-joint mode is at
/// 86–94 rad/s. Within 2 % of the payload from (h0 of both stages): 1 ms 0.13 s, 2 ms 1.3 s,
/// 5 ms 1.9 s; with the paper's TD (h0 = 0.03–0.04 s) m̂ ranges over 0–2.1 kg after 0.5 s and
/// never settles (a forgetting factor of 0.999 does not help: 0–2.2 kg), and with the paper's
/// TD rates in the law too the run diverges at 1.8 s. Hence h0 = the control period, r = 1e5.
fn fixed2(nominal: f64, estimator: &str) -> String {
    format!(
        r#"
model = "fixed2"
duration = 13.5
control_rate = 1000.0
[plant]
payload = 1.0
[integrator]
kind = "rk4"
substeps = 5
[controller]
kind = "composite"
nominal_payload = {nominal}
inverse_dynamics = "full"
lambda = [20.0, 20.0]
kv = [400.0, 800.0]
boundary_layer = 0.2
rates = "measured"
[controller.td]
stage1_r = [1e5, 1e5]
stage1_h0 = [0.001, 0.001]
stage2_r = [1e5, 1e5]
stage2_h0 = [0.001, 0.001]
[controller.estimator]
{estimator}
[controller.network]
enabled = true
[path]
kind = "points"
times = [0.0, 4.0, 8.0, 12.0]
positions = [[0.0, 0.0], [0.4, -0.3], [0.7, 0.3], [0.3, 0.1]]
"#
    )
}

/// The fixed-base path tracks with the WRLSM on fast-TD accelerations (nominal 0.3 kg) and
/// with the estimate frozen at the true mass: within 0.01 rad throughout (max |e| 4.2e-6,
/// 1.6e-5 rad either way), the WRLSM's m̂ within 2 % from 0.13 s (0.6 % overshoot); links'
/// first-mode RMS after 2 s 7.4e-3, 1.9e-3 m; link 1's peak deflection 2.9 % of its length.
#[test]
fn fixed2_tracks_with_the_wrlsm_or_a_frozen_estimate() {
    for (label, nominal, estimator) in [
        ("wrlsm", 0.3, "kind = \"wrlsm\""),
        ("frozen", 1.0, "kind = \"frozen\""),
    ] {
        let text = fixed2(nominal, estimator);
        let sc = Scenario::from_str(&text, "fixed2.toml").unwrap_or_else(|e| panic!("{e}"));
        let r = run(&sc);
        never_leaves_the_band(&r.metrics);
        below(
            &format!("{label}: max |e|"),
            &r.max_abs_error(),
            &[1.5e-5, 5e-5],
        );
        finds_the_payload(&r.metrics, 0.25, 0.015);
        inside_the_model_validity(&r.outcome);
        below(
            &format!("{label}: first-mode RMS"),
            &r.metrics.rms_mode1_after_2s,
            &[1e-2, 3e-3],
        );
        assert_eq!(r.outcome.summary.max_abs_momentum(), None);
    }
}

/// The base-momentum regression is refused on a fixed base, naming the field.
#[test]
fn fixed2_refuses_the_momentum_estimator() {
    let text = fixed2(0.3, "kind = \"momentum\"");
    let sc = Scenario::from_str(&text, "fixed2.toml").expect("parses");
    let e = sc
        .run_config(&Fixed2.shape(), Fixed2.coordinates(), &Fixed2)
        .expect_err("no base momentum");
    assert_eq!(e.field, "controller.estimator.kind", "{e}");
    assert!(e.message.contains("fixed2"), "{e}");
}

/// `text` with the per-joint list `key = [...]` set to `value` on every one of `joints` joints.
fn with_gain(text: &str, key: &str, value: &str, joints: usize) -> String {
    text.lines()
        .map(|l| {
            if l.starts_with(&format!("{key} = [")) {
                format!("{key} = [{}]", vec![value; joints].join(", "))
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every variant of the controller the paper model runs also runs on the other arms, 1 s from
/// each example file: the estimator frozen or on the equations of motion, the LQR on (either
/// manifold), the network off, the paper's sgn(s), TD rates in the law, the slow model's law
/// and computed torque; each keeps a finite state, and the switched-off parts stay at zero.
/// The LQR runs with R = diag(1e7, 1e6, …): at the paper's R = diag(100, 10, …) it drives
/// chain3 to a singular mass matrix within 0.5 s, because its τ_f acts on joint 3's tiny
/// high-frequency inertia (7e-4 kg·m²) through a loop that holds the joints, pushing the modes
/// the way the design, made with the joints free, does not expect.
#[test]
fn every_variant_runs_on_the_other_arms() {
    for name in ["chain3-w-ann", "chain4-w-ann"] {
        let path = workspace_root().join(format!("scenarios/examples/{name}.toml"));
        let base = std::fs::read_to_string(&path)
            .expect("example")
            .replace("duration = 18.0", "duration = 1.0");
        let nominal: f64 = base
            .lines()
            .find_map(|l| l.strip_prefix("nominal_payload = "))
            .and_then(|v| v.split_whitespace().next())
            .and_then(|v| v.parse().ok())
            .expect("nominal_payload");
        let joints = base
            .lines()
            .find(|l| l.starts_with("lambda"))
            .map_or(0, |l| l.matches(',').count() + 1);
        let r: Vec<String> = (0..joints)
            .map(|j| if j == 0 { "1e7".into() } else { "1e6".into() })
            .collect();
        let lqr_on = base.replace(
            "[controller.lqr]\nenabled = false",
            &format!(
                "[controller.lqr]\nenabled = true\nr = [{}]\nupdate_period = 0.05",
                r.join(", ")
            ),
        );
        let ct = {
            let head = base.split("[controller]").next().expect("head").to_string();
            let tail = base.split("[path]").nth(1).expect("path");
            let gains = base
                .lines()
                .filter(|l| l.starts_with("lambda") || l.starts_with("kv"))
                .collect::<Vec<_>>()
                .join("\n");
            format!(
                "{head}[controller]\nkind = \"computed-torque\"\nnominal_payload = {nominal:?}\ninverse_dynamics = \"full\"\n{gains}\nrates = \"measured\"\n\n[path]{tail}"
            )
        };
        let variants = [
            ("frozen", base.replace("kind = \"momentum\"", "kind = \"frozen\"")),
            ("wrlsm", base.replace("kind = \"momentum\"", "kind = \"wrlsm\"")),
            ("lqr-eq8", lqr_on.clone()),
            (
                "lqr-zero",
                lqr_on.replace("update_period = 0.05", "update_period = 0.05\nmanifold = \"zero\""),
            ),
            (
                "network-off",
                base.replace(
                    "[controller.network]\nenabled = true",
                    "[controller.network]\nenabled = false",
                ),
            ),
            ("sgn", base.replace("boundary_layer = 0.2", "boundary_layer = 0.0")),
            // TD rates in the law need TDs faster than the paper's (h0 = 30–40 ms lags chain3's
            // light joint into chatter) and a velocity gain their lag allows: h0 = 2 ms with
            // Kv = 200 holds; Kv = 1600 on the light joint diverges.
            (
                "td-rates",
                with_gain(&base, "kv", "200.0", joints)
                    .replace(
                    "rates = \"measured\"",
                    &format!(
                        "rates = \"td\"\n\n[controller.td]\nstage1_r = [{r}]\nstage1_h0 = [{h}]\nstage2_r = [{r}]\nstage2_h0 = [{h}]",
                        r = vec!["1e5"; joints].join(", "),
                        h = vec!["0.002"; joints].join(", ")
                    ),
                ),
            ),
            // The slow model's law is a velocity gain Λ·M̄rr + Kv on the lightest joint's tiny
            // high-frequency inertia: at Λ = 20 it diverges within 2 ms at 2 kHz; Λ = 1, Kv = 0.5
            // holds.
            (
                "slow-law",
                with_gain(&with_gain(&base, "lambda", "1.0", joints), "kv", "0.5", joints)
                    .replace("inverse_dynamics = \"full\"", "inverse_dynamics = \"slow\""),
            ),
            ("computed-torque", ct),
        ];
        for (variant, text) in variants {
            assert_ne!(
                text, base,
                "{name} {variant}: the edit must change the file"
            );
            let sc = Scenario::from_str(&text, &format!("{name}-{variant}.toml"))
                .unwrap_or_else(|e| panic!("{name} {variant}: {e}"));
            let o = run_scenario(&sc, &mut |_, _| {})
                .unwrap_or_else(|e| panic!("{name} {variant}: {e}"));
            let tr = &o.trajectory;
            let last = tr.row(tr.rows() - 1);
            assert!(last.iter().all(|v| v.is_finite()), "{name} {variant}");
            let momentum = o.summary.max_abs_momentum().expect("free-floating");
            assert!(momentum < 1e-6, "{name} {variant}: momenta {momentum:e}");
            let column_max = |prefix: &str| -> f64 {
                tr.columns()
                    .iter()
                    .filter(|c| {
                        c.strip_prefix(prefix)
                            .is_some_and(|k| k.chars().all(|d| d.is_ascii_digit()) && !k.is_empty())
                    })
                    .flat_map(|c| tr.column(c).expect("column"))
                    .fold(0.0, |m, v| f64::max(m, v.abs()))
            };
            if matches!(variant, "network-off" | "computed-torque") {
                assert_eq!(column_max("f_hat"), 0.0, "{name} {variant}");
            }
            if !variant.starts_with("lqr") {
                assert_eq!(column_max("tau_fast"), 0.0, "{name} {variant}");
            } else {
                assert!(
                    column_max("tau_fast") > 0.0,
                    "{name} {variant}: the LQR acts"
                );
            }
            if matches!(variant, "frozen" | "computed-torque") {
                let m_hat: Vec<f64> = tr.column("m_hat").expect("m_hat").collect();
                assert!(m_hat.iter().all(|&m| m == nominal), "{name} {variant}");
            }
        }
    }
}

/// The one-joint arm (models/one_link.toml) closes the loop along a sinusoid: the per-joint
/// settings, the network's input (θ0, θ1) and the LQR on its two modes at one joint.
#[test]
fn one_joint_arm_tracks_a_sinusoid() {
    let text = r#"
model = "one_link"
duration = 4.0
control_rate = 2000.0

[plant]
payload = 1.0

[integrator]
kind = "rk4"
substeps = 2

[controller]
kind = "composite"
nominal_payload = 0.2
inverse_dynamics = "full"
lambda = [20.0]
kv = [400.0]
boundary_layer = 0.2
rates = "measured"

[controller.estimator]
kind = "momentum"

[controller.network]
enabled = true
centre_range = [-0.5, 0.5]
width_range = [0.3, 0.6]

[controller.lqr]
enabled = true
r = [1e6]

[path]
kind = "sinusoid"
amplitude = [0.3]
frequency = [0.25]
phase = [0.0]
"#;
    let r = run(&Scenario::from_str(text, "one_link.toml").unwrap_or_else(|e| panic!("{e}")));
    never_leaves_the_band(&r.metrics);
    finds_the_payload(&r.metrics, 0.5, 0.02);
    momentum_below_1e_6(&r.outcome);
    assert_eq!(r.metrics.track_settle_s.len(), 1);
    let tau_fast: f64 = r
        .outcome
        .trajectory
        .column("tau_fast1")
        .expect("tau_fast1")
        .fold(0.0, |m, v| f64::max(m, v.abs()));
    assert!(tau_fast > 0.0, "the LQR acts");
}

/// chain3-w-ann with a 2 kg target captured at 4 s and everything released at 8 s (the arm then
/// carries nothing), the estimator on momentum changes over 0.05 s with the CUSUM test. The
/// model is wrong by the event's mass until the window refills: with the motor on link 1's
/// undeflected frame and the earlier 1.5 s path, a 0.1 s window let the 4 kg over-estimate
/// after the release drive joint 3 (high-frequency inertia ~7e-4 kg·m²) unstable at 2 kHz
/// within that 0.1 s (torques of 7 kN·m); on this arm and path 0.1 s holds too, and 0.05 s
/// keeps the exposure short (measured either way: max |τ| 1.4 N·m). Momentum drift 3.0e-7: RK4's
/// error (÷16 per halved step: 1.9e-8 at six steps per sample), the events themselves keep the
/// momentum to 4e-15.
#[test]
fn chain3_captures_and_releases_with_its_own_setting() {
    use flexarm_cli::metrics::event_metrics;
    let path = workspace_root().join("scenarios/examples/chain3-w-ann.toml");
    let text = std::fs::read_to_string(&path).expect("chain3-w-ann.toml");
    let events = "[[events]]\nt = 4.0\nkind = \"capture\"\nmass = 2.0\nvelocity = [0.0, 0.1]\n\n\
                  [[events]]\nt = 8.0\nkind = \"release\"\n\n[controller]";
    let estimator = "kind = \"momentum-change\"\nwindow = 0.05\n\
                     detection = { drift = 0.1, threshold = 0.005 }";
    let (from, to) = (
        "[controller.estimator]\nkind = \"momentum\"",
        "[controller.estimator]\n",
    );
    assert!(text.contains(from), "chain3-w-ann's estimator");
    let edited =
        text.replacen("[controller]", events, 1)
            .replacen(from, &format!("{to}{estimator}"), 1);
    let sc = Scenario::from_str(&edited, "chain3-capture.toml").unwrap_or_else(|e| panic!("{e}"));
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let m = event_metrics(&o.trajectory, &o.summary).expect("metrics");
    assert_eq!(m.len(), 2);
    for e in &m {
        assert!(e.momentum_error.expect("free-floating") < 1e-9, "{e:?}");
        assert!(e.detect_delay_s.expect("detected") < 0.05, "{e:?}");
        assert!(e.reidentify_s.expect("re-identified") <= 0.5, "{e:?}");
        assert!(e.recover_s.expect("recovered") <= 2.0, "{e:?}");
    }
    // After the release the arm carries nothing and the estimate follows.
    assert_eq!(m[1].payload, 0.0);
    below("max |τ|", &o.summary.max_abs_tau, &[3.0; 3]);
    inside_the_model_validity(&o);
    assert!(o.summary.max_momentum_drift.expect("free-floating") < 1e-6);
}
