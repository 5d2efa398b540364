//! The start-up transition from rest at θ(0) onto the desired path. The paper starts on the
//! path (e(0) = −1 rad); a blend or a mode-shaped transition instead moves the arm onto it
//! over a set time, the latter so that the lowest flexible modes are left without residual
//! vibration when it ends (a departure from the paper, used by the `improved` profile).

use super::reference::SinusoidalPath;
use nalgebra::{Complex, DMatrix, DVector};

/// How the reference joins the path.
#[derive(Clone, Debug, PartialEq)]
pub enum Startup {
    /// The paper's: the reference is the path from t = 0.
    None,
    /// θr = θ(0) + p(t/T)(θd − θ(0)) with the quintic p(x) = 10x³ − 15x⁴ + 6x⁵.
    Blend {
        /// T (s).
        duration: f64,
    },
    /// θr = θd + δ, δ a polynomial over [0, T] that starts the arm from rest and leaves the
    /// `modes` lowest held-joint modes with no residual vibration (the polynomial analogue of
    /// a ZV input shaper; `robust` also cancels the first order in a frequency error, like a
    /// ZVD shaper, which needs T of about a period of the mode).
    Shaped {
        /// T (s).
        duration: f64,
        /// How many of the lowest held-joint modes to cancel.
        modes: usize,
        /// Also cancel the derivative of the residual with respect to the frequency.
        robust: bool,
    },
}

/// Why a transition could not be planned.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The vibration conditions are singular (two shaped modes at nearly the same frequency).
    #[error("the shaped start-up is singular (shaped frequencies {0:?} rad/s)")]
    Singular(Vec<f64>),
    /// A mode frequency equals the path's, so the path has no steady forced response.
    #[error("a shaped mode at {0} rad/s resonates with the path")]
    Resonant(f64),
    /// More conditions than the evaluator's fixed scratch holds (degree ≤ 31).
    #[error("{0} shaped conditions need a polynomial above degree 31; shape fewer modes")]
    TooManyModes(usize),
}

/// A planned transition: per joint the Bernstein coefficients of δ(τ), τ = t/T, and of its
/// first and second τ-derivatives (a well-conditioned basis in which the end conditions fix
/// the three outer coefficients on each side).
#[derive(Clone, Debug, PartialEq)]
pub struct Transition {
    duration: f64,
    joints: Vec<[Vec<f64>; 3]>,
}

/// Subintervals of the composite Simpson rule for ∫₀¹ Bₖ(τ) e^{−iατ} dτ (error below
/// 1e-13 for the degrees and ωT used here).
const SIMPSON_INTERVALS: usize = 4096;

