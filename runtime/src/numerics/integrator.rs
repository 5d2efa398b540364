//! Time integration of the plant between sample instants: fixed-step RK4 and adaptive
//! Dormand–Prince 5(4). The input is held (zero-order hold) over a call, and the adaptive
//! integrator ends each call exactly at the sample instant, never stepping across it.

/// Plant state (ζ, ζ̇); also used for its time derivative (ζ̇, ζ̈).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// Generalized coordinates (or their rates).
    pub zeta: [f64; N],
    /// Generalized velocities (or accelerations).
    pub zeta_dot: [f64; N],
}

impl<const N: usize> State<N> {
    /// The zero state.
    pub fn zero() -> Self {
        State {
            zeta: [0.0; N],
            zeta_dot: [0.0; N],
        }
    }

    /// `self + Σ cᵢ·kᵢ`.
    pub fn plus(&self, terms: &[(f64, &State<N>)]) -> State<N> {
        let mut out = *self;
        for &(c, k) in terms {
            for i in 0..N {
                out.zeta[i] += c * k.zeta[i];
                out.zeta_dot[i] += c * k.zeta_dot[i];
            }
        }
        out
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.zeta
            .iter()
            .chain(&self.zeta_dot)
            .all(|x| x.is_finite())
    }

    /// Index (in ζ, then ζ̇ as N + i) of the first non-finite component.
    pub fn first_non_finite(&self) -> Option<usize> {
        self.zeta
            .iter()
            .chain(&self.zeta_dot)
            .position(|x| !x.is_finite())
    }
}

/// How the plant is integrated.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Method {
    /// Classical Runge–Kutta with `substeps` equal steps per sample interval.
    Rk4 {
        /// Steps per sample interval (≥ 1).
        substeps: usize,
    },
    /// Dormand–Prince 5(4) with error per step below `atol + rtol·|y|` (RMS norm).
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
}

/// Counters of the work done.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub evaluations: u64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps (adaptive only).
    pub rejected: u64,
}

/// An integrator with its memory (the last adaptive step size and the FSAL derivative).
#[derive(Clone, Debug)]
pub struct Integrator<const N: usize> {
    method: Method,
    step: Option<f64>,
    /// Work done so far.
    pub stats: Stats,
}

/// Smallest step the adaptive integrator may take before giving up.
const MIN_STEP: f64 = 1e-14;

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Fifth minus fourth order weights: the local error estimate.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// Why integration stopped; `E` is the dynamics' own error.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError<E> {
    /// The dynamics failed.
    #[error(transparent)]
    Dynamics(#[from] E),
    /// The adaptive step fell below the smallest allowed step.
    #[error("the adaptive step size fell below {MIN_STEP:e} s (stiff or diverging dynamics)")]
    StepTooSmall,
}

impl<const N: usize> Integrator<N> {
    /// A new integrator.
    pub fn new(method: Method) -> Self {
        Integrator {
            method,
            step: None,
            stats: Stats::default(),
        }
    }

    /// Forgets the last adaptive step size, as at the start: after a jump in the state.
    pub fn restart(&mut self) {
        self.step = None;
    }

    /// Advances `y` from `t0` to `t1` with `f(t, y) = dy/dt`.
    pub fn advance<E>(
        &mut self,
        f: &mut impl FnMut(f64, &State<N>) -> Result<State<N>, E>,
        t0: f64,
        t1: f64,
        y: &mut State<N>,
    ) -> Result<(), IntegrationError<E>> {
        match self.method {
            Method::Rk4 { substeps } => {
                let h = (t1 - t0) / substeps as f64;
                for k in 0..substeps {
                    let t = t0 + h * k as f64;
                    *y = self.rk4_step(f, t, h, y)?;
                }
                Ok(())
            }
            Method::DormandPrince { rtol, atol } => self.dopri(f, t0, t1, y, rtol, atol),
        }
    }

    fn rk4_step<E>(
        &mut self,
        f: &mut impl FnMut(f64, &State<N>) -> Result<State<N>, E>,
        t: f64,
        h: f64,
        y: &State<N>,
    ) -> Result<State<N>, E> {
        let k1 = f(t, y)?;
        let k2 = f(t + 0.5 * h, &y.plus(&[(0.5 * h, &k1)]))?;
        let k3 = f(t + 0.5 * h, &y.plus(&[(0.5 * h, &k2)]))?;
        let k4 = f(t + h, &y.plus(&[(h, &k3)]))?;
        self.stats.evaluations += 4;
        self.stats.accepted += 1;
        Ok(y.plus(&[
            (h / 6.0, &k1),
            (h / 3.0, &k2),
            (h / 3.0, &k3),
            (h / 6.0, &k4),
        ]))
    }

