//! Payload estimators on data from the simulated plant: WRLSM on the full equations of motion
//! and the momentum regression reach the true mass to 1e-6 with exact signals, the momentum
//! estimator to 2 % with tracking-differentiator rates, and both track a step in mass with
//! forgetting.

use flexarm::control::payload_estimator::{
    regression_rows, EstimatorSettings, PayloadEstimator, Regression, RegressionBuffers,
};
use flexarm::control::tracking_differentiator::TdParamSet;
use flexarm::dynamics::plant::{Disturbance, Plant, PlantError, PlantWorkspace};
use flexarm::numerics::integrator::{Integrator, Method, State};
use flexarm_registry::{flexarm_model_shen2023 as paper, Shen2023};

const N: usize = paper::DOF;
const RATE: f64 = 1000.0;

/// One sample of the plant: state, exact acceleration, and the generalized forces.
struct Sample {
    zeta: [f64; N],
    zeta_dot: [f64; N],
    zeta_ddot: [f64; N],
    q: [f64; N],
}

/// 4 s of the paper model from rest under sinusoidal joint torques, sampled at 1 kHz.
fn plant_data(payload: f64) -> Vec<Sample> {
    let plant = Plant::<Shen2023, N>::new(payload, &[], Disturbance::None);
    let mut ws = PlantWorkspace::default();
    let mut integ = Integrator::<N>::new(Method::Rk4 { substeps: 4 });
    let mut y = State::<N>::zero();
    let mut out = Vec::new();
    let dt = 1.0 / RATE;
    for k in 0..4000 {
        let t = k as f64 * dt;
        let tau = [4.0 * (0.6 * t).sin(), 1.0 * (1.3 * t + 1.0).sin()];
        let acc = plant
            .accelerations(&mut ws, t, &y.zeta, &y.zeta_dot, &tau)
            .expect("plant");
        let mut q = [0.0; N];
        q[3] = tau[0];
        q[4] = tau[1];
        out.push(Sample {
            zeta: y.zeta,
            zeta_dot: y.zeta_dot,
            zeta_ddot: std::array::from_fn(|i| acc[i]),
            q,
        });
        let mut f = |t: f64, s: &State<N>| {
            let a = plant.accelerations(&mut ws, t, &s.zeta, &s.zeta_dot, &tau)?;
            Ok::<_, PlantError>(State {
                zeta: s.zeta_dot,
                zeta_dot: std::array::from_fn(|i| a[i]),
            })
        };
        integ
            .advance(&mut f, t, t + dt, &mut y)
            .expect("integrates");
    }
    out
}

fn settings(rows: usize, forgetting: f64) -> EstimatorSettings {
    EstimatorSettings {
        initial: 1.0,
        covariance: 2000.0,
        forgetting,
        row_weights: vec![1.0; rows],
        min_excitation: 1e-12,
        max_covariance: 1e8,
        range: (0.0, 100.0),
        detection: None,
    }
}

fn estimate(
    kind: Regression,
    data: &[Sample],
    est: &mut PayloadEstimator,
    rates: &dyn Fn(usize) -> [f64; N],
) {
    let mut b = RegressionBuffers::new(kind);
    let (mut phi, mut eta) = ([0.0; N], [0.0; N]);
    for (k, s) in data.iter().enumerate() {
        let rate = rates(k);
        let n = regression_rows::<Shen2023, N>(
            kind,
            &mut b,
            &s.zeta,
            &rate,
            &s.zeta_ddot,
            &s.q,
            &mut phi,
            &mut eta,
        );
        if n > 0 {
            est.update(&phi[..n], &eta[..n]);
        }
    }
}

#[test]
fn wrlsm_with_exact_signals_finds_the_mass() {
    let data = plant_data(6.0);
    let mut est = PayloadEstimator::new(settings(N, 1.0));
    estimate(Regression::EquationsOfMotion, &data, &mut est, &|k| {
        data[k].zeta_dot
    });
    assert!((est.estimate - 6.0).abs() < 6e-6, "m̂ = {}", est.estimate);
}

#[test]
fn momentum_estimator_with_exact_rates_finds_the_mass() {
    let data = plant_data(6.0);
    let mut est = PayloadEstimator::new(settings(3, 1.0));
    estimate(Regression::Momentum, &data, &mut est, &|k| data[k].zeta_dot);
    assert!((est.estimate - 6.0).abs() < 6e-6, "m̂ = {}", est.estimate);
}

