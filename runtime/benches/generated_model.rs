//! Cost of one evaluation of the generated paper model: (M0, Cm) and (H0, CH).

use divan::black_box;
use flexarm::models::flexarm_model_shen2023 as paper;

fn main() {
    divan::main();
}

const ZETA: [f64; paper::DOF] = [0.3, -0.2, 0.4, 0.7, -0.5, 0.01, -0.004, 0.2, -0.03];
const ZETA_DOT: [f64; paper::DOF] = [0.1, 0.05, -0.2, 0.3, 0.6, 0.02, -0.01, 0.4, 0.1];

#[divan::bench]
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

#[divan::bench]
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

#[divan::bench]
fn trig_only(b: divan::Bencher) {
    b.bench_local(|| paper::Trig::new(black_box(&ZETA)));
}
