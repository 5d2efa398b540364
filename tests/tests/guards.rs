//! Numerical guards: each ill-conditioned, non-finite or diverging case ends in a typed error or
//! a counted, reported skip, never in a silently wrong number. One regression test per guard:
//! the payload estimator (runtime/src/control/payload_estimator.rs), the CARE solver
//! (runtime/src/numerics/riccati.rs) and the simulator's divergence stop
//! (runtime/src/sim/engine.rs).

use flexarm::catalog::AnyModel;
use flexarm::control::payload_estimator::{EstimatorSettings, PayloadEstimator, UpdateStatus};
use flexarm::dynamics::plant::{Disturbance, Plant};
use flexarm::numerics::integrator::State;
use flexarm::numerics::riccati::{solve_care, solve_care_warm, CareSolution, RiccatiError};
use flexarm::scenario::Scenario;
use flexarm::sim::engine::{run_with, Driver, Failure, Outcome, SimError};
use flexarm::sim::output::write_outputs;
use flexarm::GeneratedModel;
use flexarm_registry::run_scenario;
use flexarm_registry::Shen2023;
use nalgebra::{Matrix2, Matrix3, SMatrix, Vector3};
use std::path::PathBuf;

// ---------------------------------------------------------------------------------------------
// Payload estimator

fn settings() -> EstimatorSettings {
    EstimatorSettings {
        initial: 1.0,
        covariance: 2000.0,
        forgetting: 1.0,
        row_weights: vec![1.0; 3],
        min_excitation: 1e-12,
        max_covariance: 1e8,
        range: (0.0, 100.0),
        detection: None,
    }
}

/// A well-excited sample of η = m·φ.
fn sample(k: usize, m: f64) -> ([f64; 3], [f64; 3]) {
    let phi = [
        1.0 + 0.5 * (k as f64).sin(),
        0.3 * (0.7 * k as f64).cos(),
        0.2,
    ];
    (phi, phi.map(|p| m * p))
}

#[test]
fn estimator_skips_and_counts_non_finite_samples() {
    // The same run with and without bad samples (NaN or ±∞ in φ or η, one row at a time):
    // the bad ones must change nothing, so both end on the same bits.
    let mut clean = PayloadEstimator::new(settings());
    let mut dirty = PayloadEstimator::new(settings());
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    let mut injected = 0;
    for k in 0..60 {
        let (phi, eta) = sample(k, 6.0);
        assert_eq!(clean.update_checked(&phi, &eta), UpdateStatus::Updated);
        assert_eq!(dirty.update_checked(&phi, &eta), UpdateStatus::Updated);
        if k % 3 == 0 {
            let (mut p, mut e) = (phi, eta);
            let (row, value, in_phi) = ((k / 3) % 3, bad[(k / 9) % 3], (k / 3) % 2 == 0);
            if in_phi {
                p[row] = value;
            } else {
                e[row] = value;
            }
            let before = (dirty.estimate, dirty.covariance);
            assert_eq!(dirty.update_checked(&p, &e), UpdateStatus::NonFinite);
            assert_eq!(dirty.status, UpdateStatus::NonFinite);
            assert_eq!((dirty.estimate, dirty.covariance), before);
            // Σwφ² is reported as NaN when φ itself was bad.
            assert_eq!(dirty.excitation.is_nan(), in_phi, "{}", dirty.excitation);
            injected += 1;
        }
    }
    assert_eq!(dirty.estimate.to_bits(), clean.estimate.to_bits());
    assert_eq!(dirty.covariance.to_bits(), clean.covariance.to_bits());
    assert_eq!(
        (dirty.non_finite, dirty.skipped, dirty.updates),
        (injected, injected, clean.updates)
    );
    // (The prior's weight 1/N0 still biases 60 samples by ~4e-5.)
    assert!((dirty.estimate - 6.0).abs() < 1e-3, "{}", dirty.estimate);
    // The plain `update` takes the same path and returns the (unchanged) estimate.
    assert_eq!(
        dirty.update(&[f64::NAN, 1.0, 1.0], &[6.0, 6.0, 6.0]),
        clean.estimate
    );
    assert_eq!(dirty.non_finite, injected + 1);
}

