//! The payload point r_p(ζ) and its Jacobian J_p = ∂r_p/∂ζ (docs/model.md §1.3, §2.2) of every
//! registered model (every `models/*.toml`, through `flexarm_registry::for_each_model!`), at
//! seeded random states:
//!
//! - Cm = J_pᵀ J_p, entry by entry, to 1e-12 of the largest |Cm| entry (the payload split
//!   M = M0 + m·Cm is exactly the payload's kinetic energy ½ m |J_p ζ̇|²);
//! - J_p equals the central difference (r_p(ζ + h e_k) − r_p(ζ − h e_k)) / 2h, h = 1e-6, to 1e-8
//!   of the largest |J_p| entry (truncation ≈ h²·|r_p'''| ≈ 1e-12 m, rounding ≈ ε|r_p|/h ≈ 1e-9);
//! - r_p equals the chain's geometry computed here from the model file: the base position (or
//!   the fixed mount at the origin), R(θ0)(l0, 0), then per link R(αi)(li, δi) with αi the sum
//!   of the angles so far and δi = Σj φij(li) qij the tip deflection, perpendicular to the
//!   link's axis, for a clamped-free link and zero for a pinned-pinned (the next joint is on
//!   the chord) or rigid link, to 1e-12 of the arm's reach;
//! - `MAX_PAYLOAD` is the model file's `[payload] max_mass`, infinite when absent.
//!
//! Independent of the generator: only the model-file parser of `flexarm_codegen` is used. The
//! cantilever tip values φ(l) come from the frequency roots found here by bisection on
//! `cos x + 1/cosh x = 0` and the mode shape in a cancellation-free exponential form; the
//! coordinate layout is rebuilt here from the links and checked against `COORDINATES`.

// Index loops read like the matrix formulas they check.
#![allow(clippy::needless_range_loop)]

use flexarm::model::Shape;
use flexarm::GeneratedModel;
use flexarm_codegen::model::{BaseKind, Boundary, Model, NextFrame};
use flexarm_tests::{
    cantilever_root, for_every_model, gauss_legendre, model_file, outboard_load, random_state, rng,
    LoadedCantilever, ModelCheck,
};

/// Random states per model and check.
const STATES: usize = 50;
/// Cm = J_pᵀ J_p, relative to the largest |Cm| entry.
const CM_TOLERANCE: f64 = 1e-12;
/// Step of the central differences (m or rad).
const STEP: f64 = 1e-6;
/// J_p against the central differences, relative to the largest |J_p| entry.
const DIFFERENCE_TOLERANCE: f64 = 1e-8;
/// r_p against the geometry, relative to the arm's reach plus the base's distance.
const POSITION_TOLERANCE: f64 = 1e-12;

fn jacobian<M: GeneratedModel<N>, const N: usize>(zeta: &[f64; N]) -> [[f64; N]; 2] {
    let mut jp = [[0.0; N]; 2];
    M::payload_jacobian(zeta, &M::trig(zeta), &mut jp);
    jp
}

fn position<M: GeneratedModel<N>, const N: usize>(zeta: &[f64; N]) -> [f64; 2] {
    M::payload_position(zeta, &M::trig(zeta))
}

struct CmIsJpTransposeJp;

impl ModelCheck for CmIsJpTransposeJp {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(31);
        let mut worst = 0.0f64;
        for _ in 0..STATES {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let (mut m0, mut cm) = ([[0.0; N]; N], [[0.0; N]; N]);
            M::mass_matrix(&zeta, &M::trig(&zeta), &mut m0, &mut cm);
            let jp = jacobian::<M, N>(&zeta);
            let scale = cm.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(scale > 0.0, "{name}: Cm is zero");
            for i in 0..N {
                for j in 0..N {
                    let jtj = jp[0][i] * jp[0][j] + jp[1][i] * jp[1][j];
                    let err = (cm[i][j] - jtj).abs() / scale;
                    worst = worst.max(err);
                    assert!(
                        err <= CM_TOLERANCE,
                        "{name}: Cm[{i}][{j}] = {} but (JpᵀJp)[{i}][{j}] = {jtj} at {zeta:?}",
                        cm[i][j]
                    );
                }
            }
        }
        eprintln!("{name}: Cm = JpᵀJp to {worst:.2e} of max|Cm| (< {CM_TOLERANCE:e})");
    }
}

#[test]
fn cm_is_jp_transpose_jp() {
    for_every_model(&CmIsJpTransposeJp);
}

struct JacobianIsTheDerivative;

