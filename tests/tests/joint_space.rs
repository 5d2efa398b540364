//! The joint-space model (docs/model.md §3) against the full system: same accelerations at zero
//! momentum, Ṁ* − 2H* skew with Ṁ* by finite differences, the Schur identity of eq. 9, and
//! the fast subsystem's frequencies against the full system's free vibration.

use flexarm::catalog::JointSpaceOf;
use flexarm::dynamics::joint_space::JointSpaceWorkspace;
use flexarm::dynamics::plant::{mass_matrix, Disturbance, Plant, PlantWorkspace};
use flexarm::sim::engine::zero_momentum;
use flexarm::GeneratedModel;
use flexarm_registry::{flexarm_model_shen2023 as paper, Shen2023};
use flexarm_tests::{random_state, rng};
use nalgebra::{DMatrix, SMatrix, SVector};

const N: usize = paper::DOF;
const NV: usize = paper::JOINTS + paper::MODES;
type Reduced = JointSpaceOf<Shen2023>;

fn nu_of(zeta: &[f64; N]) -> [f64; NV] {
    let mut nu = [0.0; NV];
    nu.copy_from_slice(&zeta[3..]);
    nu
}

#[test]
fn reduced_accelerations_equal_the_full_systems() {
    let mut r = rng(21);
    for payload in [0.0, 1.5, 6.0] {
        let plant = Plant::<Shen2023, N>::new(payload, &[], Disturbance::None);
        let reduced = Reduced::new(payload);
        let mut ws = JointSpaceWorkspace::default();
        for _ in 0..30 {
            let (zeta, mut zeta_dot) = random_state::<Shen2023, N>(&mut r);
            zero_momentum::<Shen2023, N>(&zeta, &mut zeta_dot, payload)
                .expect("base block invertible");
            let tau = [3.0, -1.5];
            let full = plant
                .accelerations(&mut PlantWorkspace::default(), 0.0, &zeta, &zeta_dot, &tau)
                .expect("solve");
            let (nu, nu_dot) = (nu_of(&zeta), nu_of(&zeta_dot));
            let (m, h) = reduced
                .mass_and_coriolis(&mut ws, &nu, &nu_dot)
                .expect("reduced model");
            let mut rhs = SVector::<f64, NV>::zeros();
            for i in 0..NV {
                let q = if i < 2 { tau[i] } else { 0.0 };
                rhs[i] = q - Shen2023::STIFFNESS[3 + i] * nu[i];
            }
            rhs -= h * SVector::<f64, NV>::from(nu_dot);
            let acc = m.cholesky().expect("M* positive definite").solve(&rhs);
            let scale = (0..NV).fold(1.0f64, |s, i| s.max(full[3 + i].abs()));
            for i in 0..NV {
                let err = (acc[i] - full[3 + i]).abs() / scale;
                assert!(
                    err < 1e-9,
                    "payload {payload}: ν̈[{i}] reduced {} vs full {} ({err:e})",
                    acc[i],
                    full[3 + i]
                );
            }
        }
    }
}

#[test]
fn reduced_mass_matrix_does_not_depend_on_the_base_pose() {
    let mut r = rng(22);
    let reduced = Reduced::new(2.0);
    let mut ws = JointSpaceWorkspace::default();
    for _ in 0..20 {
        let (zeta, _) = random_state::<Shen2023, N>(&mut r);
        let m = mass_matrix::<Shen2023, N>(&zeta, 2.0, &mut PlantWorkspace::default());
        let mbb: SMatrix<f64, 3, 3> = m.fixed_view::<3, 3>(0, 0).into_owned();
        let mbv: SMatrix<f64, 3, NV> = m.fixed_view::<3, NV>(0, 3).into_owned();
        let mvv: SMatrix<f64, NV, NV> = m.fixed_view::<NV, NV>(3, 3).into_owned();
        let schur = mvv - mbv.transpose() * mbb.try_inverse().expect("invertible") * mbv;
        let at_origin = reduced.mass(&mut ws, &nu_of(&zeta)).expect("reduced");
        let err = (schur - at_origin).abs().max() / at_origin.abs().max();
        assert!(err < 1e-12, "M* changes with the base pose by {err:e}");
    }
}

#[test]
fn mstar_dot_minus_2hstar_is_skew_with_finite_difference_mdot() {
    let mut r = rng(23);
    let reduced = Reduced::new(6.0);
    let mut ws = JointSpaceWorkspace::default();
    for _ in 0..20 {
        let (zeta, zeta_dot) = random_state::<Shen2023, N>(&mut r);
        let (nu, nu_dot) = (nu_of(&zeta), nu_of(&zeta_dot));
        let (_, h) = reduced
            .mass_and_coriolis(&mut ws, &nu, &nu_dot)
            .expect("reduced");
        let mut along = |step: f64| {
            let shifted: [f64; NV] = std::array::from_fn(|i| nu[i] + step * nu_dot[i]);
            reduced.mass(&mut ws, &shifted).expect("reduced")
        };
        let central = |h: f64, along: &mut dyn FnMut(f64) -> SMatrix<f64, NV, NV>| {
            (along(h) - along(-h)) / (2.0 * h)
        };
        let (d1, d2) = (central(1e-3, &mut along), central(5e-4, &mut along));
        let mdot = (d2 * 4.0 - d1) / 3.0;
        let s = mdot - h * 2.0;
        let scale = h.abs().max().max(1.0);
        let err = (s + s.transpose()).abs().max() / scale;
        assert!(err < 1e-9, "Ṁ* − 2H* not skew: {err:e}");
    }
}

