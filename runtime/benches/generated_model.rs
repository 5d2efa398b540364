//! Cost of one evaluation of the generated paper model: (M0, Cm) and (H0, CH).

use divan::black_box;
use flexarm_registry::flexarm_model_shen2023 as paper;

fn main() {
    divan::main();
}

const ZETA: [f64; paper::DOF] = [0.3, -0.2, 0.4, 0.7, -0.5, 0.01, -0.004, 0.2, -0.03];
const ZETA_DOT: [f64; paper::DOF] = [0.1, 0.05, -0.2, 0.3, 0.6, 0.02, -0.01, 0.4, 0.1];

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn mass_matrix_m0_cm(b: divan::Bencher) {
    let (mut m0, mut cm) = (
        [[0.0; paper::DOF]; paper::DOF],
        [[0.0; paper::DOF]; paper::DOF],
    );
    b.bench_local(|| {
        let zeta = black_box(&ZETA);
        let trig = paper::Trig::new(zeta);
        paper::mass_matrix(zeta, &trig, &mut m0, &mut cm);
        black_box((&m0, &cm));
    });
}

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn coriolis_matrix_h0_ch(b: divan::Bencher) {
    let (mut h0, mut ch) = (
        [[0.0; paper::DOF]; paper::DOF],
        [[0.0; paper::DOF]; paper::DOF],
    );
    b.bench_local(|| {
        let zeta = black_box(&ZETA);
        let trig = paper::Trig::new(zeta);
        paper::coriolis_matrix(zeta, black_box(&ZETA_DOT), &trig, &mut h0, &mut ch);
        black_box((&h0, &ch));
    });
}

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn trig_only(b: divan::Bencher) {
    b.bench_local(|| paper::Trig::new(black_box(&ZETA)));
}

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn mass_matrix_given_trig(b: divan::Bencher) {
    let (mut m0, mut cm) = (
        [[0.0; paper::DOF]; paper::DOF],
        [[0.0; paper::DOF]; paper::DOF],
    );
    let trig = paper::Trig::new(&ZETA);
    b.bench_local(|| {
        paper::mass_matrix(black_box(&ZETA), black_box(&trig), &mut m0, &mut cm);
        black_box((&m0, &cm));
    });
}

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn coriolis_matrix_given_trig(b: divan::Bencher) {
    let (mut h0, mut ch) = (
        [[0.0; paper::DOF]; paper::DOF],
        [[0.0; paper::DOF]; paper::DOF],
    );
    let trig = paper::Trig::new(&ZETA);
    b.bench_local(|| {
        paper::coriolis_matrix(
            black_box(&ZETA),
            black_box(&ZETA_DOT),
            black_box(&trig),
            &mut h0,
            &mut ch,
        );
        black_box((&h0, &ch));
    });
}

#[divan::bench(sample_count = 200, sample_size = 2000)]
fn coriolis_forces_given_trig(b: divan::Bencher) {
    let (mut h0v, mut chv) = ([0.0; paper::DOF], [0.0; paper::DOF]);
    let trig = paper::Trig::new(&ZETA);
    b.bench_local(|| {
        paper::coriolis_forces(
            black_box(&ZETA),
            black_box(&ZETA_DOT),
            black_box(&trig),
            &mut h0v,
            &mut chv,
        );
        black_box((&h0v, &chv));
    });
}
