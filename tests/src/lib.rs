//! Shared fixtures for the physics tests: every registered model, model files, random states,
//! matrix assembly; and the TOML mutation engine of the parser fuzz tests.

use flexarm::GeneratedModel;
use flexarm_codegen::Model;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

pub mod toml_mutation;

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ is in the workspace")
        .to_path_buf()
}

/// A check that applies to any model, run on every registered one by [`for_every_model`].
pub trait ModelCheck {
    /// Checks model `M`, registered as `name` (its model file is `models/<name>.toml`);
    /// panics on failure.
    fn check<M: GeneratedModel<N>, const N: usize>(&self, name: &'static str);
}

/// Runs `check` on every model of the registry, in name order, through
/// `flexarm_registry::for_each_model!`: a model file added under `models/` is checked once
/// `cargo xtask regenerate` has registered it, with no test edit. A failing model does not
/// stop the others: its panic (printed as usual) is caught, and at the end one panic names
/// every model that failed. Returns the names visited.
pub fn for_every_model(check: &impl ModelCheck) -> Vec<&'static str> {
    /// Infers `N` from the model's unit value (`_` for a const argument needs Rust 1.89).
    fn one<C: ModelCheck, M: GeneratedModel<N>, const N: usize>(
        check: &C,
        _model: M,
        name: &'static str,
    ) {
        check.check::<M, N>(name);
    }
    let (mut visited, mut failed) = (Vec::new(), Vec::new());
    macro_rules! visit {
        ($model:path, $name:literal) => {
            visited.push($name);
            if catch_unwind(AssertUnwindSafe(|| one(check, $model, $name))).is_err() {
                failed.push($name);
            }
        };
    }
    flexarm_registry::for_each_model!(visit);
    assert!(
        failed.is_empty(),
        "failed for {failed:?} of {visited:?} (messages above)"
    );
    visited
}

/// Reads `models/<name>.toml`.
pub fn model_file(name: &str) -> Model {
    let path = workspace_root().join("models").join(format!("{name}.toml"));
    Model::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The j-th root (j ≥ 1) of `cos x · cosh x = −1` (a clamped-free beam's βl), written
/// `cos x + 1/cosh x = 0` so it stays O(1); it lies in ((j−1)π, jπ), where the function changes
/// sign. Bisection to the last bit, independent of the generator's own root finder.
pub fn cantilever_root(j: usize) -> f64 {
    let f = |x: f64| x.cos() + 1.0 / x.cosh();
    let (mut a, mut b) = (
        (j - 1) as f64 * std::f64::consts::PI,
        j as f64 * std::f64::consts::PI,
    );
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no sign change for root {j}");
    loop {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            return m;
        }
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
}

/// Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1], by Newton's method on
/// the three-term recurrence of the Legendre polynomials (independent of the generator's own
/// rule in `flexarm_codegen::quadrature`).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut rule = Vec::with_capacity(n);
    for i in 1..=n {
        let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            // p1 = P_n(x), p0 = P_{n−1}(x).
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        rule.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    rule
}

/// A seeded generator, so failures reproduce.
pub fn rng(seed: u64) -> ChaCha8Rng {
    rand::SeedableRng::seed_from_u64(seed)
}

/// A random state: positions in ±2 m, angles in ±π, modal coordinates in ±0.3 m,
/// rates in ±1 per second.
pub fn random_state<M: GeneratedModel<N>, const N: usize>(
    rng: &mut ChaCha8Rng,
) -> ([f64; N], [f64; N]) {
    let mut zeta = [0.0; N];
    let mut zeta_dot = [0.0; N];
    for (i, name) in M::COORDINATES.iter().enumerate() {
        zeta[i] = if name.starts_with("theta") {
            rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI)
        } else if name.starts_with('q') {
            rng.gen_range(-0.3..0.3)
        } else {
            rng.gen_range(-2.0..2.0)
        };
        zeta_dot[i] = rng.gen_range(-1.0..1.0);
    }
    (zeta, zeta_dot)
}

/// `M = M0 + m·Cm` at ζ.
pub fn mass_matrix<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    payload: f64,
) -> [[f64; N]; N] {
    let (mut m0, mut cm) = ([[0.0; N]; N], [[0.0; N]; N]);
    M::mass_matrix(zeta, &M::trig(zeta), &mut m0, &mut cm);
    combine(&m0, &cm, payload)
}

