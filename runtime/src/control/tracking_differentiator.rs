//! Han's discrete tracking differentiator (TD), the paper's eqs. 18–19 read as in docs/model.md §5:
//! `x1 ← x1 + h·x2`, `x2 ← x2 + h·fhan(x1 − v, x2, r, h0)`, so `x1` tracks the signal `v` and
//! `x2` its derivative (J. Han, "From PID to active disturbance rejection control", 2009).
//!
//! The mass estimator (eq. 14) needs joint accelerations, so each joint angle goes through two
//! stages ([`CascadedTd`]): stage 1 on θ gives θ̇, stage 2 on that θ̇ gives θ̈.
//!
//! Near the signal (`|y| ≤ d0`, `|a| ≤ d`) fhan is linear, `fhan = −2·x2/h0 − (x1 − v)/h0²`, and
//! the TD is a critically damped filter `1/(h0·s + 1)²` whatever `r`: on a sinusoid of frequency
//! ω it lags by about `2·h0·ω` rad. `r` only bounds the acceleration (`|fhan| ≤ r`) far from it.

/// Why a TD could not be built.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum TdError {
    /// `r ≤ 0` or not finite.
    #[error("TD speed factor r must be positive and finite, got {0}")]
    SpeedFactor(f64),
    /// `h0 ≤ 0` or not finite.
    #[error("TD filter factor h0 must be positive and finite, got {0}")]
    FilterFactor(f64),
    /// `h ≤ 0` or not finite.
    #[error("TD sample period h must be positive and finite, got {0}")]
    SamplePeriod(f64),
    /// `h0 < h`: fhan is synthesised for steps of `h0`, and with longer steps the discrete TD
    /// overshoots (its linear part has the double pole `1 − h/h0`, unstable for `h0 < h/2`).
    #[error("TD filter factor h0 = {h0} is below the sample period h = {h}")]
    FilterFactorBelowSamplePeriod {
        /// Filter factor.
        h0: f64,
        /// Sample period.
        h: f64,
    },
}

/// Sign with `sgn(0) = 0` (`f64::signum` gives ±1 at ±0). NaN maps to 0; fhan still returns NaN.
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Han's time-optimal synthesis function, eq. 19 as corrected in docs/model.md §5: the acceleration,
/// bounded by `r`, that brings `(x1, x2)` to rest at 0 in about the fewest steps of length `h0`.
///
/// `d = r·h0`, `d0 = h0·d`, `y = x1 + h0·x2`, `a0 = √(d² + 8r|y|)`;
/// `a = x2 + (a0 − d)/2·sgn(y)` if `|y| > d0`, else `x2 + y/h0`;
/// `fhan = −r·sgn(a)` if `|a| > d`, else `−r·a/d`.
pub fn fhan(x1: f64, x2: f64, r: f64, h0: f64) -> f64 {
    let d = r * h0;
    let d0 = h0 * d;
    let y = x1 + h0 * x2;
    let a = if y.abs() > d0 {
        let a0 = (d * d + 8.0 * r * y.abs()).sqrt();
        x2 + 0.5 * (a0 - d) * sgn(y)
    } else {
        x2 + y / h0
    };
    if a.abs() > d {
        -r * sgn(a)
    } else {
        -r * a / d
    }
}

/// The same function in Han's (2009) branch-free form, written independently of [`fhan`] as a
/// cross-check: its `d`, `a0`, `a1`, `a2`, `a` are [`fhan`]'s `d0`, `h0·x2`, `h0·a0`, `h0·a`.
/// At the switching boundaries the `sgn` differences give ½ and average the two branches, which
/// agree there, so both forms are the same (continuous) function.
pub fn fhan_han2009(x1: f64, x2: f64, r: f64, h0: f64) -> f64 {
    let d = r * h0 * h0;
    let a0 = h0 * x2;
    let y = x1 + a0;
    let a1 = (d * (d + 8.0 * y.abs())).sqrt();
    let a2 = a0 + sgn(y) * (a1 - d) / 2.0;
    let sy = (sgn(y + d) - sgn(y - d)) / 2.0;
    let a = (a0 + y - a2) * sy + a2;
    let sa = (sgn(a + d) - sgn(a - d)) / 2.0;
    -r * (a / d - sgn(a)) * sa - r * sgn(a)
}

