//! The rigid limit (`models/rigid2.toml`: free-floating base, two rigid uniform rods, two hub
//! point masses, payload point mass) against a closed-form hand derivation.
//!
//! The 5×5 mass matrix is written out twice by hand: as Σ_b m_b J_vᵀJ_v + I_b J_ωᵀJ_ω with every
//! body's centre-of-mass Jacobian column spelled out in sines and cosines of θ0, θ0+θ1,
//! θ0+θ1+θ2 (the columns are themselves checked against difference quotients of the body
//! positions of docs/model.md §1), and in the classic compact form (total mass, first moments,
//! `a + b cos θ` entries). Both are compared with the generated `M = M0 + m·Cm` (and `M0`, `Cm`
//! separately) at 50 seeded random states (plus four folded/stretched/right-angle poses) and
//! payloads 0, 1, 1.5, 6, 20 kg, to 1e-12 relative to the largest entry. The hand formula's
//! analytic derivatives (checked against Richardson-extrapolated central differences of the
//! hand formula) give the hand `∂M/∂ζk` and, through the
//! Christoffel symbols of docs/model.md §2, the hand Coriolis matrix, compared with the generated
//! partials (1e-12) and `H = H0 + m·CH` (1e-9).

// Index loops read like the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use flexarm::GeneratedModel;
use flexarm_codegen::model::{BaseKind, Boundary};
use flexarm_registry::{flexarm_model_rigid2 as rigid2, Rigid2};
use flexarm_tests::{
    coriolis_matrix, mass_matrix, mass_matrix_partials, max_abs, model_file, random_state, rng,
};

const N: usize = rigid2::DOF;
type Mat = [[f64; N]; N];
type Vec2 = [f64; 2];

/// Coordinate indices in ζ = [x0, y0, θ0, θ1, θ2].
const X0: usize = 0;
const Y0: usize = 1;
const T0: usize = 2;
const T1: usize = 3;
const T2: usize = 4;
const NAMES: [&str; N] = ["x0", "y0", "theta0", "theta1", "theta2"];

const STATES: usize = 50;
const PAYLOADS: [f64; 5] = [0.0, 1.0, 1.5, 6.0, 20.0];
const TOL_M: f64 = 1e-12;
const TOL_H: f64 = 1e-9;

/// The physical parameters, read from the model file.
#[derive(Clone, Copy, Debug)]
struct Params {
    m0: f64,
    j0: f64,
    l0: f64,
    l1: f64,
    rho1: f64,
    mh1: f64,
    l2: f64,
    rho2: f64,
    mh2: f64,
}

impl Params {
    fn from_file() -> Self {
        let model = model_file("rigid2");
        let (m0, j0) = match model.base.kind {
            BaseKind::FreeFloating { mass, inertia } => (mass, inertia),
            BaseKind::Fixed => panic!("rigid2 must have a free-floating base"),
        };
        assert_eq!(model.links.len(), 2, "rigid2 must have two links");
        for (i, link) in model.links.iter().enumerate() {
            assert_eq!(
                link.boundary,
                Boundary::Rigid,
                "link {} of rigid2 is not rigid",
                i + 1
            );
        }
        assert_eq!(Rigid2::COORDINATES, NAMES, "unexpected coordinate order");
        let (a, b) = (&model.links[0], &model.links[1]);
        Params {
            m0,
            j0,
            l0: model.base.joint_offset,
            l1: a.length,
            rho1: a.density,
            mh1: a.hub_mass,
            l2: b.length,
            rho2: b.density,
            mh2: b.hub_mass,
        }
    }