#[test]
fn estimator_skips_an_update_that_would_overflow() {
    // Finite rows whose update overflows: a huge covariance and residual with an excitation
    // just above the threshold. Clamping ∞ would report the range's upper end as the estimate.
    let mut s = settings();
    s.covariance = 1e15;
    s.max_covariance = 1e15;
    let mut e = PayloadEstimator::new(s);
    let status = e.update_checked(&[1e-6, 0.0, 0.0], &[1e308, 0.0, 0.0]);
    assert_eq!(status, UpdateStatus::NonFinite);
    assert_eq!((e.estimate, e.covariance), (1.0, 1e15));
    assert_eq!(e.non_finite, 1);
}

#[test]
fn estimator_reports_low_excitation() {
    let mut e = PayloadEstimator::new(settings());
    let status = e.update_checked(&[1e-7, 0.0, 0.0], &[5.0, 5.0, 5.0]);
    assert_eq!(status, UpdateStatus::LowExcitation);
    assert_eq!((e.estimate, e.covariance), (1.0, 2000.0));
    assert_eq!((e.low_excitation, e.skipped, e.updates), (1, 1, 0));
    assert!((e.excitation - 1e-14).abs() < 1e-28, "{}", e.excitation);
    // All-zero rows (no motion) likewise.
    assert_eq!(
        e.update_checked(&[0.0; 3], &[0.0; 3]),
        UpdateStatus::LowExcitation
    );
    assert_eq!(e.low_excitation, 2);
}

#[test]
fn strong_excitation_neither_freezes_nor_reverses_the_estimator() {
    // Regression: eq. 17's N − KφN cancels when N·φᵀWφ is large. At N = 1e8 (the default
    // max_covariance) and φᵀWφ ≈ 1.07e8 it gave N' = −1.5e-8 (the exact value is +9.3e-9),
    // at φᵀWφ = 1e10 exactly 0, after which the estimator never moves again, forgetting or not.
    for pp in [1.0715193052376093e8_f64, 1e10, 1e14] {
        let mut s = settings();
        s.covariance = 1e8;
        s.forgetting = 0.95;
        let mut e = PayloadEstimator::new(s);
        // One strongly excited sample at the old payload, 1.5 kg …
        let phi = [pp.sqrt(), 0.0, 0.0];
        e.update_checked(&phi, &phi.map(|p| 1.5 * p));
        let exact = 1.0 / (1.0 / 1e8 + pp) / 0.95;
        assert!(
            e.covariance > 0.0 && (e.covariance - exact).abs() <= 1e-12 * exact,
            "φᵀWφ = {pp:e}: N = {:e}, exact {exact:e}",
            e.covariance
        );
        assert!((e.estimate - 1.5).abs() < 1e-6, "{}", e.estimate);
        // … then the payload becomes 6 kg: forgetting must let the estimate follow (the sample's
        // information, up to 1e14, decays as 0.95ᵏ against a steady ≈ 22 of the new samples).
        for k in 0..1000 {
            let (phi, eta) = sample(k, 6.0);
            e.update_checked(&phi, &eta);
            assert!(
                e.covariance > 0.0,
                "φᵀWφ = {pp:e}, sample {k}: N = {:e}",
                e.covariance
            );
        }
        assert!(
            (e.estimate - 6.0).abs() < 1e-6,
            "φᵀWφ = {pp:e}: m̂ = {} (frozen or reversed)",
            e.estimate
        );
        assert_eq!(e.non_finite + e.low_excitation + e.saturated, 0);
    }
}

#[test]
fn covariance_blow_up_is_capped_and_counted() {
    // Forgetting with excitation barely above the threshold: N grows by 1/λ per sample until
    // max_covariance holds it.
    let mut s = settings();
    s.forgetting = 0.9;
    s.max_covariance = 1e6;
    let mut e = PayloadEstimator::new(s);
    for _ in 0..200 {
        assert_eq!(
            e.update_checked(&[1e-5, 0.0, 0.0], &[1e-5, 0.0, 0.0]),
            UpdateStatus::Updated
        );
        assert!(e.covariance <= 1e6 && e.covariance > 0.0);
    }
    assert_eq!(e.covariance, 1e6);
    // 2000·0.9⁻ᵏ passes 1e6 after 59 samples.
    assert!(e.covariance_capped > 100, "{}", e.covariance_capped);
    // A well-excited sample afterwards still gives a sane estimate.
    let (phi, eta) = sample(0, 6.0);
    e.update_checked(&phi, &eta);
    assert!((e.estimate - 6.0).abs() < 1e-3, "{}", e.estimate);
}