/// Parameters of one TD stage: speed factor `r` (acceleration bound) and filter factor `h0`
/// (smoothing; lag ≈ `2·h0` per unit frequency). Both positive and finite.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct TdParams {
    r: f64,
    h0: f64,
}

impl TdParams {
    /// Checked parameters.
    pub fn new(r: f64, h0: f64) -> Result<Self, TdError> {
        if !(r.is_finite() && r > 0.0) {
            return Err(TdError::SpeedFactor(r));
        }
        if !(h0.is_finite() && h0 > 0.0) {
            return Err(TdError::FilterFactor(h0));
        }
        Ok(TdParams { r, h0 })
    }

    /// Speed factor `r`.
    pub fn r(&self) -> f64 {
        self.r
    }

    /// Filter factor `h0`.
    pub fn h0(&self) -> f64 {
        self.h0
    }
}

/// State of one TD stage: `x1` tracks the signal, `x2` its derivative.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct TdState {
    /// Signal estimate.
    pub x1: f64,
    /// Derivative estimate.
    pub x2: f64,
}

/// One TD stage on one signal (eq. 18, discretised with sample period `h`). The parameters are
/// fixed at construction; the state is the only thing that changes.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct TrackingDifferentiator {
    params: TdParams,
    h: f64,
    state: TdState,
}

fn check_period(params: TdParams, h: f64) -> Result<(), TdError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(TdError::SamplePeriod(h));
    }
    if params.h0 < h {
        return Err(TdError::FilterFactorBelowSamplePeriod { h0: params.h0, h });
    }
    Ok(())
}

impl TrackingDifferentiator {
    /// A TD at rest at zero, sampled every `h` seconds (`h` positive, finite and ≤ `h0`).
    pub fn new(params: TdParams, h: f64) -> Result<Self, TdError> {
        check_period(params, h)?;
        Ok(TrackingDifferentiator {
            params,
            h,
            state: TdState::default(),
        })
    }

    /// The stage's parameters.
    pub fn params(&self) -> TdParams {
        self.params
    }

    /// Sample period `h`.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Current state.
    pub fn state(&self) -> TdState {
        self.state
    }

    /// Sets the state, e.g. to the first measurement and a known rate to skip the transient.
    pub fn reset(&mut self, x1: f64, x2: f64) {
        self.state = TdState { x1, x2 };
    }

    /// Takes the sample `v` at step k and advances to step k + 1; returns the new `(x1, x2)`.
    /// Both right-hand sides use the old state (explicit Euler on eq. 18).
    pub fn update(&mut self, v: f64) -> (f64, f64) {
        self.update_with(v, fhan)
    }

    /// [`Self::update`] with another synthesis function (tests feed it deliberately broken ones).
    fn update_with(&mut self, v: f64, f: impl Fn(f64, f64, f64, f64) -> f64) -> (f64, f64) {
        let TdState { x1, x2 } = self.state;
        let u = f(x1 - v, x2, self.params.r, self.params.h0);
        self.state = TdState {
            x1: x1 + self.h * x2,
            x2: x2 + self.h * u,
        };
        (self.state.x1, self.state.x2)
    }
}

/// Parameters of a two-stage TD on one signal.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct CascadeParams {
    /// Stage 1, on the signal: gives its rate.
    pub stage1: TdParams,
    /// Stage 2, on stage 1's rate: gives the acceleration.
    pub stage2: TdParams,
}

/// Two TD stages on one signal: stage 1 on the measured position `v` gives (position, rate);
/// stage 2 on stage 1's rate gives (smoothed rate, acceleration).
///
/// The reported rate is stage 1's `x2`, not stage 2's `x1`: the latter is the same signal passed
/// through one more filter, so it lags by a further ≈ `2·h0₂`. Stage 2 is fed stage 1's rate
/// after this step's update (the freshest value).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct CascadedTd {
    stage1: TrackingDifferentiator,
    stage2: TrackingDifferentiator,
}

