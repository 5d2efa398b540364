//! Kinetic energy by direct quadrature against the generated mass matrix.
//!
//! For every registered model (every `models/*.toml`, through
//! `flexarm_registry::for_each_model!`, its geometry read from the model file of the name the
//! registry gives), at 20 seeded random states each and payload masses 0, 1.5 and 6 kg, this
//! test computes the kinetic energy of MODEL.md §2,
//!
//! ```text
//! T = ½ m0|ṙ0|² + ½ J0 θ̇0² + Σi ½ mhi|ṗi|² + Σi ½ ∫ ρi|ṙi(x)|² dx + ½ m|ṙp|²,
//! ```
//!
//! straight from the position formulas of MODEL.md §1 (generalised to N links as its
//! "Longer chains" section says; a fixed base has no term and does not move) and checks that
//! it equals `½ ζ̇ᵀ (M0 + m·Cm) ζ̇` from the generated code to 1e-10 relative. It also
//! rebuilds every entry of M from the quadrature energy by polarisation,
//! `Mij = T(ei + ej) − T(ei) − T(ej)`, and compares entry by entry (relative to the largest
//! entry), which also catches an asymmetric or mis-placed entry that a single quadratic form
//! could hide.
//!
//! Why it is independent of the generator: nothing here calls into `flexarm_codegen` except
//! the model-file parser. The clamped-free frequency roots (bisection on
//! `cos x + 1/cosh x = 0`) and the Gauss–Legendre nodes and weights (Newton on the Legendre
//! recurrence) are the test fixtures' own (`flexarm_tests`); the mode shapes (in a
//! cancellation-free exponential form), the composite rule and the point velocities
//! (differentiated by hand: `d/dt R(α)v = α̇ J R(α) v + R(α) v̇`, with `J` the rotation by
//! +π/2) are all written out below. No modal integral is precomputed:
//! the energy density `ρ|ṙ(x)|²` is integrated directly at each state, so any error in the
//! generator's symbolic derivation, its modal constants or its coordinate ordering shows up
//! as an energy mismatch.

use approx::{abs_diff_eq, relative_eq};
use flexarm::GeneratedModel;
use flexarm_codegen::model::{BaseKind, Boundary, Model, NextFrame};
use flexarm_tests::{
    cantilever_root, for_every_model, gauss_legendre, mass_matrix, model_file, outboard_load,
    random_state, rng, LoadedCantilever, ModelCheck,
};
use std::f64::consts::PI;

/// Payload masses at which the energies are compared (kg).
const PAYLOADS: [f64; 3] = [0.0, 1.5, 6.0];
/// Random states per model.
const STATES: usize = 20;
/// Relative tolerance on the energy and on the entries of M.
const TOLERANCE: f64 = 1e-10;
/// Composite Gauss–Legendre rule on each link: panels × points per panel.
const PANELS: usize = 6;
const POINTS: usize = 16;

// ---------------------------------------------------------------------------------------
// Planar vectors.

type V2 = [f64; 2];

fn add(a: V2, b: V2) -> V2 {
    [a[0] + b[0], a[1] + b[1]]
}

fn scale(s: f64, a: V2) -> V2 {
    [s * a[0], s * a[1]]
}

fn norm2(a: V2) -> f64 {
    a[0] * a[0] + a[1] * a[1]
}

