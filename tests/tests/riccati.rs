//! The CARE solver (runtime/src/numerics/riccati.rs): SLICOT's SB02MD example, the paper's fast system
//! (docs/model.md §4–5) at 20 configurations, cold against warm starts, random stabilisable systems,
//! and the cases that must fail: non-stabilisable pairs, undamped modes Q does not see, bad input.

use flexarm::catalog::JointSpaceOf;
use flexarm::dynamics::joint_space::JointSpaceWorkspace;
use flexarm::numerics::riccati::{
    solve_care, solve_care_warm, CareSolution, RiccatiError, TOLERANCE,
};
use flexarm_registry::Shen2023;
use flexarm_tests::rng;
use nalgebra::{Cholesky, DMatrix, Matrix2, SMatrix, Vector2};
use rand::Rng;

type Fast = (SMatrix<f64, 8, 8>, SMatrix<f64, 8, 2>);

/// A_f, B_f of eq. 43 (with the errata) at θ, θ̇ = 0.
fn fast_system(payload: f64, theta: [f64; 2]) -> Fast {
    let model = JointSpaceOf::<Shen2023>::new(payload);
    let sp = model
        .singular_perturbation(&mut JointSpaceWorkspace::default(), &theta, &[0.0, 0.0])
        .expect("mass matrix positive definite");
    let (a, b) = sp.fast_system::<8>();
    (
        SMatrix::from_fn(|i, j| a[(i, j)]),
        SMatrix::from_fn(|i, j| b[(i, j)]),
    )
}

/// docs/model.md §4: Q = diag(100, 10, …, 10), R = diag(100, 10).
fn paper_weights() -> (SMatrix<f64, 8, 8>, Matrix2<f64>) {
    let mut q = SMatrix::<f64, 8, 8>::identity() * 10.0;
    q[(0, 0)] = 100.0;
    (q, Matrix2::from_diagonal(&Vector2::new(100.0, 10.0)))
}

/// Independent checks of a solution: residual, symmetry, P ≻ 0 (nalgebra's Cholesky),
/// K = R⁻¹BᵀP, and the eigenvalues of A − BK (nalgebra's Schur) in the open left half-plane.
fn check<const NX: usize, const NU: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
    s: &CareSolution<NX, NU>,
) -> f64 {
    let p = s.p;
    // PBR⁻¹BᵀP as (BᵀP)ᵀR⁻¹(BᵀP): (PG)P loses ‖P‖²‖G‖ε to cancellation.
    let y = b.transpose() * p;
    let pgp = y.transpose() * r.try_inverse().expect("R invertible") * y;
    let residual = (a.transpose() * p + p * a - pgp + q).norm() / q.norm();
    assert!(
        residual <= TOLERANCE,
        "{NX}×{NU}: residual {residual:e} (reported {:e}), ‖P‖ {:e}",
        s.residual,
        p.norm()
    );
    assert!(
        s.residual <= TOLERANCE,
        "reported {:e} (recomputed {residual:e})",
        s.residual
    );
    assert!(
        (p - p.transpose()).norm() <= 1e-14 * p.norm(),
        "P not symmetric"
    );
    assert!(Cholesky::new(p).is_some(), "P not positive definite");
    let k = r.try_inverse().unwrap() * b.transpose() * p;
    assert!((k - s.k).norm() <= 1e-10 * k.norm(), "K ≠ R⁻¹BᵀP");
    let f = DMatrix::from_fn(NX, NX, |i, j| (a - b * s.k)[(i, j)]);
    let worst = f
        .complex_eigenvalues()
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(worst < 0.0, "A − BK not Hurwitz: max Re λ = {worst:e}");
    residual
}

#[test]
fn slicot_sb02md_example() {
    // SB02MD documentation: A = [0 1; 0 0], Q = diag(1, 2), G = BR⁻¹Bᵀ = diag(0, 1).
    let a = Matrix2::new(0.0, 1.0, 0.0, 0.0);
    let b = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
    let q = Matrix2::new(1.0, 0.0, 0.0, 2.0);
    let r = SMatrix::<f64, 1, 1>::new(1.0);
    let s = solve_care(&a, &b, &q, &r).expect("solves");
    let x = Matrix2::new(2.0, 1.0, 1.0, 2.0);
    assert!((s.p - x).amax() <= 1e-12, "P = {}", s.p);
    check(&a, &b, &q, &r, &s);
    let warm = solve_care_warm(&a, &b, &q, &r, &s).expect("solves");
    assert_eq!(
        warm.iterations, 0,
        "an exact previous solution needs no step"
    );
    assert!((warm.p - x).amax() <= 1e-12);
}