impl ModelCheck for JacobianIsTheDerivative {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let mut r = rng(32);
        let mut worst = 0.0f64;
        for _ in 0..STATES {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let jp = jacobian::<M, N>(&zeta);
            let scale = jp.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            for k in 0..N {
                let (mut plus, mut minus) = (zeta, zeta);
                plus[k] += STEP;
                minus[k] -= STEP;
                let (rp, rm) = (position::<M, N>(&plus), position::<M, N>(&minus));
                for axis in 0..2 {
                    let difference = (rp[axis] - rm[axis]) / (plus[k] - minus[k]);
                    let err = (jp[axis][k] - difference).abs() / scale;
                    worst = worst.max(err);
                    assert!(
                        err <= DIFFERENCE_TOLERANCE,
                        "{name}: Jp[{axis}][{}] = {} but the central difference is {difference}",
                        M::COORDINATES[k],
                        jp[axis][k]
                    );
                }
            }
        }
        eprintln!(
            "{name}: Jp = central differences of rp (h = {STEP:e}) to {worst:.2e} of max|Jp| \
             (< {DIFFERENCE_TOLERANCE:e})"
        );
    }
}

#[test]
fn jacobian_is_the_derivative_of_the_position() {
    for_every_model(&JacobianIsTheDerivative);
}

// ---------------------------------------------------------------------------------------
// The geometry, from the model file.

/// φj(l) of a clamped-free beam normalised to ∫φ² = l:
/// φ(x) = cosh βx − cos βx − σ(sinh βx − sin βx), σ = (cosh βl + cos βl)/(sinh βl + sin βl),
/// at x = l written as ½(1−σ)e^{βl} + ½(1+σ)e^{−βl} − cos βl + σ sin βl with 1 − σ free of
/// the cancellation of cosh against sinh. (It does not depend on l.)
fn cantilever_tip(j: usize) -> f64 {
    let bl = cantilever_root(j);
    let (s, c) = bl.sin_cos();
    let den = bl.sinh() + s;
    let sigma = (bl.cosh() + c) / den;
    let one_minus_sigma = (-(-bl).exp() + s - c) / den;
    0.5 * one_minus_sigma * bl.exp() + 0.5 * (1.0 + sigma) * (-bl).exp() - c + sigma * s
}