#[test]
fn momentum_change_estimator_is_the_batch_least_squares_of_momentum_differences() {
    use flexarm::model::GeneratedModel;
    const LAG: usize = 500;
    let data = plant_data(6.0);
    let mut est = PayloadEstimator::new(settings(3, 1.0));
    estimate(
        Regression::MomentumChange { lag: LAG },
        &data,
        &mut est,
        &|k| data[k].zeta_dot,
    );
    // The first LAG samples form no row: there is nothing to difference yet.
    assert_eq!(est.updates + est.skipped, (data.len() - LAG) as u64);
    // Independently: base rows of M0·ζ̇ and Cm·ζ̇ at every sample, differenced over LAG
    // samples, and the weighted least squares with the prior m̂(0) = 1 kg, N(0) = 2000.
    let base = |s: &Sample| {
        let (mut m0, mut cm) = ([[0.0; N]; N], [[0.0; N]; N]);
        Shen2023::mass_matrix(&s.zeta, &Shen2023::trig(&s.zeta), &mut m0, &mut cm);
        let row =
            |m: &[[f64; N]; N], i: usize| -> f64 { (0..N).map(|j| m[i][j] * s.zeta_dot[j]).sum() };
        // (px, py, l0 about the origin).
        let momentum = |m: &[[f64; N]; N]| {
            let p = [0, 1, 2].map(|i| row(m, i));
            [p[0], p[1], p[2] + s.zeta[0] * p[1] - s.zeta[1] * p[0]]
        };
        (momentum(&m0), momentum(&cm))
    };
    let rows: Vec<_> = data.iter().map(base).collect();
    let (mut num, mut den) = (1.0 / 2000.0, 1.0 / 2000.0);
    for k in LAG..data.len() {
        for i in 0..3 {
            let phi = rows[k].1[i] - rows[k - LAG].1[i];
            let eta = -(rows[k].0[i] - rows[k - LAG].0[i]);
            num += phi * eta;
            den += phi * phi;
        }
    }
    let batch = num / den;
    assert!(
        (est.estimate - batch).abs() < 1e-9 * batch,
        "{} vs {batch}",
        est.estimate
    );
    assert!((est.estimate - 6.0).abs() < 6e-4, "m̂ = {}", est.estimate);
}

#[test]
fn momentum_estimator_with_td_rates_is_within_two_percent() {
    let data = plant_data(6.0);
    // The paper's stage-1 speed factor with a 10 ms filter factor: its 80 ms lag (h0 = 0.04)
    // distorts the 37–79 rad/s modal rates and biases m̂ by 9 % (measured: 5.44 kg); at
    // h0 = 0.02 the bias is 3.2 %, at 0.01 s 1.0 %, at 0.005 s 0.3 %.
    let paper = TdParamSet::<2>::paper().signals()[0].stage1;
    let p =
        flexarm::control::tracking_differentiator::TdParams::new(paper.r(), 0.01).expect("params");
    let params = flexarm::control::tracking_differentiator::CascadeParams {
        stage1: p,
        stage2: p,
    };
    let mut tds: Vec<_> = (0..N)
        .map(|_| {
            flexarm::control::tracking_differentiator::CascadedTd::new(params, 1.0 / RATE)
                .expect("TD")
        })
        .collect();
    let rates: Vec<[f64; N]> = data
        .iter()
        .map(|s| std::array::from_fn(|i| tds[i].update(s.zeta[i]).1))
        .collect();
    let mut est = PayloadEstimator::new(settings(3, 1.0));
    estimate(Regression::Momentum, &data, &mut est, &|k| rates[k]);
    assert!(
        (est.estimate - 6.0).abs() < 0.02 * 6.0,
        "m̂ = {}",
        est.estimate
    );
}

#[test]
fn forgetting_tracks_a_step_in_mass() {
    let (light, heavy) = (plant_data(1.5), plant_data(6.0));
    for (kind, rows) in [
        (Regression::EquationsOfMotion, N),
        (Regression::Momentum, 3),
    ] {
        let mut est = PayloadEstimator::new(settings(rows, 0.995));
        estimate(kind, &light, &mut est, &|k| light[k].zeta_dot);
        assert!(
            (est.estimate - 1.5).abs() < 1.5e-6,
            "{kind:?}: m̂ = {} before the step",
            est.estimate
        );
        estimate(kind, &heavy, &mut est, &|k| heavy[k].zeta_dot);
        assert!(
            (est.estimate - 6.0).abs() < 6e-6,
            "{kind:?}: m̂ = {} after the step",
            est.estimate
        );
    }
}