/// `H = H0 + m·CH` at (ζ, ζ̇).
pub fn coriolis_matrix<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    zeta_dot: &[f64; N],
    payload: f64,
) -> [[f64; N]; N] {
    let (mut h0, mut ch) = ([[0.0; N]; N], [[0.0; N]; N]);
    M::coriolis_matrix(zeta, zeta_dot, &M::trig(zeta), &mut h0, &mut ch);
    combine(&h0, &ch, payload)
}

/// `∂M/∂ζk` for every k, `[k][i][j]`.
pub fn mass_matrix_partials<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    payload: f64,
) -> Vec<[[f64; N]; N]> {
    let mut dm0 = Box::new([[[0.0; N]; N]; N]);
    let mut dcm = Box::new([[[0.0; N]; N]; N]);
    M::mass_matrix_partials(zeta, &M::trig(zeta), &mut dm0, &mut dcm);
    (0..N).map(|k| combine(&dm0[k], &dcm[k], payload)).collect()
}

/// `a + m·b`.
pub fn combine<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N], m: f64) -> [[f64; N]; N] {
    let mut out = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            out[i][j] = a[i][j] + m * b[i][j];
        }
    }
    out
}

/// Largest absolute entry.
pub fn max_abs<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    a.iter().flatten().fold(0.0, |m, x| m.max(x.abs()))
}

/// The rigid outboard chain on link `i`'s tip, straight: (mass, first moment along the tip
/// tangent, moment of inertia about the tip), the next hub included, written out here
/// independently of the generator's `TipLoad`.
pub fn outboard_load(model: &Model, i: usize) -> (f64, f64, f64) {
    let (mut mass, mut moment, mut inertia, mut r) = (0.0, 0.0, 0.0, 0.0);
    for link in &model.links[i + 1..] {
        let m = link.density * link.length;
        // A hub at r, a uniform rod over [r, r + l]: inertia ρ∫x² dx about the tip.
        mass += link.hub_mass + m;
        moment += link.hub_mass * r + m * (r + link.length / 2.0);
        inertia +=
            link.hub_mass * r * r + link.density * ((r + link.length).powi(3) - r.powi(3)) / 3.0;
        r += link.length;
    }
    (mass, moment, inertia)
}

/// Mode j (1-based) of a clamped beam (length l, density ρ) whose tip carries a rigid body
/// (mass, first moment, inertia about the tip), found independently of the generator: the
/// shape is a e^{β(x−l)} + b e^{−βx} + c cos βx + d sin βx (every term bounded on [0, l]),
/// the 4×4 matrix of the clamped root and the two tip conditions EI φ″ = ω²(Sφ + Jφ′),
/// EI φ‴ = −ω²(Mφ + Sφ′) is scanned in βl for sign changes of its determinant and bisected,
/// and the shape is its null vector (SVD), scaled to ∫φ² = l with φ″(0) > 0.
#[derive(Clone, Copy, Debug)]
pub struct LoadedCantilever {
    /// Wavenumber β (1/m).
    pub beta: f64,
    /// Length (m).
    pub length: f64,
    /// (a, b, c, d), scaled.
    pub coefficients: [f64; 4],
}

