//! The generated functions over a batch of K states, on flat row-major buffers and behind a
//! pointer ([`BatchDynamics`]), so a by-name caller (the Python bindings) loops in Rust at the
//! model's fixed size instead of once per state through a dynamic call.
//!
//! States are `K × N` (`zeta[s·N + i]` is ζᵢ of state s); matrices come out `K × N × N`,
//! row-major, so a NumPy array of shape (K, N, N) views the buffer as it is.

use super::joint_space::JointSpaceModel;
use super::plant::{Disturbance, Plant, PlantError, PlantWorkspace};
use crate::model::GeneratedModel;
use nalgebra::SMatrix;

/// Where a batch's matrices go: split into the payload-free part and the payload regressor
/// (M0 and Cm, H0 and CH), or summed at one payload mass (M = M0 + m·Cm).
#[derive(Debug)]
pub enum Parts<'a> {
    /// The two parts, each a full output buffer.
    Split {
        /// M0, H0, H0·ζ̇ or ∂M0/∂ζ.
        zero: &'a mut [f64],
        /// Cm, CH, CH·ζ̇ or ∂Cm/∂ζ.
        regressor: &'a mut [f64],
    },
    /// The sum at payload mass `payload` (kg).
    AtPayload {
        /// Payload mass.
        payload: f64,
        /// The output buffer.
        total: &'a mut [f64],
    },
}

impl Parts<'_> {
    fn len(&self) -> usize {
        match self {
            Parts::Split { zero, regressor } => {
                assert_eq!(zero.len(), regressor.len(), "both parts have one size");
                zero.len()
            }
            Parts::AtPayload { total, .. } => total.len(),
        }
    }

    /// Writes block `s` of `per` values from the two parts computed for it.
    fn write(&mut self, s: usize, per: usize, zero: &[f64], regressor: &[f64]) {
        let range = s * per..(s + 1) * per;
        match self {
            Parts::Split {
                zero: z,
                regressor: r,
            } => {
                z[range.clone()].copy_from_slice(zero);
                r[range].copy_from_slice(regressor);
            }
            Parts::AtPayload { payload, total } => {
                for ((o, a), b) in total[range].iter_mut().zip(zero).zip(regressor) {
                    *o = a + *payload * b;
                }
            }
        }
    }
}

/// A batched call whose state `index` could not be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("state {index}: {source}")]
pub struct BatchError {
    /// The state's position in the batch.
    pub index: usize,
    /// Why.
    #[source]
    pub source: PlantError,
}

/// The joint-space model of docs/model.md §3 and the singular-perturbation pieces at one
/// state, every matrix flat row-major (NV = NR + NF coordinates: NR joints, NF modes).
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpaceValues {
    /// M*(ν), NV × NV (the paper's eq. 2).
    pub m_star: Vec<f64>,
    /// H*(ν, ν̇), NV × NV, the Christoffel matrix of M*.
    pub h_star: Vec<f64>,
    /// The slow and fast subsystems at the state's θ, θ̇ (q = q̇ = 0); None without modes.
    pub singular_perturbation: Option<SingularPerturbationValues>,
}

/// The paper's eqs. 4–11 and 43 at (θ, θ̇), flat row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct SingularPerturbationValues {
    /// μ = (min kᵢ)^(−1/2).
    pub mu: f64,
    /// K̃ = μ²K on the modes, NF × NF.
    pub k_tilde: Vec<f64>,
    /// M̄rr (eq. 9), NR × NR.
    pub m_rr: Vec<f64>,
    /// H̄rr, NR × NR.
    pub h_rr: Vec<f64>,
    /// H̄fr (eq. 8), NF × NR.
    pub h_fr: Vec<f64>,
    /// N̄rr of N̄ = M*⁻¹ (eq. 4), NR × NR.
    pub n_rr: Vec<f64>,
    /// N̄rf, NR × NF.
    pub n_rf: Vec<f64>,
    /// N̄fr, NF × NR.
    pub n_fr: Vec<f64>,
    /// N̄ff, NF × NF.
    pub n_ff: Vec<f64>,
    /// A_f of the fast system (eq. 43, docs/model.md §5), 2NF × 2NF.
    pub a_f: Vec<f64>,
    /// B_f, 2NF × NR.
    pub b_f: Vec<f64>,
}