impl Transition {
    /// Plans δ for each joint of `path` from rest at `theta0`, over `duration`, cancelling the
    /// residual vibration of modes at `frequencies` (rad/s, held-joint, from the controller's
    /// model). Each joint is shaped on its own, so the cancellation holds for any coupling of
    /// the joint accelerations into a mode.
    pub fn plan(
        path: &SinusoidalPath,
        theta0: &[f64],
        duration: f64,
        frequencies: &[f64],
        robust: bool,
    ) -> Result<Transition, PlanError> {
        let t = duration;
        let per_mode = if robust { 4 } else { 2 };
        let free = per_mode * frequencies.len();
        let degree = free + 5;
        if degree > MAX_DEGREE {
            return Err(PlanError::TooManyModes(free));
        }
        let dd = (degree * (degree - 1)) as f64;
        // ∫₀¹ e^{−iωTτ} B(τ) dτ and ∫₀¹ τ e^{−iωTτ} B(τ) dτ for the degree − 2 basis.
        let moments: Vec<_> = frequencies
            .iter()
            .map(|w| bernstein_moments(w * t, degree - 2))
            .collect();
        let mut joints = Vec::with_capacity(theta0.len());
        for (i, &start) in theta0.iter().enumerate() {
            let (p, v, a) = path.at(i, 0.0);
            let mut b = vec![0.0; degree + 1];
            b[0] = start - p;
            b[1] = b[0] - v * t / degree as f64;
            b[2] = -a * t * t / dd + 2.0 * b[1] - b[0];
            if free > 0 {
                // δ'' = Σ dd (b[k+2] − 2b[k+1] + b[k]) B_k: the vibration conditions
                // ∫₀ᵀ e^{−iωs} δ̈ ds = R(ω) and d/dω of it, linear in b[3..degree − 2].
                let second = |b: &[f64], k: usize| dd * (b[k + 2] - 2.0 * b[k + 1] + b[k]);
                let conditions = |b: &[f64]| -> Vec<f64> {
                    let mut out = Vec::with_capacity(free);
                    for (m0, m1) in &moments {
                        let (mut f, mut df) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
                        for k in 0..=degree - 2 {
                            let c = second(b, k);
                            f += m0[k] * (c / t);
                            df += m1[k] * Complex::new(0.0, -c);
                        }
                        out.extend([f.re, f.im]);
                        if robust {
                            out.extend([df.re, df.im]);
                        }
                    }
                    out
                };
                let base = conditions(&b);
                let mut m = DMatrix::<f64>::zeros(free, free);
                for u in 0..free {
                    let mut e = vec![0.0; degree + 1];
                    e[3 + u] = 1.0;
                    for (r, x) in conditions(&e).into_iter().enumerate() {
                        m[(r, u)] = x;
                    }
                }
                let mut rhs = DVector::<f64>::zeros(free);
                for (j, &w) in frequencies.iter().enumerate() {
                    let (r, dr) = path.forced_start(i, w).ok_or(PlanError::Resonant(w))?;
                    for (k, x) in [r.re, r.im, dr.re, dr.im]
                        .into_iter()
                        .take(per_mode)
                        .enumerate()
                    {
                        rhs[per_mode * j + k] = x - base[per_mode * j + k];
                    }
                }
                let x = m
                    .lu()
                    .solve(&rhs)
                    .filter(|x| x.iter().all(|v| v.is_finite()))
                    .ok_or_else(|| PlanError::Singular(frequencies.to_vec()))?;
                b[3..3 + free].copy_from_slice(x.as_slice());
            }
            let n = degree as f64;
            let b1: Vec<f64> = b.windows(2).map(|w| n * (w[1] - w[0])).collect();
            let b2: Vec<f64> = b1.windows(2).map(|w| (n - 1.0) * (w[1] - w[0])).collect();
            joints.push([b, b1, b2]);
        }
        Ok(Transition { duration, joints })
    }

    /// δ, δ̇, δ̈ of joint `i` at time `t` (zero from the end of the transition on).
    pub fn offset(&self, i: usize, t: f64) -> (f64, f64, f64) {
        if t >= self.duration {
            return (0.0, 0.0, 0.0);
        }
        let x = (t / self.duration).max(0.0);
        let [b, b1, b2] = &self.joints[i];
        let s = 1.0 / self.duration;
        (
            de_casteljau(b, x),
            de_casteljau(b1, x) * s,
            de_casteljau(b2, x) * s * s,
        )
    }

    /// The transition's length (s).
    pub fn duration(&self) -> f64 {
        self.duration
    }
}

/// Highest polynomial degree a transition may have (the evaluator's scratch size − 1).
const MAX_DEGREE: usize = 31;

/// A Bernstein polynomial at x ∈ [0, 1] (fixed-size scratch: degree ≤ 31, no allocation).
fn de_casteljau(b: &[f64], x: f64) -> f64 {
    let mut w = [0.0; MAX_DEGREE + 1];
    let n = b.len();
    w[..n].copy_from_slice(b);
    for r in 1..n {
        for k in 0..n - r {
            w[k] = w[k] * (1.0 - x) + w[k + 1] * x;
        }
    }
    w[0]
}