impl CascadedTd {
    /// Both stages at rest at zero, sampled every `h` seconds.
    pub fn new(params: CascadeParams, h: f64) -> Result<Self, TdError> {
        Ok(CascadedTd {
            stage1: TrackingDifferentiator::new(params.stage1, h)?,
            stage2: TrackingDifferentiator::new(params.stage2, h)?,
        })
    }

    /// Stage 1 (position, rate).
    pub fn stage1(&self) -> &TrackingDifferentiator {
        &self.stage1
    }

    /// Stage 2 (smoothed rate, acceleration).
    pub fn stage2(&self) -> &TrackingDifferentiator {
        &self.stage2
    }

    /// Sets both stages to a known position, rate and acceleration.
    pub fn reset(&mut self, position: f64, rate: f64, acceleration: f64) {
        self.stage1.reset(position, rate);
        self.stage2.reset(rate, acceleration);
    }

    /// Takes the position sample `v`; returns (position, rate, acceleration) estimates.
    pub fn update(&mut self, v: f64) -> (f64, f64, f64) {
        let (position, rate) = self.stage1.update(v);
        let (_, acceleration) = self.stage2.update(rate);
        (position, rate, acceleration)
    }
}

/// Cascade parameters for each of `N` signals (joints).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct TdParamSet<const N: usize> {
    signals: [CascadeParams; N],
}

impl<const N: usize> TdParamSet<N> {
    /// A set from per-signal cascade parameters.
    pub fn new(signals: [CascadeParams; N]) -> Self {
        TdParamSet { signals }
    }

    /// Per-signal parameters.
    pub fn signals(&self) -> &[CascadeParams; N] {
        &self.signals
    }

    /// One cascaded TD per signal, at rest at zero, sampled every `h` seconds.
    pub fn build(&self, h: f64) -> Result<[CascadedTd; N], TdError> {
        for p in &self.signals {
            check_period(p.stage1, h)?;
            check_period(p.stage2, h)?;
        }
        Ok(self.signals.map(|p| CascadedTd {
            stage1: TrackingDifferentiator {
                params: p.stage1,
                h,
                state: TdState::default(),
            },
            stage2: TrackingDifferentiator {
                params: p.stage2,
                h,
                state: TdState::default(),
            },
        }))
    }
}

/// Default TD settings for `joints` joints: the paper's joint-1 cascade on joint 1 and its
/// joint-2 cascade on every further joint (the paper gives values for two joints only).
pub fn paper_defaults(joints: usize) -> Vec<CascadeParams> {
    let paper = TdParamSet::<2>::paper();
    (0..joints).map(|i| paper.signals()[i.min(1)]).collect()
}