/// The generated functions of a model over K states at once; every buffer's length is a
/// multiple of the per-state size and all agree on K (a mismatch panics: the caller checks).
pub trait BatchDynamics {
    /// M0 and Cm, or M at a payload: `zeta` K × N in, K × N × N out.
    fn mass_matrix(&self, zeta: &[f64], out: Parts<'_>);
    /// H0 and CH, or H at a payload (K × N × N).
    fn coriolis_matrix(&self, zeta: &[f64], zeta_dot: &[f64], out: Parts<'_>);
    /// H0·ζ̇ and CH·ζ̇, or H·ζ̇ at a payload (K × N).
    fn coriolis_forces(&self, zeta: &[f64], zeta_dot: &[f64], out: Parts<'_>);
    /// ∂M0/∂ζₖ and ∂Cm/∂ζₖ, or ∂M/∂ζₖ at a payload: K × N × N × N, index [s, k, i, j].
    fn mass_matrix_partials(&self, zeta: &[f64], out: Parts<'_>);
    /// The payload point r_p (m), K × 2.
    fn payload_position(&self, zeta: &[f64], out: &mut [f64]);
    /// J_p = ∂r_p/∂ζ, K × 2 × N.
    fn payload_jacobian(&self, zeta: &[f64], out: &mut [f64]);
    /// ζ̈ from M ζ̈ = Bτ − Hζ̇ − Kζ at a payload mass (the model's K, no damping, no
    /// disturbance), `tau` K × joints, `out` K × N.
    fn forward_dynamics(
        &self,
        zeta: &[f64],
        zeta_dot: &[f64],
        tau: &[f64],
        payload: f64,
        out: &mut [f64],
    ) -> Result<(), BatchError>;
    /// M*, H* and the singular-perturbation pieces at one state ζ, ζ̇ (N each).
    fn joint_space(
        &self,
        zeta: &[f64],
        zeta_dot: &[f64],
        payload: f64,
    ) -> Result<JointSpaceValues, PlantError>;
}

/// The number of states in `zeta` (a whole number of N-vectors, or a panic).
fn states<const N: usize>(zeta: &[f64]) -> usize {
    assert_eq!(zeta.len() % N, 0, "states are N values each");
    zeta.len() / N
}

fn state<const N: usize>(zeta: &[f64], s: usize) -> &[f64; N] {
    zeta[s * N..(s + 1) * N]
        .try_into()
        .expect("a state is N values")
}

/// [`BatchDynamics::mass_matrix`] at the model's size.
pub fn mass_matrix<M: GeneratedModel<N>, const N: usize>(zeta: &[f64], mut out: Parts<'_>) {
    let k = states::<N>(zeta);
    assert_eq!(out.len(), k * N * N, "K × N × N outputs");
    let mut m0 = [[0.0; N]; N];
    let mut cm = [[0.0; N]; N];
    for s in 0..k {
        let z = state::<N>(zeta, s);
        M::mass_matrix(z, &M::trig(z), &mut m0, &mut cm);
        out.write(s, N * N, m0.as_flattened(), cm.as_flattened());
    }
}

/// [`BatchDynamics::coriolis_matrix`] at the model's size.
pub fn coriolis_matrix<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64],
    zeta_dot: &[f64],
    mut out: Parts<'_>,
) {
    let k = states::<N>(zeta);
    assert_eq!(zeta_dot.len(), zeta.len(), "one ζ̇ per ζ");
    assert_eq!(out.len(), k * N * N, "K × N × N outputs");
    let mut h0 = [[0.0; N]; N];
    let mut ch = [[0.0; N]; N];
    for s in 0..k {
        let z = state::<N>(zeta, s);
        let zd = state::<N>(zeta_dot, s);
        M::coriolis_matrix(z, zd, &M::trig(z), &mut h0, &mut ch);
        out.write(s, N * N, h0.as_flattened(), ch.as_flattened());
    }
}

/// [`BatchDynamics::coriolis_forces`] at the model's size.
pub fn coriolis_forces<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64],
    zeta_dot: &[f64],
    mut out: Parts<'_>,
) {
    let k = states::<N>(zeta);
    assert_eq!(zeta_dot.len(), zeta.len(), "one ζ̇ per ζ");
    assert_eq!(out.len(), k * N, "K × N outputs");
    let mut h0v = [0.0; N];
    let mut chv = [0.0; N];
    for s in 0..k {
        let z = state::<N>(zeta, s);
        let zd = state::<N>(zeta_dot, s);
        M::coriolis_forces(z, zd, &M::trig(z), &mut h0v, &mut chv);
        out.write(s, N, &h0v, &chv);
    }
}

