//! Payload-mass estimators: the paper's weighted recursive least squares (eqs. 14–17 with the
//! errata of docs/model.md §5) on a linear-in-m regression η = φ·m, fed by the full equations
//! of motion, the base rows of the (zero) momentum or the change of the momentum over a
//! window; with optional CUSUM detection of a payload change that resets the covariance.

use crate::model::GeneratedModel;

/// Which regression feeds the recursive least squares.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Regression {
    /// Full equations of motion: φ = Cm ζ̈ + CH ζ̇, η = Q − M0 ζ̈ − H0 ζ̇ − Kζ (needs ζ̈).
    EquationsOfMotion,
    /// Momentum rows (zero for a free-floating system from rest): φ = (Cm ζ̇)_b,
    /// η = −(M0 ζ̇)_b, b the rows of px, py and l0 about the origin (needs only ζ̇).
    Momentum,
    /// Change of the base momentum over `lag` estimator samples (zero between payload events,
    /// whatever the momentum): φ = Δ(Cm ζ̇)_b, η = −Δ(M0 ζ̇)_b (needs only ζ̇).
    MomentumChange {
        /// Samples between the two momenta differenced (≥ 1).
        lag: usize,
    },
}

impl Regression {
    /// True for the regressions on the base momentum (free-floating models only).
    pub fn uses_momentum(self) -> bool {
        matches!(
            self,
            Regression::Momentum | Regression::MomentumChange { .. }
        )
    }
}

/// CUSUM test for a payload change on the one-sample mass error δm = Σwφ(η − φm̂) / Σwφ²
/// (docs/model.md §8): g± ← max(0, g± + (±δm − ν)·T), a change when g+ or g− exceeds h.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct ChangeDetection {
    /// Drift ν (kg): one-sample errors below it never accumulate (changes of ≳ 2ν are found).
    pub drift: f64,
    /// Threshold h (kg·s): a change of Δm is signalled after about h / (Δm − ν) seconds.
    pub threshold: f64,
    /// Covariance N after a detected change: large, so the old estimate, known to be wrong,
    /// weighs almost nothing against the new samples.
    pub covariance: f64,
    /// Time between estimator updates T (s).
    pub period: f64,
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
    /// Change detection (None: the paper's plain WRLSM).
    pub detection: Option<ChangeDetection>,
}

/// What one [`PayloadEstimator::update_checked`] did with its sample.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum UpdateStatus {
    /// No sample yet.
    #[default]
    Initial,
    /// The estimate and covariance were updated.
    Updated,
    /// Updated, but the estimate left the physical range and was clamped to it: the
    /// regression disagrees with physics (biased signals, a wrong model, too little excitation).
    Saturated,
    /// Skipped: Σ wᵢφᵢ² below `min_excitation` (a vanishing regressor carries no information).
    LowExcitation,
    /// Skipped: φ, η or the update they give is NaN or infinite (a failed measurement or
    /// differentiator); the estimate and covariance are left as they were.
    NonFinite,
    /// The change test fired: the covariance was reset (to the detection's) and the sample,
    /// which mixes the old payload and the new, was not used.
    ChangeDetected,
}