#[test]
fn paper_fast_system_at_20_configurations_cold_and_warm() {
    let (q, r) = paper_weights();
    let mut previous: Option<CareSolution<8, 2>> = None;
    let mut worst = 0.0_f64;
    // Along the paper's desired path θd(t) = [cos 0.2πt, 1 + sin 0.2πt], t = 0, 0.5, …, 9.5 s,
    // at the true payload of the ΔM = 5 case.
    for i in 0..20 {
        let t = 0.5 * i as f64;
        let w = 0.2 * std::f64::consts::PI;
        let (a, b) = fast_system(6.0, [(w * t).cos(), 1.0 + (w * t).sin()]);
        let cold = solve_care(&a, &b, &q, &r).unwrap_or_else(|e| panic!("t = {t}: {e}"));
        worst = worst.max(check(&a, &b, &q, &r, &cold));
        if let Some(prev) = previous {
            let warm = solve_care_warm(&a, &b, &q, &r, &prev).unwrap_or_else(|e| panic!("{e}"));
            check(&a, &b, &q, &r, &warm);
            let diff = (warm.p - cold.p).norm() / cold.p.norm();
            assert!(diff <= 1e-9, "t = {t}: warm P differs by {diff:e}");
        }
        previous = Some(cold);
    }
    assert!(worst <= 1e-10, "largest residual {worst:e}");
}

#[test]
fn paper_fast_system_other_payloads_and_nearby_warm_starts() {
    let (q, r) = paper_weights();
    for payload in [0.0, 1.0, 1.5] {
        let (a, b) = fast_system(payload, [0.3, 0.8]);
        let cold = solve_care(&a, &b, &q, &r).expect("solves");
        check(&a, &b, &q, &r, &cold);
        for delta in [1e-4, 1e-3, 1e-2] {
            let (a1, b1) = fast_system(payload, [0.3 + delta, 0.8 - delta]);
            let warm = solve_care_warm(&a1, &b1, &q, &r, &cold).expect("solves");
            check(&a1, &b1, &q, &r, &warm);
            let reference = solve_care(&a1, &b1, &q, &r).expect("solves");
            assert!((warm.p - reference.p).norm() <= 1e-9 * reference.p.norm());
            assert!(warm.iterations <= 6, "{} Newton steps", warm.iterations);
        }
    }
}

#[test]
fn non_stabilisable_pair_is_an_error() {
    // The unstable mode 1 is not reached by the input: no gain can stabilise it.
    let a = Matrix2::new(1.0, 0.0, 0.0, -1.0);
    let b = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
    let (q, r) = (Matrix2::identity(), SMatrix::<f64, 1, 1>::new(1.0));
    let e = solve_care(&a, &b, &q, &r).expect_err("not stabilisable");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
    let bogus = CareSolution {
        p: Matrix2::identity(),
        k: SMatrix::<f64, 1, 2>::zeros(),
        residual: 0.0,
        iterations: 0,
    };
    let e = solve_care_warm(&a, &b, &q, &r, &bogus).expect_err("not stabilisable");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
}

#[test]
fn undetectable_cases_behave_as_documented() {
    let (b, r) = (Matrix2::identity(), Matrix2::identity());
    // An unstable mode Q does not see: SDA alone converges to the non-stabilising P₁₁ = 0; the
    // regularised Newton restart finds the stabilising P = diag(2, √2 − 1).
    let a = Matrix2::new(1.0, 0.0, 0.0, -1.0);
    let q = Matrix2::new(0.0, 0.0, 0.0, 1.0);
    let s = solve_care(&a, &b, &q, &r).expect("stabilising solution exists");
    let expected = Matrix2::new(2.0, 0.0, 0.0, 2f64.sqrt() - 1.0);
    assert!((s.p - expected).amax() <= 1e-10, "P = {}", s.p);
    // A stable mode Q does not see: the stabilising P is only semidefinite.
    let a = Matrix2::new(-1.0, 0.0, 0.0, -2.0);
    let e = solve_care(&a, &b, &q, &r).expect_err("P singular");
    assert_eq!(e, RiccatiError::NotPositiveDefinite { matrix: "P" });
    // An undamped mode Q does not see: the Hamiltonian has imaginary eigenvalues, no stabilising
    // solution exists (only its limit P = 0).
    let a = Matrix2::new(0.0, 1.0, -1.0, 0.0);
    let b1 = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
    let e = solve_care(&a, &b1, &Matrix2::zeros(), &SMatrix::<f64, 1, 1>::new(1.0))
        .expect_err("no stabilising solution");
    assert!(matches!(e, RiccatiError::NotStabilising { .. }), "{e:?}");
}