/// [`BatchDynamics::mass_matrix_partials`] at the model's size.
pub fn mass_matrix_partials<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64],
    mut out: Parts<'_>,
) {
    let k = states::<N>(zeta);
    assert_eq!(out.len(), k * N * N * N, "K × N × N × N outputs");
    // N³ values each: on the heap once, not on the stack per call.
    let mut dm0 = Box::new([[[0.0; N]; N]; N]);
    let mut dcm = Box::new([[[0.0; N]; N]; N]);
    for s in 0..k {
        let z = state::<N>(zeta, s);
        M::mass_matrix_partials(z, &M::trig(z), &mut dm0, &mut dcm);
        out.write(
            s,
            N * N * N,
            dm0.as_flattened().as_flattened(),
            dcm.as_flattened().as_flattened(),
        );
    }
}

/// [`BatchDynamics::payload_position`] at the model's size.
pub fn payload_position<M: GeneratedModel<N>, const N: usize>(zeta: &[f64], out: &mut [f64]) {
    let k = states::<N>(zeta);
    assert_eq!(out.len(), k * 2, "K × 2 outputs");
    for (s, o) in out.chunks_exact_mut(2).enumerate() {
        let z = state::<N>(zeta, s);
        o.copy_from_slice(&M::payload_position(z, &M::trig(z)));
    }
}

/// [`BatchDynamics::payload_jacobian`] at the model's size.
pub fn payload_jacobian<M: GeneratedModel<N>, const N: usize>(zeta: &[f64], out: &mut [f64]) {
    let k = states::<N>(zeta);
    assert_eq!(out.len(), k * 2 * N, "K × 2 × N outputs");
    let mut jp = [[0.0; N]; 2];
    for (s, o) in out.chunks_exact_mut(2 * N).enumerate() {
        let z = state::<N>(zeta, s);
        M::payload_jacobian(z, &M::trig(z), &mut jp);
        o.copy_from_slice(jp.as_flattened());
    }
}

/// [`BatchDynamics::forward_dynamics`] at the model's size.
pub fn forward_dynamics<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64],
    zeta_dot: &[f64],
    tau: &[f64],
    payload: f64,
    out: &mut [f64],
) -> Result<(), BatchError> {
    let k = states::<N>(zeta);
    assert_eq!(zeta_dot.len(), zeta.len(), "one ζ̇ per ζ");
    assert_eq!(tau.len(), k * M::JOINTS, "K × joints torques");
    assert_eq!(out.len(), k * N, "K × N outputs");
    let plant = Plant::<M, N>::new(payload, &[], Disturbance::None);
    let mut ws = PlantWorkspace::<N>::default();
    for s in 0..k {
        let torques = &tau[s * M::JOINTS..(s + 1) * M::JOINTS];
        let acc = plant
            .accelerations(
                &mut ws,
                0.0,
                state::<N>(zeta, s),
                state::<N>(zeta_dot, s),
                torques,
            )
            .map_err(|source| BatchError { index: s, source })?;
        out[s * N..(s + 1) * N].copy_from_slice(acc.as_slice());
    }
    Ok(())
}

/// Row-major values of a (column-major) nalgebra matrix.
fn row_major<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