impl TdParamSet<2> {
    /// The paper's values (§IV, read r_{stage,joint}): stage 1 r = 3200, h0 = 0.04 on both
    /// joints; stage 2 r = 1500, h0 = 0.03 (joint 1) and r = 2000, h0 = 0.04 (joint 2).
    pub fn paper() -> Self {
        let p = |r, h0| TdParams { r, h0 };
        TdParamSet::new([
            CascadeParams {
                stage1: p(3200.0, 0.04),
                stage2: p(1500.0, 0.03),
            },
            CascadeParams {
                stage1: p(3200.0, 0.04),
                stage2: p(2000.0, 0.04),
            },
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 1e-3;

    /// Max over t ∈ [t_from, t_end] of |rate − cos t| and |acc + sin t| for v = sin t, from rest.
    fn sine_errors(params: CascadeParams, t_from: f64, t_end: f64) -> (f64, f64) {
        let mut td = CascadedTd::new(params, H).unwrap();
        let (mut e_rate, mut e_acc) = (0.0f64, 0.0f64);
        let steps = (t_end / H).round() as usize;
        for k in 0..steps {
            let t = k as f64 * H;
            let (_, rate, acc) = td.update(t.sin());
            let t1 = t + H; // the outputs are the state at step k + 1
            if t1 >= t_from {
                e_rate = e_rate.max((rate - t1.cos()).abs());
                e_acc = e_acc.max((acc + t1.sin()).abs());
            }
        }
        (e_rate, e_acc)
    }

    fn cascade(r1: f64, h01: f64, r2: f64, h02: f64) -> CascadeParams {
        CascadeParams {
            stage1: TdParams::new(r1, h01).unwrap(),
            stage2: TdParams::new(r2, h02).unwrap(),
        }
    }

    /// Phase error of the linear TD, `|1 − e^{−iφ}/(1 + (h0ω)²)|` with `φ = 2·atan(h0ω)`, summed
    /// over the stages' filter factors, at ω = 1: the steady error on a unit sinusoid.
    fn linear_prediction(h0s: &[f64]) -> f64 {
        let (mut mag, mut phase) = (1.0, 0.0);
        for &h0 in h0s {
            mag /= 1.0 + h0 * h0;
            phase += 2.0 * h0.atan();
        }
        ((1.0 - mag * f64::cos(phase)).powi(2) + (mag * f64::sin(phase)).powi(2)).sqrt()
    }

    #[test]
    fn paper_joint1_tracks_sine_rate_and_acceleration() {
        let p = TdParamSet::paper().signals()[0];
        let (e_rate, e_acc) = sine_errors(p, 2.0, 10.0);
        // Measured over t ∈ [2, 10] s: e_rate = 0.0794, e_acc = 0.1377 (the linear prediction
        // is 0.0799 and 0.1397: lag ≈ 2·0.04 rad, then 2·(0.04 + 0.03) rad). Bounds 1.5×.
        assert!(e_rate < 0.12, "stage-1 rate error {e_rate}");
        assert!(e_acc < 0.21, "stage-2 acceleration error {e_acc}");
        // The errors are lag, not noise: they cannot be much smaller either.
        assert!(e_rate > 0.06 && e_acc > 0.1, "{e_rate} {e_acc}");
    }

    #[test]
    fn paper_joint2_tracks_sine_rate_and_acceleration() {
        let p = TdParamSet::paper().signals()[1];
        let (e_rate, e_acc) = sine_errors(p, 2.0, 10.0);
        // Measured: 0.0794 and 0.1575 (stage 2 has h0 = 0.04 here). Bounds 1.5×.
        assert!(e_rate < 0.12, "stage-1 rate error {e_rate}");
        assert!(e_acc < 0.24, "stage-2 acceleration error {e_acc}");
    }

    #[test]
    fn error_shrinks_with_filter_factor_as_linear_theory_predicts() {
        // Halving both stages' h0 each time. Measured (rate, acc):
        // (0.0794, 0.1377), (0.0395, 0.0680), (0.0195, 0.0330); predicted (0.0799, 0.1397),
        // (0.0400, 0.0700), (0.0200, 0.0350).
        let mut previous = (f64::INFINITY, f64::INFINITY);
        for (h01, h02) in [(0.04, 0.03), (0.02, 0.015), (0.01, 0.0075)] {
            let (e_rate, e_acc) = sine_errors(cascade(3200.0, h01, 1500.0, h02), 2.0, 10.0);
            assert!(
                e_rate < 0.6 * previous.0,
                "h0 = {h01}: rate {e_rate}, was {previous:?}"
            );
            assert!(
                e_acc < 0.6 * previous.1,
                "h0 = {h01}: acc {e_acc}, was {previous:?}"
            );
            let (p_rate, p_acc) = (linear_prediction(&[h01]), linear_prediction(&[h01, h02]));
            assert!(
                (e_rate / p_rate - 1.0).abs() < 0.1,
                "rate {e_rate} vs {p_rate}"
            );
            assert!((e_acc / p_acc - 1.0).abs() < 0.1, "acc {e_acc} vs {p_acc}");
            previous = (e_rate, e_acc);
        }
        // The fastest case, with stated bounds (measured 0.0195, 0.0330; bounds 1.5×).
        assert!(previous.0 < 0.03 && previous.1 < 0.05, "{previous:?}");
    }

    #[test]
    fn speed_factor_does_not_matter_near_the_signal() {
        // In the linear region fhan = −2·x2/h0 − (x1 − v)/h0², independent of r.
        let slow = sine_errors(cascade(200.0, 0.04, 200.0, 0.03), 2.0, 10.0);
        let fast = sine_errors(cascade(3200.0, 0.04, 1500.0, 0.03), 2.0, 10.0);
        assert!((slow.0 - fast.0).abs() < 1e-12 && (slow.1 - fast.1).abs() < 1e-12);
        // Linear form itself.
        let (r, h0, x1, x2) = (3200.0, 0.04, 0.3, -2.0);
        let expected = -2.0 * x2 / h0 - x1 / (h0 * h0);
        assert!((fhan(x1, x2, r, h0) - expected).abs() < 1e-9 * r);
    }

    /// Deterministic splitmix64: uniform f64 in [0, 1).
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }

        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }

        /// ±10^U(lo, hi).
        fn signed_log(&mut self, lo: f64, hi: f64) -> f64 {
            let m = 10f64.powf(self.uniform(lo, hi));
            if self.next() < 0.5 {
                -m
            } else {
                m
            }
        }
    }

