//! Payload-mass estimators: the paper's weighted recursive least squares (eqs. 14–17 with the
//! errata of MODEL.md §5) on a linear-in-m regression η = φ·m, fed either by the full
//! equations of motion or by the base rows of the (zero) momentum.

use crate::model::GeneratedModel;

/// Which regression feeds the recursive least squares.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Regression {
    /// Full equations of motion: φ = Cm ζ̈ + CH ζ̇, η = Q − M0 ζ̈ − H0 ζ̇ − Kζ (needs ζ̈).
    EquationsOfMotion,
    /// Base momentum rows (zero for a free-floating system from rest): φ = (Cm ζ̇)_b,
    /// η = −(M0 ζ̇)_b, b = x0, y0, θ0 (needs only ζ̇).
    Momentum,
}

/// Immutable estimator settings.
#[derive(Clone, Debug, PartialEq)]
pub struct EstimatorSettings {
    /// Initial estimate m̂(0) (kg).
    pub initial: f64,
    /// Initial covariance N(0) (kg² per unit regressor², the paper's N0).
    pub covariance: f64,
    /// Forgetting factor λ ∈ (0, 1]: N ← N/λ after each update (1 = none).
    pub forgetting: f64,
    /// Weight of each regression row (the diagonal of L_k⁻¹; the paper leaves L_k open).
    pub row_weights: Vec<f64>,
    /// Updates are skipped while Σ wᵢφᵢ² is below this (a vanishing regressor).
    pub min_excitation: f64,
    /// The covariance is kept at or below this (no blow-up under forgetting without excitation).
    pub max_covariance: f64,
    /// Physical range the estimate is clamped to (kg).
    pub range: (f64, f64),
}

/// The estimator's evolving state.
#[derive(Clone, Debug, PartialEq)]
pub struct PayloadEstimator {
    settings: EstimatorSettings,
    /// Current estimate m̂ (kg).
    pub estimate: f64,
    /// Current covariance N.
    pub covariance: f64,
    /// Updates performed and skipped for lack of excitation.
    pub updates: u64,
    /// Updates skipped.
    pub skipped: u64,
}

impl PayloadEstimator {
    /// A new estimator at its initial estimate.
    pub fn new(settings: EstimatorSettings) -> Self {
        PayloadEstimator {
            estimate: settings.initial.clamp(settings.range.0, settings.range.1),
            covariance: settings.covariance,
            settings,
            updates: 0,
            skipped: 0,
        }
    }

    /// One WRLSM update with rows `phi`, `eta` (same length as the row weights).
    ///
    /// With a scalar parameter and L_k = diag(1/wᵢ), eqs. 15–17 become
    /// K = N φᵀW / (1 + N φᵀWφ), m̂ ← m̂ + K(η − φ m̂), N ← (N − K φ N)/λ.
    pub fn update(&mut self, phi: &[f64], eta: &[f64]) -> f64 {
        let w = &self.settings.row_weights;
        let mut pp = 0.0;
        let mut pe = 0.0;
        for i in 0..phi.len() {
            pp += w[i] * phi[i] * phi[i];
            pe += w[i] * phi[i] * (eta[i] - phi[i] * self.estimate);
        }
        if !(pp.is_finite() && pe.is_finite()) || pp < self.settings.min_excitation {
            self.skipped += 1;
            return self.estimate;
        }
        let n = self.covariance;
        let denom = 1.0 + n * pp;
        let gain = n / denom;
        self.estimate =
            (self.estimate + gain * pe).clamp(self.settings.range.0, self.settings.range.1);
        self.covariance =
            ((n - gain * pp * n) / self.settings.forgetting).min(self.settings.max_covariance);
        self.updates += 1;
        self.estimate
    }
}

/// Buffers for forming regressions (no allocation per sample).
// Index loops below state the matrix-vector products of eq. 14 directly.
#[derive(Clone, Debug)]
pub struct RegressionBuffers<const N: usize> {
    m0: [[f64; N]; N],
    cm: [[f64; N]; N],
    h0v: [f64; N],
    chv: [f64; N],
}

impl<const N: usize> Default for RegressionBuffers<N> {
    fn default() -> Self {
        RegressionBuffers {
            m0: [[0.0; N]; N],
            cm: [[0.0; N]; N],
            h0v: [0.0; N],
            chv: [0.0; N],
        }
    }
}

