//! True-plant parameter errors (`[plant] stiffness_scale`, scalar `damping`; docs/model.md
//! §2.3): the scaled plant conserves its own energy, is the stiffer arm the model file would
//! give, runs its free vibration √s faster, keeps the controller on the model, and a single
//! damping ratio is the array of equal ones.

use flexarm::catalog::AnyModel;
use flexarm::dynamics::modal_analysis::held_modes;
use flexarm::dynamics::plant::{mass_matrix, Disturbance, Plant, PlantWorkspace};
use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm::GeneratedModel;
use flexarm_registry::{flexarm_model_shen2023 as paper, run_scenario, Shen2023, Shen2023Ei10};
use flexarm_tests::workspace_root;
use nalgebra::SMatrix;

const N: usize = paper::DOF;

/// The free-vibration scenario (zero torque, zero momentum, bent links) with `plant` lines
/// added to `[plant]` and the further `(from, to)` edits.
fn free_vibration(plant: &str, edits: &[(&str, &str)]) -> Scenario {
    let path = workspace_root().join("scenarios/open-loop/free-vibration.toml");
    let mut text = std::fs::read_to_string(path).expect("scenario");
    for (from, to) in [("payload = 1.5", format!("payload = 1.5\n{plant}"))]
        .into_iter()
        .chain(edits.iter().map(|(f, t)| (*f, t.to_string())))
    {
        assert!(text.contains(from), "{from:?}");
        text = text.replacen(from, &to, 1);
    }
    Scenario::from_str(&text, "free-vibration.toml").unwrap_or_else(|e| panic!("{e}"))
}

