//! Cost of the fast subsystem's LQR design: the CARE of the paper's (A_f, B_f) (eq. 43, docs/model.md
//! §5) with Q = diag(100, 10, …), R = diag(100, 10), at θ = [0.3, 0.8], θ̇ = 0, payload 6 kg;
//! cold (SDA) and warm (Newton from the solution at θ + [δ, δ], as in gain scheduling).

use divan::black_box;
use flexarm::catalog::JointSpaceOf;
use flexarm::dynamics::joint_space::JointSpaceWorkspace;
use flexarm::numerics::riccati::{solve_care, solve_care_warm};
use flexarm_registry::Shen2023;
use nalgebra::{Matrix2, SMatrix, Vector2};

fn main() {
    divan::main();
}

type Problem = (
    SMatrix<f64, 8, 8>,
    SMatrix<f64, 8, 2>,
    SMatrix<f64, 8, 8>,
    Matrix2<f64>,
);

fn problem(theta: [f64; 2]) -> Problem {
    let model = JointSpaceOf::<Shen2023>::new(6.0);
    let sp = model
        .singular_perturbation(&mut JointSpaceWorkspace::default(), &theta, &[0.0, 0.0])
        .expect("mass matrix positive definite");
    let (a, b) = sp.fast_system::<8>();
    let mut q = SMatrix::<f64, 8, 8>::identity() * 10.0;
    q[(0, 0)] = 100.0;
    (
        SMatrix::from_fn(|i, j| a[(i, j)]),
        SMatrix::from_fn(|i, j| b[(i, j)]),
        q,
        Matrix2::from_diagonal(&Vector2::new(100.0, 10.0)),
    )
}

/// From scratch.
#[divan::bench(sample_count = 500, sample_size = 100)]
fn cold(bencher: divan::Bencher) {
    let (a, b, q, r) = problem([0.3, 0.8]);
    bencher.bench_local(|| {
        solve_care(black_box(&a), black_box(&b), black_box(&q), black_box(&r)).expect("solves")
    });
}

/// From the solution at θ + [δ, δ] (δ = 0: the verification alone).
#[divan::bench(args = [0.0, 1e-4, 1e-3, 1e-2], sample_count = 500, sample_size = 100)]
fn warm(bencher: divan::Bencher, delta: f64) {
    let (a, b, q, r) = problem([0.3, 0.8]);
    let (a0, b0, _, _) = problem([0.3 + delta, 0.8 + delta]);
    let previous = solve_care(&a0, &b0, &q, &r).expect("solves");
    bencher.bench_local(|| {
        solve_care_warm(
            black_box(&a),
            black_box(&b),
            black_box(&q),
            black_box(&r),
            black_box(&previous),
        )
        .expect("solves")
    });
}