/// Per Bernstein basis function Bₖ of `degree`: ∫₀¹ Bₖ e^{−iατ} dτ and ∫₀¹ τ Bₖ e^{−iατ} dτ,
/// by the composite Simpson rule.
fn bernstein_moments(alpha: f64, degree: usize) -> (Vec<Complex<f64>>, Vec<Complex<f64>>) {
    let h = 1.0 / SIMPSON_INTERVALS as f64;
    let mut m0 = vec![Complex::new(0.0, 0.0); degree + 1];
    let mut m1 = m0.clone();
    let mut binomial = vec![1.0; degree + 1];
    for k in 1..degree {
        binomial[k] = binomial[k - 1] * (degree + 1 - k) as f64 / k as f64;
    }
    for s in 0..=SIMPSON_INTERVALS {
        let x = s as f64 * h;
        let weight = if s == 0 || s == SIMPSON_INTERVALS {
            1.0
        } else if s % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let e = Complex::new(0.0, -alpha * x).exp() * (weight * h / 3.0);
        for k in 0..=degree {
            let basis = binomial[k] * x.powi(k as i32) * (1.0 - x).powi((degree - k) as i32);
            m0[k] += e * basis;
            m1[k] += e * (basis * x);
        }
    }
    (m0, m1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Free-vibration amplitude left in q̈ + ω²q = −r̈ (from rest) after the transition,
    /// relative to the path's steady forced response, with r = θd + δ.
    fn residual(path: &SinusoidalPath, plan: &Transition, i: usize, w: f64) -> f64 {
        let acc = |t: f64| path.at(i, t).2 + plan.offset(i, t).2;
        let (mut q, mut v, mut t) = (0.0, 0.0, 0.0);
        let h = 1e-4;
        let f = |t: f64, q: f64, v: f64| (v, -w * w * q - acc(t));
        while t < plan.duration() + 0.5 {
            let (k1q, k1v) = f(t, q, v);
            let (k2q, k2v) = f(t + h / 2.0, q + h / 2.0 * k1q, v + h / 2.0 * k1v);
            let (k3q, k3v) = f(t + h / 2.0, q + h / 2.0 * k2q, v + h / 2.0 * k2v);
            let (k4q, k4v) = f(t + h, q + h * k3q, v + h * k3v);
            q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += h;
        }
        let (a, big) = (path.amplitude[i], path.omega);
        let arg = big * t + path.phase[i];
        let qf = a * big * big * arg.sin() / (w * w - big * big);
        let vf = a * big.powi(3) * arg.cos() / (w * w - big * big);
        (((q - qf) * w).powi(2) + (v - vf).powi(2)).sqrt() / w
    }

    #[test]
    fn starts_from_rest_and_ends_on_the_path() {
        let path = SinusoidalPath::paper();
        let theta0 = [0.2, -0.1];
        for (frequencies, robust, coefficients) in [(&[2.3][..], false, 8), (&[2.3, 9.7], true, 14)]
        {
            let plan = Transition::plan(&path, &theta0, 1.8, frequencies, robust).unwrap();
            for (i, start) in theta0.iter().enumerate() {
                let (p, v, a) = path.at(i, 0.0);
                let (d, d1, d2) = plan.offset(i, 0.0);
                assert!((p + d - start).abs() < 1e-12);
                assert!((v + d1).abs() < 1e-10 && (a + d2).abs() < 1e-9);
                // δ, δ', δ'' vanish at τ = 1 exactly: the last Bernstein coefficients are zero.
                let [b, b1, b2] = &plan.joints[i];
                assert_eq!(b.len(), coefficients);
                let end = [
                    de_casteljau(b, 1.0),
                    de_casteljau(b1, 1.0),
                    de_casteljau(b2, 1.0),
                ];
                assert_eq!(end, [0.0, 0.0, 0.0]);
            }
        }
    }

    #[test]
    fn too_many_conditions_are_refused() {
        let path = SinusoidalPath::paper();
        let w: Vec<f64> = (1..=7).map(|k| 2.0 * k as f64).collect();
        assert_eq!(
            Transition::plan(&path, &[0.0, 0.0], 2.0, &w, true),
            Err(PlanError::TooManyModes(28))
        );
        assert!(Transition::plan(&path, &[0.0, 0.0], 2.0, &w[..6], true).is_ok());
    }

    #[test]
    fn leaves_no_residual_vibration_and_is_robust_to_frequency_error() {
        let path = SinusoidalPath::paper();
        let theta0 = [0.0, 0.0];
        let w = 2.3;
        let shaped = Transition::plan(&path, &theta0, 1.5, &[w], true).unwrap();
        let plain = Transition::plan(&path, &theta0, 1.5, &[], false).unwrap();
        for i in 0..2 {
            let unshaped = residual(&path, &plain, i, w);
            assert!(
                unshaped > 0.05,
                "the unshaped transition excites the mode: {unshaped}"
            );
            assert!(residual(&path, &shaped, i, w) < 1e-6 * unshaped);
            // First order in the frequency error cancels too: ±10 % leaves a few per cent.
            // First order in a frequency error cancels too: the residual grows as its square
            // (measured: 1.0 %, 3.9 %, 14.6 % of the unshaped one at 5, 10, 20 % low).
            for f in [0.9, 1.1] {
                let r = residual(&path, &shaped, i, w * f);
                assert!(r < 0.1 * residual(&path, &plain, i, w * f), "{f}: {r}");
                let half = residual(&path, &shaped, i, w * (1.0 + (f - 1.0) / 2.0));
                assert!((3.0..5.0).contains(&(r / half)), "{f}: not second order");
            }
        }
    }
}