    /// Random (x1, x2, r, h0) with `|y|/d0` log-spread over [1e-2, 1e2] and `a/d` either
    /// log-spread the same way or uniform in [−1.5, 1.5] (x2 solved from a), so that every
    /// combination of branches (|y| ≶ d0, |a| ≶ d) is well represented.
    fn random_input(rng: &mut Rng) -> (f64, f64, f64, f64) {
        let r = 10f64.powf(rng.uniform(0.0, 4.0));
        let h0 = 10f64.powf(rng.uniform(-3.0, -1.0));
        let (d, d0) = (r * h0, r * h0 * h0);
        let y = d0 * rng.signed_log(-2.0, 2.0);
        let a = d * if rng.next() < 0.5 {
            rng.signed_log(-2.0, 2.0)
        } else {
            rng.uniform(-1.5, 1.5)
        };
        let x2 = if y.abs() > d0 {
            a - 0.5 * ((d * d + 8.0 * r * y.abs()).sqrt() - d) * sgn(y)
        } else {
            a - y / h0
        };
        (y - h0 * x2, x2, r, h0)
    }

    /// Which branches `fhan` takes: (|y| > d0, |a| > d).
    fn branches(x1: f64, x2: f64, r: f64, h0: f64) -> (bool, bool) {
        let (d, d0, y) = (r * h0, r * h0 * h0, x1 + h0 * x2);
        let outer = y.abs() > d0;
        let a = if outer {
            x2 + 0.5 * ((d * d + 8.0 * r * y.abs()).sqrt() - d) * sgn(y)
        } else {
            x2 + y / h0
        };
        (outer, a.abs() > d)
    }

    fn agree(f: f64, g: f64, r: f64) -> bool {
        (f - g).abs() <= 1e-12 * f.abs().max(r)
    }

    #[test]
    fn both_forms_agree_on_random_inputs_in_all_branches() {
        let mut rng = Rng(0x5EED_F1A5);
        let mut counts = [[0usize; 2]; 2];
        let mut worst = 0.0f64;
        for _ in 0..200_000 {
            let (x1, x2, r, h0) = random_input(&mut rng);
            let (f, g) = (fhan(x1, x2, r, h0), fhan_han2009(x1, x2, r, h0));
            assert!(
                agree(f, g, r),
                "fhan{:?} = {f}, han2009 = {g}",
                (x1, x2, r, h0)
            );
            assert!(f.abs() <= r, "|fhan| > r at {:?}", (x1, x2, r, h0));
            worst = worst.max((f - g).abs() / r);
            let (outer, saturated) = branches(x1, x2, r, h0);
            counts[outer as usize][saturated as usize] += 1;
        }
        // Every branch combination is exercised (measured: each gets 21–29% of the draws).
        for row in counts {
            for n in row {
                assert!(n > 30_000, "branch counts {counts:?}");
            }
        }
        // Measured worst |Δ|/r: 5.3e-15 (a few ulps of the larger terms).
        assert!(worst < 1e-13, "worst {worst:e}");
    }