/// The estimator's evolving state.
#[derive(Clone, Debug, PartialEq)]
pub struct PayloadEstimator {
    settings: EstimatorSettings,
    /// Current estimate m̂ (kg).
    pub estimate: f64,
    /// Current covariance N.
    pub covariance: f64,
    /// Updates performed (including saturated ones).
    pub updates: u64,
    /// Samples skipped, for either reason: `low_excitation + non_finite`.
    pub skipped: u64,
    /// Samples skipped for lack of excitation.
    pub low_excitation: u64,
    /// Samples skipped because φ, η or the update was not finite.
    pub non_finite: u64,
    /// Updates whose estimate was clamped to the physical range.
    pub saturated: u64,
    /// Updates whose covariance was held at `max_covariance` (forgetting without excitation).
    pub covariance_capped: u64,
    /// Payload changes detected (covariance resets).
    pub detections: u64,
    /// CUSUM statistics (g+, g−) of the change test (kg·s).
    pub cusum: (f64, f64),
    /// Σ wᵢφᵢ² of the last sample (NaN if it was not finite): the information it carried.
    pub excitation: f64,
    /// What the last sample did.
    pub status: UpdateStatus,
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
            low_excitation: 0,
            non_finite: 0,
            saturated: 0,
            covariance_capped: 0,
            detections: 0,
            cusum: (0.0, 0.0),
            excitation: 0.0,
            status: UpdateStatus::Initial,
        }
    }

    /// True when the estimator runs the change test.
    pub fn detects_changes(&self) -> bool {
        self.settings.detection.is_some()
    }

    /// One WRLSM update with rows `phi`, `eta` (same length, at most one per row weight);
    /// returns the estimate. See [`PayloadEstimator::update_checked`].
    pub fn update(&mut self, phi: &[f64], eta: &[f64]) -> f64 {
        self.update_checked(phi, eta);
        self.estimate
    }

    /// One WRLSM update with rows `phi`, `eta`; returns what it did (also kept in `status`
    /// and counted).
    ///
    /// With a scalar parameter and L_k = diag(1/wᵢ), eqs. 15–17 become
    /// K = N φᵀW / (1 + N φᵀWφ), m̂ ← m̂ + K(η − φ m̂), N ← (N − K φ N)/λ.
    ///
    /// Guards: a sample with a non-finite φ or η (or a non-finite result) is skipped and
    /// counted, so one bad measurement cannot poison the estimate; so is a sample with
    /// Σ wᵢφᵢ² < `min_excitation`. When N φᵀWφ > 1e8, N − KφN cancels (it loses more than
    /// 1e-8 of N, and beyond about 1e15 comes out zero, freezing the estimator, or negative,
    /// reversing the gain): 1/(1/N + φᵀWφ), equal in exact arithmetic, is used instead. N stays
    /// at or below `max_covariance`; an estimate outside the physical range is clamped and
    /// reported as [`UpdateStatus::Saturated`].
    pub fn update_checked(&mut self, phi: &[f64], eta: &[f64]) -> UpdateStatus {
        let w = &self.settings.row_weights;
        assert!(
            phi.len() == eta.len() && phi.len() <= w.len(),
            "payload estimator: {} regressor rows, {} measurement rows, {} row weights",
            phi.len(),
            eta.len(),
            w.len()
        );
        let mut pp = 0.0;
        let mut pe = 0.0;
        for i in 0..phi.len() {
            pp += w[i] * phi[i] * phi[i];
            pe += w[i] * phi[i] * (eta[i] - phi[i] * self.estimate);
        }
        self.excitation = if pp.is_finite() { pp } else { f64::NAN };
        let status = if let Some(reset) = self.change_detected(pp, pe) {
            self.covariance = reset;
            self.cusum = (0.0, 0.0);
            self.detections += 1;
            UpdateStatus::ChangeDetected
        } else {
            self.apply(pp, pe)
        };
        match status {
            UpdateStatus::LowExcitation => self.low_excitation += 1,
            UpdateStatus::NonFinite => self.non_finite += 1,
            UpdateStatus::Saturated => self.saturated += 1,
            UpdateStatus::Updated | UpdateStatus::Initial | UpdateStatus::ChangeDetected => {}
        }
        match status {
            UpdateStatus::LowExcitation
            | UpdateStatus::NonFinite
            | UpdateStatus::ChangeDetected => self.skipped += 1,
            _ => self.updates += 1,
        }
        self.status = status;
        status
    }

    /// Advances the CUSUM test on δm = pe / pp (only on samples the update would use);
    /// the covariance to reset to when it signals a change.
    fn change_detected(&mut self, pp: f64, pe: f64) -> Option<f64> {
        let d = self.settings.detection?;
        if !(pp.is_finite() && pe.is_finite()) || pp < self.settings.min_excitation {
            return None;
        }
        let dm = pe / pp;
        let (up, down) = self.cusum;
        self.cusum = (
            (up + (dm - d.drift) * d.period).max(0.0),
            (down + (-dm - d.drift) * d.period).max(0.0),
        );
        (self.cusum.0 > d.threshold || self.cusum.1 > d.threshold).then_some(d.covariance)
    }

    /// The update from Σ wφ² and Σ wφ(η − φm̂), or why there is none.
    fn apply(&mut self, pp: f64, pe: f64) -> UpdateStatus {
        if !(pp.is_finite() && pe.is_finite()) {
            return UpdateStatus::NonFinite;
        }
        if pp < self.settings.min_excitation {
            return UpdateStatus::LowExcitation;
        }
        let n = self.covariance;
        let denom = 1.0 + n * pp;
        let gain = n / denom;
        let raw = self.estimate + gain * pe;
        if !raw.is_finite() {
            return UpdateStatus::NonFinite;
        }
        let shrunk = n - gain * pp * n;
        let shrunk = if n * pp > 1e8 || shrunk <= 0.0 {
            // The information form N'⁻¹ = N⁻¹ + φᵀWφ: no cancellation, no overflow.
            1.0 / (1.0 / n + pp)
        } else {
            shrunk
        };
        let next = shrunk / self.settings.forgetting;
        if next > self.settings.max_covariance {
            self.covariance_capped += 1;
        }
        self.covariance = next.min(self.settings.max_covariance);
        let (lo, hi) = self.settings.range;
        self.estimate = raw.clamp(lo, hi);
        if raw < lo || raw > hi {
            UpdateStatus::Saturated
        } else {
            UpdateStatus::Updated
        }
    }
}

