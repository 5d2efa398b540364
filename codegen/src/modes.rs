//! Euler–Bernoulli mode shapes and the modal integrals the Lagrangian needs (docs/model.md §1–2).
//!
//! Computed at generation time to full f64 precision: cantilever eigenvalues by bisection on
//! the well-conditioned form `cos x + 1/cosh x = 0`, shapes in an overflow-free form, and
//! integrals by composite Gauss–Legendre quadrature.

use crate::model::{Boundary, Link, NextFrame};
use crate::quadrature::GaussLegendre;

/// Root `βl` of `cos βl · cosh βl = −1` for cantilever mode `j` (1-based).
pub fn cantilever_eigenvalue(j: usize) -> f64 {
    assert!(j >= 1);
    let centre = (2 * j - 1) as f64 * std::f64::consts::FRAC_PI_2;
    let f = |x: f64| x.cos() + 1.0 / x.cosh();
    bisect(
        f,
        centre - std::f64::consts::FRAC_PI_4,
        centre + std::f64::consts::FRAC_PI_4,
    )
}

/// The root of `f` in [lo, hi], where it changes sign, to the last bit: bisection until the
/// ends are adjacent floats, then the end with the smaller residual.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if f(lo).abs() <= f(hi).abs() {
        lo
    } else {
        hi
    }
}

/// The rigid outboard chain a tip-tangent link carries, at the reference configuration
/// (straight, no payload): what loads its tip when the joints are held (docs/model.md §1.4).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct TipLoad {
    /// Outboard mass (kg), the next hub included.
    pub mass: f64,
    /// Its first moment about the tip along the tip tangent (kg·m).
    pub moment: f64,
    /// Its moment of inertia about the tip (kg·m²).
    pub inertia: f64,
}

impl TipLoad {
    /// The load on link `i`'s tip from links `i+1…` and their hubs, straight, as rigid bodies.
    pub fn outboard(links: &[Link], i: usize) -> TipLoad {
        let (mut mass, mut moment, mut inertia, mut r) = (0.0, 0.0, 0.0, 0.0);
        for link in &links[i + 1..] {
            let (rho, l) = (link.density, link.length);
            mass += link.hub_mass + rho * l;
            moment += link.hub_mass * r + rho * l * (r + 0.5 * l);
            inertia += link.hub_mass * r * r + rho * ((r + l).powi(3) - r.powi(3)) / 3.0;
            r += l;
        }
        TipLoad {
            mass,
            moment,
            inertia,
        }
    }
}

/// One mode of one link: its shape and the integrals of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// Wavenumber β (1/m).
    pub beta: f64,
    /// Cantilever shape coefficient σ (zero for pinned-pinned).
    pub sigma: f64,
    /// `1 − σ`, computed without cancellation (σ → 1 as βl grows); 1 for pinned-pinned. The
    /// emitted `mode_shape` uses it for the growing exponential of the cantilever shape.
    pub one_minus_sigma: f64,
    /// Scale of the shape, so that ∫φ² = l: exactly 1 except for a tip-loaded cantilever.
    pub amplitude: f64,
    /// `φ(l)`, the tip deflection per unit modal coordinate (exactly 0 for pinned-pinned).
    pub tip: f64,
    /// `φ′(l)`, the tip slope per unit modal coordinate (rad/m).
    pub slope: f64,
    /// `∫₀ˡ φ dx`.
    pub integral: f64,
    /// `∫₀ˡ x φ dx`.
    pub first_moment: f64,
    /// Modal stiffness `EI ∫ (φ'')² dx` (`EI β⁴ l` for an unloaded shape).
    pub stiffness: f64,
}

/// The integrals of the axial shortening u(x) = −½ Σjk qj qk Gjk(x), Gjk(x) = ∫₀ˣ φj′ φk′ dξ
/// (docs/model.md §1.7); pairs `(j, k)`, j ≤ k, in the order of [`Shortening::pairs`].
#[derive(Clone, Debug, PartialEq)]
pub struct Shortening {
    /// The mode pairs (0-based), j ≤ k.
    pub pairs: Vec<(usize, usize)>,
    /// `Gjk(l)`.
    pub end: Vec<f64>,
    /// `∫₀ˡ Gjk dx`.
    pub integral: Vec<f64>,
    /// `∫₀ˡ x Gjk dx`.
    pub first_moment: Vec<f64>,
    /// `∫₀ˡ φm Gjk dx`, `[m][pair]`.
    pub with_mode: Vec<Vec<f64>>,
    /// `∫₀ˡ Gjk Gmn dx`, `[pair][pair]`.
    pub product: Vec<Vec<f64>>,
}

