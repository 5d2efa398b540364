//! The simulated plant against physics: momentum and energy conservation, RK4's order of
//! convergence against the adaptive integrator, the shipped scenarios, and the guards.

use flexarm::dynamics::plant::{Disturbance, Plant, PlantWorkspace};
use flexarm::numerics::integrator::Method;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::{
    Control, Failure, Outcome, SimError, ENERGY_GAIN_TOLERANCE, MOMENTUM_DRIFT_TOLERANCE,
};
use flexarm_registry::run_scenario;
use flexarm_registry::{flexarm_model_shen2023 as paper, Shen2023};
use flexarm_tests::workspace_root;
use std::path::{Path, PathBuf};

const N: usize = paper::DOF;

fn scenario(rel: &str) -> Scenario {
    Scenario::from_file(&workspace_root().join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

fn simulate(sc: &Scenario) -> Outcome {
    run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn momentum_stays_zero_under_sinusoidal_torques() {
    let mut sc = scenario("scenarios/open-loop/sinusoid.toml");
    sc.run.method = Method::DormandPrince {
        rtol: 1e-10,
        atol: 1e-14,
    };
    let s = simulate(&sc).summary;
    assert!(s.max_abs_momentum().expect("free-floating") < 1e-9, "{s:?}");
    // The torques do move the arm (a few radians), so the check is not vacuous.
    assert!(s.final_zeta[3].abs() > 0.5 && s.energy_final > 1.0, "{s:?}");
}

#[test]
fn energy_is_conserved_in_free_vibration() {
    let sc = scenario("scenarios/open-loop/free-vibration.toml");
    assert!(
        sc.run.zero_momentum
            && matches!(
                sc.run.control,
                Control::OpenLoop(flexarm::sim::open_loop::Input::Zero)
            )
    );
    let s = simulate(&sc).summary;
    assert!(
        s.max_abs_energy_change < 1e-9 * s.energy_initial,
        "energy drift {:e}",
        s.max_abs_energy_change / s.energy_initial
    );
    assert!(s.max_abs_momentum().expect("free-floating") < 1e-9, "{s:?}");
}

fn final_state(sc: &Scenario) -> Vec<f64> {
    let o = simulate(sc);
    let tr = &o.trajectory;
    tr.row(tr.rows() - 1)
        .iter()
        .skip(1)
        .take(2 * N)
        .copied()
        .collect()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

/// RK4 against Dormand–Prince at rtol 1e-12 on the paper model over 10 s. At a 250 Hz
/// sample rate (the torque held over 4 ms) and RK4 steps of 0.5, 0.25 and 0.125 ms the error
/// falls about 16× per halving (measured 14.1 and 15.0; coarser steps are not yet
/// asymptotic on this plant); at the shipped 5 kHz rate RK4 then agrees with the adaptive
/// solution within what that order predicts, C·h⁴ with C from the finest run.
#[test]
fn rk4_converges_at_fourth_order_to_the_adaptive_solution() {
    let at_rate = |rate: f64, method: Method| {
        let mut sc = scenario("scenarios/open-loop/sinusoid.toml");
        sc.run.control_rate = rate;
        sc.run.samples = (sc.run.duration * rate).round() as usize;
        sc.run.output_every = sc.run.samples;
        sc.run.method = method;
        final_state(&sc)
    };
    let reference = at_rate(
        250.0,
        Method::DormandPrince {
            rtol: 1e-12,
            atol: 1e-15,
        },
    );
    let steps: [f64; 3] = [5e-4, 2.5e-4, 1.25e-4];
    let errors: Vec<f64> = [8usize, 16, 32]
        .iter()
        .map(|&substeps| distance(&at_rate(250.0, Method::Rk4 { substeps }), &reference))
        .collect();
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (12.0..20.0).contains(&ratio),
            "halving the step cut the error by {ratio} ({errors:?})"
        );
    }
    let c = errors[2] / steps[2].powi(4);
    let h: f64 = 1.0 / 5000.0;
    let predicted = c * h.powi(4);
    let adaptive = at_rate(
        5000.0,
        Method::DormandPrince {
            rtol: 1e-12,
            atol: 1e-15,
        },
    );
    let e = distance(&at_rate(5000.0, Method::Rk4 { substeps: 1 }), &adaptive);
    assert!(
        e < 4.0 * predicted,
        "5 kHz: RK4 − adaptive = {e:e}, fourth order predicts {predicted:e}"
    );
}

fn scenario_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("scenarios/") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            scenario_files(&path, out);
        } else if path.extension().is_some_and(|x| x == "toml") {
            out.push(path);
        }
    }
}