/// [`BatchDynamics::joint_space`] at the model's sizes (NX = 2·NF).
pub fn joint_space<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
>(
    zeta: &[f64; N],
    zeta_dot: &[f64; N],
    payload: f64,
) -> Result<JointSpaceValues, PlantError> {
    let model = JointSpaceModel::<M, N, NV, NR, NF>::new(payload);
    let mut ws = Default::default();
    let nu: [f64; NV] = zeta[M::BASE..].try_into().expect("N = BASE + NV");
    let nu_dot: [f64; NV] = zeta_dot[M::BASE..].try_into().expect("N = BASE + NV");
    let (m_star, h_star) = model.mass_and_coriolis(&mut ws, &nu, &nu_dot)?;
    let singular_perturbation = if NF == 0 {
        None
    } else {
        let theta: [f64; NR] = nu[..NR].try_into().expect("NV = NR + NF");
        let theta_dot: [f64; NR] = nu_dot[..NR].try_into().expect("NV = NR + NF");
        let sp = model.singular_perturbation(&mut ws, &theta, &theta_dot)?;
        let (a_f, b_f) = sp.fast_system::<NX>();
        Some(SingularPerturbationValues {
            mu: sp.mu,
            k_tilde: row_major(&sp.k_tilde),
            m_rr: row_major(&sp.m_rr),
            h_rr: row_major(&sp.h_rr),
            h_fr: row_major(&sp.h_fr),
            n_rr: row_major(&sp.n_rr),
            n_rf: row_major(&sp.n_rf),
            n_fr: row_major(&sp.n_fr),
            n_ff: row_major(&sp.n_ff),
            a_f: row_major(&a_f),
            b_f: row_major(&b_f),
        })
    };
    Ok(JointSpaceValues {
        m_star: row_major(&m_star),
        h_star: row_major(&h_star),
        singular_perturbation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One free-floating link with one mode: enough to exercise the layouts.
    struct Toy;

    impl GeneratedModel<4> for Toy {
        const NAME: &'static str = "toy";
        const COORDINATES: [&'static str; 4] = ["x0", "y0", "theta0", "theta1"];
        const STIFFNESS: [f64; 4] = [0.0; 4];
        const FREE_FLOATING: bool = true;
        const BASE: usize = 3;
        const JOINTS: usize = 1;
        const MODES: usize = 0;
        const MODES_PER_LINK: &'static [usize] = &[0];
        const LINK_LENGTHS: &'static [f64] = &[1.0];
        const MODE_LINK: &'static [usize] = &[];
        const MAX_PAYLOAD: f64 = f64::INFINITY;
        const MODE_CONVERGENCE: crate::model::mode_convergence::ModeConvergence =
            crate::model::mode_convergence::ModeConvergence {
                reference_modes_per_link: 6,
                tolerance: 0.05,
                held: &[],
                held_reference: &[],
                free: &[],
                free_reference: &[],
            };
        type Trig = ();
        fn trig(_: &[f64; 4]) {}
        fn mass_matrix(z: &[f64; 4], _: &(), m0: &mut [[f64; 4]; 4], cm: &mut [[f64; 4]; 4]) {
            for i in 0..4 {
                for j in 0..4 {
                    m0[i][j] = if i == j {
                        2.0 + z[3]
                    } else {
                        0.1 * (i + j) as f64
                    };
                    cm[i][j] = (10 * i + j) as f64;
                }
            }
        }
        fn coriolis_matrix(
            _: &[f64; 4],
            zd: &[f64; 4],
            _: &(),
            h0: &mut [[f64; 4]; 4],
            ch: &mut [[f64; 4]; 4],
        ) {
            for i in 0..4 {
                for j in 0..4 {
                    h0[i][j] = zd[j] * i as f64;
                    ch[i][j] = -zd[i];
                }
            }
        }
        fn coriolis_forces(
            _: &[f64; 4],
            zd: &[f64; 4],
            _: &(),
            h0v: &mut [f64; 4],
            chv: &mut [f64; 4],
        ) {
            *h0v = *zd;
            *chv = zd.map(|x| 2.0 * x);
        }
        fn mass_matrix_partials(
            z: &[f64; 4],
            _: &(),
            dm0: &mut [[[f64; 4]; 4]; 4],
            dcm: &mut [[[f64; 4]; 4]; 4],
        ) {
            for k in 0..4 {
                for i in 0..4 {
                    for j in 0..4 {
                        dm0[k][i][j] = (100 * k + 10 * i + j) as f64 + z[0];
                        dcm[k][i][j] = -((100 * k + 10 * i + j) as f64);
                    }
                }
            }
        }
        fn payload_position(z: &[f64; 4], _: &()) -> [f64; 2] {
            [z[0] + 1.0, z[1] - 1.0]
        }
        fn payload_jacobian(z: &[f64; 4], _: &(), jp: &mut [[f64; 4]; 2]) {
            jp[0] = [1.0, 0.0, z[2], 0.0];
            jp[1] = [0.0, 1.0, 0.0, z[3]];
        }
        fn mode_shape(_: usize, _: f64) -> f64 {
            0.0
        }
    }

    fn two_states() -> Vec<f64> {
        vec![0.0, 0.0, 0.0, 1.0, 5.0, 6.0, 7.0, 3.0]
    }

    #[test]
    fn matrices_are_row_major_per_state_and_sum_at_the_payload() {
        let zeta = two_states();
        let (mut m0, mut cm, mut m) = (vec![0.0; 32], vec![0.0; 32], vec![0.0; 32]);
        mass_matrix::<Toy, 4>(
            &zeta,
            Parts::Split {
                zero: &mut m0,
                regressor: &mut cm,
            },
        );
        mass_matrix::<Toy, 4>(
            &zeta,
            Parts::AtPayload {
                payload: 0.5,
                total: &mut m,
            },
        );
        assert_eq!(m0[0], 3.0, "state 0, diagonal 2 + θ1");
        assert_eq!(m0[16 + 5], 5.0, "state 1, (1, 1)");
        assert_eq!(m0[16 + 4 + 2], 0.30000000000000004, "state 1, (1, 2)");
        assert_eq!(cm[16 + 4 * 2 + 3], 23.0, "row 2, column 3");
        for i in 0..32 {
            assert_eq!(m[i], m0[i] + 0.5 * cm[i]);
        }
    }

    #[test]
    fn partials_are_indexed_state_coordinate_row_column() {
        let zeta = two_states();
        let (mut d0, mut dc) = (vec![0.0; 128], vec![0.0; 128]);
        mass_matrix_partials::<Toy, 4>(
            &zeta,
            Parts::Split {
                zero: &mut d0,
                regressor: &mut dc,
            },
        );
        assert_eq!(d0[64 + 16 * 2 + 4 + 3], 213.0 + 5.0);
        assert_eq!(dc[16 * 3 + 4 * 2], -320.0);
    }

    #[test]
    fn vectors_and_the_jacobian_follow_the_states() {
        let zeta = two_states();
        let zeta_dot = vec![1.0, 2.0, 3.0, 4.0, -1.0, -2.0, -3.0, -4.0];
        let mut h = vec![0.0; 8];
        coriolis_forces::<Toy, 4>(
            &zeta,
            &zeta_dot,
            Parts::AtPayload {
                payload: 1.0,
                total: &mut h,
            },
        );
        assert_eq!(h, zeta_dot.iter().map(|x| 3.0 * x).collect::<Vec<_>>());
        let mut r = vec![0.0; 4];
        payload_position::<Toy, 4>(&zeta, &mut r);
        assert_eq!(r, [1.0, -1.0, 6.0, 5.0]);
        let mut j = vec![0.0; 16];
        payload_jacobian::<Toy, 4>(&zeta, &mut j);
        assert_eq!(&j[8..], &[1.0, 0.0, 7.0, 0.0, 0.0, 1.0, 0.0, 3.0]);
    }

    #[test]
    #[should_panic(expected = "K × N × N outputs")]
    fn a_short_output_buffer_is_refused() {
        mass_matrix::<Toy, 4>(
            &two_states(),
            Parts::AtPayload {
                payload: 0.0,
                total: &mut [0.0; 31],
            },
        );
    }
}
