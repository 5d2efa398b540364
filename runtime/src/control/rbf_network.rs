//! The RBF network that compensates the lumped uncertainty f (paper eqs. 32–37): Gaussian
//! units φⱼ(x) = exp(−‖x − cⱼ‖² / (2bⱼ²)), output f̂ = Ŵᵀφ(x), adaptation Ŵ̇ = −γ0 φ sᵀ.

/// Immutable network layout: centres and widths.
#[derive(Clone, Debug, PartialEq)]
pub struct RbfLayout {
    /// Input dimension.
    pub inputs: usize,
    /// Unit centres in input space, unit after unit (`inputs` values each).
    pub centres: Vec<f64>,
    /// Unit widths bⱼ.
    pub widths: Vec<f64>,
}

impl RbfLayout {
    /// `units` centres of `inputs` coordinates and widths drawn uniformly in the given open
    /// intervals by a seeded generator (splitmix64), so a layout is reproducible from its seed.
    pub fn seeded(
        units: usize,
        inputs: usize,
        centre_range: (f64, f64),
        width_range: (f64, f64),
        seed: u64,
    ) -> Self {
        let mut state = seed;
        let mut uniform = |lo: f64, hi: f64| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            // 53 random bits in (0, 1), never 0: widths must be positive.
            let u = ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
            lo + (hi - lo) * u
        };
        let centres = (0..units * inputs)
            .map(|_| uniform(centre_range.0, centre_range.1))
            .collect();
        let widths = (0..units)
            .map(|_| uniform(width_range.0, width_range.1))
            .collect();
        RbfLayout {
            inputs,
            centres,
            widths,
        }
    }

    /// Number of units.
    pub fn units(&self) -> usize {
        self.widths.len()
    }

    /// φ(x) into `out` (length = units).
    pub fn activations(&self, x: &[f64], out: &mut [f64]) {
        debug_assert_eq!(x.len(), self.inputs, "network input dimension");
        let centres = self.centres.chunks_exact(self.inputs.max(1));
        for ((o, c), b) in out.iter_mut().zip(centres).zip(&self.widths) {
            let d2: f64 = x.iter().zip(c).map(|(xi, ci)| (xi - ci) * (xi - ci)).sum();
            // Far from a centre the unit is 0 to within f64 anyway; skipping exp there avoids
            // libm's slow underflow path.
            let q = d2 / (2.0 * b * b);
            *o = if q < 745.0 { (-q).exp() } else { 0.0 };
        }
    }
}

/// Network weights Ŵ (units × outputs) and the activation buffer.
#[derive(Clone, Debug, PartialEq)]
pub struct RbfNetwork<const NO: usize> {
    layout: RbfLayout,
    /// Learning rate γ0 (a scalar times the identity).
    pub gamma: f64,
    /// Weights, one row per unit.
    pub weights: Vec<[f64; NO]>,
    phi: Vec<f64>,
}

impl<const NO: usize> RbfNetwork<NO> {
    /// A network with Ŵ(0) = 0.
    pub fn new(layout: RbfLayout, gamma: f64) -> Self {
        let n = layout.units();
        RbfNetwork {
            layout,
            gamma,
            weights: vec![[0.0; NO]; n],
            phi: vec![0.0; n],
        }
    }

    /// f̂ = Ŵᵀφ(x) (eq. 33); also keeps φ(x) for [`RbfNetwork::adapt`].
    pub fn output(&mut self, x: &[f64]) -> [f64; NO] {
        self.layout.activations(x, &mut self.phi);
        let mut f = [0.0; NO];
        for (w, p) in self.weights.iter().zip(&self.phi) {
            for (fi, wi) in f.iter_mut().zip(w) {
                *fi += wi * p;
            }
        }
        f
    }

    /// One explicit Euler step of Ŵ̇ = −γ0 φ sᵀ (eq. 37) over `dt`, with φ from the last output.
    pub fn adapt(&mut self, s: &[f64; NO], dt: f64) {
        for (w, p) in self.weights.iter_mut().zip(&self.phi) {
            for (wi, si) in w.iter_mut().zip(s) {
                *wi -= dt * self.gamma * p * si;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeded_layout_is_reproducible_and_in_range() {
        let a = RbfLayout::seeded(25, 3, (0.0, 0.1), (0.0, 0.1), 7);
        let b = RbfLayout::seeded(25, 3, (0.0, 0.1), (0.0, 0.1), 7);
        assert_eq!(a, b);
        assert_ne!(a, RbfLayout::seeded(25, 3, (0.0, 0.1), (0.0, 0.1), 8));
        assert!(a.centres.iter().all(|&c| c > 0.0 && c < 0.1));
        assert!(a.widths.iter().all(|&w| w > 0.0 && w < 0.1));
    }

    #[test]
    fn adaptation_descends_the_sliding_error() {
        // With s = f̂ − f_target the law Ŵ̇ = −γφsᵀ drives f̂ to the target at a fixed input.
        let layout = RbfLayout {
            inputs: 1,
            centres: vec![0.0, 0.5],
            widths: vec![0.5, 0.5],
        };
        let mut net = RbfNetwork::<2>::new(layout, 5.0);
        let target = [1.0, -2.0];
        for _ in 0..2000 {
            let f = net.output(&[0.2]);
            net.adapt(&[f[0] - target[0], f[1] - target[1]], 1e-2);
        }
        let f = net.output(&[0.2]);
        assert!(
            (f[0] - 1.0).abs() < 1e-6 && (f[1] + 2.0).abs() < 1e-6,
            "{f:?}"
        );
    }

    #[test]
    fn units_are_gaussian() {
        let layout = RbfLayout {
            inputs: 2,
            centres: vec![0.0, 0.0],
            widths: vec![2.0],
        };
        let mut out = [0.0];
        layout.activations(&[2.0, 0.0], &mut out);
        assert!((out[0] - (-0.5f64).exp()).abs() < 1e-15);
    }
}