#[test]
fn slow_inertia_is_the_schur_complement_of_the_inverse() {
    let reduced = Reduced::new(6.0);
    let mut ws = JointSpaceWorkspace::default();
    let mut r = rng(24);
    for _ in 0..20 {
        let (zeta, zeta_dot) = random_state::<Shen2023, N>(&mut r);
        let sp = reduced
            .singular_perturbation(&mut ws, &[zeta[3], zeta[4]], &[zeta_dot[3], zeta_dot[4]])
            .expect("sp");
        let rhs = sp.n_rr - sp.n_rf * sp.n_ff.try_inverse().expect("invertible") * sp.n_fr;
        let lhs = sp.m_rr.try_inverse().expect("invertible");
        let err = (lhs - rhs).abs().max() / lhs.abs().max();
        assert!(err < 1e-10, "M̄rr⁻¹ ≠ N̄rr − N̄rf N̄ff⁻¹ N̄fr: {err:e}");
        let (a, b) = sp.fast_system::<8>();
        assert_eq!(
            (a.nrows(), a.ncols(), b.nrows(), b.ncols()),
            (8, 8, 8, 2),
            "B_f = [0; N̄fr] (errata)"
        );
        assert!((b[(4, 0)] - sp.n_fr[(0, 0)]).abs() == 0.0 && b[(0, 0)] == 0.0);
        assert!(
            (sp.mu - 1.0 / Shen2023::STIFFNESS[7].sqrt()).abs() < 1e-15,
            "μ from the softest mode (q21)"
        );
    }
}

/// With q = 0 and the joints free (τ = 0) the fast subsystem's frequencies, √eig(N̄ff K), must
/// be the nonzero free-vibration frequencies of the full 9-coordinate system at rest.
#[test]
fn fast_subsystem_frequencies_are_the_full_systems() {
    for payload in [0.0, 6.0] {
        let reduced = Reduced::new(payload);
        let theta = [0.4, -0.7];
        let sp = reduced
            .singular_perturbation(&mut JointSpaceWorkspace::default(), &theta, &[0.0, 0.0])
            .expect("sp");
        let k = SMatrix::<f64, 4, 4>::from_fn(|i, j| {
            if i == j {
                Shen2023::STIFFNESS[5 + i]
            } else {
                0.0
            }
        });
        let mut fast: Vec<f64> = (sp.n_ff * k)
            .complex_eigenvalues()
            .iter()
            .map(|c| c.re.sqrt())
            .collect();
        fast.sort_by(f64::total_cmp);
        let mut zeta = [0.0; N];
        zeta[3] = theta[0];
        zeta[4] = theta[1];
        let m = mass_matrix::<Shen2023, N>(&zeta, payload, &mut PlantWorkspace::default());
        let l = DMatrix::from_fn(N, N, |i, j| m[(i, j)])
            .cholesky()
            .expect("M")
            .l();
        let li = l.try_inverse().expect("L invertible");
        let kf = DMatrix::from_fn(
            N,
            N,
            |i, j| if i == j { Shen2023::STIFFNESS[i] } else { 0.0 },
        );
        let mut full: Vec<f64> = (&li * kf * li.transpose())
            .symmetric_eigenvalues()
            .iter()
            .map(|x| x.max(0.0).sqrt())
            .collect();
        full.sort_by(f64::total_cmp);
        let full = &full[N - 4..];
        for (a, b) in fast.iter().zip(full) {
            assert!(
                (a - b).abs() < 1e-9 * b,
                "payload {payload}: fast ω {a} vs full {b}"
            );
        }
    }
}

/// z̄ of eq. 8 is where the fast equation (6) balances at μ = 0:
/// N̄ff K̃ z̄ = −(N̄fr H̄rr + N̄ff H̄fr) θ̇ + N̄fr (τ̄ − ξ).
#[test]
fn slow_manifold_balances_the_fast_equation() {
    let reduced = Reduced::new(1.5);
    let (theta, theta_dot) = ([0.3, 1.1], [0.4, -0.9]);
    let sp = reduced
        .singular_perturbation(&mut JointSpaceWorkspace::default(), &theta, &theta_dot)
        .expect("sp");
    let td = SVector::<f64, 2>::from(theta_dot);
    let tau = SVector::<f64, 2>::new(2.0, -0.7);
    let z = sp.z_bar(&td, &tau).expect("N̄ff invertible");
    let lhs = sp.n_ff * sp.k_tilde * z;
    let rhs = -(sp.n_fr * sp.h_rr + sp.n_ff * sp.h_fr) * td + sp.n_fr * tau;
    assert!((lhs - rhs).abs().max() < 1e-12 * rhs.abs().max());
    assert!(z.abs().max() > 0.0);
}