#[test]
fn estimate_outside_the_physical_range_is_reported() {
    let mut e = PayloadEstimator::new(settings());
    assert_eq!(
        e.update_checked(&[1.0, 0.0, 0.0], &[-100.0, 0.0, 0.0]),
        UpdateStatus::Saturated
    );
    assert_eq!((e.estimate, e.saturated, e.updates), (0.0, 1, 1));
    assert_eq!(
        e.update_checked(&[1.0, 0.0, 0.0], &[1e6, 0.0, 0.0]),
        UpdateStatus::Saturated
    );
    assert_eq!((e.estimate, e.saturated), (100.0, 2));
}

#[test]
#[should_panic(expected = "payload estimator: 3 regressor rows, 2 measurement rows")]
fn mismatched_rows_are_a_clear_panic() {
    PayloadEstimator::new(settings()).update(&[1.0; 3], &[1.0; 2]);
}

// ---------------------------------------------------------------------------------------------
// Riccati solver

/// A lightly damped oscillator pair with two inputs: a well-posed reference problem.
fn care_problem() -> (Matrix2<f64>, Matrix2<f64>, Matrix2<f64>, Matrix2<f64>) {
    (
        Matrix2::new(0.0, 1.0, -2.0, -0.1),
        Matrix2::identity(),
        Matrix2::identity(),
        Matrix2::identity(),
    )
}

#[test]
fn care_rejects_non_finite_input_naming_the_argument() {
    let (a, b, q, r) = care_problem();
    let solution = solve_care(&a, &b, &q, &r).expect("well-posed");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (name, (i, j)) in [("A", (1, 0)), ("B", (0, 1)), ("Q", (1, 1)), ("R", (0, 0))] {
            let (mut a, mut b, mut q, mut r) = (a, b, q, r);
            match name {
                "A" => a[(i, j)] = bad,
                "B" => b[(i, j)] = bad,
                "Q" => q[(i, j)] = bad,
                _ => r[(i, j)] = bad,
            }
            let want = RiccatiError::NonFinite { argument: name };
            assert_eq!(solve_care(&a, &b, &q, &r), Err(want), "{bad} in {name}");
            assert_eq!(
                solve_care_warm(&a, &b, &q, &r, &solution),
                Err(want),
                "{bad} in {name}, warm start"
            );
        }
    }
}

#[test]
fn care_rejects_singular_or_indefinite_r() {
    let (a, b, q, _) = care_problem();
    let not_pd = Err(RiccatiError::NotPositiveDefinite { matrix: "R" });
    let cases = [
        ("indefinite", Matrix2::new(1.0, 0.0, 0.0, -1.0)),
        ("exactly singular", Matrix2::new(1.0, 1.0, 1.0, 1.0)),
        // Singular, but rounding leaves a Cholesky pivot of 1.1e-16 > 0: formerly a
        // `Singular { step: "Cayley transform of A − BK (Newton step)" }` from deep inside.
        ("singular up to rounding", Matrix2::new(0.1, 0.3, 0.3, 0.9)),
        // Condition 4e13: formerly `Singular { step: "A − γI or W_γ (SDA start) …" }`.
        ("ill-conditioned", Matrix2::new(1.0, 1.0, 1.0, 1.0 + 1e-13)),
        ("zero", Matrix2::zeros()),
    ];
    for (what, r) in cases {
        assert_eq!(solve_care(&a, &b, &q, &r), not_pd, "R {what}");
    }
    // The guard is invariant under diagonal scaling: a badly scaled but well-conditioned R
    // (κ = 1e12 before scaling) still solves.
    let r = Matrix2::new(1e6, 0.0, 0.0, 1e-6);
    let s = solve_care(&a, &b, &q, &r).expect("diagonal R with spread weights");
    assert!(s.k.iter().all(|x| x.is_finite()));
}

