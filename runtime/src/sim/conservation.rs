//! What the dynamics conserve, tracked over a run to tell when its numerics went wrong
//! (docs/model.md §2.4): the arm's energy against the work done on it.

use crate::dynamics::plant::Disturbance;
use crate::numerics::integrator::State;

/// The arm's energy against the work done on it: the torques' (exact under the hold), the
/// disturbance's (trapezoidal at the samples) and the payload events' jumps. Damping only
/// removes energy, so E − E(0) − W ≤ 0 up to the integration's error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyBalance {
    /// W (J).
    work: f64,
    /// The scale: the largest energy over the rows plus every |work increment| (J).
    scale: f64,
    /// The largest gain E − E(0) − W over the rows (J) and when (s).
    worst: (f64, f64),
}

impl EnergyBalance {
    /// Adds the work of one sample interval, from the states at its ends.
    pub fn interval<const N: usize>(
        &mut self,
        plant_disturbance: Disturbance,
        joints: std::ops::Range<usize>,
        tau: &[f64],
        (t0, y0): (f64, &State<N>),
        (t1, y1): (f64, &State<N>),
    ) {
        for (k, i) in joints.enumerate() {
            let torque = tau[k] * (y1.zeta[i] - y0.zeta[i]);
            let power = |t: f64, y: &State<N>| {
                -plant_disturbance.value(t, y.zeta[i], y.zeta_dot[i]) * y.zeta_dot[i]
            };
            let xi = 0.5 * (t1 - t0) * (power(t0, y0) + power(t1, y1));
            self.work += torque + xi;
            self.scale += torque.abs() + xi.abs();
        }
    }

    /// Adds a payload event's jump of the arm's energy.
    pub fn jump(&mut self, change: f64) {
        self.work += change;
        self.scale += change.abs();
    }

    /// Judges a row at time `t` with energy `energy` against the initial `initial`.
    pub fn row(&mut self, t: f64, initial: f64, energy: f64) {
        self.scale = self.scale.max(energy.abs());
        let gain = energy - initial - self.work;
        if gain > self.worst.0 {
            self.worst = (gain, t);
        }
    }

    /// The largest gain over the run's scale, with the gain (J), the scale (J) and when (s).
    pub fn worst(&self) -> (f64, f64, f64, f64) {
        let (gain, t) = self.worst;
        let ratio = if gain > 0.0 {
            gain / self.scale.max(f64::MIN_POSITIVE)
        } else {
            0.0
        };
        (ratio, gain, self.scale, t)
    }
}

impl EnergyBalance {
    /// A balance starting from the initial energy `initial` (J).
    pub fn starting_at(initial: f64) -> Self {
        EnergyBalance {
            scale: initial.abs(),
            ..EnergyBalance::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(theta: f64, rate: f64) -> State<2> {
        State {
            zeta: [0.0, theta],
            zeta_dot: [0.0, rate],
        }
    }

    #[test]
    fn held_torques_do_their_exact_work_and_only_a_gain_beyond_it_counts() {
        let mut b = EnergyBalance::starting_at(10.0);
        // 2 N·m over 0.3 rad: 0.6 J in; an arm at 10.6 J has gained nothing beyond it.
        let (y0, y1) = (state(0.1, 1.0), state(0.4, 2.0));
        b.interval(Disturbance::None, 1..2, &[2.0], (0.0, &y0), (0.1, &y1));
        b.row(0.1, 10.0, 10.6);
        assert_eq!(b.worst().0, 0.0);
        // Damping took 0.5 J out: no gain either.
        b.row(0.2, 10.0, 10.1);
        assert_eq!(b.worst().0, 0.0);
        // 0.01 J more than the work: a gain of 0.01 J over the scale (10.6 J, the largest
        // energy), at its time.
        b.row(0.3, 10.0, 10.61);
        let (ratio, gain, scale, t) = b.worst();
        assert!(
            (gain - 0.01).abs() < 1e-12 && scale == 10.61 && t == 0.3,
            "{:?}",
            b.worst()
        );
        assert!((ratio - 0.01 / 10.61).abs() < 1e-12);
    }

    #[test]
    fn an_event_jump_and_the_disturbance_are_work() {
        let mut b = EnergyBalance::starting_at(1.0);
        b.jump(-0.25);
        b.row(0.0, 1.0, 0.75);
        assert_eq!(b.worst().0, 0.0);
        // ξ = 0.3 θ θ̇ sin t resists the motion: its work is −∫ξθ̇, trapezoidal at the ends.
        let (y0, y1) = (state(1.0, 1.0), state(1.1, 1.0));
        b.interval(Disturbance::Paper, 1..2, &[0.0], (1.0, &y0), (1.1, &y1));
        let xi = |t: f64, th: f64| 0.3 * th * t.sin();
        let expected = -0.5 * 0.1 * (xi(1.0, 1.0) + xi(1.1, 1.1));
        assert!((b.work - (-0.25 + expected)).abs() < 1e-15);
    }
}