#[test]
fn every_shipped_scenario_conserves_the_momentum() {
    let mut files = Vec::new();
    scenario_files(&workspace_root().join("scenarios"), &mut files);
    files.sort();
    assert!(files.len() >= 2, "{files:?}");
    // Two workers (the CI machine's cores) share the files.
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                while let Some(f) =
                    files.get(next.fetch_add(1, std::sync::atomic::Ordering::Relaxed))
                {
                    let sc = Scenario::from_file(f).unwrap_or_else(|e| panic!("{e}"));
                    let s = run_scenario(&sc, &mut |_, _| {})
                        .unwrap_or_else(|e| panic!("{e}"))
                        .summary;
                    // Arm, captured targets and released masses together (zero initial
                    // momentum: without events this is the arm's |P|).
                    assert!(
                        s.max_momentum_drift.expect("free-floating") < 1e-6,
                        "{}: {s:?}",
                        f.display()
                    );
                    // Ten times inside the tolerance that fails a run.
                    let (ratio, ..) = s.energy_balance.worst();
                    assert!(
                        ratio < 0.1 * ENERGY_GAIN_TOLERANCE,
                        "{}: energy gain {ratio:e} of its scale",
                        f.display()
                    );
                    let (_, d) = s.momentum_drift().expect("free-floating");
                    assert!(
                        d.ratio < 0.1 * MOMENTUM_DRIFT_TOLERANCE,
                        "{}: {d:?}",
                        f.display()
                    );
                    if s.events.is_empty() {
                        assert!(s.max_abs_momentum().expect("free-floating") < 1e-6);
                    }
                }
            });
        }
    });
}