/// `R(a)·v`.
fn rot(a: f64, v: V2) -> V2 {
    let (s, c) = a.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// `R(π/2)·v`, so that `d/dt R(α)v = α̇ J(R(α)v) + R(α)v̇`.
fn perp(v: V2) -> V2 {
    [-v[1], v[0]]
}

// ---------------------------------------------------------------------------------------
// Gauss–Legendre quadrature.

/// Composite rule on [0, l]: `(x, w)` pairs.
fn composite_rule(l: f64) -> Vec<(f64, f64)> {
    let base = gauss_legendre(POINTS);
    let h = l / PANELS as f64;
    let mut rule = Vec::with_capacity(PANELS * POINTS);
    for p in 0..PANELS {
        let mid = (p as f64 + 0.5) * h;
        for &(t, w) in &base {
            rule.push((mid + 0.5 * h * t, 0.5 * h * w));
        }
    }
    rule
}

// ---------------------------------------------------------------------------------------
// Mode shapes.

/// One mode shape φ(x) on [0, l], normalised to ∫φ² = l.
#[derive(Clone, Copy, Debug)]
enum Shape {
    /// `√2 sin(kx)`, k = jπ/l.
    Pinned { k: f64 },
    /// `cosh βx − cos βx − σ(sinh βx − sin βx)`, evaluated as
    /// `½(1−σ)e^{βx} + ½(1+σ)e^{−βx} − cos βx + σ sin βx`.
    Cantilever {
        beta: f64,
        sigma: f64,
        one_minus_sigma: f64,
    },
    /// A tip-tangent link's eigenfunction of its cantilever loaded by the rigid outboard chain
    /// (the fixtures' own 4×4 solution).
    Loaded(LoadedCantilever),
}

impl Shape {
    fn pinned(j: usize, l: f64) -> Shape {
        Shape::Pinned {
            k: j as f64 * PI / l,
        }
    }

    fn cantilever(j: usize, l: f64) -> Shape {
        let bl = cantilever_root(j);
        let (s, c) = bl.sin_cos();
        let den = bl.sinh() + s;
        // σ = (cosh βl + cos βl)/(sinh βl + sin βl); 1 − σ without the cancellation
        // of cosh against sinh: sinh βl − cosh βl = −e^{−βl}.
        let sigma = (bl.cosh() + c) / den;
        let one_minus_sigma = (-(-bl).exp() + s - c) / den;
        Shape::Cantilever {
            beta: bl / l,
            sigma,
            one_minus_sigma,
        }
    }

    fn value(self, x: f64) -> f64 {
        match self {
            Shape::Pinned { k } => std::f64::consts::SQRT_2 * (k * x).sin(),
            Shape::Cantilever {
                beta,
                sigma,
                one_minus_sigma,
            } => {
                let bx = beta * x;
                let (s, c) = bx.sin_cos();
                0.5 * one_minus_sigma * bx.exp() + 0.5 * (1.0 + sigma) * (-bx).exp() - c + sigma * s
            }
            Shape::Loaded(shape) => shape.value(x),
        }
    }

    /// φ′(x).
    fn slope(self, x: f64) -> f64 {
        match self {
            Shape::Pinned { k } => std::f64::consts::SQRT_2 * k * (k * x).cos(),
            Shape::Cantilever {
                beta,
                sigma,
                one_minus_sigma,
            } => {
                let bx = beta * x;
                let (s, c) = bx.sin_cos();
                beta * (0.5 * one_minus_sigma * bx.exp() - 0.5 * (1.0 + sigma) * (-bx).exp()
                    + s
                    + sigma * c)
            }
            Shape::Loaded(shape) => shape.slope(x),
        }
    }
}

// ---------------------------------------------------------------------------------------
// The model, read independently of the generator.

/// `(weight, φj′ at the node)` of the rule on [0, x] of one point.
type InnerRule = Vec<(f64, Vec<f64>)>;

/// One link with its quadrature rule and mode-shape tables.
struct LinkData {
    length: f64,
    hub_mass: f64,
    /// `(x, ρ·w)` quadrature points.
    rule: Vec<(f64, f64)>,
    /// `phi[k][j]` = φj at quadrature point k.
    phi: Vec<Vec<f64>>,
    /// φj at the end point (zero for pinned-pinned: the next joint is on the chord).
    phi_end: Vec<f64>,
    /// φj′ at the end point where the next frame turns with the tip slope (tip-tangent),
    /// zero otherwise.
    slope_end: Vec<f64>,
    /// With foreshortening: φj′ at the inner rule's points of [0, x] for each outer point
    /// (and the end last), `(weight, φ′)` pairs: u(x) = −½∫₀ˣ (w′)² dξ at each state.
    shortening: Option<Vec<InnerRule>>,
    /// Index of θi in ζ.
    angle: usize,
    /// Index of qi1 in ζ.
    first_mode: usize,
    modes: usize,
}

/// Everything the energy needs, with the coordinate layout derived here from the links.
struct Chain {
    /// `(m0, J0)` for a free-floating base; `None` for a fixed base.
    base: Option<(f64, f64)>,
    joint_offset: f64,
    links: Vec<LinkData>,
    names: Vec<String>,
}

impl Chain {
    fn new(model: &Model) -> Chain {
        let base = match model.base.kind {
            BaseKind::FreeFloating { mass, inertia } => Some((mass, inertia)),
            BaseKind::Fixed => None,
        };
        let mut names: Vec<String> = Vec::new();
        if base.is_some() {
            names.extend(["x0", "y0", "theta0"].map(String::from));
        }
        let n_links = model.links.len();
        let first_angle = names.len();
        for i in 1..=n_links {
            names.push(format!("theta{i}"));
        }
        let mut links = Vec::new();
        for (i, link) in model.links.iter().enumerate() {
            let l = link.length;
            let tip_tangent = link.next_frame == NextFrame::TipTangent;
            let shapes: Vec<Shape> = match link.boundary {
                Boundary::Rigid => Vec::new(),
                Boundary::PinnedPinned => (1..=link.modes).map(|j| Shape::pinned(j, l)).collect(),
                Boundary::ClampedFree if tip_tangent => {
                    let load = outboard_load(model, i);
                    (1..=link.modes)
                        .map(|j| Shape::Loaded(LoadedCantilever::new(j, l, link.density, load)))
                        .collect()
                }
                Boundary::ClampedFree => {
                    (1..=link.modes).map(|j| Shape::cantilever(j, l)).collect()
                }
            };
            let first_mode = names.len();
            for j in 1..=shapes.len() {
                names.push(format!("q{}{}", i + 1, j));
            }
            let rule: Vec<(f64, f64)> = composite_rule(l)
                .into_iter()
                .map(|(x, w)| (x, link.density * w))
                .collect();
            let phi = rule
                .iter()
                .map(|&(x, _)| shapes.iter().map(|s| s.value(x)).collect())
                .collect();
            let phi_end = match link.boundary {
                Boundary::ClampedFree => shapes.iter().map(|s| s.value(l)).collect(),
                _ => vec![0.0; shapes.len()],
            };
            let slope_end = if tip_tangent {
                shapes.iter().map(|s| s.slope(l)).collect()
            } else {
                vec![0.0; shapes.len()]
            };
            let inner = |x: f64| -> InnerRule {
                composite_rule(x)
                    .into_iter()
                    .map(|(t, w)| (w, shapes.iter().map(|s| s.slope(t)).collect()))
                    .collect()
            };
            let shortening = link.foreshortening.then(|| {
                let mut tables: Vec<InnerRule> = rule.iter().map(|&(x, _)| inner(x)).collect();
                tables.push(inner(l));
                tables
            });
            links.push(LinkData {
                length: l,
                hub_mass: link.hub_mass,
                rule,
                phi,
                phi_end,
                slope_end,
                shortening,
                angle: first_angle + i,
                first_mode,
                modes: shapes.len(),
            });
        }
        Chain {
            base,
            joint_offset: model.base.joint_offset,
            links,
            names,
        }
    }

    /// Kinetic energy split as `(T0, Tp)` with `T = T0 + m·Tp` (`Tp` = ½|ṙp|²), and the
    /// per-body parts of T0 for diagnostics: `[base, hub 1, link 1, hub 2, link 2, …]`.
    fn energy(&self, zeta: &[f64], zeta_dot: &[f64]) -> (f64, f64, Vec<f64>) {
        let mut parts = Vec::new();
        // Base: r0 = (x0, y0), attitude θ0.
        let (mut p_dot, mut alpha, mut alpha_dot) = match self.base {
            Some((m0, j0)) => {
                let r0_dot = [zeta_dot[0], zeta_dot[1]];
                parts.push(0.5 * m0 * norm2(r0_dot) + 0.5 * j0 * zeta_dot[2] * zeta_dot[2]);
                // p1 = r0 + R(θ0)(l0, 0).
                let arm = rot(zeta[2], [self.joint_offset, 0.0]);
                (
                    add(r0_dot, scale(zeta_dot[2], perp(arm))),
                    zeta[2],
                    zeta_dot[2],
                )
            }
            None => {
                parts.push(0.0);
                ([0.0, 0.0], 0.0, 0.0)
            }
        };
        for link in &self.links {
            // Hub at the root joint p_i.
            parts.push(0.5 * link.hub_mass * norm2(p_dot));
            // α_i = α_{i−1} + (tip slope of link i−1 if tip-tangent) + θ_i.
            alpha += zeta[link.angle];
            alpha_dot += zeta_dot[link.angle];
            let q = &zeta[link.first_mode..link.first_mode + link.modes];
            let q_dot = &zeta_dot[link.first_mode..link.first_mode + link.modes];
            // Axial shortening u = −½∫₀ˣ (w′)², u̇ = −∫₀ˣ w′ẇ′ at a point's inner rule.
            let shorten = |table: &[(f64, Vec<f64>)]| -> (f64, f64) {
                let (mut u, mut u_dot) = (0.0, 0.0);
                for (w, dphi) in table {
                    let slope: f64 = dphi.iter().zip(q).map(|(f, q)| f * q).sum();
                    let rate: f64 = dphi.iter().zip(q_dot).map(|(f, q)| f * q).sum();
                    u -= 0.5 * w * slope * slope;
                    u_dot -= w * slope * rate;
                }
                (u, u_dot)
            };
            // ṙ(x) = ṗ + α̇ J R(α)(x + u, w) + R(α)(u̇, ẇ).
            let point_velocity = |x: f64, phi: &[f64], axial: (f64, f64)| -> V2 {
                let w: f64 = phi.iter().zip(q).map(|(f, q)| f * q).sum();
                let w_dot: f64 = phi.iter().zip(q_dot).map(|(f, q)| f * q).sum();
                let d = rot(alpha, [x + axial.0, w]);
                add(
                    add(p_dot, scale(alpha_dot, perp(d))),
                    rot(alpha, [axial.1, w_dot]),
                )
            };
            let axial = |k: usize| match &link.shortening {
                Some(tables) => shorten(&tables[k]),
                None => (0.0, 0.0),
            };
            let mut beam = 0.0;
            for (k, (&(x, rho_w), phi)) in link.rule.iter().zip(&link.phi).enumerate() {
                beam += rho_w * norm2(point_velocity(x, phi, axial(k)));
            }
            parts.push(0.5 * beam);
            // Next joint (or payload) at r_i(l_i): its velocity is ṙ_i(l_i).
            p_dot = point_velocity(link.length, &link.phi_end, axial(link.rule.len()));
            // A tip-tangent link turns the next frame by its tip slope.
            alpha += link
                .slope_end
                .iter()
                .zip(q)
                .map(|(f, q)| f * q)
                .sum::<f64>();
            alpha_dot += link
                .slope_end
                .iter()
                .zip(q_dot)
                .map(|(f, q)| f * q)
                .sum::<f64>();
        }
        (parts.iter().sum(), 0.5 * norm2(p_dot), parts)
    }
}

// ---------------------------------------------------------------------------------------
// The check.

/// `M0` and `Cm` from the quadrature energy by polarisation: `Mii = 2T(ei)`,
/// `Mij = T(ei + ej) − T(ei) − T(ej)`.
fn polarise<const N: usize>(chain: &Chain, zeta: &[f64; N]) -> ([[f64; N]; N], [[f64; N]; N]) {
    let energy = |i: usize, j: usize| {
        let mut v = [0.0; N];
        v[i] = 1.0;
        v[j] = 1.0;
        let (t0, tp, _) = chain.energy(zeta, &v);
        (t0, tp)
    };
    let diag: Vec<(f64, f64)> = (0..N).map(|i| energy(i, i)).collect();
    let (mut m0, mut cm) = ([[0.0; N]; N], [[0.0; N]; N]);
    for i in 0..N {
        m0[i][i] = 2.0 * diag[i].0;
        cm[i][i] = 2.0 * diag[i].1;
        for j in 0..i {
            let (a, b) = energy(i, j);
            m0[i][j] = a - diag[i].0 - diag[j].0;
            cm[i][j] = b - diag[i].1 - diag[j].1;
            m0[j][i] = m0[i][j];
            cm[j][i] = cm[i][j];
        }
    }
    (m0, cm)
}

struct EnergyMatchesQuadrature;

impl ModelCheck for EnergyMatchesQuadrature {
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str) {
        energy_matches_quadrature::<M, N>(name);
    }
}

