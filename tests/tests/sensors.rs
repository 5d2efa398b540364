//! The sensor model between the truth and the controller (`[sensors]`, docs/model.md §11):
//! the noise has the asked mean and deviation and is white and independent between
//! coordinates, quantised readings are multiples of the quantum, a delay shifts the readings
//! by exactly its sample count, the noise stream is the seed's, an all-zero table changes
//! nothing, and the trajectory's `e{j}` stays the true tracking error.

use flexarm::numerics::integrator::State;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm::sim::sensors::{Channel, SensorSettings, Sensors};
use flexarm_registry::{flexarm_model_shen2023 as paper, run_scenario, Shen2023};
use flexarm_tests::workspace_root;

const N: usize = paper::DOF;

/// A truth with every entry distinct and off any quantum grid.
fn truth(k: usize) -> State<N> {
    let x = k as f64;
    State {
        zeta: std::array::from_fn(|i| 0.1 * (i as f64 + 1.0) + 0.37 * (0.013 * x).sin()),
        zeta_dot: std::array::from_fn(|i| -0.2 * (i as f64 + 1.0) + 0.29 * (0.011 * x).cos()),
    }
}

fn noisy() -> SensorSettings {
    let c = |noise| Channel {
        noise,
        resolution: 0.0,
    };
    SensorSettings {
        seed: 3,
        delay: 0,
        joint: c(1e-3),
        joint_rate: c(1e-2),
        base_position: c(2e-3),
        base_angle: c(5e-4),
        base_rate: c(3e-3),
        mode: c(1e-4),
        mode_rate: c(2e-2),
    }
}

/// σ asked of each entry of (ζ, ζ̇) by [`noisy`] on shen2023 (x0 y0 θ0 θ1 θ2 q11 q12 q21 q22).
fn sigma(i: usize) -> f64 {
    let s = noisy();
    let group = |i: usize, pos: f64, ang: f64, joint: f64, mode: f64| match i {
        0 | 1 => pos,
        2 => ang,
        3 | 4 => joint,
        _ => mode,
    };
    if i < N {
        group(
            i,
            s.base_position.noise,
            s.base_angle.noise,
            s.joint.noise,
            s.mode.noise,
        )
    } else {
        let r = s.base_rate.noise;
        group(i - N, r, r, s.joint_rate.noise, s.mode_rate.noise)
    }
}

/// Reading − truth of every entry of (ζ, ζ̇) over `n` samples, entry-major.
fn errors(settings: &SensorSettings, n: usize) -> Vec<Vec<f64>> {
    let mut sensors = Sensors::<N>::new::<Shen2023>(settings);
    let mut out: Vec<Vec<f64>> = (0..2 * N).map(|_| Vec::with_capacity(n)).collect();
    for k in 0..n {
        let y = truth(k);
        let r = *sensors.measure(&y);
        for i in 0..N {
            out[i].push(r.zeta[i] - y.zeta[i]);
            out[N + i].push(r.zeta_dot[i] - y.zeta_dot[i]);
        }
    }
    out
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn deviation(v: &[f64]) -> f64 {
    let m = mean(v);
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

/// Sample correlation of a and b.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (mean(a), mean(b));
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma) * (x - ma)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb) * (y - mb)).sum();
    cov / (va * vb).sqrt()
}

/// Over n = 200 000 samples of N(0, σ²) noise the sample mean has standard error σ/√n and the
/// sample standard deviation σ/√(2(n − 1)) (its asymptotic distribution for a Gaussian); the
/// sample correlation of independent series, and the lag-1 autocorrelation of a white one,
/// have standard error 1/√n. Each bound is 5 standard errors: a correct generator fails one
/// of the 18 + 18 + 18 + 17 checks with probability below 4·10⁻⁵ (and the seed is fixed).
#[test]
fn noise_has_the_asked_mean_and_deviation_and_is_white() {
    let n = 200_000;
    let e = errors(&noisy(), n);
    let se = 1.0 / (n as f64).sqrt();
    for (i, v) in e.iter().enumerate() {
        let s = sigma(i);
        let (m, d) = (mean(v), deviation(v));
        assert!(m.abs() < 5.0 * s * se, "entry {i}: mean {m:e}, σ {s:e}");
        assert!(
            (d - s).abs() < 5.0 * s / (2.0 * (n - 1) as f64).sqrt(),
            "entry {i}: deviation {d:e}, σ {s:e}"
        );
        let lag = correlation(&v[1..], &v[..n - 1]);
        assert!(
            lag.abs() < 5.0 * se,
            "entry {i}: lag-1 autocorrelation {lag}"
        );
        if i > 0 {
            let r = correlation(v, &e[i - 1]);
            assert!(
                r.abs() < 5.0 * se,
                "entries {i}, {}: correlation {r}",
                i - 1
            );
        }
    }
}

#[test]
fn only_the_noisy_groups_are_perturbed() {
    let mut s = SensorSettings {
        seed: 9,
        ..Default::default()
    };
    s.mode.noise = 1e-3;
    let e = errors(&s, 100);
    for (i, v) in e.iter().enumerate() {
        let modal = (5..N).contains(&i);
        assert_eq!(v.iter().all(|&x| x == 0.0), !modal, "entry {i}: {v:?}");
    }
}

