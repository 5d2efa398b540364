//! What the controller measures (`[sensors]`, docs/model.md §11): the true state plus white
//! Gaussian noise, quantised, and delayed by whole control samples. Settings in
//! [`SensorSettings`], the noise stream and the delay line in [`Sensors`], sized at
//! construction.

use crate::model::GeneratedModel;
use crate::numerics::integrator::State;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Noise and quantisation of one group of measured coordinates.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Channel {
    /// σ of the white Gaussian noise added at each sample (the coordinates' unit; 0: none).
    pub noise: f64,
    /// Quantum q of the reading, q·round(x/q) after the noise (0: none).
    pub resolution: f64,
}

impl Channel {
    fn reading(&self, truth: f64, normal: f64) -> f64 {
        let x = if self.noise > 0.0 {
            truth + self.noise * normal
        } else {
            truth
        };
        if self.resolution > 0.0 {
            self.resolution * (x / self.resolution).round()
        } else {
            x
        }
    }
}

/// The sensors of a closed loop; the default measures the truth exactly.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SensorSettings {
    /// Seed of the noise stream.
    pub seed: u64,
    /// Control samples between a measurement and the controller seeing it.
    pub delay: usize,
    /// Joint angles (rad).
    pub joint: Channel,
    /// Joint rates (rad/s).
    pub joint_rate: Channel,
    /// Base position x0, y0 (m).
    pub base_position: Channel,
    /// Base attitude θ0 (rad).
    pub base_angle: Channel,
    /// Base velocities ẋ0, ẏ0 (m/s) and θ̇0 (rad/s).
    pub base_rate: Channel,
    /// Modal coordinates (m), the strain-gauge readings.
    pub mode: Channel,
    /// Modal rates (m/s).
    pub mode_rate: Channel,
}

impl SensorSettings {
    /// The base channels' settings by their scenario field names (all zero on a fixed base).
    pub fn base_fields(&self) -> [(&'static str, f64); 6] {
        let (p, a, r) = (self.base_position, self.base_angle, self.base_rate);
        [
            ("base_position_noise", p.noise),
            ("base_position_resolution", p.resolution),
            ("base_angle_noise", a.noise),
            ("base_angle_resolution", a.resolution),
            ("base_rate_noise", r.noise),
            ("base_rate_resolution", r.resolution),
        ]
    }
}

/// The sensors' state in a run: the channel of every coordinate and rate, the noise stream
/// and the last `delay + 1` measurements.
pub struct Sensors<const N: usize> {
    zeta: [Channel; N],
    zeta_dot: [Channel; N],
    noisy: bool,
    rng: ChaCha8Rng,
    ring: Vec<State<N>>,
    sample: usize,
}

impl<const N: usize> Sensors<N> {
    /// Sensors on model `M`: its base coordinates x0, y0, θ0 (a free-floating base), joint
    /// angles and modal coordinates each get their group's channel.
    pub fn new<M: GeneratedModel<N>>(settings: &SensorSettings) -> Self {
        let s = settings;
        let (nr, base) = (M::JOINTS, M::BASE);
        let mut zeta = [Channel::default(); N];
        let mut zeta_dot = [Channel::default(); N];
        for i in 0..N {
            (zeta[i], zeta_dot[i]) = if i + 1 < base {
                (s.base_position, s.base_rate)
            } else if i < base {
                (s.base_angle, s.base_rate)
            } else if i < base + nr {
                (s.joint, s.joint_rate)
            } else {
                (s.mode, s.mode_rate)
            };
        }
        Sensors {
            noisy: zeta.iter().chain(&zeta_dot).any(|c| c.noise > 0.0),
            zeta,
            zeta_dot,
            rng: ChaCha8Rng::seed_from_u64(s.seed),
            ring: vec![State::zero(); s.delay + 1],
            sample: 0,
        }
    }

    /// The reading the controller sees at the next sample k (calls are samples 0, 1, …):
    /// the measurement of sample k − delay, or of sample 0 before that. When any σ is set,
    /// each sample draws 2N standard normals, ζ then ζ̇ in coordinate order, so a seed gives
    /// every coordinate the same normals whatever the σ.
    pub fn measure(&mut self, truth: &State<N>) -> &State<N> {
        let len = self.ring.len();
        let (noisy, rng) = (self.noisy, &mut self.rng);
        let mut normal = || {
            if noisy {
                StandardNormal.sample(rng)
            } else {
                0.0
            }
        };
        let slot = &mut self.ring[self.sample % len];
        for i in 0..N {
            slot.zeta[i] = self.zeta[i].reading(truth.zeta[i], normal());
        }
        for i in 0..N {
            slot.zeta_dot[i] = self.zeta_dot[i].reading(truth.zeta_dot[i], normal());
        }
        let seen = self.sample.saturating_sub(len - 1);
        self.sample += 1;
        &self.ring[seen % len]
    }
}