#[test]
fn care_rejects_indefinite_q() {
    let (a, b, _, r) = care_problem();
    let not_psd = Err(RiccatiError::NotPositiveSemidefinite { matrix: "Q" });
    // Diagonal with a negative weight: formerly `NoConvergence { residual: NaN }`.
    assert_eq!(
        solve_care(&a, &b, &Matrix2::new(1.0, 0.0, 0.0, -0.5), &r),
        not_psd
    );
    // Eigenvalues 3 and −1, positive diagonal: formerly accepted, with a gain returned.
    assert_eq!(
        solve_care(&a, &b, &Matrix2::new(1.0, 2.0, 2.0, 1.0), &r),
        not_psd
    );
    let (_, _, q, _) = care_problem();
    let s = solve_care(&a, &b, &q, &r).expect("well-posed");
    assert_eq!(
        solve_care_warm(&a, &b, &Matrix2::new(1.0, 2.0, 2.0, 1.0), &r, &s),
        not_psd
    );
    // Semidefinite weights are fine, including a rank-one Q = ccᵀ whose computed eigenvalue
    // 0 may come out at −1e-17 by rounding.
    let c = Vector3::new(0.3, -1.7, 2.9);
    let q3 = c * c.transpose();
    let a3 = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -1.0, -2.0, -3.0);
    let b3 = Matrix3::identity();
    let s = solve_care(&a3, &b3, &q3, &Matrix3::identity());
    assert!(
        !matches!(s, Err(RiccatiError::NotPositiveSemidefinite { .. })),
        "{s:?}"
    );
    let q_diag = Matrix2::new(1.0, 0.0, 0.0, 0.0);
    let s = solve_care(&Matrix2::new(1.0, 1.0, 0.0, 1.0), &b, &q_diag, &r)
        .expect("semidefinite Q with (Q, A) detectable");
    assert!(s.k.iter().all(|x| x.is_finite()));
}

#[test]
fn care_rejects_a_non_stabilisable_pair() {
    // Mode 1 (growth rate 0.5) is reached by no input.
    let a = Matrix3::new(0.5, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0, -2.0);
    let b = SMatrix::<f64, 3, 1>::new(0.0, 0.0, 1.0);
    let (q, r) = (Matrix3::identity(), SMatrix::<f64, 1, 1>::new(1.0));
    let e = solve_care(&a, &b, &q, &r).expect_err("not stabilisable");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
    let stable_guess = CareSolution {
        p: Matrix3::identity(),
        k: SMatrix::<f64, 1, 3>::zeros(),
        residual: 0.0,
        iterations: 0,
    };
    let e = solve_care_warm(&a, &b, &q, &r, &stable_guess).expect_err("not stabilisable");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
    // No input at all: the same.
    let e = solve_care(&a, &SMatrix::<f64, 3, 1>::zeros(), &q, &r).expect_err("B = 0");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
}