/// Forms the rows of η = φ·m into `phi`, `eta` and returns how many there are: N rows of the
/// equations of motion (MODEL.md §5, eq. 14 on the full system; `q` the generalized forces,
/// `acc` needed) or the 3 base-momentum rows (only `rate` needed).
#[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
pub fn regression_rows<M: GeneratedModel<N>, const N: usize>(
    kind: Regression,
    b: &mut RegressionBuffers<N>,
    zeta: &[f64; N],
    rate: &[f64; N],
    acc: &[f64; N],
    q: &[f64; N],
    phi: &mut [f64; N],
    eta: &mut [f64; N],
) -> usize {
    let trig = M::trig(zeta);
    M::mass_matrix(zeta, &trig, &mut b.m0, &mut b.cm);
    match kind {
        Regression::Momentum => {
            for i in 0..3 {
                phi[i] = 0.0;
                eta[i] = 0.0;
                for j in 0..N {
                    phi[i] += b.cm[i][j] * rate[j];
                    eta[i] -= b.m0[i][j] * rate[j];
                }
            }
            3
        }
        Regression::EquationsOfMotion => {
            M::coriolis_forces(zeta, rate, &trig, &mut b.h0v, &mut b.chv);
            for i in 0..N {
                let mut cm_acc = 0.0;
                let mut m0_acc = 0.0;
                for j in 0..N {
                    cm_acc += b.cm[i][j] * acc[j];
                    m0_acc += b.m0[i][j] * acc[j];
                }
                phi[i] = cm_acc + b.chv[i];
                eta[i] = q[i] - m0_acc - b.h0v[i] - M::STIFFNESS[i] * zeta[i];
            }
            N
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings() -> EstimatorSettings {
        EstimatorSettings {
            initial: 1.0,
            covariance: 2000.0,
            forgetting: 1.0,
            row_weights: vec![1.0; 3],
            min_excitation: 1e-12,
            max_covariance: 1e6,
            range: (0.0, 50.0),
        }
    }

    #[test]
    fn recursion_equals_the_batch_weighted_least_squares() {
        // With λ = 1 the recursion is exactly m̂ = (m̂0/N0 + Σ wφη) / (1/N0 + Σ wφ²).
        let mut e = PayloadEstimator::new(settings());
        let (mut num, mut den) = (1.0 / 2000.0, 1.0 / 2000.0);
        for k in 0..50 {
            let phi = [(k as f64).sin(), 0.5, (0.3 * k as f64).cos()];
            let eta: Vec<f64> = phi
                .iter()
                .map(|p| 6.0 * p + 0.01 * (k as f64).cos())
                .collect();
            e.update(&phi, &eta);
            num += phi.iter().zip(&eta).map(|(p, q)| p * q).sum::<f64>();
            den += phi.iter().map(|p| p * p).sum::<f64>();
        }
        assert!(
            (e.estimate - num / den).abs() < 1e-12,
            "{} vs {}",
            e.estimate,
            num / den
        );
        assert!((e.estimate - 6.0).abs() < 1e-2);
    }

    #[test]
    fn vanishing_regressor_changes_nothing() {
        let mut e = PayloadEstimator::new(settings());
        let before = e.clone();
        e.update(&[0.0, 1e-9, 0.0], &[5.0, 5.0, 5.0]);
        e.update(&[f64::NAN, 1.0, 0.0], &[5.0, 5.0, 5.0]);
        assert_eq!(
            (e.estimate, e.covariance),
            (before.estimate, before.covariance)
        );
        assert_eq!(e.skipped, 2);
    }

    #[test]
    fn forgetting_tracks_a_step_and_the_covariance_stays_bounded() {
        let run = |forgetting: f64| {
            let mut s = settings();
            s.forgetting = forgetting;
            s.max_covariance = 100.0;
            let mut e = PayloadEstimator::new(s);
            for k in 0..400 {
                let m = if k < 200 { 1.5 } else { 6.0 };
                let phi = [1.0 + 0.1 * (k as f64).sin(), 0.2, 0.0];
                let eta: Vec<f64> = phi.iter().map(|p| m * p).collect();
                e.update(&phi, &eta);
                assert!(e.covariance <= 100.0);
            }
            e
        };
        // Without forgetting the estimate averages the two masses; with λ = 0.95 the first
        // 200 samples weigh λ²⁰⁰ ≈ 3.5e-5 and the estimate follows the step.
        assert!((run(1.0).estimate - 6.0).abs() > 1.0);
        let mut e = run(0.95);
        assert!((e.estimate - 6.0).abs() < 1e-3, "{}", e.estimate);
        for _ in 0..1000 {
            e.update(&[0.0, 0.0, 0.0], &[0.0, 0.0, 0.0]);
        }
        assert!(e.covariance <= 100.0);
    }

    #[test]
    fn estimate_is_clamped_to_the_physical_range() {
        let mut e = PayloadEstimator::new(settings());
        e.update(&[1.0, 0.0, 0.0], &[-100.0, 0.0, 0.0]);
        assert_eq!(e.estimate, 0.0);
    }
}