/// `R(a)·v`.
fn rot(a: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The chain's payload point from the model file, with the coordinate names of the layout
/// it assumes (base, joints, modes link by link).
struct Geometry {
    free: bool,
    joint_offset: f64,
    /// Per link: length and tip value φj(l) of each mode (zero unless clamped-free).
    links: Vec<(f64, Vec<f64>)>,
    /// Per link: φj′(l) where the next frame turns with the tip slope (tip-tangent), else 0.
    slopes: Vec<Vec<f64>>,
    /// Per link with foreshortening: its clamped-free shapes, for u(l) = −½∫₀ˡ (w′)² dx.
    shortening: Vec<Option<Vec<LoadedCantilever>>>,
    names: Vec<String>,
}

impl Geometry {
    fn new(model: &Model) -> Geometry {
        let free = matches!(model.base.kind, BaseKind::FreeFloating { .. });
        let mut names: Vec<String> = Vec::new();
        if free {
            names.extend(["x0", "y0", "theta0"].map(String::from));
        }
        names.extend((1..=model.links.len()).map(|i| format!("theta{i}")));
        let mut links = Vec::new();
        let (mut slopes, mut shortening) = (Vec::new(), Vec::new());
        for (i, link) in model.links.iter().enumerate() {
            let tip_tangent = link.next_frame == NextFrame::TipTangent;
            // The fixtures' own loaded cantilever (a zero load is the plain one).
            let load = if tip_tangent {
                outboard_load(model, i)
            } else {
                (0.0, 0.0, 0.0)
            };
            let shapes: Vec<LoadedCantilever> = (1..=link.modes)
                .filter(|_| link.boundary == Boundary::ClampedFree)
                .map(|j| LoadedCantilever::new(j, link.length, link.density, load))
                .collect();
            let tips: Vec<f64> = (1..=link.modes)
                .map(|j| match link.boundary {
                    Boundary::ClampedFree if tip_tangent => shapes[j - 1].value(link.length),
                    Boundary::ClampedFree => cantilever_tip(j),
                    // √2 sin(jπ) = 0: the next joint (or the payload) is on the chord.
                    Boundary::PinnedPinned | Boundary::Rigid => 0.0,
                })
                .collect();
            slopes.push(if tip_tangent {
                shapes.iter().map(|s| s.slope(link.length)).collect()
            } else {
                vec![0.0; link.modes]
            });
            assert!(
                !link.foreshortening || link.boundary == Boundary::ClampedFree,
                "this geometry shortens clamped-free links only"
            );
            shortening.push(link.foreshortening.then_some(shapes));
            names.extend((1..=tips.len()).map(|j| format!("q{}{j}", i + 1)));
            links.push((link.length, tips));
        }
        Geometry {
            free,
            joint_offset: model.base.joint_offset,
            links,
            slopes,
            shortening,
            names,
        }
    }

    /// Base distance from the origin plus the undeflected reach l0 + Σ li (m).
    fn scale(&self, zeta: &[f64]) -> f64 {
        let base = if self.free {
            zeta[0].hypot(zeta[1])
        } else {
            0.0
        };
        base + self.joint_offset + self.links.iter().map(|l| l.0).sum::<f64>()
    }

    fn payload_point(&self, zeta: &[f64]) -> [f64; 2] {
        let (mut p, mut alpha, mut next) = if self.free {
            let arm = rot(zeta[2], [self.joint_offset, 0.0]);
            ([zeta[0] + arm[0], zeta[1] + arm[1]], zeta[2], 3)
        } else {
            ([self.joint_offset, 0.0], 0.0, 0)
        };
        let mut mode = next + self.links.len();
        for (i, (length, tips)) in self.links.iter().enumerate() {
            alpha += zeta[next];
            next += 1;
            let q = &zeta[mode..mode + tips.len()];
            let deflection: f64 = tips.iter().zip(q).map(|(t, q)| t * q).sum();
            // u(l) = −½∫₀ˡ (w′)² dx by a 16-point rule on 8 panels.
            let shortening = match &self.shortening[i] {
                Some(shapes) => {
                    let h = length / 8.0;
                    let mut u = 0.0;
                    for p in 0..8 {
                        for &(t, w) in &gauss_legendre(16) {
                            let x = (p as f64 + 0.5 + 0.5 * t) * h;
                            let slope: f64 =
                                shapes.iter().zip(q).map(|(s, q)| s.slope(x) * q).sum();
                            u -= 0.25 * h * w * slope * slope;
                        }
                    }
                    u
                }
                None => 0.0,
            };
            mode += tips.len();
            let d = rot(alpha, [*length + shortening, deflection]);
            p = [p[0] + d[0], p[1] + d[1]];
            // A tip-tangent link turns the next frame by its tip slope.
            alpha += self.slopes[i]
                .iter()
                .zip(q)
                .map(|(s, q)| s * q)
                .sum::<f64>();
        }
        p
    }
}

struct PositionIsTheGeometry;

impl ModelCheck for PositionIsTheGeometry {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let g = Geometry::new(&model_file(name));
        assert_eq!(g.names, M::COORDINATES, "{name}: coordinate layout");
        for ((length, tips), slopes) in g.links.iter().zip(&g.slopes) {
            if slopes.iter().any(|&s| s != 0.0) {
                continue;
            }
            for (j, t) in tips.iter().enumerate() {
                // The tip value of a clamped-free mode is ±2 (docs/model.md §1.4).
                assert!(
                    *t == 0.0 || (t.abs() - 2.0).abs() < 1e-9,
                    "{name}: φ{}(l = {length}) = {t}",
                    j + 1
                );
            }
        }
        let mut r = rng(33);
        let mut worst = 0.0f64;
        for _ in 0..STATES {
            let (zeta, _) = random_state::<M, N>(&mut r);
            let got = position::<M, N>(&zeta);
            let want = g.payload_point(&zeta);
            let scale = g.scale(&zeta);
            for axis in 0..2 {
                let err = (got[axis] - want[axis]).abs() / scale;
                worst = worst.max(err);
                assert!(
                    err <= POSITION_TOLERANCE,
                    "{name}: rp[{axis}] = {} but the geometry gives {} at {zeta:?}",
                    got[axis],
                    want[axis]
                );
            }
        }
        // The straight, undeformed arm reaches along the base's x-axis.
        let mut straight = [0.0; N];
        if g.free {
            (straight[0], straight[1]) = (0.3, -0.7);
        }
        let tip = position::<M, N>(&straight);
        let reach = g.scale(&[0.0, 0.0]);
        let base = if g.free { [0.3, -0.7] } else { [0.0, 0.0] };
        assert!(
            (tip[0] - base[0] - reach).abs() < 1e-12 * reach && (tip[1] - base[1]).abs() < 1e-15,
            "{name}: straight arm's tip at {tip:?}, reach {reach}"
        );
        eprintln!(
            "{name}: rp = geometry from the model file to {worst:.2e} of the reach \
             (< {POSITION_TOLERANCE:e})"
        );
    }
}

#[test]
fn position_is_the_geometry_of_the_model_file() {
    for_every_model(&PositionIsTheGeometry);
}

struct MaxPayloadIsTheModelFiles;

impl ModelCheck for MaxPayloadIsTheModelFiles {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        let want = model_file(name).max_payload.unwrap_or(f64::INFINITY);
        assert_eq!(M::MAX_PAYLOAD, want, "{name}: MAX_PAYLOAD");
        assert_eq!(Shape::of::<M, N>().max_payload, want, "{name}: Shape");
    }
}

#[test]
fn max_payload_is_the_model_files() {
    let visited = for_every_model(&MaxPayloadIsTheModelFiles);
    // Both cases are exercised: a rated payload and none.
    assert!(visited.contains(&"shen2023"));
    assert_eq!(flexarm_registry::flexarm_model_shen2023::MAX_PAYLOAD, 20.0);
    assert!(visited.iter().any(|n| model_file(n).max_payload.is_none()));
}