/// Buffers for forming regressions (no allocation per sample), with the momenta the
/// momentum-change regression differences against.
// Index loops below state the matrix-vector products of eq. 14 directly.
#[derive(Clone, Debug)]
pub struct RegressionBuffers<const N: usize> {
    m0: [[f64; N]; N],
    cm: [[f64; N]; N],
    h0v: [f64; N],
    chv: [f64; N],
    /// Ring of past ((Cm ζ̇)_b, (M0 ζ̇)_b), `lag` long.
    history: Vec<([f64; 3], [f64; 3])>,
    /// Entries of `history` filled since the start or the last [`RegressionBuffers::forget`].
    filled: usize,
    /// Where the next entry goes (the oldest entry once full).
    next: usize,
}

impl<const N: usize> RegressionBuffers<N> {
    /// Buffers for regression `kind`.
    pub fn new(kind: Regression) -> Self {
        let lag = match kind {
            Regression::MomentumChange { lag } => lag,
            _ => 0,
        };
        RegressionBuffers {
            m0: [[0.0; N]; N],
            cm: [[0.0; N]; N],
            h0v: [0.0; N],
            chv: [0.0; N],
            history: vec![([0.0; 3], [0.0; 3]); lag],
            filled: 0,
            next: 0,
        }
    }

    /// Drops the remembered momenta (after a detected change, so that no difference mixes
    /// the momenta before and after it).
    pub fn forget(&mut self) {
        self.filled = 0;
        self.next = 0;
    }
}

/// Forms the rows of η = φ·m into `phi`, `eta` and returns how many there are: N rows of the
/// equations of motion (docs/model.md §5, eq. 14 on the full system; `q` the generalized forces,
/// `acc` needed), or the base-momentum rows, 3 of a free-floating model (only `rate` needed);
/// the momentum change gives none until `lag` samples are remembered.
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
        Regression::Momentum | Regression::MomentumChange { .. } => {
            let (mut cm_b, mut m0_b) = ([0.0; 3], [0.0; 3]);
            for i in 0..M::BASE {
                for j in 0..N {
                    cm_b[i] += b.cm[i][j] * rate[j];
                    m0_b[i] += b.m0[i][j] * rate[j];
                }
            }
            // (px, py, l0) with l0 about the inertial origin: p_θ0 alone is conserved only
            // while the linear momentum is zero (docs/model.md §2).
            for v in [&mut cm_b, &mut m0_b] {
                v[2] += zeta[0] * v[1] - zeta[1] * v[0];
            }
            let Regression::MomentumChange { lag } = kind else {
                for i in 0..M::BASE {
                    phi[i] = cm_b[i];
                    eta[i] = -m0_b[i];
                }
                return M::BASE;
            };
            let rows = if b.filled == lag {
                let (cm_old, m0_old) = b.history[b.next];
                for i in 0..M::BASE {
                    phi[i] = cm_b[i] - cm_old[i];
                    eta[i] = -(m0_b[i] - m0_old[i]);
                }
                M::BASE
            } else {
                b.filled += 1;
                0
            };
            b.history[b.next] = (cm_b, m0_b);
            b.next = (b.next + 1) % lag;
            rows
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
            detection: None,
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
    fn cusum_finds_a_step_resets_the_covariance_and_reidentifies() {
        let run = |detection: Option<ChangeDetection>| {
            let mut s = settings();
            s.detection = detection;
            let mut e = PayloadEstimator::new(s);
            let mut found = Vec::new();
            for k in 0..400 {
                let m = if k < 200 { 1.5 } else { 6.0 };
                let phi = [1.0 + 0.1 * (k as f64).sin(), 0.2, 0.0];
                let eta: Vec<f64> = phi.iter().map(|p| m * p).collect();
                if e.update_checked(&phi, &eta) == UpdateStatus::ChangeDetected {
                    found.push(k);
                    assert_eq!(e.covariance, 1e6);
                }
            }
            (e, found)
        };
        let detection = ChangeDetection {
            drift: 0.25,
            threshold: 0.01,
            covariance: 1e6,
            period: 1e-3,
        };
        // δm = 4.5 kg on the first sample after the step: (4.5 − 0.25)·1e-3 = 4.25e-3 kg·s per
        // sample, so the third sample crosses h = 0.01 kg·s; none fires on the constant mass.
        let (e, found) = run(Some(detection));
        assert_eq!(found, vec![202]);
        assert_eq!(e.detections, 1);
        // After the reset only the prior m̂/N weighs the old mass: error ≈ 4.5 / (1e6 Σφ²).
        assert!((e.estimate - 6.0).abs() < 1e-7, "{}", e.estimate);
        // Without the test the estimate averages the two masses.
        let (plain, none) = run(None);
        assert!(none.is_empty() && (plain.estimate - 6.0).abs() > 1.0);
    }

    #[test]
    fn estimate_is_clamped_to_the_physical_range() {
        let mut e = PayloadEstimator::new(settings());
        e.update(&[1.0, 0.0, 0.0], &[-100.0, 0.0, 0.0]);
        assert_eq!(e.estimate, 0.0);
    }
}
