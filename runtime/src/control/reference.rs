//! Desired joint paths.

use nalgebra::Complex;

/// Ω of the paper's path θd = [cos Ωt, 1 + sin Ωt] (rad/s).
pub const PAPER_OMEGA: f64 = 0.2 * std::f64::consts::PI;

/// Joint paths θd,i(t) = cᵢ + Aᵢ sin(Ω t + φᵢ), one frequency for all joints.
#[derive(Clone, Debug, PartialEq)]
pub struct SinusoidalPath {
    /// cᵢ (rad).
    pub offset: Vec<f64>,
    /// Aᵢ (rad).
    pub amplitude: Vec<f64>,
    /// φᵢ (rad).
    pub phase: Vec<f64>,
    /// Ω (rad/s).
    pub omega: f64,
}

impl SinusoidalPath {
    /// The paper's path θd = [cos 0.2πt, 1 + sin 0.2πt] (MODEL.md §4).
    pub fn paper() -> Self {
        SinusoidalPath {
            offset: vec![0.0, 1.0],
            amplitude: vec![1.0, 1.0],
            phase: vec![std::f64::consts::FRAC_PI_2, 0.0],
            omega: PAPER_OMEGA,
        }
    }

    /// θd, θ̇d, θ̈d of joint `i` at time `t`.
    pub fn at(&self, i: usize, t: f64) -> (f64, f64, f64) {
        let (a, w) = (self.amplitude[i], self.omega);
        let (s, c) = (w * t + self.phase[i]).sin_cos();
        (self.offset[i] + a * s, a * w * c, -a * w * w * s)
    }

    /// For a mode q̈ + ω²q = −θ̈d,i starting at rest when the path starts, R = −(q̇f + iω qf)
    /// at t = 0 with qf the steady forced response, and dR/dω: the complex amplitude a
    /// start-up transition must supply to leave no free vibration. None at resonance.
    pub fn forced_start(&self, i: usize, omega: f64) -> Option<(Complex<f64>, Complex<f64>)> {
        let (a, big, phi) = (self.amplitude[i], self.omega, self.phase[i]);
        let d = omega * omega - big * big;
        if d.abs() < 1e-9 * omega * omega {
            return None;
        }
        // qf = AΩ² sin(Ωt + φ)/d, q̇f = AΩ³ cos(Ωt + φ)/d.
        let num = Complex::new(
            a * big.powi(3) * phi.cos(),
            omega * a * big * big * phi.sin(),
        );
        let r = -num / d;
        let dnum = Complex::new(0.0, a * big * big * phi.sin());
        let dr = -dnum / d + num * (2.0 * omega / (d * d));
        Some((r, dr))
    }
}

/// The paper's path θd = [cos 0.2πt, 1 + sin 0.2πt] (MODEL.md §4), with its derivatives.
pub fn paper_path(t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let w = PAPER_OMEGA;
    let (s, c) = (w * t).sin_cos();
    ([c, 1.0 + s], [-w * s, w * c], [-w * w * c, -w * w * s])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_are_consistent() {
        let h = 1e-5;
        for t in [0.0, 0.7, 3.1] {
            let (p0, v0, a0) = paper_path(t);
            let (pp, vp, _) = paper_path(t + h);
            let (pm, vm, _) = paper_path(t - h);
            for i in 0..2 {
                assert!(((pp[i] - pm[i]) / (2.0 * h) - v0[i]).abs() < 1e-9);
                assert!(((vp[i] - vm[i]) / (2.0 * h) - a0[i]).abs() < 1e-9);
            }
            assert!(p0[0].abs() <= 1.0);
        }
        assert_eq!(paper_path(0.0).0, [1.0, 1.0]);
    }

    #[test]
    fn sinusoidal_paper_path_is_the_paper_path() {
        let path = SinusoidalPath::paper();
        for t in [0.0, 0.7, 3.1, 9.9] {
            let (p, v, a) = paper_path(t);
            for i in 0..2 {
                let (pi, vi, ai) = path.at(i, t);
                assert!((pi - p[i]).abs() < 1e-15 && (vi - v[i]).abs() < 1e-15);
                assert!((ai - a[i]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn forced_start_derivative_matches_finite_differences() {
        let path = SinusoidalPath::paper();
        for i in 0..2 {
            let w = 2.3;
            let h = 1e-6;
            let (_, dr) = path.forced_start(i, w).unwrap();
            let (rp, _) = path.forced_start(i, w + h).unwrap();
            let (rm, _) = path.forced_start(i, w - h).unwrap();
            assert!(((rp - rm) / (2.0 * h) - dr).norm() < 1e-7);
        }
        assert!(path.forced_start(0, path.omega).is_none());
    }
}
