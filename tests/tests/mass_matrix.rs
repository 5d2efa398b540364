//! Structural properties of the generated M and H for every checked-in model: symmetry and
//! positive definiteness, cyclic base position, invariance under a rigid rotation of the
//! whole system, exact partial derivatives, and skew-symmetry of Ṁ − 2H.

// Index loops read like the matrix formulas they check.
#![allow(clippy::needless_range_loop)]

use flexarm::GeneratedModel;
use flexarm_registry::{
    flexarm_model_chain3 as chain3, flexarm_model_chain4 as chain4, flexarm_model_rigid2 as rigid2,
    flexarm_model_shen2023 as shen2023, Chain3, Chain4, Rigid2, Shen2023,
};
use flexarm_tests::{
    coriolis_matrix, mass_matrix, mass_matrix_partials, max_abs, random_state, rng,
};
use nalgebra::{DMatrix, SMatrix};

const PAYLOADS: [f64; 3] = [0.0, 1.5, 6.0];

fn symmetric_positive_definite<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(1);
    for _ in 0..200 {
        let (zeta, _) = random_state::<M, N>(&mut r);
        for m in PAYLOADS {
            let mm = mass_matrix::<M, N>(&zeta, m);
            for i in 0..N {
                for j in 0..N {
                    assert_eq!(
                        mm[i][j],
                        mm[j][i],
                        "{}: M not symmetric at ({i},{j})",
                        M::NAME
                    );
                }
            }
            let a = DMatrix::<f64>::from_fn(N, N, |i, j| mm[i][j]);
            let eig = a.clone().symmetric_eigenvalues();
            let min = eig.min();
            assert!(
                min > 1e-9 * eig.max(),
                "{}: M not positive definite, min eigenvalue {min}",
                M::NAME
            );
            assert!(a.cholesky().is_some(), "{}: Cholesky failed", M::NAME);
        }
    }
}

fn base_position_is_cyclic<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(2);
    for _ in 0..50 {
        let (zeta, _) = random_state::<M, N>(&mut r);
        let d = mass_matrix_partials::<M, N>(&zeta, 2.0);
        assert_eq!(max_abs(&d[0]), 0.0, "{}: ∂M/∂x0 ≠ 0", M::NAME);
        assert_eq!(max_abs(&d[1]), 0.0, "{}: ∂M/∂y0 ≠ 0", M::NAME);
        let mut shifted = zeta;
        shifted[0] += 3.7;
        shifted[1] -= 1.3;
        assert_eq!(
            mass_matrix::<M, N>(&zeta, 2.0),
            mass_matrix::<M, N>(&shifted, 2.0),
            "{}",
            M::NAME
        );
    }
}

/// Rotating the whole system about the origin by φ maps (x0, y0) → R(φ)(x0, y0),
/// θ0 → θ0 + φ; kinetic energy is unchanged, so M(ζ) = Jᵀ M(ζ') J with J = ∂ζ'/∂ζ.
fn rotation_invariance<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(3);
    for k in 0..50 {
        let (zeta, _) = random_state::<M, N>(&mut r);
        let phi = 0.37 + 0.61 * k as f64;
        let (s, c) = phi.sin_cos();
        let mut rotated = zeta;
        rotated[0] = c * zeta[0] - s * zeta[1];
        rotated[1] = s * zeta[0] + c * zeta[1];
        rotated[2] = zeta[2] + phi;
        let mut j = SMatrix::<f64, N, N>::identity();
        j[(0, 0)] = c;
        j[(0, 1)] = -s;
        j[(1, 0)] = s;
        j[(1, 1)] = c;
        for m in PAYLOADS {
            let a = SMatrix::<f64, N, N>::from_fn(|i, jj| mass_matrix::<M, N>(&zeta, m)[i][jj]);
            let b = SMatrix::<f64, N, N>::from_fn(|i, jj| mass_matrix::<M, N>(&rotated, m)[i][jj]);
            let back = j.transpose() * b * j;
            let err = (back - a).abs().max() / a.abs().max();
            assert!(
                err < 1e-12,
                "{}: rotation changes M by {err:e} (relative)",
                M::NAME
            );
        }
    }
}

