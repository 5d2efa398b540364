//! Vibration as a user measures it (docs/model.md §10): each flexible link's peak deflection in
//! metres and against its length, the payload's distance from where the rigid arm on the
//! desired path would hold it, the residual vibration (modes minus their quasi-static part)
//! and the torque rate; and the validity guard of the small-deflection model.

use serde::Serialize;

/// Largest |w|/l a run may reach and still be inside the model's validity. The linear-curvature
/// beam without axial shortening errs by O((w/l)²) (the foreshortening of a deflected beam is
/// ½∫w′² ≈ (w/l)²·l, 1 % of the length at 10 %); beyond 10 % that error is no longer small
/// against the deflection itself.
pub const VALIDITY_LIMIT: f64 = 0.1;

/// The vibration figures of one closed-loop run (keys of summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Vibration {
    /// Per flexible link, the largest |deflection| along it over every control sample (m).
    pub peak_deflection: Vec<f64>,
    /// Per flexible link, `peak_deflection / length`.
    pub peak_deflection_ratio: Vec<f64>,
    /// RMS over the output rows of |r_p − r_p(rigid arm on the reference)| (m); the reference is
    /// the desired path once a start-up blend is over.
    pub payload_error_rms: f64,
    /// Per flexible link, RMS over the output rows of the peak deflection of the residual
    /// modes q − q̄ (q̄ the slow manifold of eq. 8 at the row's state) (m).
    pub residual_vibration_rms: Vec<f64>,
    /// Per joint, RMS of (τ(k) − τ(k−1))/T over the control samples (N·m/s): chatter shows here.
    pub torque_rate_rms: Vec<f64>,
    /// Per flexible link, RMS of its peak |deflection| (m) over the control samples from the
    /// desired path's end to the run's (a path that ends: via-points or CSV samples): the
    /// vibration the manoeuvre leaves behind. None for a path that never ends or ends after
    /// the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub residual_vibration_rms_after_path: Option<Vec<f64>>,
    /// Every `peak_deflection_ratio` ≤ `validity_limit`.
    pub valid: bool,
    /// [`VALIDITY_LIMIT`].
    pub validity_limit: f64,
}

/// Running sums of the figures; sized once, nothing allocated per sample.
#[derive(Clone, Debug)]
pub struct VibrationMonitor {
    lengths: Vec<f64>,
    period: f64,
    peak: Vec<f64>,
    residual_sq: Vec<f64>,
    payload_sq: f64,
    rows: usize,
    previous_tau: Vec<f64>,
    rate_sq: Vec<f64>,
    rates: usize,
    path_end: Option<f64>,
    after_sq: Vec<f64>,
    after: usize,
}

impl VibrationMonitor {
    /// A monitor for flexible links of the given lengths, `joints` torques at period `period`,
    /// along a desired path that ends at `path_end` (s) if it does.
    pub fn new(lengths: Vec<f64>, joints: usize, period: f64, path_end: Option<f64>) -> Self {
        let links = lengths.len();
        VibrationMonitor {
            lengths,
            period,
            peak: vec![0.0; links],
            residual_sq: vec![0.0; links],
            payload_sq: 0.0,
            rows: 0,
            previous_tau: Vec::with_capacity(joints),
            rate_sq: vec![0.0; joints],
            rates: 0,
            path_end,
            after_sq: vec![0.0; links],
            after: 0,
        }
    }

    /// One control sample at `t`: the links' peak |deflection| and the torques applied from it.
    pub fn sample(&mut self, t: f64, deflection: impl Iterator<Item = f64>, tau: &[f64]) {
        let after = self.path_end.is_some_and(|end| t >= end);
        for ((p, s), w) in self.peak.iter_mut().zip(&mut self.after_sq).zip(deflection) {
            *p = p.max(w.abs());
            if after {
                *s += w * w;
            }
        }
        self.after += usize::from(after);
        if self.previous_tau.len() == tau.len() {
            for ((s, t), p) in self.rate_sq.iter_mut().zip(tau).zip(&self.previous_tau) {
                let rate = (t - p) / self.period;
                *s += rate * rate;
            }
            self.rates += 1;
            self.previous_tau.copy_from_slice(tau);
        } else {
            self.previous_tau.clear();
            self.previous_tau.extend_from_slice(tau);
        }
    }

    /// One output row: the payload's task-space error and the links' residual peak deflection.
    pub fn row(&mut self, payload_error: f64, residual: impl Iterator<Item = f64>) {
        self.payload_sq += payload_error * payload_error;
        for (s, r) in self.residual_sq.iter_mut().zip(residual) {
            *s += r * r;
        }
        self.rows += 1;
    }

    /// The figures so far.
    pub fn figures(&self) -> Vibration {
        let rms = |sum: f64, n: usize| if n > 0 { (sum / n as f64).sqrt() } else { 0.0 };
        let ratio: Vec<f64> = self
            .peak
            .iter()
            .zip(&self.lengths)
            .map(|(p, l)| p / l)
            .collect();
        Vibration {
            peak_deflection: self.peak.clone(),
            valid: ratio.iter().all(|r| *r <= VALIDITY_LIMIT),
            peak_deflection_ratio: ratio,
            payload_error_rms: rms(self.payload_sq, self.rows),
            residual_vibration_rms: self
                .residual_sq
                .iter()
                .map(|s| rms(*s, self.rows))
                .collect(),
            torque_rate_rms: self.rate_sq.iter().map(|s| rms(*s, self.rates)).collect(),
            // None too when the path ends after the run's last row: nothing was measured.
            residual_vibration_rms_after_path: (self.path_end.is_some() && self.after > 0)
                .then(|| self.after_sq.iter().map(|s| rms(*s, self.after)).collect()),
            validity_limit: VALIDITY_LIMIT,
        }
    }
}