#[test]
fn care_never_returns_a_non_finite_gain() {
    // Badly scaled problems end in an error or in a finite, verified gain.
    let (a, b, q, r) = care_problem();
    for s in [1e-150, 1e-30, 1e30, 1e150, 1e200] {
        for (what, result) in [
            ("A", solve_care(&(a * s), &b, &q, &r)),
            ("B", solve_care(&a, &(b * s), &q, &r)),
            ("Q", solve_care(&a, &b, &(q * s), &r)),
            ("R", solve_care(&a, &b, &q, &(r * s))),
        ] {
            if let Ok(sol) = result {
                assert!(
                    sol.k.iter().chain(sol.p.iter()).all(|x| x.is_finite()),
                    "{what} × {s:e}: {sol:?}"
                );
                assert!(sol.residual <= flexarm::numerics::riccati::TOLERANCE);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Simulator

const SCENARIO: &str = r#"
model = "shen2023"
duration = 2.0
control_rate = 100.0
output_rate = 100.0
[plant]
payload = 6.0
[integrator]
kind = "rk4"
"#;

fn scenario(text: &str) -> Scenario {
    Scenario::from_str(text, "guards.toml").unwrap_or_else(|e| panic!("{e}"))
}

/// Joint torques `value` on joint `joint` (0-based) from sample `from` on, zero before.
struct Kick {
    from: usize,
    joint: usize,
    value: f64,
}

impl Driver<9> for Kick {
    fn torques(
        &mut self,
        k: usize,
        _t: f64,
        _y: &State<9>,
        tau: &mut [f64],
    ) -> Result<(), Failure> {
        tau.fill(0.0);
        if k >= self.from {
            tau[self.joint] = self.value;
        }
        Ok(())
    }
}

fn run_kick(sc: &Scenario, mut kick: Kick) -> Result<Outcome, SimError> {
    let plant = Plant::<Shen2023, 9>::new(sc.run.payload, &sc.run.damping, Disturbance::None);
    let config = sc.run_config(&Shen2023.shape(), Shen2023.coordinates(), &Shen2023)?;
    run_with(&config, &plant, &mut kick, &mut |_, _| {})
}

/// The quantities a failure may name: a coordinate or its rate, a torque, the mass matrix.
fn names_a_quantity(message: &str) -> bool {
    message.contains("mass matrix")
        || message.contains("tau")
        || message.contains("exceeds 1e6")
        || Shen2023::COORDINATES.iter().any(|c| {
            message.contains(&format!("{c} is not finite"))
                || message.contains(&format!("{c}_dot is not finite"))
        })
}

/// Asserts a `Failed` error at a sample instant in `[from, to]` that names a quantity, and
/// that its message starts with that time.
fn assert_failed(result: Result<Outcome, SimError>, rate: f64, from: f64, to: f64) -> String {
    let e = match result {
        Ok(o) => panic!("the run succeeded ({} rows)", o.summary.rows),
        Err(e) => e,
    };
    let text = e.to_string();
    let SimError::Failed { time, failure } = e else {
        panic!("not a run failure: {text}");
    };
    let message = failure.to_string();
    assert!(
        (from..=to).contains(&time) && (time * rate - (time * rate).round()).abs() < 1e-9,
        "time {time} not a sample instant in [{from}, {to}]: {text}"
    );
    assert!(text.starts_with(&format!("t = {time} s: ")), "{text}");
    assert!(names_a_quantity(&message), "no quantity named: {text}");
    message
}

#[test]
fn non_finite_torque_stops_the_run_at_its_sample() {
    let sc = scenario(SCENARIO);
    for (joint, value) in [(0, f64::NAN), (1, f64::INFINITY)] {
        let message = assert_failed(
            run_kick(
                &sc,
                Kick {
                    from: 25,
                    joint,
                    value,
                },
            ),
            100.0,
            0.25,
            0.25,
        );
        assert_eq!(
            message,
            format!("the controller's torque tau{} is not finite", joint + 1)
        );
    }
}

#[test]
fn diverging_plant_stops_with_time_and_quantity() {
    // An absurd torque from t = 0.1 s: the state overflows within a step or two, with either
    // integrator, and the run stops there rather than writing infinities.
    let rk4 = scenario(SCENARIO);
    let dp = scenario(&SCENARIO.replace(
        "kind = \"rk4\"",
        "kind = \"dormand-prince\"\nrtol = 1e-8\natol = 1e-10",
    ));
    for sc in [&rk4, &dp] {
        for value in [1e30, 1e150, 1e300] {
            assert_failed(
                run_kick(
                    sc,
                    Kick {
                        from: 10,
                        joint: 0,
                        value,
                    },
                ),
                100.0,
                0.1,
                0.13,
            );
        }
    }
    // Absurd initial rates are refused by the scenario itself, beyond the sin/cos range.
    let text = format!("{SCENARIO}[initial]\nzeta_dot = [0, 0, 0, 0, 0, 0, 0, 1e200, 0]\n");
    let e = Scenario::from_str(&text, "kick.toml").expect_err("out of range");
    assert!(
        e.to_string()
            .contains("initial.zeta_dot[7]: must be within ±1e6"),
        "{e}"
    );
}

#[test]
fn divergence_names_the_coordinate() {
    // Rates just inside the accepted range carry the state past ±1e6 within a second; the run
    // stops naming the coordinate, not with a singular-matrix message.
    let text = format!("{SCENARIO}[initial]\nzeta_dot = [9e5, 0, 0, 0, 0, 0, 0, 0, 0]\n");
    let message = assert_failed(
        run_scenario(&scenario(&text), &mut |_, _| {}),
        100.0,
        0.0,
        2.0,
    );
    assert!(
        message.starts_with("|x0| = ") && message.contains("exceeds 1e6"),
        "{message}"
    );
}

#[test]
fn failed_run_writes_no_file() {
    // The CLI's sequence (runtime/cli/src/main.rs: run the model, then write_outputs only on
    // success; runtime/cli/tests/simulate_cli.rs checks the binary itself): a diverging scenario
    // leaves the output directory without trajectory.csv or summary.json.
    let text = SCENARIO
        .replace("duration = 2.0", "duration = 5.0")
        .replace(
            "control_rate = 100.0\noutput_rate = 100.0",
            "control_rate = 20.0\noutput_rate = 20.0",
        )
        + "[input]\nkind = \"constant\"\ntorque = [300.0, 300.0]\n";
    let dir =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("guards-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let result = run_scenario(&scenario(&text), &mut |_, _| {})
        .and_then(|outcome| write_outputs(&dir, &outcome).map(|()| outcome));
    assert_failed(result, 20.0, 0.05, 5.0);
    for name in [
        "trajectory.csv",
        "summary.json",
        ".trajectory.csv.tmp",
        ".summary.json.tmp",
    ] {
        assert!(!dir.join(name).exists(), "{name} written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