/// The modal description of one link.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkModes {
    /// Boundary conditions.
    pub boundary: Boundary,
    /// Length.
    pub length: f64,
    /// The tip load the shapes are eigenfunctions for (a tip-tangent clamped-free link).
    pub load: Option<TipLoad>,
    /// The retained modes.
    pub modes: Vec<Mode>,
    /// `∫₀ˡ φi φj dx`: l δij, except between the shapes of a tip-loaded cantilever.
    pub gram: Vec<Vec<f64>>,
    /// The shortening integrals, when the link has foreshortening.
    pub shortening: Option<Shortening>,
}

impl LinkModes {
    /// The modes of every link of a chain: a tip-tangent clamped-free link carries the
    /// eigenfunctions of its cantilever loaded by the outboard chain ([`TipLoad::outboard`]).
    pub fn chain(links: &[Link]) -> Vec<LinkModes> {
        links
            .iter()
            .enumerate()
            .map(|(i, link)| {
                let loaded = link.boundary == Boundary::ClampedFree
                    && link.next_frame == NextFrame::TipTangent;
                let load = loaded.then(|| TipLoad::outboard(links, i));
                LinkModes::with(link, link.modes, load)
            })
            .collect()
    }

    /// `n` modes of a link, eigenfunctions of its beam with `load` at a clamped-free tip.
    pub fn with(link: &Link, n: usize, load: Option<TipLoad>) -> LinkModes {
        let l = link.length;
        let quad = GaussLegendre::new(24);
        let loaded_roots = load.map(|t| {
            let rho = link.density;
            loaded_cantilever_roots(
                n,
                t.mass / (rho * l),
                t.moment / (rho * l * l),
                t.inertia / (rho * l * l * l),
            )
        });
        let modes = (1..=n)
            .map(|j| {
                let (beta, sigma, one_minus_sigma) = match (link.boundary, &loaded_roots) {
                    (Boundary::PinnedPinned, _) => (j as f64 * std::f64::consts::PI / l, 0.0, 1.0),
                    (Boundary::ClampedFree, None) => {
                        let bl = cantilever_eigenvalue(j);
                        (bl / l, cantilever_sigma(bl), self::one_minus_sigma(bl))
                    }
                    (Boundary::ClampedFree, Some(roots)) => {
                        let (bl, sigma, oms) = roots[j - 1];
                        (bl / l, sigma, oms)
                    }
                    (Boundary::Rigid, _) => unreachable!("rigid links have no modes"),
                };
                let oms = shape_oms(link.boundary, load.is_some(), beta, l, one_minus_sigma);
                let raw = |x: f64| shape_terms(link.boundary, beta, sigma, oms, x);
                let amplitude = match load {
                    None => 1.0,
                    Some(_) => (l / quad.integrate(0.0, l, 32, |x| raw(x).0.powi(2))).sqrt(),
                };
                let shape = |x: f64| amplitude * raw(x).0;
                // φ(l) is exactly 0 (pinned-pinned) or ±2 = 2·sign(sin βl) (clamped-free, from
                // cos βl cosh βl = −1); using the identity keeps rounding noise out of the code.
                let tip = match (link.boundary, load) {
                    (Boundary::PinnedPinned, _) => 0.0,
                    (_, None) => 2.0f64.copysign((beta * l).sin()),
                    (_, Some(_)) => shape(l),
                };
                let slope = amplitude * raw(l).1;
                let (integral, first_moment) = match link.boundary {
                    // Closed forms, so that even modes integrate to exactly zero.
                    Boundary::PinnedPinned => {
                        let jpi = j as f64 * std::f64::consts::PI;
                        let odd = if j % 2 == 1 { 1.0 } else { -1.0 };
                        let integral = if j % 2 == 1 {
                            2.0 * std::f64::consts::SQRT_2 * l / jpi
                        } else {
                            0.0
                        };
                        (integral, odd * std::f64::consts::SQRT_2 * l * l / jpi)
                    }
                    _ => (
                        quad.integrate(0.0, l, 32, shape),
                        quad.integrate(0.0, l, 32, |x| x * shape(x)),
                    ),
                };
                // EI∫φ″² = EI β⁴ (∫φ² + tip terms / ρ) for the loaded eigenfunction: the tip
                // conditions turn the boundary terms of the integration by parts into its
                // kinetic energy (docs/model.md §1.4).
                let stiffness = match load {
                    None => link.flexural_rigidity * beta.powi(4) * l,
                    Some(t) => {
                        let tip_terms = t.mass * tip * tip
                            + 2.0 * t.moment * tip * slope
                            + t.inertia * slope * slope;
                        link.flexural_rigidity * beta.powi(4) * (l + tip_terms / link.density)
                    }
                };
                Mode {
                    beta,
                    sigma,
                    one_minus_sigma,
                    amplitude,
                    tip,
                    slope,
                    integral,
                    first_moment,
                    stiffness,
                }
            })
            .collect::<Vec<Mode>>();
        let mut lm = LinkModes {
            boundary: link.boundary,
            length: l,
            load,
            modes,
            gram: Vec::new(),
            shortening: None,
        };
        lm.gram = (0..n)
            .map(|a| {
                (0..n)
                    .map(|b| match load {
                        None if a == b => l,
                        None => 0.0,
                        Some(_) => quad.integrate(0.0, l, 32, |x| lm.shape(a, x) * lm.shape(b, x)),
                    })
                    .collect()
            })
            .collect();
        if link.foreshortening && n > 0 {
            lm.shortening = Some(lm.shortening_integrals());
        }
        lm
    }

