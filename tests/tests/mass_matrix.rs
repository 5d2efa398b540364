//! Structural properties of the generated M and H for every registered model (every
//! `models/*.toml`, through `flexarm_registry::for_each_model!`): symmetry and positive
//! definiteness, cyclic base position, invariance under a rigid rotation of the whole system,
//! exact partial derivatives, and skew-symmetry of Ṁ − 2H.
//!
//! A fixed-base model has no base coordinates (BASE = 0): the cyclic base position does not
//! apply to it, and the rigid rotation is the one about the fixed joint 1 (θ1 → θ1 + φ).
//! Each check prints its worst figure per model (`--nocapture` to see them).

// Index loops read like the matrix formulas they check.
#![allow(clippy::needless_range_loop)]

use approx::relative_eq;
use flexarm::GeneratedModel;
use flexarm_tests::{
    coriolis_matrix, for_every_model, mass_matrix, mass_matrix_partials, max_abs, random_state,
    rng, ModelCheck,
};
use nalgebra::{DMatrix, SMatrix};

const PAYLOADS: [f64; 3] = [0.0, 1.5, 6.0];

struct SymmetricPositiveDefinite;

impl ModelCheck for SymmetricPositiveDefinite {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(1);
        let mut worst = f64::INFINITY;
        for _ in 0..200 {
            let (zeta, _) = random_state::<M, N>(&mut r);
            for m in PAYLOADS {
                let mm = mass_matrix::<M, N>(&zeta, m);
                for i in 0..N {
                    for j in 0..N {
                        assert_eq!(mm[i][j], mm[j][i], "{name}: M not symmetric at ({i},{j})");
                    }
                }
                let a = DMatrix::<f64>::from_fn(N, N, |i, j| mm[i][j]);
                let eig = a.clone().symmetric_eigenvalues();
                let min = eig.min();
                worst = worst.min(min / eig.max());
                assert!(
                    min > 1e-9 * eig.max(),
                    "{name}: M not positive definite, min eigenvalue {min}"
                );
                assert!(a.cholesky().is_some(), "{name}: Cholesky failed");
            }
        }
        eprintln!("{name}: M symmetric; smallest λmin/λmax {worst:.3e} (must exceed 1e-9)");
    }
}

#[test]
fn symmetric_positive_definite() {
    for_every_model(&SymmetricPositiveDefinite);
}

/// Free-floating only: a fixed base has no x0, y0.
struct BasePositionIsCyclic;

impl ModelCheck for BasePositionIsCyclic {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        if !M::FREE_FLOATING {
            eprintln!("{name}: fixed base, no base position: cyclic base position not applicable");
            return;
        }
        let mut r = rng(2);
        for _ in 0..50 {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let d = mass_matrix_partials::<M, N>(&zeta, 2.0);
            assert_eq!(max_abs(&d[0]), 0.0, "{name}: ∂M/∂x0 ≠ 0");
            assert_eq!(max_abs(&d[1]), 0.0, "{name}: ∂M/∂y0 ≠ 0");
            let mut shifted = zeta;
            shifted[0] += 3.7;
            shifted[1] -= 1.3;
            assert_eq!(
                mass_matrix::<M, N>(&zeta, 2.0),
                mass_matrix::<M, N>(&shifted, 2.0),
                "{name}"
            );
        }
        eprintln!("{name}: ∂M/∂x0 = ∂M/∂y0 = 0 and M unchanged by a base shift, exactly");
    }
}

#[test]
fn base_position_is_cyclic() {
    for_every_model(&BasePositionIsCyclic);
}

/// Rotating the whole system by φ leaves the kinetic energy unchanged, so
/// M(ζ) = Jᵀ M(ζ') J with J = ∂ζ'/∂ζ. Free-floating, the rotation is about the origin:
/// (x0, y0) → R(φ)(x0, y0), θ0 → θ0 + φ. Fixed base, it is about joint 1, which does not
/// move: θ1 → θ1 + φ and J = I, i.e. M does not depend on θ1.
struct RotationInvariance;

impl ModelCheck for RotationInvariance {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(3);
        let mut worst = 0.0f64;
        for k in 0..50 {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let phi = 0.37 + 0.61 * k as f64;
            let (s, c) = phi.sin_cos();
            let mut rotated = zeta;
            let mut j = SMatrix::<f64, N, N>::identity();
            if M::FREE_FLOATING {
                rotated[0] = c * zeta[0] - s * zeta[1];
                rotated[1] = s * zeta[0] + c * zeta[1];
                rotated[2] = zeta[2] + phi;
                j[(0, 0)] = c;
                j[(0, 1)] = -s;
                j[(1, 0)] = s;
                j[(1, 1)] = c;
            } else {
                assert_eq!(M::COORDINATES[M::BASE], "theta1", "{name}");
                rotated[M::BASE] = zeta[M::BASE] + phi;
            }
            for m in PAYLOADS {
                let (ma, mb) = (
                    mass_matrix::<M, N>(&zeta, m),
                    mass_matrix::<M, N>(&rotated, m),
                );
                let a = SMatrix::<f64, N, N>::from_fn(|i, jj| ma[i][jj]);
                let b = SMatrix::<f64, N, N>::from_fn(|i, jj| mb[i][jj]);
                let back = j.transpose() * b * j;
                let scale = a.abs().max();
                let err = (back - a).abs().max() / scale;
                worst = worst.max(err);
                // Entry by entry within 1e-12 of max|M|.
                assert!(
                    relative_eq!(back, a, epsilon = 1e-12 * scale, max_relative = 1e-12),
                    "{name}: rotation changes M by {err:e} (relative)"
                );
            }
        }
        let about = if M::FREE_FLOATING {
            "the origin"
        } else {
            "joint 1"
        };
        eprintln!("{name}: rotation about {about} changes M by {worst:.3e} of max|M| (< 1e-12)");
    }
}

#[test]
fn rotation_invariance() {
    for_every_model(&RotationInvariance);
}

/// Generated ∂M/∂ζk against Richardson-extrapolated central differences of M.
struct PartialsMatchDifferences;

impl ModelCheck for PartialsMatchDifferences {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(4);
        let mut worst = 0.0f64;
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
                        worst = worst.max(err);
                        assert!(err < 1e-9, "{name}: ∂M[{i}][{j}]/∂ζ{k} off by {err:e}");
                    }
                }
            }
        }
        eprintln!("{name}: ∂M/∂ζ off finite differences by {worst:.3e} of max|M| (< 1e-9)");
    }
}

#[test]
fn partials_match_differences() {
    for_every_model(&PartialsMatchDifferences);
}

/// Ṁ − 2H is skew, with Ṁ = Σk ∂M/∂ζk ζ̇k from the generated partial derivatives (verified
/// against finite differences above), a route independent of the Christoffel code.
struct MdotMinus2hIsSkew;

impl ModelCheck for MdotMinus2hIsSkew {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(5);
        let mut worst = 0.0f64;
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
                        worst = worst.max(err);
                        assert!(err < 1e-10, "{name}: (Ṁ−2H) not skew at ({i},{j}): {err:e}");
                    }
                }
            }
        }
        eprintln!("{name}: (Ṁ−2H) + (Ṁ−2H)ᵀ at most {worst:.3e} of max(1, max|H|) (< 1e-10)");
    }
}

#[test]
fn mdot_minus_2h_is_skew() {
    for_every_model(&MdotMinus2hIsSkew);
}