fn energy_matches_quadrature<M: GeneratedModel<N>, const N: usize>(name: &str) {
    let model = model_file(name);
    let chain = Chain::new(&model);
    assert_eq!(
        chain.names,
        M::COORDINATES.to_vec(),
        "{name}: coordinate order of the generated code differs from MODEL.md's"
    );
    assert_eq!(
        chain.names,
        model.coordinate_names(),
        "{name}: model file order"
    );

    // Self-checks of the ingredients: quadrature exactness and mode normalisation.
    for link in &chain.links {
        let l = link.length;
        let rho: f64 = link.rule.iter().map(|&(_, w)| w).sum::<f64>() / l;
        let x4: f64 = link.rule.iter().map(|&(x, w)| w * x.powi(4)).sum::<f64>() / rho;
        assert!(
            relative_eq!(x4, l.powi(5) / 5.0, epsilon = 0.0, max_relative = 1e-14),
            "{name}: quadrature of x⁴ {x4}, exact {}",
            l.powi(5) / 5.0
        );
        for a in 0..link.modes {
            for b in 0..link.modes {
                let ab: f64 = link
                    .rule
                    .iter()
                    .zip(&link.phi)
                    .map(|(&(_, w), phi)| w * phi[a] * phi[b])
                    .sum::<f64>()
                    / (rho * l);
                let expected = if a == b { 1.0 } else { 0.0 };
                // A loaded cantilever's shapes are orthogonal only with the tip body's terms.
                if a != b && link.slope_end.iter().any(|&s| s != 0.0) {
                    continue;
                }
                assert!(
                    abs_diff_eq!(ab, expected, epsilon = 1e-13),
                    "{name}: ∫φ{}φ{}/l = {ab}, expected {expected}",
                    a + 1,
                    b + 1
                );
            }
        }
    }

    // A different seeded stream per model (several share N).
    let seed = name.bytes().fold(0x6b69_6e65_7469_6300u64, |h, b| {
        h.rotate_left(8) ^ u64::from(b)
    });
    let mut rng = rng(seed);
    let (mut worst_t, mut worst_m) = (0.0f64, 0.0f64);
    for state in 0..STATES {
        let (zeta, zeta_dot) = random_state::<M, N>(&mut rng);
        let (t0, tp, parts) = chain.energy(&zeta, &zeta_dot);
        let (m0_quad, cm_quad) = polarise::<N>(&chain, &zeta);
        for &m in &PAYLOADS {
            let mm = mass_matrix::<M, N>(&zeta, m);
            let mut t_gen = 0.0;
            for i in 0..N {
                for j in 0..N {
                    t_gen += 0.5 * zeta_dot[i] * mm[i][j] * zeta_dot[j];
                }
            }
            let t_quad = t0 + m * tp;
            let rel = (t_gen - t_quad).abs() / t_quad.abs();
            worst_t = worst_t.max(rel);
            assert!(
                relative_eq!(t_gen, t_quad, epsilon = 0.0, max_relative = TOLERANCE),
                "{name}, state {state}, payload {m}: T by quadrature {t_quad:.15e}, \
                 ½ζ̇ᵀMζ̇ {t_gen:.15e}, relative difference {rel:.3e}\n\
                 ζ = {zeta:?}\nζ̇ = {zeta_dot:?}\n\
                 parts [base, hub1, link1, hub2, link2, …] = {parts:?}, payload ½|ṙp|² = {tp:e}"
            );

            // Entry by entry, against M0 + m·Cm rebuilt from the quadrature energy.
            let scale_m = mm.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
            for i in 0..N {
                for j in 0..N {
                    let quad = m0_quad[i][j] + m * cm_quad[i][j];
                    let rel = (mm[i][j] - quad).abs() / scale_m;
                    worst_m = worst_m.max(rel);
                    assert!(
                        rel < TOLERANCE,
                        "{name}, state {state}, payload {m}: M[{}][{}] generated {:.15e}, \
                         quadrature {quad:.15e} (difference {:.3e} of max|M| {scale_m:.3e})\n\
                         ζ = {zeta:?}",
                        chain.names[i],
                        chain.names[j],
                        mm[i][j],
                        mm[i][j] - quad,
                    );
                }
            }
        }
    }
    eprintln!(
        "{name}: largest relative error in T {worst_t:.3e}, in M entries (of max|M|) {worst_m:.3e}"
    );
}

#[test]
fn kinetic_energy_matches_quadrature() {
    for_every_model(&EnergyMatchesQuadrature);
}