    /// `φj(x)` for mode index `j` (0-based).
    pub fn shape(&self, j: usize, x: f64) -> f64 {
        self.terms(j, x).0
    }

    /// `φj′(x)` for mode index `j` (0-based).
    pub fn slope(&self, j: usize, x: f64) -> f64 {
        self.terms(j, x).1
    }

    fn terms(&self, j: usize, x: f64) -> (f64, f64) {
        let m = &self.modes[j];
        let oms = shape_oms(
            self.boundary,
            self.load.is_some(),
            m.beta,
            self.length,
            m.one_minus_sigma,
        );
        let (a, b) = shape_terms(self.boundary, m.beta, m.sigma, oms, x);
        (m.amplitude * a, m.amplitude * b)
    }

    /// `Gjk(x) = ∫₀ˣ φj′ φk′ dξ` for every pair, by Gauss–Legendre on [0, x].
    fn shortening_at(&self, quad: &GaussLegendre, pairs: &[(usize, usize)], x: f64) -> Vec<f64> {
        pairs
            .iter()
            .map(|&(j, k)| quad.integrate(0.0, x, 8, |t| self.slope(j, t) * self.slope(k, t)))
            .collect()
    }

    fn shortening_integrals(&self) -> Shortening {
        let n = self.modes.len();
        let pairs: Vec<(usize, usize)> = (0..n).flat_map(|j| (j..n).map(move |k| (j, k))).collect();
        let np = pairs.len();
        let l = self.length;
        let quad = GaussLegendre::new(24);
        // One tabulation of G at the outer rule's nodes serves every integral.
        let nodes = quad.composite_nodes(0.0, l, 32);
        let table: Vec<(f64, f64, Vec<f64>)> = nodes
            .iter()
            .map(|&(x, w)| (x, w, self.shortening_at(&quad, &pairs, x)))
            .collect();
        let sum = |f: &dyn Fn(f64, &[f64]) -> f64| -> f64 {
            table.iter().map(|(x, w, g)| w * f(*x, g)).sum()
        };
        Shortening {
            end: self.shortening_at(&quad, &pairs, l),
            integral: (0..np).map(|p| sum(&|_, g| g[p])).collect(),
            first_moment: (0..np).map(|p| sum(&|x, g| x * g[p])).collect(),
            with_mode: (0..n)
                .map(|m| {
                    (0..np)
                        .map(|p| sum(&|x, g| self.shape(m, x) * g[p]))
                        .collect()
                })
                .collect(),
            product: (0..np)
                .map(|a| (0..np).map(|b| sum(&|_, g| g[a] * g[b])).collect())
                .collect(),
            pairs,
        }
    }
}