/// Generated ∂M/∂ζk against Richardson-extrapolated central differences of M.
fn partials_match_differences<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(4);
    for _ in 0..10 {
        let (zeta, _) = random_state::<M, N>(&mut r);
        let d = mass_matrix_partials::<M, N>(&zeta, 1.5);
        let scale = max_abs(&mass_matrix::<M, N>(&zeta, 1.5));
        for (k, dk) in d.iter().enumerate() {
            let central = |h: f64| {
                let (mut p, mut q) = (zeta, zeta);
                p[k] += h;
                q[k] -= h;
                let (a, b) = (mass_matrix::<M, N>(&p, 1.5), mass_matrix::<M, N>(&q, 1.5));
                let mut out = [[0.0; N]; N];
                for i in 0..N {
                    for j in 0..N {
                        out[i][j] = (a[i][j] - b[i][j]) / (2.0 * h);
                    }
                }
                out
            };
            let (d1, d2) = (central(1e-3), central(5e-4));
            for i in 0..N {
                for j in 0..N {
                    let richardson = (4.0 * d2[i][j] - d1[i][j]) / 3.0;
                    let err = (richardson - dk[i][j]).abs() / scale;
                    assert!(err < 1e-9, "{}: ∂M[{i}][{j}]/∂ζ{k} off by {err:e}", M::NAME);
                }
            }
        }
    }
}

/// Ṁ − 2H is skew, with Ṁ = Σk ∂M/∂ζk ζ̇k from the generated partial derivatives (verified
/// against finite differences above), a route independent of the Christoffel code.
fn mdot_minus_2h_is_skew<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(5);
    for _ in 0..100 {
        let (zeta, zeta_dot) = random_state::<M, N>(&mut r);
        for m in PAYLOADS {
            let d = mass_matrix_partials::<M, N>(&zeta, m);
            let h = coriolis_matrix::<M, N>(&zeta, &zeta_dot, m);
            let mut s = [[0.0; N]; N];
            for i in 0..N {
                for j in 0..N {
                    let mdot: f64 = (0..N).map(|k| d[k][i][j] * zeta_dot[k]).sum();
                    s[i][j] = mdot - 2.0 * h[i][j];
                }
            }
            let scale = max_abs(&h).max(1.0);
            for i in 0..N {
                for j in 0..N {
                    let err = (s[i][j] + s[j][i]).abs() / scale;
                    assert!(
                        err < 1e-10,
                        "{}: (Ṁ−2H) not skew at ({i},{j}): {err:e}",
                        M::NAME
                    );
                }
            }
        }
    }
}

macro_rules! model_tests {
    ($module:ident, $ty:ty, $n:expr) => {
        mod $module {
            use super::*;
            #[test]
            fn symmetric_positive_definite() {
                super::symmetric_positive_definite::<$ty, { $n }>();
            }
            #[test]
            fn base_position_is_cyclic() {
                super::base_position_is_cyclic::<$ty, { $n }>();
            }
            #[test]
            fn rotation_invariance() {
                super::rotation_invariance::<$ty, { $n }>();
            }
            #[test]
            fn partials_match_differences() {
                super::partials_match_differences::<$ty, { $n }>();
            }
            #[test]
            fn mdot_minus_2h_is_skew() {
                super::mdot_minus_2h_is_skew::<$ty, { $n }>();
            }
        }
    };
}

model_tests!(paper, Shen2023, shen2023::DOF);
model_tests!(three_links, Chain3, chain3::DOF);
model_tests!(four_links, Chain4, chain4::DOF);
model_tests!(rigid_links, Rigid2, rigid2::DOF);