fn run(sc: &Scenario) -> Outcome {
    run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

fn column(o: &Outcome, name: &str) -> Vec<f64> {
    o.trajectory.column(name).expect("column").collect()
}

/// With the links at 2× and 0.5× their stiffness, T + (the scaled strain energy) stays within
/// 1e-9 of its start over 10 s (measured 1.6e-10), and the motion is not the model's.
#[test]
fn the_scaled_plant_conserves_its_energy() {
    let scaled = run(&free_vibration("stiffness_scale = [2.0, 0.5]", &[]));
    let s = &scaled.summary;
    assert!(
        s.max_abs_energy_change < 1e-9 * s.energy_initial,
        "energy drift {:e}",
        s.max_abs_energy_change / s.energy_initial
    );
    let nominal = run(&free_vibration("", &[]));
    let k = Shen2023::STIFFNESS;
    let zeta0 = [0.0, 0.0, 0.0, 0.3, -0.4, 0.02, -0.005, 0.1, -0.01];
    let strain = |scale: [f64; 4]| -> f64 {
        (0..4)
            .map(|i| 0.5 * scale[i] * k[5 + i] * zeta0[5 + i] * zeta0[5 + i])
            .sum()
    };
    // Same kinetic energy at t = 0; the potential is the scaled K's.
    let expected = nominal.summary.energy_initial - strain([1.0; 4]) + strain([2.0, 2.0, 0.5, 0.5]);
    assert!(
        (s.energy_initial - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        s.energy_initial
    );
    let (a, b) = (column(&scaled, "q21"), column(&nominal, "q21"));
    let gap = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(gap > 1e-3, "the scale changed q21 by {gap:e} m only");
}

/// shen2023 at stiffness_scale = 10 is shen2023_ei10 (both links at EI × 10, everything else
/// the same): K agrees to rounding, and so does 10 s of free vibration (measured: identical).
#[test]
fn scale_ten_is_the_ten_times_stiffer_model() {
    let plant =
        Plant::<Shen2023, N>::with_stiffness_scale(1.5, &[], &[10.0, 10.0], Disturbance::None);
    for (i, (&k, &k10)) in plant
        .stiffness
        .iter()
        .zip(&Shen2023Ei10::STIFFNESS)
        .enumerate()
    {
        assert!((k - k10).abs() <= 1e-14 * k10, "K[{i}]: {k} vs {k10}");
    }
    let scaled = run(&free_vibration("stiffness_scale = 10.0", &[]));
    let mut other = free_vibration("", &[]);
    other.model = "shen2023_ei10".into();
    let stiffer = run(&other);
    let (a, b) = (&scaled.trajectory, &stiffer.trajectory);
    assert_eq!(a.rows(), b.rows());
    let mut gap = 0.0f64;
    for r in 0..a.rows() {
        for (x, y) in a.row(r)[1..=2 * N].iter().zip(&b.row(r)[1..=2 * N]) {
            gap = gap.max((x - y).abs());
        }
    }
    assert!(
        gap < 1e-8,
        "shen2023 × 10 and shen2023_ei10 differ by {gap:e}"
    );
}

/// From rest with τ = 0, M(ζ)ζ̈ + H(ζ, ζ̇)ζ̇ + sKζ = 0 is M ζ″ + H ζ′ + Kζ = 0 in the time
/// √s·t (H is quadratic in the rates): the scaled plant runs the model's motion √s times
/// faster, ζ_s(t) = ζ(√s t), ζ̇_s(t) = √s ζ̇(√s t). At s = 4 over 10 s against the model over
/// 20 s sampled twice as sparsely (measured: 4.5e-9 apart); link 2's first mode q21 crosses
/// zero at half the times (218 crossings, period ratio 2 − 2e-12), so its frequency doubles;
/// and the held-joint
/// frequencies of the scaled K are √s times the model's.
#[test]
fn free_vibration_runs_root_s_faster() {
    let from_rest = [(
        "zeta_dot = [0.0, 0.0, 0.0, 0.1, -0.2, 0.0, 0.0, 0.0, 0.0]\n",
        "",
    )];
    let fast_sampling = [
        from_rest[0],
        ("control_rate = 100.0", "control_rate = 200.0"),
        ("output_rate = 100.0", "output_rate = 200.0"),
    ];
    let long = [from_rest[0], ("duration = 10.0", "duration = 20.0")];
    let scaled = run(&free_vibration("stiffness_scale = 4.0", &fast_sampling));
    let nominal = run(&free_vibration("", &long));
    let (a, b) = (&scaled.trajectory, &nominal.trajectory);
    assert_eq!(a.rows(), b.rows());
    let mut gap = 0.0f64;
    for r in 0..a.rows() {
        let (x, y) = (a.row(r), b.row(r));
        for i in 1..=N {
            gap = gap.max((x[i] - y[i]).abs());
            gap = gap.max((x[N + i] - 2.0 * y[N + i]).abs() / 2.0);
        }
    }
    assert!(gap < 1e-7, "ζ_s(t) and ζ(2t) differ by {gap:e}");
    let crossings = |o: &Outcome| -> Vec<f64> {
        let (t, q) = (column(o, "t"), column(o, "q21"));
        (1..q.len())
            .filter(|&i| q[i - 1].signum() != q[i].signum())
            .map(|i| t[i - 1] + (t[i] - t[i - 1]) * q[i - 1] / (q[i - 1] - q[i]))
            .collect()
    };
    let (fast, slow) = (crossings(&scaled), crossings(&nominal));
    assert!(
        fast.len() >= 8 && fast.len() == slow.len(),
        "{fast:?} {slow:?}"
    );
    let period = |c: &[f64]| (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64;
    let ratio = period(&slow) / period(&fast);
    assert!((ratio - 2.0).abs() < 1e-3 * 2.0, "frequency ratio {ratio}");

    let plant =
        Plant::<Shen2023, N>::with_stiffness_scale(1.5, &[], &[4.0, 4.0], Disturbance::None);
    let zeta: [f64; N] = [0.0, 0.0, 0.0, 0.3, -0.4, 0.0, 0.0, 0.0, 0.0];
    let m = mass_matrix::<Shen2023, N>(&zeta, 1.5, &mut PlantWorkspace::default());
    let reduced = reduced_mass(&m);
    let k = |source: &[f64; N]| -> [f64; 4] { std::array::from_fn(|i| source[5 + i]) };
    let model = held_modes::<6, 2, 4>(&reduced, &k(&Shen2023::STIFFNESS)).expect("modes");
    let truth = held_modes::<6, 2, 4>(&reduced, &k(&plant.stiffness)).expect("modes");
    for (i, (a, b)) in model.frequencies.iter().zip(&truth.frequencies).enumerate() {
        assert!(
            (b / a - 2.0).abs() < 1e-12,
            "held mode {i}: {b} vs {a} rad/s"
        );
    }
}

/// M* = M_νν − M_νb M_bb⁻¹ M_bν of a free-floating M (docs/model.md §3.1).
fn reduced_mass(m: &SMatrix<f64, N, N>) -> SMatrix<f64, 6, 6> {
    let mbb: SMatrix<f64, 3, 3> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let mbv: SMatrix<f64, 3, 6> = m.fixed_view::<3, 6>(0, 3).into_owned();
    let mvv: SMatrix<f64, 6, 6> = m.fixed_view::<6, 6>(3, 3).into_owned();
    mvv - mbv.transpose() * mbb.try_inverse().expect("M_bb") * mbv
}

/// The controller, its from-model design and its LQR weights are the model's whatever the
/// true stiffness.
#[test]
fn the_controller_keeps_the_model() {
    let path = workspace_root().join("scenarios/stiffness/ei1-w-ann-dm5.toml");
    let text = std::fs::read_to_string(&path).expect("scenario");
    let with = |extra: &str| {
        let t = text.replacen("[plant]", &format!("[plant]\n{extra}"), 1);
        Scenario::from_str(&t, "ei1.toml")
            .and_then(|sc| sc.run_config(&Shen2023.shape(), Shen2023.coordinates(), &Shen2023))
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let (nominal, scaled) = (with(""), with("stiffness_scale = [3.0, 0.25]"));
    assert_eq!(nominal.control, scaled.control);
    assert_eq!(scaled.stiffness_scale, vec![3.0, 0.25]);
}

/// A scale of exactly 1 is the model, bit for bit (k·1.0 = k).
#[test]
fn a_scale_of_one_changes_nothing() {
    let a = run(&free_vibration(
        "stiffness_scale = [1.0, 1.0]\ndamping = 0.01",
        &[],
    ));
    let b = run(&free_vibration("damping = 0.01", &[]));
    assert!(a.trajectory.to_csv() == b.trajectory.to_csv());
}

#[test]
fn a_single_damping_ratio_is_the_array_of_equal_ones() {
    let a = run(&free_vibration("damping = 0.02", &[]));
    let b = run(&free_vibration("damping = [0.02, 0.02, 0.02, 0.02]", &[]));
    assert!(a.trajectory.to_csv() == b.trajectory.to_csv());
    let e: Vec<f64> = column(&a, "energy");
    assert!(
        e[e.len() - 1] < 0.9 * e[0],
        "the ratio damps: {} → {} J",
        e[0],
        e[e.len() - 1]
    );
    let (mut sa, mut sb) = (a.summary, b.summary);
    sa.wall_s = 0.0;
    sb.wall_s = 0.0;
    assert_eq!(sa, sb);
}