/// Roots `(βl, σ, 1 − σ)` of the first `n` modes of a cantilever whose tip carries a rigid body
/// of mass ratio `mass` = M/(ρl), first-moment ratio `moment` = S/(ρl²) and inertia ratio
/// `inertia` = J/(ρl³). With φ = cosh βx − cos βx − σ(sinh βx − sin βx) and ω² = EIβ⁴/ρ, the tip
/// conditions EI φ‴ = −ω²(Mφ + Sφ′) and EI φ″ = ω²(Sφ + Jφ′) are two linear equations in
/// (1, σ); their determinant, scaled by e^{−2βl}, is scanned for sign changes and bisected.
pub fn loaded_cantilever_roots(
    n: usize,
    mass: f64,
    moment: f64,
    inertia: f64,
) -> Vec<(f64, f64, f64)> {
    // Rows (A, B, B − A) of the moment and shear conditions, A − σB = 0, scaled by e^{−λ}
    // except B − A, which is O(1) by itself.
    let rows = |lam: f64| {
        let e = (-lam).exp();
        let (s, c) = lam.sin_cos();
        let (ch, sh) = (0.5 * (1.0 + e * e), 0.5 * (1.0 - e * e));
        let (cs, ss) = (c * e, s * e);
        let (p0, q0) = (ch - cs, sh - ss);
        let (p1, q1) = (sh + ss, ch - cs);
        let (p2, q2) = (ch + cs, sh + ss);
        let (p3, q3) = (sh - ss, ch + cs);
        let (m, sm, j) = (lam * mass, lam * lam * moment, lam.powi(3) * inertia);
        let moment_row = (
            p2 - sm * p0 - j * p1,
            q2 - sm * q0 - j * q1,
            (-e + s - c) - sm * (-e + c - s) - j * (e - c - s),
        );
        let shear_row = (
            p3 + m * p0 + sm * p1,
            q3 + m * q0 + sm * q1,
            (e + c + s) + m * (-e + c - s) + sm * (e - c - s),
        );
        (moment_row, shear_row)
    };
    let det = |lam: f64| {
        let ((a1, b1, _), (a2, b2, _)) = rows(lam);
        a1 * b2 - a2 * b1
    };
    let mut roots = Vec::with_capacity(n);
    let step = 0.01;
    let mut lo = 1e-3;
    let mut f_lo = det(lo);
    while roots.len() < n {
        let hi = lo + step;
        let f_hi = det(hi);
        if f_lo == 0.0 || (f_lo > 0.0) != (f_hi > 0.0) {
            let lam = bisect(det, lo, hi);
            let ((a1, b1, d1), (a2, b2, d2)) = rows(lam);
            // σ = A/B from the better-conditioned row; 1 − σ = (B − A)/B with B unscaled.
            let scale = lam.exp();
            let (sigma, oms) = if b2.abs() >= b1.abs() {
                (a2 / b2, d2 / (b2 * scale))
            } else {
                (a1 / b1, d1 / (b1 * scale))
            };
            roots.push((lam, sigma, oms));
        }
        lo = hi;
        f_lo = f_hi;
    }
    roots
}

/// `σ = (cosh βl + cos βl)/(sinh βl + sin βl)`.
pub fn cantilever_sigma(bl: f64) -> f64 {
    1.0 - one_minus_sigma(bl)
}

/// `1 − σ = (sin βl − cos βl − e^{−βl})/(sinh βl + sin βl)`, free of the cancellation of
/// `1 − σ` itself (sinh βl − cosh βl = −e^{−βl}).
pub fn one_minus_sigma(bl: f64) -> f64 {
    (-(-bl).exp() + bl.sin() - bl.cos()) / (bl.sinh() + bl.sin())
}

/// The 1 − σ the shape is evaluated with: an unloaded cantilever's is recomputed from βl as
/// the generator always has (so its constants keep their bits); a loaded one's is the root's.
fn shape_oms(boundary: Boundary, loaded: bool, beta: f64, l: f64, oms: f64) -> f64 {
    match boundary {
        Boundary::ClampedFree if !loaded => one_minus_sigma(beta * l),
        _ => oms,
    }
}