impl LoadedCantilever {
    /// The j-th mode of the loaded cantilever.
    pub fn new(j: usize, length: f64, density: f64, load: (f64, f64, f64)) -> LoadedCantilever {
        let (mass, moment, inertia) = load;
        let matrix = |lam: f64| {
            let eps = (-lam).exp();
            let (s, c) = lam.sin_cos();
            let (m, sm, jm) = (
                lam * mass / (density * length),
                lam * lam * moment / (density * length * length),
                lam.powi(3) * inertia / (density * length.powi(3)),
            );
            // f^(k)(l)/β^k for k = 0..3 of each basis function.
            let d = [
                [1.0, 1.0, 1.0, 1.0],
                [eps, -eps, eps, -eps],
                [c, -s, -c, s],
                [s, c, -s, -c],
            ];
            let mut a = nalgebra::Matrix4::zeros();
            let root = [[eps, 1.0, 1.0, 0.0], [eps, -1.0, 0.0, 1.0]];
            for f in 0..4 {
                a[(0, f)] = root[0][f];
                a[(1, f)] = root[1][f];
                a[(2, f)] = d[f][2] - sm * d[f][0] - jm * d[f][1];
                a[(3, f)] = d[f][3] + m * d[f][0] + sm * d[f][1];
            }
            a
        };
        let det = |lam: f64| matrix(lam).determinant();
        let (mut lo, mut found) = (0.01, 0);
        let lam = loop {
            let hi = lo + 0.01;
            assert!(
                hi < 4.0 * j as f64 + 8.0,
                "no root {j} of the loaded cantilever below βl = {hi}"
            );
            if (det(lo) > 0.0) != (det(hi) > 0.0) {
                found += 1;
                if found == j {
                    let (mut a, mut b) = (lo, hi);
                    let fa = det(a) > 0.0;
                    while b - a > 4.0 * f64::EPSILON * b {
                        let mid = 0.5 * (a + b);
                        if (det(mid) > 0.0) == fa {
                            a = mid;
                        } else {
                            b = mid;
                        }
                    }
                    break 0.5 * (a + b);
                }
            }
            lo = hi;
        };
        let svd = matrix(lam).svd(false, true);
        let v_t = svd.v_t.expect("V requested");
        let k = svd
            .singular_values
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .expect("four singular values")
            .0;
        let v = [v_t[(k, 0)], v_t[(k, 1)], v_t[(k, 2)], v_t[(k, 3)]];
        let mut shape = LoadedCantilever {
            beta: lam / length,
            length,
            coefficients: v,
        };
        let norm: f64 = gauss_legendre(24)
            .iter()
            .flat_map(|&(t, w)| {
                (0..16).map(move |p| {
                    let h = length / 16.0;
                    (h * (p as f64 + 0.5 + 0.5 * t), 0.5 * h * w)
                })
            })
            .map(|(x, w)| w * shape.value(x).powi(2))
            .sum();
        let sign = if shape.curvature(0.0) > 0.0 {
            1.0
        } else {
            -1.0
        };
        let scale = sign * (length / norm).sqrt();
        shape.coefficients = v.map(|c| c * scale);
        shape
    }

    /// The k-th derivative at x.
    pub fn derivative(&self, k: i32, x: f64) -> f64 {
        let b = self.beta;
        let [a, bb, c, d] = self.coefficients;
        let grow = (b * (x - self.length)).exp();
        let decay = (-b * x).exp();
        let (s, co) = (b * x).sin_cos();
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let (cos_k, sin_k) = match k.rem_euclid(4) {
            0 => (co, s),
            1 => (-s, co),
            2 => (-co, -s),
            _ => (s, -co),
        };
        b.powi(k) * (a * grow + bb * sign * decay + c * cos_k + d * sin_k)
    }

    /// φ(x).
    pub fn value(&self, x: f64) -> f64 {
        self.derivative(0, x)
    }

    /// φ′(x).
    pub fn slope(&self, x: f64) -> f64 {
        self.derivative(1, x)
    }

    /// φ″(x).
    pub fn curvature(&self, x: f64) -> f64 {
        self.derivative(2, x)
    }
}