/// The paper's W-ANN ΔM = 5 run at 1 kHz, where its sampled law is unstable
/// (docs/model.md §6): the momentum drifts past the tolerance and the run fails, naming it.
#[test]
fn a_drifting_momentum_fails_the_run() {
    let path = workspace_root().join("scenarios/paper/w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("w-ann-dm5.toml");
    let at_1khz: String = text
        .lines()
        .map(|l| {
            if l.starts_with("control_rate") {
                "control_rate = 1000.0"
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let sc = Scenario::from_str(&at_1khz, "w-ann-dm5-1khz.toml").unwrap_or_else(|e| panic!("{e}"));
    match run_scenario(&sc, &mut |_, _| {}) {
        Err(SimError::Failed {
            time,
            failure: Failure::MomentumDrift { ratio, .. },
        }) => {
            assert!(ratio > MOMENTUM_DRIFT_TOLERANCE);
            assert!(time > 0.0 && time < sc.run.duration, "{time}");
        }
        Err(e) => panic!("another failure: {e}"),
        Ok(o) => panic!("ran to the end: drift {:?}", o.summary.max_momentum_drift),
    }
}

/// fixed2 vibrating freely with RK4 just past its stability limit on the fastest mode
/// (342 rad/s at 118 Hz: ωh = 2.9 > 2.83): no work is done, the energy grows, and the run fails
/// naming it. A fixed base has no momentum to judge; at 120 Hz RK4 only dissipates.
#[test]
fn a_fixed_base_run_that_gains_energy_fails() {
    let text = |rate: f64| {
        format!(
            "model = \"fixed2\"\nduration = 2.0\ncontrol_rate = {rate:.1}\noutput_rate = 2.0\n\
             [plant]\npayload = 0.0\n[integrator]\nkind = \"rk4\"\n\
             [initial]\nzeta = [0.2, -0.1, 0.01, 0.005, -0.002]\n\
             [input]\nkind = \"constant\"\ntorque = [0.0, 0.0]\n"
        )
    };
    let sc =
        Scenario::from_str(&text(118.0), "fixed2-118hz.toml").unwrap_or_else(|e| panic!("{e}"));
    match run_scenario(&sc, &mut |_, _| {}) {
        Err(SimError::Failed {
            failure: Failure::EnergyGain { ratio, gain, .. },
            ..
        }) => assert!(ratio > ENERGY_GAIN_TOLERANCE && gain > 0.0),
        Err(e) => panic!("another failure: {e}"),
        Ok(o) => panic!("ran to the end: {:?}", o.summary.energy_final),
    }
    let sc =
        Scenario::from_str(&text(120.0), "fixed2-120hz.toml").unwrap_or_else(|e| panic!("{e}"));
    let s = run_scenario(&sc, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{e}"))
        .summary;
    assert!(s.energy_final < s.energy_initial);
}

#[test]
fn divergence_stops_the_run_naming_time_and_quantity() {
    let text = r#"
model = "shen2023"
duration = 5.0
control_rate = 20.0
[plant]
payload = 1.0
[integrator]
kind = "rk4"
[input]
kind = "constant"
torque = [300.0, 300.0]
"#;
    let sc = Scenario::from_str(text, "diverging.toml").expect("valid scenario");
    match run_scenario(&sc, &mut |_, _| {}) {
        Err(SimError::Failed { time, failure }) => {
            assert!(time > 0.0 && time < 5.0, "{time}");
            assert!(
                matches!(
                    failure,
                    Failure::NotFinite { .. }
                        | Failure::NotFiniteInStep { .. }
                        | Failure::OutOfRange { .. }
                        | Failure::Plant { .. }
                ),
                "{failure}"
            );
        }
        Err(e) => panic!("unexpected error {e}"),
        Ok(o) => panic!(
            "a 300 N·m torque at 20 Hz RK4 should diverge: {:?}",
            o.summary
        ),
    }
}

#[test]
fn singular_mass_matrix_is_an_error() {
    let plant = Plant::<Shen2023, N>::new(-1.0e4, &[], Disturbance::None);
    let zeta = [0.0, 0.0, 0.0, 0.3, 0.2, 0.0, 0.0, 0.0, 0.0];
    let r = plant.accelerations(
        &mut PlantWorkspace::default(),
        0.0,
        &zeta,
        &[0.0; N],
        &[0.0, 0.0],
    );
    assert!(r.is_err());
}

#[test]
fn identical_runs_give_identical_trajectories() {
    let sc = scenario("scenarios/open-loop/free-vibration.toml");
    let (a, b) = (simulate(&sc), simulate(&sc));
    assert_eq!(a.trajectory.to_csv(), b.trajectory.to_csv());
    let mut sa = a.summary;
    let mut sb = b.summary;
    sa.wall_s = 0.0;
    sb.wall_s = 0.0;
    assert_eq!(sa, sb);
}

#[test]
fn modal_damping_dissipates_energy() {
    let mut sc = scenario("scenarios/open-loop/free-vibration.toml");
    sc.run.damping = vec![0.02; 4];
    let o = simulate(&sc);
    let energy: Vec<f64> = o.trajectory.column("energy").expect("energy").collect();
    for w in energy.windows(2) {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-12),
            "energy rose from {} to {}",
            w[0],
            w[1]
        );
    }
    assert!(
        energy[energy.len() - 1] < 0.9 * energy[0],
        "2 % damping over 10 s removes energy: {energy:?}"
    );
}

#[test]
fn sample_instants_are_k_over_f_exactly() {
    // k·(1/f) would give 0.030000000000000002 at k = 3 and f = 100 Hz; t = k/f is the double
    // nearest the instant, so the trajectory prints it as written.
    let mut sc = scenario("scenarios/open-loop/sinusoid.toml");
    sc.run.samples = (0.2 * sc.run.control_rate) as usize;
    sc.run.duration = 0.2;
    let o = simulate(&sc);
    let every = sc.run.output_every as f64;
    for (i, t) in o.trajectory.column("t").expect("t").enumerate() {
        assert_eq!(t, i as f64 * every / sc.run.control_rate, "row {i}");
    }
    let csv = o.trajectory.to_csv();
    assert!(
        csv.lines().any(|l| l.starts_with("0.03,")),
        "{}",
        &csv[..200]
    );
    assert!(!csv.contains("0.030000000000000002"));
}
