//! The Rust side of the Python bindings' targets: `BatchDynamics::mass_matrix` over 100,000
//! states of the paper model through the by-name pointer (the loop `Model.mass_matrix` runs),
//! into a fresh output buffer each time as the bindings allocate one; and one state, the
//! floor under a single Python call.

use divan::black_box;
use flexarm::dynamics::batch::Parts;

fn main() {
    divan::main();
}

const STATES: usize = 100_000;

/// Deterministic states spread over the joint angles and modes.
fn states(dof: usize) -> Vec<f64> {
    (0..STATES * dof)
        .map(|i| ((i as f64) * 0.618_033_988_749_895).fract() - 0.5)
        .collect()
}

#[divan::bench(sample_count = 20)]
fn mass_matrix_100k_states_at_a_payload(b: divan::Bencher) {
    let model = flexarm_registry::find("shen2023").expect("the paper model");
    let n = model.shape().dof;
    let zeta = states(n);
    b.bench_local(|| {
        let mut total = vec![0.0; STATES * n * n];
        model.mass_matrix(
            black_box(&zeta),
            Parts::AtPayload {
                payload: 6.0,
                total: &mut total,
            },
        );
        black_box(total)
    });
}

#[divan::bench(sample_count = 200, sample_size = 1000)]
fn mass_matrix_one_state_at_a_payload(b: divan::Bencher) {
    let model = flexarm_registry::find("shen2023").expect("the paper model");
    let n = model.shape().dof;
    let zeta = &states(n)[..n];
    b.bench_local(|| {
        let mut total = vec![0.0; n * n];
        model.mass_matrix(
            black_box(zeta),
            Parts::AtPayload {
                payload: 6.0,
                total: &mut total,
            },
        );
        black_box(total)
    });
}