#[test]
fn quantised_readings_are_multiples_of_the_quantum() {
    let q = 1e-3;
    let mut s = noisy();
    s.joint.resolution = q;
    s.mode_rate.resolution = 2.5e-2;
    let mut sensors = Sensors::<N>::new::<Shen2023>(&s);
    let mut clean = Sensors::<N>::new::<Shen2023>(&noisy());
    for k in 0..10_000 {
        let y = truth(k);
        let r = *sensors.measure(&y);
        let unquantised = *clean.measure(&y);
        for (i, v, u, q) in [
            (3, r.zeta[3], unquantised.zeta[3], q),
            (4, r.zeta[4], unquantised.zeta[4], q),
            (N + 7, r.zeta_dot[7], unquantised.zeta_dot[7], 2.5e-2),
        ] {
            let steps = v / q;
            assert_eq!(v, q * steps.round(), "entry {i} at {k}: {v}");
            assert!(
                (steps - steps.round()).abs() < 1e-9,
                "entry {i} at {k}: {v}"
            );
            // Applied after the noise: the nearest multiple of the noisy reading.
            assert!(
                (v - u).abs() <= 0.5 * q * (1.0 + 1e-12),
                "entry {i}: {v} from {u}"
            );
        }
        assert_eq!(r.zeta[5], unquantised.zeta[5], "an unquantised entry");
    }
}

#[test]
fn a_delay_shows_the_reading_of_d_samples_earlier() {
    let d = 7;
    let mut delayed = noisy();
    delayed.delay = d;
    let mut late = Sensors::<N>::new::<Shen2023>(&delayed);
    let mut now = Sensors::<N>::new::<Shen2023>(&noisy());
    let prompt: Vec<State<N>> = (0..200).map(|k| *now.measure(&truth(k))).collect();
    for k in 0..200 {
        let seen = *late.measure(&truth(k));
        assert_eq!(seen, prompt[k.saturating_sub(d)], "sample {k}");
    }
}

fn scenario(rel: &str) -> Scenario {
    Scenario::from_file(&workspace_root().join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

/// The paper's W-ANN run with `table` appended, 1 s long.
fn paper_with(table: &str) -> Scenario {
    let path = workspace_root().join("scenarios/paper/w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("paper scenario") + table;
    let mut sc = Scenario::from_str(&text, "w-ann-dm5.toml").unwrap_or_else(|e| panic!("{e}"));
    sc.run.shorten(2500);
    sc.run.output_every = 25;
    sc
}

fn run(sc: &Scenario) -> Outcome {
    run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// The trajectory and the summary without its wall time.
fn outputs(o: Outcome) -> (String, String) {
    let mut s = o.summary;
    s.wall_s = 0.0;
    (o.trajectory.to_csv(), format!("{s:?}"))
}

#[test]
fn all_zero_sensors_are_bit_identical_to_none() {
    let zeros = "\n[sensors]\nseed = 5\ndelay = 0\njoint_noise = 0.0\njoint_resolution = 0.0\n\
        joint_rate_noise = 0.0\njoint_rate_resolution = 0.0\nbase_position_noise = 0.0\n\
        base_position_resolution = 0.0\nbase_angle_noise = 0.0\nbase_angle_resolution = 0.0\n\
        base_rate_noise = 0.0\nbase_rate_resolution = 0.0\nmode_noise = 0.0\n\
        mode_resolution = 0.0\nmode_rate_noise = 0.0\nmode_rate_resolution = 0.0\n";
    let a = outputs(run(&paper_with("")));
    let b = outputs(run(&paper_with(zeros)));
    assert!(a.0 == b.0, "trajectories differ");
    assert_eq!(a.1, b.1);
}

#[test]
fn the_seed_fixes_the_noise() {
    let table = |seed: u64| format!("\n[sensors]\nseed = {seed}\njoint_noise = 1e-3\n");
    let a = outputs(run(&paper_with(&table(1))));
    let b = outputs(run(&paper_with(&table(1))));
    let c = outputs(run(&paper_with(&table(2))));
    assert!(a == b, "same seed, different runs");
    assert!(a.0 != c.0, "another seed, the same trajectory");
    assert!(
        a.0 != outputs(run(&paper_with(""))).0,
        "noise changed nothing"
    );
}

/// `e{j}` is θj − θj,d of the recorded (true) state, bit for bit, while the controller's own
/// error is of the noisy reading: its sliding variable differs from the truth's.
#[test]
fn the_error_column_is_the_true_error_under_noise() {
    let mut sc = scenario("scenarios/examples/paper-noisy.toml");
    sc.run.shorten(2500);
    sc.run.output_every = 5;
    let o = run(&sc);
    let tr = &o.trajectory;
    let col = |name: &str| -> Vec<f64> {
        tr.column(name)
            .unwrap_or_else(|| panic!("{name}"))
            .collect()
    };
    for j in 1..=2 {
        let (theta, desired, e) = (
            col(&format!("theta{j}")),
            col(&format!("theta{j}_d")),
            col(&format!("e{j}")),
        );
        for (r, ((t, d), e)) in theta.iter().zip(&desired).zip(&e).enumerate() {
            assert_eq!(*e, t - d, "joint {j}, row {r}");
        }
    }
    // s = ė + Λe with the measured rate (the paper's path, no start-up blend, Λ = 5): from the
    // truth it differs from the controller's by the noise.
    let (t, s1, e1, rate1) = (col("t"), col("s1"), col("e1"), col("theta1_dot"));
    let w = 0.2 * std::f64::consts::PI;
    let largest = (0..s1.len()).fold(0.0f64, |m, r| {
        let truth = rate1[r] + w * (w * t[r]).sin() + 5.0 * e1[r];
        m.max((s1[r] - truth).abs())
    });
    assert!(
        largest > 1e-3,
        "the controller's s is the truth's within {largest:e}: no noise reached it"
    );
}