    fn dopri<E>(
        &mut self,
        f: &mut impl FnMut(f64, &State<N>) -> Result<State<N>, E>,
        t0: f64,
        t1: f64,
        y: &mut State<N>,
        rtol: f64,
        atol: f64,
    ) -> Result<(), IntegrationError<E>> {
        let mut t = t0;
        let mut h = self.step.unwrap_or((t1 - t0).min(1e-3));
        // The input changes at t0, so the first-same-as-last derivative is recomputed here.
        let mut k1 = f(t, y)?;
        self.stats.evaluations += 1;
        while t < t1 {
            // Land exactly on t1 rather than leave a sliver of a step before it.
            let last = t + h * (1.0 + 1e-9) >= t1;
            let step = if last { t1 - t } else { h };
            let k2 = f(t + C2 * step, &y.plus(&[(step * A21, &k1)]))?;
            let k3 = f(
                t + C3 * step,
                &y.plus(&[(step * A31, &k1), (step * A32, &k2)]),
            )?;
            let k4 = f(
                t + C4 * step,
                &y.plus(&[(step * A41, &k1), (step * A42, &k2), (step * A43, &k3)]),
            )?;
            let k5 = f(
                t + C5 * step,
                &y.plus(&[
                    (step * A51, &k1),
                    (step * A52, &k2),
                    (step * A53, &k3),
                    (step * A54, &k4),
                ]),
            )?;
            let k6 = f(
                t + step,
                &y.plus(&[
                    (step * A61, &k1),
                    (step * A62, &k2),
                    (step * A63, &k3),
                    (step * A64, &k4),
                    (step * A65, &k5),
                ]),
            )?;
            let y_new = y.plus(&[
                (step * B1, &k1),
                (step * B3, &k3),
                (step * B4, &k4),
                (step * B5, &k5),
                (step * B6, &k6),
            ]);
            let k7 = f(t + step, &y_new)?;
            self.stats.evaluations += 6;
            let err = State::zero().plus(&[
                (step * E1, &k1),
                (step * E3, &k3),
                (step * E4, &k4),
                (step * E5, &k5),
                (step * E6, &k6),
                (step * E7, &k7),
            ]);
            let norm = error_norm(&err, y, &y_new, rtol, atol);
            if norm <= 1.0 && y_new.is_finite() {
                t = if last { t1 } else { t + step };
                *y = y_new;
                k1 = k7;
                self.stats.accepted += 1;
                let factor = if norm == 0.0 {
                    5.0
                } else {
                    (0.9 * norm.powf(-0.2)).clamp(0.2, 5.0)
                };
                // A shortened last step says nothing about the natural step size.
                if !last || step >= h {
                    h = step * factor;
                }
            } else {
                self.stats.rejected += 1;
                let factor = if norm.is_finite() {
                    (0.9 * norm.powf(-0.2)).clamp(0.2, 1.0)
                } else {
                    0.2
                };
                h = step * factor;
                if h < MIN_STEP {
                    return Err(IntegrationError::StepTooSmall);
                }
            }
        }
        self.step = Some(h);
        Ok(())
    }
}

fn error_norm<const N: usize>(
    err: &State<N>,
    y0: &State<N>,
    y1: &State<N>,
    rtol: f64,
    atol: f64,
) -> f64 {
    let mut sum = 0.0;
    let parts = [
        (&err.zeta, &y0.zeta, &y1.zeta),
        (&err.zeta_dot, &y0.zeta_dot, &y1.zeta_dot),
    ];
    for (e, a, b) in parts {
        for i in 0..N {
            let scale = atol + rtol * a[i].abs().max(b[i].abs());
            sum += (e[i] / scale).powi(2);
        }
    }
    (sum / (2 * N) as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −x, exact solution cos t.
    fn oscillator(_t: f64, y: &State<1>) -> Result<State<1>, std::convert::Infallible> {
        Ok(State {
            zeta: y.zeta_dot,
            zeta_dot: [-y.zeta[0]],
        })
    }

    fn run(method: Method, samples: usize, t_end: f64) -> (f64, Stats) {
        let mut y = State {
            zeta: [1.0],
            zeta_dot: [0.0],
        };
        let mut integ = Integrator::new(method);
        let dt = t_end / samples as f64;
        for k in 0..samples {
            integ
                .advance(&mut oscillator, k as f64 * dt, (k + 1) as f64 * dt, &mut y)
                .expect("integrates");
        }
        ((y.zeta[0] - t_end.cos()).abs(), integ.stats)
    }

    #[test]
    fn rk4_is_fourth_order() {
        let (e1, _) = run(Method::Rk4 { substeps: 1 }, 100, 10.0);
        let (e2, _) = run(Method::Rk4 { substeps: 1 }, 200, 10.0);
        let ratio = e1 / e2;
        assert!(
            (14.0..18.0).contains(&ratio),
            "halving h divides the error by {ratio}"
        );
    }

    #[test]
    fn dormand_prince_meets_its_tolerance() {
        for rtol in [1e-6, 1e-9, 1e-12] {
            let (e, stats) = run(
                Method::DormandPrince {
                    rtol,
                    atol: rtol * 1e-3,
                },
                10,
                10.0,
            );
            assert!(e < 100.0 * rtol, "rtol {rtol}: error {e}");
            assert!(stats.accepted > 0);
        }
    }

    #[test]
    fn adaptive_steps_end_on_sample_instants() {
        let mut seen = Vec::new();
        let mut f = |t: f64, y: &State<1>| {
            seen.push(t);
            oscillator(t, y)
        };
        let mut y = State {
            zeta: [1.0],
            zeta_dot: [0.0],
        };
        let mut integ = Integrator::new(Method::DormandPrince {
            rtol: 1e-4,
            atol: 1e-8,
        });
        integ
            .advance(&mut f, 0.0, 0.37, &mut y)
            .expect("integrates");
        assert!(
            seen.iter().all(|&t| t <= 0.37),
            "evaluated beyond the sample instant"
        );
        assert!(seen.contains(&0.37));
    }
}
