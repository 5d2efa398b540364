//! Cost of the plant: one full right-hand side (M, H, factor, solve), a payload capture (one
//! LDLᵀ solve) and the real-time factor of the open-loop paper scenario (10 s, RK4 at 5 kHz).

use divan::black_box;
use flexarm::catalog::{AnyModel, ControllerOf};
use flexarm::dynamics::plant::{Disturbance, Plant, PlantWorkspace};
use flexarm::scenario::Scenario;
use flexarm::sim::engine::{Control, RunConfig};
use flexarm_registry::{flexarm_model_shen2023 as paper, Shen2023};
use std::path::Path;

/// The scenario as a run configuration on the paper model.
fn config(scenario: &Scenario) -> RunConfig {
    scenario
        .run_config(&Shen2023.shape(), Shen2023.coordinates(), &Shen2023)
        .unwrap_or_else(|e| panic!("{e}"))
}

fn main() {
    divan::main();
}

const ZETA: [f64; paper::DOF] = [0.3, -0.2, 0.4, 0.7, -0.5, 0.01, -0.004, 0.2, -0.03];
const ZETA_DOT: [f64; paper::DOF] = [0.1, 0.05, -0.2, 0.3, 0.6, 0.02, -0.01, 0.4, 0.1];

/// M, H at the true payload, Q − Hζ̇ − Kζ, Cholesky factorisation and solve.
#[divan::bench(sample_count = 200, sample_size = 1000)]
fn right_hand_side(b: divan::Bencher) {
    let plant = Plant::<Shen2023, { paper::DOF }>::new(6.0, &[], Disturbance::Paper);
    let mut ws = PlantWorkspace::default();
    b.bench_local(|| {
        plant
            .accelerations(
                &mut ws,
                black_box(1.0),
                black_box(&ZETA),
                black_box(&ZETA_DOT),
                black_box(&[1.0, 2.0]),
            )
            .expect("positive definite")
    });
}

/// A capture of a 5 kg target: M(m⁺), J_p, one LDLᵀ factorization and solve.
#[divan::bench(sample_count = 200, sample_size = 1000)]
fn capture_event(b: divan::Bencher) {
    let mut ws = PlantWorkspace::default();
    b.bench_local(|| {
        let mut v = ZETA_DOT;
        flexarm::dynamics::impact::capture::<Shen2023, { paper::DOF }>(
            &mut ws,
            black_box(&ZETA),
            &mut v,
            black_box(1.0),
            black_box(5.0),
            black_box([0.2, -0.1]),
        )
        .expect("positive definite");
        v
    });
}

/// The open-loop paper scenario, without writing files: 200 000 right-hand sides for 10 s.
#[divan::bench(sample_count = 5)]
fn open_loop_paper_10s(b: divan::Bencher) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/open-loop/sinusoid.toml");
    let config = config(&Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}")));
    b.bench(|| {
        Shen2023
            .run(&config, &mut |_, _| {})
            .expect("runs")
            .summary
            .evaluations
    });
}

/// Cholesky factor and solve of the 9×9 mass matrix alone.
#[divan::bench(sample_count = 200, sample_size = 1000)]
fn cholesky_factor_solve(b: divan::Bencher) {
    let mut ws = PlantWorkspace::<{ paper::DOF }>::default();
    let m = flexarm::dynamics::plant::mass_matrix::<Shen2023, { paper::DOF }>(&ZETA, 6.0, &mut ws);
    let a: [[f64; paper::DOF]; paper::DOF] = m.data.0;
    b.bench_local(|| {
        let mut l = black_box(a);
        let mut x = black_box(ZETA_DOT);
        flexarm::numerics::cholesky::factor(&mut l).expect("positive definite");
        flexarm::numerics::cholesky::solve(&l, &mut x);
        x
    });
}

/// One step of the paper's composite controller (TDs, WRLSM, joint-space model, network, LQR
/// with a warm-started Riccati re-solve every 25th step as in the paper scenarios), and of the
/// improved profile's (full-model inverse dynamics, momentum estimator, LQR re-solved every
/// 50th step).
#[divan::bench(sample_count = 100, sample_size = 200, args = ["paper", "improved"])]
fn controller_step(b: divan::Bencher, profile: &str) {
    use flexarm::control::composite::Measurement;
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../scenarios/{profile}/w-ann-dm5.toml"));
    let scenario = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let period = 1.0 / scenario.run.control_rate;
    let Control::Composite(settings) = config(&scenario).control else {
        panic!("closed loop");
    };
    let mut c = ControllerOf::<Shen2023>::new(*settings, &[0.0; paper::DOF], &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut t = 0.0;
    b.bench_local(|| {
        t += period;
        let meas = Measurement {
            zeta: &ZETA,
            zeta_dot: &ZETA_DOT,
            zeta_ddot: None,
        };
        let mut tau = [0.0; 2];
        c.step(black_box(t), &meas, &mut tau).expect("step");
        tau
    });
}

/// The closed-loop paper scenario (W-ANN, ΔM = 5) at its 2.5 kHz rate, without writing files.
#[divan::bench(sample_count = 5)]
fn closed_loop_paper_10s(b: divan::Bencher) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper/w-ann-dm5.toml");
    let config = config(&Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}")));
    b.bench(|| {
        Shen2023
            .run(&config, &mut |_, _| {})
            .expect("runs")
            .summary
            .evaluations
    });
}

/// The improved profile's W-ANN run at ΔM = 5, 10 s at its 1 kHz, without writing files.
#[divan::bench(sample_count = 5)]
fn closed_loop_improved_10s(b: divan::Bencher) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/improved/w-ann-dm5.toml");
    let config = config(&Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}")));
    b.bench(|| {
        Shen2023
            .run(&config, &mut |_, _| {})
            .expect("runs")
            .summary
            .evaluations
    });
}

/// The same loop at 5 kHz (the real-time-factor target's rate).
#[divan::bench(sample_count = 5)]
fn closed_loop_paper_10s_at_5khz(b: divan::Bencher) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper/w-ann-dm5.toml");
    let mut scenario = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    scenario.run.control_rate = 5000.0;
    scenario.run.samples = 50_000;
    scenario.run.output_every = 50;
    scenario.run.method = flexarm::numerics::integrator::Method::Rk4 { substeps: 1 };
    let config = config(&scenario);
    b.bench(|| {
        Shen2023
            .run(&config, &mut |_, _| {})
            .expect("runs")
            .summary
            .evaluations
    });
}
