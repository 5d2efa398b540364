//! Euler–Bernoulli mode shapes and the modal integrals the Lagrangian needs (docs/model.md §1–2).
//!
//! Computed at generation time to full f64 precision: cantilever eigenvalues by bisection on
//! the well-conditioned form `cos x + 1/cosh x = 0`, shapes in an overflow-free form, and
//! integrals by composite Gauss–Legendre quadrature.

use crate::model::{Boundary, Link};
use crate::quadrature::GaussLegendre;

/// Root `βl` of `cos βl · cosh βl = −1` for cantilever mode `j` (1-based).
pub fn cantilever_eigenvalue(j: usize) -> f64 {
    assert!(j >= 1);
    let centre = (2 * j - 1) as f64 * std::f64::consts::FRAC_PI_2;
    let f = |x: f64| x.cos() + 1.0 / x.cosh();
    let (mut lo, mut hi) = (
        centre - std::f64::consts::FRAC_PI_4,
        centre + std::f64::consts::FRAC_PI_4,
    );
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
    // Both ends now bracket the root within one ulp; pick the one with the smaller residual.
    if f(lo).abs() <= f(hi).abs() {
        lo
    } else {
        hi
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
    /// `φ(l)`, the tip deflection per unit modal coordinate (exactly 0 for pinned-pinned).
    pub tip: f64,
    /// `∫₀ˡ φ dx`.
    pub integral: f64,
    /// `∫₀ˡ x φ dx`.
    pub first_moment: f64,
    /// Modal stiffness `EI ∫ (φ'')² dx = EI β⁴ l`.
    pub stiffness: f64,
}

/// The modal description of one link.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkModes {
    /// Boundary conditions.
    pub boundary: Boundary,
    /// Length.
    pub length: f64,
    /// The retained modes.
    pub modes: Vec<Mode>,
}

impl LinkModes {
    /// Computes the modes of a link.
    pub fn new(link: &Link) -> LinkModes {
        let l = link.length;
        let quad = GaussLegendre::new(24);
        let modes = (1..=link.modes)
            .map(|j| {
                let (beta, sigma, one_minus_sigma) = match link.boundary {
                    Boundary::PinnedPinned => (j as f64 * std::f64::consts::PI / l, 0.0, 1.0),
                    Boundary::ClampedFree => {
                        let bl = cantilever_eigenvalue(j);
                        (bl / l, cantilever_sigma(bl), self::one_minus_sigma(bl))
                    }
                    Boundary::Rigid => unreachable!("rigid links have no modes"),
                };
                let shape = |x: f64| shape_value(link.boundary, beta, sigma, l, x);
                // φ(l) is exactly 0 (pinned-pinned) or ±2 = 2·sign(sin βl) (clamped-free, from
                // cos βl cosh βl = −1); using the identity keeps rounding noise out of the code.
                let tip = match link.boundary {
                    Boundary::PinnedPinned => 0.0,
                    _ => 2.0f64.copysign((beta * l).sin()),
                };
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
                Mode {
                    beta,
                    sigma,
                    one_minus_sigma,
                    tip,
                    integral,
                    first_moment,
                    stiffness: link.flexural_rigidity * beta.powi(4) * l,
                }
            })
            .collect();
        LinkModes {
            boundary: link.boundary,
            length: l,
            modes,
        }
    }

    /// `φj(x)` for mode index `j` (0-based).
    pub fn shape(&self, j: usize, x: f64) -> f64 {
        let m = &self.modes[j];
        shape_value(self.boundary, m.beta, m.sigma, self.length, x)
    }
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

fn shape_value(boundary: Boundary, beta: f64, sigma: f64, l: f64, x: f64) -> f64 {
    match boundary {
        Boundary::PinnedPinned => std::f64::consts::SQRT_2 * (beta * x).sin(),
        Boundary::ClampedFree => {
            let bx = beta * x;
            let oms = one_minus_sigma(beta * l);
            // cosh βx − σ sinh βx = ½(1−σ)e^{βx} + ½(1+σ)e^{−βx}, free of overflow and cancellation.
            0.5 * oms * bx.exp() + 0.5 * (1.0 + sigma) * (-bx).exp() - bx.cos() + sigma * bx.sin()
        }
        Boundary::Rigid => 0.0,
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
            let lm = LinkModes::new(&link(b, 6));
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
        let lm = LinkModes::new(&link(Boundary::PinnedPinned, 3));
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
        let cf = LinkModes::new(&link(Boundary::ClampedFree, 6));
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