/// The slow/fast pieces (formed from selected partial derivatives) equal the blocks of the
/// full M*, H* at q = q̇ = 0.
#[test]
fn singular_perturbation_blocks_match_the_full_reduced_model() {
    let reduced = Reduced::new(6.0);
    let mut ws = JointSpaceWorkspace::default();
    let (theta, theta_dot) = ([0.7, -1.2], [0.9, -0.4]);
    let sp = reduced
        .singular_perturbation(&mut ws, &theta, &theta_dot)
        .expect("sp");
    let nu = [theta[0], theta[1], 0.0, 0.0, 0.0, 0.0];
    let nu_dot = [theta_dot[0], theta_dot[1], 0.0, 0.0, 0.0, 0.0];
    let (m, h) = reduced
        .mass_and_coriolis(&mut ws, &nu, &nu_dot)
        .expect("reduced");
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * m.abs().max();
    for i in 0..2 {
        for j in 0..2 {
            assert!(close(sp.m_rr[(i, j)], m[(i, j)]) && close(sp.h_rr[(i, j)], h[(i, j)]));
        }
    }
    for i in 0..4 {
        for j in 0..2 {
            assert!(
                close(sp.h_fr[(i, j)], h[(2 + i, j)]),
                "H̄fr[{i}][{j}]: {} vs {}",
                sp.h_fr[(i, j)],
                h[(2 + i, j)]
            );
        }
    }
}

/// Held-joint frequencies from the full 9-coordinate M (joint rows and columns removed, base
/// left free), by an eigen-solve independent of the reduction.
fn held_frequencies_full(theta: [f64; 2], payload: f64) -> Vec<f64> {
    let mut zeta = [0.0; N];
    zeta[3] = theta[0];
    zeta[4] = theta[1];
    let m = flexarm_tests::mass_matrix::<Shen2023, N>(&zeta, payload);
    let keep = [0, 1, 2, 5, 6, 7, 8];
    let mh = DMatrix::from_fn(7, 7, |i, j| m[keep[i]][keep[j]]);
    let kh = DMatrix::from_fn(7, 7, |i, j| {
        if i == j {
            Shen2023::STIFFNESS[keep[i]]
        } else {
            0.0
        }
    });
    let a = mh.try_inverse().expect("M invertible") * kh;
    let mut w: Vec<f64> = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.re > 1e-6)
        .map(|l| l.re.sqrt())
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

#[test]
fn held_joint_frequencies_match_the_full_system() {
    let mut ws = JointSpaceWorkspace::default();
    for payload in [1.0, 1.5, 6.0] {
        for theta in [[0.0, 0.0], [1.0, 1.0], [0.3, 2.0]] {
            let reduced = Reduced::new(payload).held_joint_frequencies(&mut ws, &theta);
            let full = held_frequencies_full(theta, payload);
            assert_eq!(full.len(), 4);
            for (a, b) in reduced.expect("frequencies").iter().zip(&full) {
                assert!((a - b).abs() < 1e-9 * b, "{payload} {theta:?}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn joint_inverse_dynamics_gives_the_asked_joint_accelerations() {
    // τ = S θ̈ + g applied to the full 9-coordinate plant at zero momentum makes the joints
    // accelerate at exactly θ̈, whatever the modes do.
    let mut r = rng(33);
    for payload in [1.5, 6.0] {
        let plant = Plant::<Shen2023, N>::new(payload, &[], Disturbance::None);
        let reduced = Reduced::new(payload);
        let mut ws = JointSpaceWorkspace::default();
        for k in 0..20 {
            let (zeta, mut zeta_dot) = random_state::<Shen2023, N>(&mut r);
            zero_momentum::<Shen2023, N>(&zeta, &mut zeta_dot, payload)
                .expect("base block invertible");
            let target = SVector::<f64, 2>::new(0.7 - 0.1 * k as f64, -1.3 + 0.2 * k as f64);
            let (s, g) = reduced
                .joint_inverse_dynamics(&mut ws, &nu_of(&zeta), &nu_of(&zeta_dot))
                .expect("inverse dynamics");
            let tau = s * target + g;
            let acc = plant
                .accelerations(
                    &mut PlantWorkspace::default(),
                    0.0,
                    &zeta,
                    &zeta_dot,
                    &[tau[0], tau[1]],
                )
                .expect("solve");
            for i in 0..2 {
                let err = (acc[3 + i] - target[i]).abs();
                assert!(
                    err < 1e-9 * (1.0 + target[i].abs()),
                    "{payload} kg, joint {i}: {err:e}"
                );
            }
        }
    }
}