/// A random system with B full column rank (so (A, B) is controllable almost surely),
/// Q = CᵀC + I, R = DᵀD + I.
fn random_problem<const NX: usize, const NU: usize>(
    r: &mut impl Rng,
) -> (
    SMatrix<f64, NX, NX>,
    SMatrix<f64, NX, NU>,
    SMatrix<f64, NX, NX>,
    SMatrix<f64, NU, NU>,
) {
    let a = SMatrix::<f64, NX, NX>::from_fn(|_, _| r.gen_range(-1.0..1.0));
    let b = SMatrix::<f64, NX, NU>::from_fn(|_, _| r.gen_range(-1.0..1.0));
    let c = SMatrix::<f64, NX, NX>::from_fn(|_, _| r.gen_range(-1.0..1.0));
    let d = SMatrix::<f64, NU, NU>::from_fn(|_, _| r.gen_range(-1.0..1.0));
    let q = c.transpose() * c + SMatrix::<f64, NX, NX>::identity();
    let rr = d.transpose() * d + SMatrix::<f64, NU, NU>::identity();
    (a, b, q, rr)
}

fn random_systems<const NX: usize, const NU: usize>(seed: u64) {
    let mut r = rng(seed);
    for _ in 0..20 {
        let (a, b, q, rr) = random_problem::<NX, NU>(&mut r);
        let s = solve_care(&a, &b, &q, &rr).unwrap_or_else(|e| panic!("{NX}×{NU}: {e}"));
        check(&a, &b, &q, &rr, &s);
        // A warm start after a small change of A.
        let a1 = a + SMatrix::<f64, NX, NX>::from_fn(|_, _| r.gen_range(-1e-3..1e-3));
        let warm = solve_care_warm(&a1, &b, &q, &rr, &s).expect("solves");
        check(&a1, &b, &q, &rr, &warm);
    }
}

#[test]
fn random_stabilisable_systems() {
    random_systems::<1, 1>(1);
    random_systems::<2, 1>(2);
    random_systems::<4, 2>(3);
    random_systems::<6, 2>(4);
    random_systems::<8, 3>(5);
    random_systems::<12, 4>(6);
}

#[test]
fn bad_input_is_rejected() {
    let (a, b) = fast_system(6.0, [0.3, 0.8]);
    let (q, r) = paper_weights();
    let mut a_nan = a;
    a_nan[(3, 2)] = f64::NAN;
    assert_eq!(
        solve_care(&a_nan, &b, &q, &r).unwrap_err(),
        RiccatiError::NonFinite { argument: "A" }
    );
    let mut b_inf = b;
    b_inf[(5, 1)] = f64::INFINITY;
    assert_eq!(
        solve_care(&a, &b_inf, &q, &r).unwrap_err(),
        RiccatiError::NonFinite { argument: "B" }
    );
    let r_indefinite = Matrix2::new(1.0, 0.0, 0.0, -1.0);
    assert_eq!(
        solve_care(&a, &b, &q, &r_indefinite).unwrap_err(),
        RiccatiError::NotPositiveDefinite { matrix: "R" }
    );
    let mut q_asym = q;
    q_asym[(0, 1)] = 1.0;
    assert_eq!(
        solve_care(&a, &b, &q_asym, &r).unwrap_err(),
        RiccatiError::NotSymmetric { argument: "Q" }
    );
    // A non-finite previous solution only costs the warm start: the cold solve takes over.
    let s = solve_care(&a, &b, &q, &r).expect("solves");
    let broken = CareSolution {
        p: SMatrix::<f64, 8, 8>::from_element(f64::NAN),
        ..s
    };
    let warm = solve_care_warm(&a, &b, &q, &r, &broken).expect("falls back to the cold solve");
    assert_eq!(warm.p, s.p);
}
