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