    #[test]
    fn both_forms_agree_on_physical_ranges() {
        // Paper parameters, angles and rates of a real arm.
        let mut rng = Rng(42);
        for _ in 0..100_000 {
            let p = TdParamSet::paper().signals()[(rng.next() * 2.0) as usize];
            let params = if rng.next() < 0.5 { p.stage1 } else { p.stage2 };
            let (r, h0) = (params.r(), params.h0());
            let x1 = rng.uniform(-20.0, 20.0);
            let x2 = rng.uniform(-200.0, 200.0);
            let (f, g) = (fhan(x1, x2, r, h0), fhan_han2009(x1, x2, r, h0));
            assert!(
                agree(f, g, r),
                "fhan{:?} = {f}, han2009 = {g}",
                (x1, x2, r, h0)
            );
        }
    }

    #[test]
    fn both_forms_agree_exactly_at_switching_boundaries() {
        // x2 = 0 makes y = x1 exactly, so y can be put on ±d0 and 0; y = 0 makes a = x2.
        for (r, h0) in [(3200.0, 0.04), (1500.0, 0.03), (1.0, 1.0), (7.0, 0.001)] {
            let (d, d0) = (r * h0, r * h0 * h0);
            let mut points = vec![(0.0, 0.0), (-0.0, -0.0)];
            for s in [-1.0, 1.0] {
                points.extend([
                    (s * d0, 0.0),
                    (0.0, s * d),
                    (s * d0, -s * d),
                    (s * d0, s * d),
                ]);
                points.extend([(s * 2.0 * d0, 0.0), (0.0, s * 2.0 * d)]);
            }
            for (x1, x2) in points {
                let (f, g) = (fhan(x1, x2, r, h0), fhan_han2009(x1, x2, r, h0));
                assert!(
                    agree(f, g, r),
                    "fhan{:?} = {f}, han2009 = {g}",
                    (x1, x2, r, h0)
                );
            }
            assert_eq!(fhan(0.0, 0.0, r, h0), 0.0);
            assert_eq!(fhan_han2009(0.0, 0.0, r, h0), 0.0);
            assert_eq!(fhan(0.0, d, r, h0), -r);
            assert_eq!(fhan_han2009(0.0, d, r, h0), -r);
        }
    }

    #[test]
    fn fhan_is_continuous_across_its_switches() {
        // The branches join (at |y| = d0, a0 = 3d so both give x2 ± d), which is why the choice
        // of ≤ or < at the boundaries does not matter.
        let (r, h0) = (3200.0, 0.04);
        let (d, d0) = (r * h0, r * h0 * h0);
        let eps = 1e-9;
        for s in [-1.0, 1.0] {
            for x2 in [-3.0 * d, -0.5 * d, 0.0, 0.7 * d, 2.0 * d] {
                let x1 = |y: f64| y - h0 * x2;
                let below = fhan(x1(s * d0 * (1.0 - eps)), x2, r, h0);
                let above = fhan(x1(s * d0 * (1.0 + eps)), x2, r, h0);
                assert!((below - above).abs() < 1e-6 * r, "y = {s}·d0, x2 = {x2}");
            }
            let below = fhan(0.0, s * d * (1.0 - eps), r, h0);
            let above = fhan(0.0, s * d * (1.0 + eps), r, h0);
            assert!((below - above).abs() < 1e-6 * r, "a = {s}·d");
        }
    }