    /// The same geometry with every mass but the payload removed: its mass matrix is `Cm`.
    fn payload_only(self) -> Self {
        Params {
            m0: 0.0,
            j0: 0.0,
            rho1: 0.0,
            mh1: 0.0,
            rho2: 0.0,
            mh2: 0.0,
            ..self
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Hand form 1: Σ over bodies of m J_vᵀ J_v + I J_ωᵀ J_ω, Jacobian columns written out.
// ---------------------------------------------------------------------------------------------

/// A rigid body (or point mass) of the chain with its Jacobians at one state.
struct Body {
    name: &'static str,
    mass: f64,
    /// Central moment of inertia (zero for point masses).
    inertia: f64,
    /// Column k: ∂(centre of mass)/∂ζk.
    jv: [Vec2; N],
    /// Entry k: ∂(body angle)/∂ζk.
    jw: [f64; N],
}

fn add(terms: &[(f64, Vec2)]) -> Vec2 {
    terms.iter().fold([0.0, 0.0], |acc, (c, v)| {
        [acc[0] + c * v[0], acc[1] + c * v[1]]
    })
}

fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// The six bodies at ζ: base, hub 1 at p1, rod 1, hub 2 at p2, rod 2, payload at the tip.
fn bodies(p: &Params, zeta: &[f64; N], payload: f64) -> [Body; 6] {
    let a0 = zeta[T0];
    let a1 = zeta[T0] + zeta[T1];
    let a2 = zeta[T0] + zeta[T1] + zeta[T2];
    // e_k = d/dα_k [cos α_k, sin α_k] = [−sin α_k, cos α_k].
    let e0 = [-a0.sin(), a0.cos()];
    let e1 = [-a1.sin(), a1.cos()];
    let e2 = [-a2.sin(), a2.cos()];
    let ex = [1.0, 0.0];
    let ey = [0.0, 1.0];
    let z = [0.0, 0.0];
    let (l0, l1, l2) = (p.l0, p.l1, p.l2);
    let (h1, h2) = (0.5 * l1, 0.5 * l2);
    let rod1 = p.rho1 * l1;
    let rod2 = p.rho2 * l2;
    [
        // r0 = (x0, y0)
        Body {
            name: "base",
            mass: p.m0,
            inertia: p.j0,
            jv: [ex, ey, z, z, z],
            jw: [0.0, 0.0, 1.0, 0.0, 0.0],
        },
        // p1 = r0 + l0 (cos θ0, sin θ0)
        Body {
            name: "hub 1",
            mass: p.mh1,
            inertia: 0.0,
            jv: [ex, ey, add(&[(l0, e0)]), z, z],
            jw: [0.0; N],
        },
        // p1 + (l1/2)(cos α1, sin α1)
        Body {
            name: "rod 1",
            mass: rod1,
            inertia: rod1 * l1 * l1 / 12.0,
            jv: [ex, ey, add(&[(l0, e0), (h1, e1)]), add(&[(h1, e1)]), z],
            jw: [0.0, 0.0, 1.0, 1.0, 0.0],
        },
        // p2 = p1 + l1 (cos α1, sin α1)
        Body {
            name: "hub 2",
            mass: p.mh2,
            inertia: 0.0,
            jv: [ex, ey, add(&[(l0, e0), (l1, e1)]), add(&[(l1, e1)]), z],
            jw: [0.0; N],
        },
        // p2 + (l2/2)(cos α2, sin α2)
        Body {
            name: "rod 2",
            mass: rod2,
            inertia: rod2 * l2 * l2 / 12.0,
            jv: [
                ex,
                ey,
                add(&[(l0, e0), (l1, e1), (h2, e2)]),
                add(&[(l1, e1), (h2, e2)]),
                add(&[(h2, e2)]),
            ],
            jw: [0.0, 0.0, 1.0, 1.0, 1.0],
        },
        // rp = p2 + l2 (cos α2, sin α2)
        Body {
            name: "payload",
            mass: payload,
            inertia: 0.0,
            jv: [
                ex,
                ey,
                add(&[(l0, e0), (l1, e1), (l2, e2)]),
                add(&[(l1, e1), (l2, e2)]),
                add(&[(l2, e2)]),
            ],
            jw: [0.0; N],
        },
    ]
}

/// Body positions and angles `[x, y, angle]` at ζ, straight from docs/model.md §1 (the point masses
/// carry angle 0: they have no rotational inertia).
fn poses(p: &Params, zeta: &[f64; N]) -> [[f64; 3]; 6] {
    let a0 = zeta[T0];
    let a1 = zeta[T0] + zeta[T1];
    let a2 = zeta[T0] + zeta[T1] + zeta[T2];
    let r0 = [zeta[X0], zeta[Y0]];
    let p1 = [r0[0] + p.l0 * a0.cos(), r0[1] + p.l0 * a0.sin()];
    let c1 = [p1[0] + 0.5 * p.l1 * a1.cos(), p1[1] + 0.5 * p.l1 * a1.sin()];
    let p2 = [p1[0] + p.l1 * a1.cos(), p1[1] + p.l1 * a1.sin()];
    let c2 = [p2[0] + 0.5 * p.l2 * a2.cos(), p2[1] + 0.5 * p.l2 * a2.sin()];
    let rp = [p2[0] + p.l2 * a2.cos(), p2[1] + p.l2 * a2.sin()];
    [
        [r0[0], r0[1], a0],
        [p1[0], p1[1], 0.0],
        [c1[0], c1[1], a1],
        [p2[0], p2[1], 0.0],
        [c2[0], c2[1], a2],
        [rp[0], rp[1], 0.0],
    ]
}

fn jacobian_mass(p: &Params, zeta: &[f64; N], payload: f64) -> Mat {
    let mut m = [[0.0; N]; N];
    for b in bodies(p, zeta, payload) {
        for i in 0..N {
            for j in 0..N {
                m[i][j] += b.mass * dot(b.jv[i], b.jv[j]) + b.inertia * b.jw[i] * b.jw[j];
            }
        }
    }
    m
}

// ---------------------------------------------------------------------------------------------
// Hand form 2: the classic compact entries, and their analytic derivatives.
// ---------------------------------------------------------------------------------------------

/// Constants of the compact form.
struct Compact {
    /// Total mass.
    mt: f64,
    /// First moments: coefficients of the unit vectors along θ0, α1, α2 in Σ m_b r_b.
    g0: f64,
    g1: f64,
    g2: f64,
    /// Squared-length terms: d0 about the base CoM offset, d1, d2 about joints 1 and 2.
    d0: f64,
    d1: f64,
    d2: f64,
    /// Cross terms multiplying cos θ1, cos(θ1+θ2), cos θ2.
    k01: f64,
    k02: f64,
    k12: f64,
}

fn compact(p: &Params, m: f64) -> Compact {
    let (l0, l1, l2) = (p.l0, p.l1, p.l2);
    let rod1 = p.rho1 * l1;
    let rod2 = p.rho2 * l2;
    // Mass carried outboard of each lever arm (rods count half for their first moment,
    // one third for their second moment about their root).
    let beyond0 = p.mh1 + rod1 + p.mh2 + rod2 + m;
    let first1 = 0.5 * rod1 + p.mh2 + rod2 + m;
    let first2 = 0.5 * rod2 + m;
    Compact {
        mt: p.m0 + beyond0,
        g0: beyond0 * l0,
        g1: first1 * l1,
        g2: first2 * l2,
        d0: p.j0 + beyond0 * l0 * l0,
        d1: (rod1 / 3.0 + p.mh2 + rod2 + m) * l1 * l1,
        d2: (rod2 / 3.0 + m) * l2 * l2,
        k01: first1 * l0 * l1,
        k02: first2 * l0 * l2,
        k12: first2 * l1 * l2,
    }
}

fn symmetrise(m: &mut Mat) {
    for i in 0..N {
        for j in 0..i {
            m[i][j] = m[j][i];
        }
    }
}

fn compact_mass(p: &Params, zeta: &[f64; N], payload: f64) -> Mat {
    let k = compact(p, payload);
    let (a0, a1, a2) = (
        zeta[T0],
        zeta[T0] + zeta[T1],
        zeta[T0] + zeta[T1] + zeta[T2],
    );
    let (s0, s1, s2) = (a0.sin(), a1.sin(), a2.sin());
    let (c0, c1, c2) = (a0.cos(), a1.cos(), a2.cos());
    let (ct1, ct2, ct12) = (zeta[T1].cos(), zeta[T2].cos(), (zeta[T1] + zeta[T2]).cos());
    let mut m = [[0.0; N]; N];
    m[X0][X0] = k.mt;
    m[Y0][Y0] = k.mt;
    m[X0][Y0] = 0.0;
    m[X0][T0] = -(k.g0 * s0 + k.g1 * s1 + k.g2 * s2);
    m[X0][T1] = -(k.g1 * s1 + k.g2 * s2);
    m[X0][T2] = -k.g2 * s2;
    m[Y0][T0] = k.g0 * c0 + k.g1 * c1 + k.g2 * c2;
    m[Y0][T1] = k.g1 * c1 + k.g2 * c2;
    m[Y0][T2] = k.g2 * c2;
    m[T0][T0] = k.d0 + k.d1 + k.d2 + 2.0 * (k.k01 * ct1 + k.k02 * ct12 + k.k12 * ct2);
    m[T0][T1] = k.d1 + k.d2 + k.k01 * ct1 + k.k02 * ct12 + 2.0 * k.k12 * ct2;
    m[T0][T2] = k.d2 + k.k02 * ct12 + k.k12 * ct2;
    m[T1][T1] = k.d1 + k.d2 + 2.0 * k.k12 * ct2;
    m[T1][T2] = k.d2 + k.k12 * ct2;
    m[T2][T2] = k.d2;
    symmetrise(&mut m);
    m
}

/// `∂M/∂ζk` of [`compact_mass`], differentiated by hand, indexed `[k][i][j]`.
fn compact_partials(p: &Params, zeta: &[f64; N], payload: f64) -> [Mat; N] {
    let k = compact(p, payload);
    let (a0, a1, a2) = (
        zeta[T0],
        zeta[T0] + zeta[T1],
        zeta[T0] + zeta[T1] + zeta[T2],
    );
    let (s0, s1, s2) = (a0.sin(), a1.sin(), a2.sin());
    let (c0, c1, c2) = (a0.cos(), a1.cos(), a2.cos());
    let (st1, st2, st12) = (zeta[T1].sin(), zeta[T2].sin(), (zeta[T1] + zeta[T2]).sin());
    let mut d = [[[0.0; N]; N]; N];
    // x0, y0 are cyclic: d[X0] = d[Y0] = 0.

    // θ0 moves α0, α1, α2; the relative angles θ1, θ2 not.
    let t = &mut d[T0];
    t[X0][T0] = -(k.g0 * c0 + k.g1 * c1 + k.g2 * c2);
    t[X0][T1] = -(k.g1 * c1 + k.g2 * c2);
    t[X0][T2] = -k.g2 * c2;
    t[Y0][T0] = -(k.g0 * s0 + k.g1 * s1 + k.g2 * s2);
    t[Y0][T1] = -(k.g1 * s1 + k.g2 * s2);
    t[Y0][T2] = -k.g2 * s2;

    // θ1 moves α1, α2 and θ1, θ1+θ2.
    let t = &mut d[T1];
    t[X0][T0] = -(k.g1 * c1 + k.g2 * c2);
    t[X0][T1] = -(k.g1 * c1 + k.g2 * c2);
    t[X0][T2] = -k.g2 * c2;
    t[Y0][T0] = -(k.g1 * s1 + k.g2 * s2);
    t[Y0][T1] = -(k.g1 * s1 + k.g2 * s2);
    t[Y0][T2] = -k.g2 * s2;
    t[T0][T0] = -2.0 * (k.k01 * st1 + k.k02 * st12);
    t[T0][T1] = -(k.k01 * st1 + k.k02 * st12);
    t[T0][T2] = -k.k02 * st12;

    // θ2 moves α2 and θ2, θ1+θ2.
    let t = &mut d[T2];
    t[X0][T0] = -k.g2 * c2;
    t[X0][T1] = -k.g2 * c2;
    t[X0][T2] = -k.g2 * c2;
    t[Y0][T0] = -k.g2 * s2;
    t[Y0][T1] = -k.g2 * s2;
    t[Y0][T2] = -k.g2 * s2;
    t[T0][T0] = -2.0 * (k.k02 * st12 + k.k12 * st2);
    t[T0][T1] = -(k.k02 * st12 + 2.0 * k.k12 * st2);
    t[T0][T2] = -(k.k02 * st12 + k.k12 * st2);
    t[T1][T1] = -2.0 * k.k12 * st2;
    t[T1][T2] = -k.k12 * st2;

    for m in d.iter_mut() {
        symmetrise(m);
    }
    d
}

/// `Hij = Σk ½(∂Mij/∂ζk + ∂Mik/∂ζj − ∂Mjk/∂ζi) ζ̇k`.
fn christoffel(dm: &[Mat; N], zeta_dot: &[f64; N]) -> Mat {
    let mut h = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            h[i][j] = (0..N)
                .map(|k| 0.5 * (dm[k][i][j] + dm[j][i][k] - dm[i][j][k]) * zeta_dot[k])
                .sum();
        }
    }
    h
}

// ---------------------------------------------------------------------------------------------
// Helpers.
// ---------------------------------------------------------------------------------------------

/// Richardson-extrapolated central difference (two levels, error O(h⁶)) of `f` at 0.
fn richardson<const R: usize, const C: usize>(
    f: impl Fn(f64) -> [[f64; C]; R],
    h: f64,
) -> [[f64; C]; R] {
    let central = |h: f64| {
        let (a, b) = (f(h), f(-h));
        let mut d = [[0.0; C]; R];
        for i in 0..R {
            for j in 0..C {
                d[i][j] = (a[i][j] - b[i][j]) / (2.0 * h);
            }
        }
        d
    };
    let (d1, d2, d4) = (central(h), central(0.5 * h), central(0.25 * h));
    let mut out = [[0.0; C]; R];
    for i in 0..R {
        for j in 0..C {
            let r1 = (4.0 * d2[i][j] - d1[i][j]) / 3.0;
            let r2 = (4.0 * d4[i][j] - d2[i][j]) / 3.0;
            out[i][j] = (16.0 * r2 - r1) / 15.0;
        }
    }
    out
}

fn shifted(zeta: &[f64; N], k: usize, t: f64) -> [f64; N] {
    let mut z = *zeta;
    z[k] += t;
    z
}

/// Largest deviation of `got` from `want`, relative to the largest entry of `want`, with where.
struct Deviation {
    rel: f64,
    i: usize,
    j: usize,
    got: f64,
    want: f64,
}

fn deviation(got: &Mat, want: &Mat) -> Deviation {
    let scale = max_abs(want);
    assert!(scale > 0.0, "reference matrix is zero");
    let mut worst = Deviation {
        rel: 0.0,
        i: 0,
        j: 0,
        got: got[0][0],
        want: want[0][0],
    };
    for i in 0..N {
        for j in 0..N {
            let rel = (got[i][j] - want[i][j]).abs() / scale;
            if rel > worst.rel || rel.is_nan() {
                worst = Deviation {
                    rel,
                    i,
                    j,
                    got: got[i][j],
                    want: want[i][j],
                };
            }
        }
    }
    worst
}

/// Asserts `got ≈ want` to `tol` relative to the largest entry of `want`; returns the error.
#[track_caller]
fn assert_close(got: &Mat, want: &Mat, tol: f64, what: &str) -> f64 {
    let d = deviation(got, want);
    assert!(
        d.rel <= tol,
        "{what}: entry ({}, {}) = {:.17e}, hand formula {:.17e}, relative error {:.3e} > {tol:e}",
        NAMES[d.i],
        NAMES[d.j],
        d.got,
        d.want,
        d.rel
    );
    d.rel
}

fn generated_split(zeta: &[f64; N]) -> (Mat, Mat) {
    let (mut m0, mut cm) = ([[0.0; N]; N], [[0.0; N]; N]);
    Rigid2::mass_matrix(zeta, &Rigid2::trig(zeta), &mut m0, &mut cm);
    (m0, cm)
}

fn generated_coriolis_split(zeta: &[f64; N], zeta_dot: &[f64; N]) -> (Mat, Mat) {
    let (mut h0, mut ch) = ([[0.0; N]; N], [[0.0; N]; N]);
    Rigid2::coriolis_matrix(zeta, zeta_dot, &Rigid2::trig(zeta), &mut h0, &mut ch);
    (h0, ch)
}

/// The seeded random states, plus a few special configurations (folded, stretched, right angles).
fn states(seed: u64) -> Vec<([f64; N], [f64; N])> {
    let mut r = rng(seed);
    let mut out: Vec<_> = (0..STATES)
        .map(|_| random_state::<Rigid2, N>(&mut r))
        .collect();
    let fpi = std::f64::consts::PI;
    for angles in [
        [0.0, 0.0, 0.0],
        [0.3, 0.0, fpi],
        [-fpi / 2.0, fpi / 2.0, -fpi / 2.0],
        [fpi, -fpi, fpi],
    ] {
        out.push((
            [1.3, -0.7, angles[0], angles[1], angles[2]],
            [0.4, -0.9, 0.8, -0.6, 1.0],
        ));
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Tests.
// ---------------------------------------------------------------------------------------------

/// The two hand forms agree with each other, and the hand Jacobian columns are the derivatives
/// of the body positions of docs/model.md §1.
#[test]
fn hand_forms_are_consistent() {
    let p = Params::from_file();
    let (mut worst_forms, mut worst_jac) = (0.0_f64, 0.0_f64);
    for (zeta, _) in states(101) {
        for m in PAYLOADS {
            let a = jacobian_mass(&p, &zeta, m);
            let b = compact_mass(&p, &zeta, m);
            worst_forms =
                worst_forms.max(assert_close(&a, &b, 1e-13, "Jacobian form vs compact form"));
        }
        let bs = bodies(&p, &zeta, 1.0);
        for k in 0..N {
            let d = richardson(|t| poses(&p, &shifted(&zeta, k, t)), 1e-2);
            for (b, body) in bs.iter().enumerate() {
                let want = [body.jv[k][0], body.jv[k][1], body.jw[k]];
                for c in 0..3 {
                    let err = (d[b][c] - want[c]).abs();
                    worst_jac = worst_jac.max(err);
                    assert!(
                        err < 1e-9,
                        "{} Jacobian column {} component {c}: hand {} vs difference quotient {}",
                        body.name,
                        NAMES[k],
                        want[c],
                        d[b][c]
                    );
                }
            }
        }
    }
    println!("hand forms: Jacobian vs compact {worst_forms:.3e}, Jacobian columns vs positions {worst_jac:.3e} m");
}

/// The generated `M`, `M0` and `Cm` match the hand formulas.
#[test]
fn mass_matrix_matches_hand_formula() {
    let p = Params::from_file();
    let cm_params = p.payload_only();
    let mut worst = 0.0_f64;
    for (zeta, _) in states(102) {
        for m in PAYLOADS {
            let got = mass_matrix::<Rigid2, N>(&zeta, m);
            worst = worst.max(assert_close(
                &got,
                &jacobian_mass(&p, &zeta, m),
                TOL_M,
                &format!("M, m = {m}"),
            ));
            worst = worst.max(assert_close(
                &got,
                &compact_mass(&p, &zeta, m),
                TOL_M,
                &format!("M, m = {m}"),
            ));
        }
        let (m0, cm) = generated_split(&zeta);
        worst = worst.max(assert_close(
            &m0,
            &jacobian_mass(&p, &zeta, 0.0),
            TOL_M,
            "M0",
        ));
        worst = worst.max(assert_close(
            &cm,
            &jacobian_mass(&cm_params, &zeta, 1.0),
            TOL_M,
            "Cm",
        ));
        worst = worst.max(assert_close(
            &cm,
            &compact_mass(&cm_params, &zeta, 1.0),
            TOL_M,
            "Cm",
        ));
    }
    println!("M: largest relative error {worst:.3e}");
}

/// The classic entries, written out in the model parameters: the total mass on the base
/// translation block, and `a + b cos θ2` for the joint block of links 1 and 2.
#[test]
fn classic_entries() {
    let p = Params::from_file();
    let (l1, l2, r1, r2) = (p.l1, p.l2, p.rho1, p.rho2);
    let mut worst = 0.0_f64;
    for (zeta, _) in states(103) {
        for m in PAYLOADS {
            let got = mass_matrix::<Rigid2, N>(&zeta, m);
            let scale = max_abs(&got);
            let c2 = zeta[T2].cos();
            let a2 = zeta[T0] + zeta[T1] + zeta[T2];
            let total = p.m0 + p.mh1 + r1 * l1 + p.mh2 + r2 * l2 + m;
            // Link 2 plus payload about joint 2.
            let a22 = r2 * l2.powi(3) / 3.0 + m * l2 * l2;
            // Link 1 plus everything it carries, about joint 1, with link 2 straight out.
            let a11 = r1 * l1.powi(3) / 3.0
                + p.mh2 * l1 * l1
                + r2 * l2 * l1 * l1
                + r2 * l2.powi(3) / 3.0
                + m * (l1 * l1 + l2 * l2);
            let b12 = r2 * l2 * l1 * l2 / 2.0 + m * l1 * l2;
            let first2 = r2 * l2 * l2 / 2.0 + m * l2;
            let entries = [
                ("(x0, x0) = total mass", X0, X0, total),
                ("(y0, y0) = total mass", Y0, Y0, total),
                ("(x0, y0) = 0", X0, Y0, 0.0),
                ("(theta2, theta2) = a22", T2, T2, a22),
                ("(theta1, theta2) = a22 + b cos θ2", T1, T2, a22 + b12 * c2),
                (
                    "(theta1, theta1) = a11 + 2b cos θ2",
                    T1,
                    T1,
                    a11 + 2.0 * b12 * c2,
                ),
                (
                    "(x0, theta2) = −first moment · sin α2",
                    X0,
                    T2,
                    -first2 * a2.sin(),
                ),
                (
                    "(y0, theta2) = first moment · cos α2",
                    Y0,
                    T2,
                    first2 * a2.cos(),
                ),
            ];
            for (what, i, j, want) in entries {
                for (ii, jj) in [(i, j), (j, i)] {
                    let rel = (got[ii][jj] - want).abs() / scale;
                    worst = worst.max(rel);
                    assert!(rel <= TOL_M, "m = {m}, entry {what}: generated {:.17e}, hand {want:.17e}, relative {rel:.3e}", got[ii][jj]);
                }
            }
        }
    }
    let (a22, b12) = (p.rho2 * l2.powi(3) / 3.0, p.rho2 * l2 * l1 * l2 / 2.0);
    println!(
        "classic entries: largest relative error {worst:.3e}; total mass {} + m, M22 = {a22} + {} m, M12 = M22 + ({b12} + {} m) cos θ2",
        p.m0 + p.mh1 + p.rho1 * l1 + p.mh2 + p.rho2 * l2,
        l2 * l2,
        l1 * l2
    );
}

/// The hand derivatives match Richardson differences of the hand formula, and the generated
/// `∂M/∂ζk` match the hand derivatives.
#[test]
fn partials_match_hand_formula() {
    let p = Params::from_file();
    let (mut worst_fd, mut worst_gen) = (0.0_f64, 0.0_f64);
    for (zeta, _) in states(104) {
        for m in PAYLOADS {
            let hand = compact_partials(&p, &zeta, m);
            let generated = mass_matrix_partials::<Rigid2, N>(&zeta, m);
            let scale = max_abs(&compact_mass(&p, &zeta, m));
            for k in 0..N {
                let fd = richardson(|t| jacobian_mass(&p, &shifted(&zeta, k, t), m), 2e-2);
                for i in 0..N {
                    for j in 0..N {
                        let e_fd = (fd[i][j] - hand[k][i][j]).abs() / scale;
                        let e_gen = (generated[k][i][j] - hand[k][i][j]).abs() / scale;
                        worst_fd = worst_fd.max(e_fd);
                        worst_gen = worst_gen.max(e_gen);
                        assert!(
                            e_fd <= 1e-10,
                            "hand ∂M({}, {})/∂{} = {} vs Richardson {} (m = {m})",
                            NAMES[i],
                            NAMES[j],
                            NAMES[k],
                            hand[k][i][j],
                            fd[i][j]
                        );
                        assert!(
                            e_gen <= TOL_M,
                            "generated ∂M({}, {})/∂{} = {:.17e} vs hand {:.17e} (m = {m}), relative {e_gen:.3e}",
                            NAMES[i],
                            NAMES[j],
                            NAMES[k],
                            generated[k][i][j],
                            hand[k][i][j]
                        );
                    }
                }
            }
        }
    }
    println!("∂M: hand vs Richardson {worst_fd:.3e}, generated vs hand {worst_gen:.3e} (relative to max |M|)");
}

/// The generated `H`, `H0` and `CH` match the Christoffel matrix of the hand `M`.
#[test]
fn coriolis_matrix_matches_hand_formula() {
    let p = Params::from_file();
    let cm_params = p.payload_only();
    let (mut worst, mut worst_identity) = (0.0_f64, 0.0_f64);
    for (zeta, zeta_dot) in states(105) {
        for m in PAYLOADS {
            let dm = compact_partials(&p, &zeta, m);
            let hand = christoffel(&dm, &zeta_dot);

            // Sanity of the hand H itself: Ṁ − 2H skew, and Hζ̇ = Ṁζ̇ − ½∇(ζ̇ᵀMζ̇).
            let mdot: Mat = std::array::from_fn(|i| {
                std::array::from_fn(|j| (0..N).map(|k| dm[k][i][j] * zeta_dot[k]).sum())
            });
            let hscale = max_abs(&hand).max(max_abs(&mdot));
            for i in 0..N {
                for j in 0..N {
                    let skew = (mdot[i][j] - 2.0 * hand[i][j]) + (mdot[j][i] - 2.0 * hand[j][i]);
                    assert!(
                        skew.abs() <= 1e-13 * hscale,
                        "hand Ṁ − 2H not skew at ({i}, {j}): {skew}"
                    );
                }
                let lhs: f64 = (0..N).map(|j| hand[i][j] * zeta_dot[j]).sum();
                let grad: f64 = (0..N)
                    .flat_map(|a| (0..N).map(move |b| (a, b)))
                    .map(|(a, b)| zeta_dot[a] * dm[i][a][b] * zeta_dot[b])
                    .sum();
                let rhs: f64 = (0..N).map(|j| mdot[i][j] * zeta_dot[j]).sum::<f64>() - 0.5 * grad;
                worst_identity = worst_identity.max((lhs - rhs).abs() / hscale);
                assert!(
                    (lhs - rhs).abs() <= 1e-13 * hscale,
                    "hand Hζ̇ ≠ Ṁζ̇ − ½∇T in row {i}: {lhs} vs {rhs}"
                );
            }

            let got = coriolis_matrix::<Rigid2, N>(&zeta, &zeta_dot, m);
            worst = worst.max(assert_close(&got, &hand, TOL_H, &format!("H, m = {m}")));
        }
        let (h0, ch) = generated_coriolis_split(&zeta, &zeta_dot);
        let hand_h0 = christoffel(&compact_partials(&p, &zeta, 0.0), &zeta_dot);
        let hand_ch = christoffel(&compact_partials(&cm_params, &zeta, 1.0), &zeta_dot);
        worst = worst.max(assert_close(&h0, &hand_h0, TOL_H, "H0"));
        worst = worst.max(assert_close(&ch, &hand_ch, TOL_H, "CH"));
    }
    println!("H: largest relative error {worst:.3e}; hand identities {worst_identity:.3e}");
}