/// `(ψ, ψ′)` at x of the unscaled shape: √2 sin βx, or cosh βx − cos βx − σ(sinh βx − sin βx)
/// as ½(1−σ)e^{βx} + ½(1+σ)e^{−βx} − cos βx + σ sin βx, free of overflow and cancellation.
fn shape_terms(boundary: Boundary, beta: f64, sigma: f64, oms: f64, x: f64) -> (f64, f64) {
    let bx = beta * x;
    let (s, c) = bx.sin_cos();
    match boundary {
        Boundary::PinnedPinned => {
            let r2 = std::f64::consts::SQRT_2;
            (r2 * s, r2 * beta * c)
        }
        Boundary::ClampedFree => {
            let (grow, decay) = (0.5 * oms * bx.exp(), 0.5 * (1.0 + sigma) * (-bx).exp());
            (
                grow + decay - c + sigma * s,
                beta * (grow - decay + s + sigma * c),
            )
        }
        Boundary::Rigid => (0.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn link(boundary: Boundary, modes: usize) -> Link {
        Link {
            length: 2.5,
            density: 1.2,
            flexural_rigidity: 50.0,
            boundary,
            modes,
            hub_mass: 0.0,
            next_frame: NextFrame::Undeflected,
            foreshortening: false,
        }
    }

    #[test]
    fn cantilever_roots() {
        assert!((cantilever_eigenvalue(1) - 1.875_104_068_711_961).abs() < 1e-14);
        assert!((cantilever_eigenvalue(2) - 4.694_091_132_974_175).abs() < 1e-14);
        for j in 1..=6 {
            let x = cantilever_eigenvalue(j);
            assert!((x.cos() * x.cosh() + 1.0).abs() < 1e-12 * x.cosh());
        }
    }

    #[test]
    fn shapes_are_orthonormal_to_length() {
        let quad = GaussLegendre::new(24);
        for b in [Boundary::PinnedPinned, Boundary::ClampedFree] {
            let lm = LinkModes::with(&link(b, 6), 6, None);
            for i in 0..6 {
                for j in 0..6 {
                    let g = quad.integrate(0.0, 2.5, 32, |x| lm.shape(i, x) * lm.shape(j, x));
                    let expected = if i == j { 2.5 } else { 0.0 };
                    assert!((g - expected).abs() < 1e-12, "{b:?} {i} {j}: {g}");
                }
            }
        }
    }

    #[test]
    fn closed_forms() {
        let lm = LinkModes::with(&link(Boundary::PinnedPinned, 3), 3, None);
        let l: f64 = 2.5;
        for (j, m) in lm.modes.iter().enumerate() {
            assert_eq!((m.sigma, m.one_minus_sigma), (0.0, 1.0));
            let jp = (j + 1) as f64 * std::f64::consts::PI;
            let int = std::f64::consts::SQRT_2 * l * (1.0 - jp.cos()) / jp;
            let mom = std::f64::consts::SQRT_2 * -l * l * jp.cos() / jp;
            assert!((m.integral - int).abs() < 1e-14);
            assert!((m.first_moment - mom).abs() < 1e-13);
            let quad = GaussLegendre::new(24);
            let q_int = quad.integrate(0.0, l, 32, |x| lm.shape(j, x));
            let q_mom = quad.integrate(0.0, l, 32, |x| x * lm.shape(j, x));
            assert!((m.integral - q_int).abs() < 1e-14 && (m.first_moment - q_mom).abs() < 1e-13);
        }
        let cf = LinkModes::with(&link(Boundary::ClampedFree, 6), 6, None);
        for m in &cf.modes {
            assert!(
                (m.tip.abs() - 2.0).abs() < 1e-12,
                "cantilever tip deflection is ±2"
            );
            assert!(
                (cf.shape(cf.modes.iter().position(|x| x == m).unwrap(), 2.5) - m.tip).abs()
                    < 1e-12
            );
            // ∫φ = 2σ/β for the cantilever mode.
            assert!((m.integral - 2.0 * m.sigma / m.beta).abs() < 1e-12);
            // 1 − σ, to the rounding of σ itself (σ is computed from it).
            assert!((m.one_minus_sigma - (1.0 - m.sigma)).abs() < 1e-15);
        }
    }
}