    /// fhan with the sgn(y) factor dropped from the outer branch: a plausible transcription slip.
    fn fhan_missing_sgn(x1: f64, x2: f64, r: f64, h0: f64) -> f64 {
        let d = r * h0;
        let d0 = h0 * d;
        let y = x1 + h0 * x2;
        let a = if y.abs() > d0 {
            let a0 = (d * d + 8.0 * r * y.abs()).sqrt();
            x2 + 0.5 * (a0 - d)
        } else {
            x2 + y / h0
        };
        if a.abs() > d {
            -r * sgn(a)
        } else {
            -r * a / d
        }
    }

    #[test]
    fn missing_sgn_is_caught_by_comparison() {
        // 10 rad below target, at rest: the true fhan accelerates up at +r, the broken one at −r.
        let (r, h0) = (3200.0, 0.04);
        assert_eq!(fhan(-10.0, 0.0, r, h0), r);
        assert_eq!(fhan_han2009(-10.0, 0.0, r, h0), r);
        assert_eq!(fhan_missing_sgn(-10.0, 0.0, r, h0), -r);

        // On random inputs it differs only where y < −d0, and there mostly.
        let mut rng = Rng(7);
        let (mut negative_outer, mut caught) = (0usize, 0usize);
        for _ in 0..50_000 {
            let (x1, x2, r, h0) = random_input(&mut rng);
            let (f, b) = (fhan(x1, x2, r, h0), fhan_missing_sgn(x1, x2, r, h0));
            if x1 + h0 * x2 < -r * h0 * h0 {
                negative_outer += 1;
                caught += !agree(f, b, r) as usize;
            } else {
                assert_eq!(f, b);
            }
        }
        assert!(negative_outer > 10_000);
        assert!(
            caught as f64 > 0.5 * negative_outer as f64,
            "{caught}/{negative_outer}"
        );
    }

    #[test]
    fn missing_sgn_fails_to_track_sine_from_an_offset() {
        // From rest at the signal the TD never leaves the linear region (|y| ≈ 0.08 ≪ d0 = 5.12)
        // and the slip is invisible: identical trajectories.
        let params = TdParamSet::paper().signals()[0].stage1;
        let mut good = TrackingDifferentiator::new(params, H).unwrap();
        let mut bad = good;
        for k in 0..5000 {
            let v = (k as f64 * H).sin();
            assert_eq!(good.update(v), bad.update_with(v, fhan_missing_sgn));
        }
        // Started 10 rad below the signal, the true TD catches up within ~0.4 s and tracks; the
        // broken one accelerates away (measured: x1 ≈ −1.4e4, x2 ≈ −9.4e3 by t = 3 s).
        let run = |f: fn(f64, f64, f64, f64) -> f64| {
            let mut td = TrackingDifferentiator::new(params, H).unwrap();
            td.reset(-10.0, 0.0);
            let mut e_rate = 0.0f64;
            for k in 0..3000 {
                let t = k as f64 * H;
                let (_, rate) = td.update_with(t.sin(), f);
                if t + H >= 2.0 {
                    e_rate = e_rate.max((rate - (t + H).cos()).abs());
                }
            }
            e_rate
        };
        let (good, bad) = (run(fhan), run(fhan_missing_sgn));
        assert!(good < 0.12, "true fhan rate error {good}");
        assert!(bad > 1e3, "broken fhan rate error {bad}");
    }

    #[test]
    fn update_uses_the_old_state() {
        let mut td = TrackingDifferentiator::new(TdParams::new(3200.0, 0.04).unwrap(), H).unwrap();
        td.reset(0.5, 2.0);
        let (x1, x2) = td.update(1.0);
        assert_eq!(x1, 0.5 + H * 2.0);
        assert_eq!(x2, 2.0 + H * fhan(0.5 - 1.0, 2.0, 3200.0, 0.04));
        assert_eq!(td.state(), TdState { x1, x2 });
    }

    #[test]
    fn cascade_feeds_stage_one_rate_into_stage_two() {
        let p = TdParamSet::paper().signals()[0];
        let mut td = CascadedTd::new(p, H).unwrap();
        td.reset(0.1, 0.2, 0.3);
        let mut s1 = TrackingDifferentiator::new(p.stage1, H).unwrap();
        let mut s2 = TrackingDifferentiator::new(p.stage2, H).unwrap();
        s1.reset(0.1, 0.2);
        s2.reset(0.2, 0.3);
        for k in 0..100 {
            let v = 0.01 * k as f64;
            let (pos, rate) = s1.update(v);
            let (_, acc) = s2.update(rate);
            assert_eq!(td.update(v), (pos, rate, acc));
        }
    }

    #[test]
    fn step_is_reached_without_exceeding_the_acceleration_bound() {
        let params = TdParams::new(100.0, 0.01).unwrap();
        let mut td = TrackingDifferentiator::new(params, H).unwrap();
        let mut previous = td.state().x2;
        let mut max_x1 = f64::NEG_INFINITY;
        for _ in 0..2000 {
            let (x1, x2) = td.update(1.0);
            assert!((x2 - previous).abs() <= H * 100.0 * (1.0 + 1e-12));
            previous = x2;
            max_x1 = max_x1.max(x1);
        }
        // Minimum time from rest to rest over 1 rad at 100 rad/s² is 0.2 s; 2 s is ample.
        let s = td.state();
        assert!((s.x1 - 1.0).abs() < 1e-9 && s.x2.abs() < 1e-7, "{s:?}");
        assert!(max_x1 < 1.0 + 0.01, "overshoot to {max_x1}");
    }

    #[test]
    fn paper_set_values() {
        let set = TdParamSet::paper();
        let s = set.signals();
        let pairs: Vec<_> = s
            .iter()
            .flat_map(|c| [c.stage1, c.stage2])
            .map(|p| (p.r(), p.h0()))
            .collect();
        assert_eq!(
            pairs,
            [
                (3200.0, 0.04),
                (1500.0, 0.03),
                (3200.0, 0.04),
                (2000.0, 0.04)
            ]
        );
        let tds = set.build(H).unwrap();
        assert_eq!(tds[1].stage2().params().r(), 2000.0);
        assert_eq!(tds[0].stage1().h(), H);
    }

    #[test]
    fn invalid_parameters_are_typed_errors() {
        for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                TdParams::new(r, 0.04),
                Err(TdError::SpeedFactor(_))
            ));
        }
        for h0 in [0.0, -0.01, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                TdParams::new(1.0, h0),
                Err(TdError::FilterFactor(_))
            ));
        }
        let p = TdParams::new(3200.0, 0.04).unwrap();
        for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                TrackingDifferentiator::new(p, h),
                Err(TdError::SamplePeriod(_))
            ));
            assert!(matches!(
                TdParamSet::paper().build(h),
                Err(TdError::SamplePeriod(_))
            ));
        }
        assert_eq!(
            TrackingDifferentiator::new(p, 0.05),
            Err(TdError::FilterFactorBelowSamplePeriod { h0: 0.04, h: 0.05 })
        );
        assert!(TdParamSet::paper().build(0.035).is_err()); // stage 2 of joint 1 has h0 = 0.03
        assert!(TrackingDifferentiator::new(p, 0.04).is_ok());
        assert!(TdParamSet::paper().build(0.03).is_ok());
    }

    #[test]
    fn filter_factor_below_half_the_period_diverges() {
        // Why h0 < h is rejected: the linear part's double pole 1 − h/h0 leaves the unit circle
        // for h0 < h/2. Built unchecked here to show it.
        let run = |h0: f64| {
            let mut td = TrackingDifferentiator {
                params: TdParams { r: 1e6, h0 },
                h: H,
                state: TdState::default(),
            };
            td.reset(0.01, 0.0);
            let mut worst = 0.0f64;
            for _ in 0..2000 {
                worst = worst.max(td.update(0.0).0.abs());
            }
            worst
        };
        assert!(run(H) <= 0.01 + 1e-12);
        assert!(run(0.4 * H) > 1.0);
    }
}
