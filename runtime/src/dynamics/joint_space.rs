//! The joint-space (reduced) model of docs/model.md §3 and the singular-perturbation pieces of
//! the paper's eqs. 4–11 and 43, computed exactly from the generated M and ∂M/∂ζ.
//!
//! With zero momentum the base velocities are `v_b = −M_bb⁻¹ M_bν ν̇`, which leaves the
//! Lagrangian ½ν̇ᵀM*ν̇ − V with `M* = M_νν − M_νb M_bb⁻¹ M_bν` (the paper's eq. 2); `H*` is its
//! Christoffel matrix, from exact partial derivatives of M* (no finite differences). On a
//! fixed base there is nothing to eliminate: M* = M, H* = H.

use super::plant::{combine, PlantError, PlantWorkspace};
use crate::model::GeneratedModel;
use nalgebra::{Cholesky, SMatrix, SVector};
use std::marker::PhantomData;

/// Base coordinates (x0, y0, θ0) a free-floating model's reduction eliminates.
const FREE_BASE: usize = 3;

/// The reduced model of model `M` with `N = BASE + NV` coordinates, `NV = NR + NF` (NR joint
/// angles, NF modal coordinates), at a given payload mass.
#[derive(Clone, Debug)]
pub struct JointSpaceModel<M, const N: usize, const NV: usize, const NR: usize, const NF: usize> {
    /// Payload mass the model is evaluated at (kg): the true one in a plant, an estimate in a controller.
    pub payload: f64,
    _model: PhantomData<M>,
}

/// Buffers for the reduced model (the partial-derivative tensors are large: boxed once).
#[derive(Clone, Debug)]
pub struct JointSpaceWorkspace<const N: usize> {
    plant: PlantWorkspace<N>,
    dm0: Box<[[[f64; N]; N]; N]>,
    dcm: Box<[[[f64; N]; N]; N]>,
}

impl<const N: usize> Default for JointSpaceWorkspace<N> {
    fn default() -> Self {
        JointSpaceWorkspace {
            plant: PlantWorkspace::default(),
            dm0: Box::new([[[0.0; N]; N]; N]),
            dcm: Box::new([[[0.0; N]; N]; N]),
        }
    }
}

/// Slow and fast subsystems at a configuration θ (with q = 0), paper eqs. 4–11.
#[derive(Clone, Debug)]
pub struct SingularPerturbation<const NR: usize, const NF: usize> {
    /// μ = (min kᵢⱼ)^(−1/2).
    pub mu: f64,
    /// K̃ = μ²K on the modal block (diagonal).
    pub k_tilde: SMatrix<f64, NF, NF>,
    /// M̄rr = M*rr(θ, q = 0) (eq. 9).
    pub m_rr: SMatrix<f64, NR, NR>,
    /// H̄rr = H*rr(θ, θ̇, q = 0, q̇ = 0).
    pub h_rr: SMatrix<f64, NR, NR>,
    /// H̄fr = H*fr(θ, θ̇, q = 0, q̇ = 0) (eq. 8).
    pub h_fr: SMatrix<f64, NF, NR>,
    /// N̄ = M*(θ, q = 0)⁻¹, blocks (eq. 4).
    pub n_rr: SMatrix<f64, NR, NR>,
    /// N̄rf.
    pub n_rf: SMatrix<f64, NR, NF>,
    /// N̄fr.
    pub n_fr: SMatrix<f64, NF, NR>,
    /// N̄ff.
    pub n_ff: SMatrix<f64, NF, NF>,
}

impl<const NR: usize, const NF: usize> SingularPerturbation<NR, NF> {
    /// The slow manifold z̄ (eq. 8): K̃⁻¹ N̄ff⁻¹ [−(N̄fr H̄rr + N̄ff H̄fr) θ̇ + N̄fr (τ̄ − ξ)].
    pub fn z_bar(
        &self,
        theta_dot: &SVector<f64, NR>,
        tau_minus_xi: &SVector<f64, NR>,
    ) -> Option<SVector<f64, NF>> {
        let inner =
            -(self.n_fr * self.h_rr + self.n_ff * self.h_fr) * theta_dot + self.n_fr * tau_minus_xi;
        let y = Cholesky::new(self.n_ff)?.solve(&inner);
        Some(SVector::<f64, NF>::from_fn(|i, _| {
            y[i] / self.k_tilde[(i, i)]
        }))
    }

    /// The fast system L̇ = A_f L + B_f τ_f of eq. 43 with the errata of docs/model.md §5:
    /// A_f = [0 I; −N̄ff K̃ 0], B_f = [0; N̄fr]; state L = [z − z̄; μ ż], fast time t/μ.
    /// Fixed size (NX = 2·NF, which stable Rust cannot write as a type), so gain scheduling
    /// allocates nothing.
    pub fn fast_system<const NX: usize>(&self) -> (SMatrix<f64, NX, NX>, SMatrix<f64, NX, NR>) {
        assert!(NX == 2 * NF, "the fast state has 2·NF components");
        let mut a = SMatrix::<f64, NX, NX>::zeros();
        let mut b = SMatrix::<f64, NX, NR>::zeros();
        let nk = -(self.n_ff * self.k_tilde);
        for i in 0..NF {
            a[(i, NF + i)] = 1.0;
            for j in 0..NF {
                a[(NF + i, j)] = nk[(i, j)];
            }
            for j in 0..NR {
                b[(NF + i, j)] = self.n_fr[(i, j)];
            }
        }
        (a, b)
    }
}

impl<M: GeneratedModel<N>, const N: usize, const NV: usize, const NR: usize, const NF: usize>
    JointSpaceModel<M, N, NV, NR, NF>
{
    /// The reduced model at payload mass `payload`; panics on inconsistent dimensions
    /// (a programming error, fixed at compile time by the caller's choice of N, NV, NR, NF).
    pub fn new(payload: f64) -> Self {
        assert!(
            N == M::BASE + NV && NV == NR + NF && NR == M::JOINTS && NF == M::MODES,
            "dimensions: N = BASE + NV, NV = NR + NF"
        );
        assert!(
            M::BASE == if M::FREE_FLOATING { FREE_BASE } else { 0 },
            "a free-floating base has x0, y0, θ0; a fixed one none"
        );
        JointSpaceModel {
            payload,
            _model: PhantomData,
        }
    }

    /// Full state ζ for ν with the base at the origin (M* does not depend on the base pose).
    fn zeta(nu: &[f64; NV]) -> [f64; N] {
        let mut z = [0.0; N];
        z[M::BASE..].copy_from_slice(nu);
        z
    }

    /// M*(ν) and ∂M*/∂νk for every k.
    pub fn mass_and_partials(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        nu: &[f64; NV],
    ) -> Result<(SMatrix<f64, NV, NV>, [SMatrix<f64, NV, NV>; NV]), PlantError> {
        let zeta = Self::zeta(nu);
        let trig = M::trig(&zeta);
        M::mass_matrix(&zeta, &trig, &mut ws.plant.m0, &mut ws.plant.cm);
        M::mass_matrix_partials(&zeta, &trig, &mut ws.dm0, &mut ws.dcm);
        let m = combine(&ws.plant.m0, &ws.plant.cm, self.payload);
        let mut partials = [SMatrix::<f64, NV, NV>::zeros(); NV];
        if M::BASE == 0 {
            for (k, dk) in partials.iter_mut().enumerate() {
                *dk = combine(&ws.dm0[k], &ws.dcm[k], self.payload)
                    .fixed_view::<NV, NV>(0, 0)
                    .into_owned();
            }
            return Ok((
                symmetrised(m.fixed_view::<NV, NV>(0, 0).into_owned()),
                partials,
            ));
        }
        const B: usize = FREE_BASE;
        let mbb: SMatrix<f64, B, B> = m.fixed_view::<B, B>(0, 0).into_owned();
        let mbv: SMatrix<f64, B, NV> = m.fixed_view::<B, NV>(0, B).into_owned();
        let mvv: SMatrix<f64, NV, NV> = m.fixed_view::<NV, NV>(B, B).into_owned();
        let chol = Cholesky::new(mbb).ok_or(PlantError::SingularMassMatrix)?;
        let x = chol.solve(&mbv);
        let mstar = mvv - mbv.transpose() * x;
        for (k, dk) in partials.iter_mut().enumerate() {
            let d = combine(&ws.dm0[B + k], &ws.dcm[B + k], self.payload);
            let dbb: SMatrix<f64, B, B> = d.fixed_view::<B, B>(0, 0).into_owned();
            let dbv: SMatrix<f64, B, NV> = d.fixed_view::<B, NV>(0, B).into_owned();
            let dvv: SMatrix<f64, NV, NV> = d.fixed_view::<NV, NV>(B, B).into_owned();
            let cross = dbv.transpose() * x;
            *dk = dvv - cross - cross.transpose() + x.transpose() * dbb * x;
        }
        Ok((symmetrised(mstar), partials))
    }

    /// M*(ν).
    pub fn mass(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        nu: &[f64; NV],
    ) -> Result<SMatrix<f64, NV, NV>, PlantError> {
        Ok(self.mass_and_partials(ws, nu)?.0)
    }

    /// M*(ν) and H*(ν, ν̇), the Christoffel matrix of M*.
    pub fn mass_and_coriolis(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        nu: &[f64; NV],
        nu_dot: &[f64; NV],
    ) -> Result<(SMatrix<f64, NV, NV>, SMatrix<f64, NV, NV>), PlantError> {
        let (m, d) = self.mass_and_partials(ws, nu)?;
        let h = SMatrix::<f64, NV, NV>::from_fn(|i, j| {
            (0..NV)
                .map(|k| 0.5 * (d[k][(i, j)] + d[j][(i, k)] - d[i][(j, k)]) * nu_dot[k])
                .sum()
        });
        Ok((m, h))
    }

    /// The joint torques τ = S θ̈ + g that give the joints the acceleration θ̈ at (ν, ν̇), the
    /// modes moving freely: from the modal rows q̈ = −M*_ff⁻¹(M*_fr θ̈ + (H*ν̇)_f + K q),
    /// S = M*_rr − M*_rf M*_ff⁻¹ M*_fr (the joints' high-frequency inertia) and
    /// g = (H*ν̇)_r − M*_rf M*_ff⁻¹((H*ν̇)_f + K q): the full model, no time-scale split.
    pub fn joint_inverse_dynamics(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        nu: &[f64; NV],
        nu_dot: &[f64; NV],
    ) -> Result<(SMatrix<f64, NR, NR>, SVector<f64, NR>), PlantError> {
        let (m, h) = self.mass_and_coriolis(ws, nu, nu_dot)?;
        let hv = h * SVector::<f64, NV>::from(*nu_dot);
        let mff: SMatrix<f64, NF, NF> = m.fixed_view::<NF, NF>(NR, NR).into_owned();
        let mfr: SMatrix<f64, NF, NR> = m.fixed_view::<NF, NR>(NR, 0).into_owned();
        let mrr: SMatrix<f64, NR, NR> = m.fixed_view::<NR, NR>(0, 0).into_owned();
        let chol = Cholesky::new(mff).ok_or(PlantError::SingularMassMatrix)?;
        let x = chol.solve(&mfr);
        let mut modal = SVector::<f64, NF>::zeros();
        for i in 0..NF {
            modal[i] = hv[NR + i] + M::STIFFNESS[M::BASE + NR + i] * nu[NR + i];
        }
        let y = chol.solve(&modal);
        let hr: SVector<f64, NR> = hv.fixed_rows::<NR>(0).into_owned();
        Ok((mrr - mfr.transpose() * x, hr - mfr.transpose() * y))
    }

    /// The slow and fast subsystems at joint angles θ and rates θ̇ (q = q̇ = 0).
    pub fn singular_perturbation(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64; NR],
        theta_dot: &[f64; NR],
    ) -> Result<SingularPerturbation<NR, NF>, PlantError> {
        // Only the partial derivatives H̄rr and H̄fr need at q = q̇ = 0 are formed: ∂M*/∂θk in
        // full and the rr block of ∂M*/∂q (half the work of all of H*).
        let mut zeta = [0.0; N];
        zeta[M::BASE..M::BASE + NR].copy_from_slice(theta);
        let trig = M::trig(&zeta);
        M::mass_matrix(&zeta, &trig, &mut ws.plant.m0, &mut ws.plant.cm);
        M::mass_matrix_partials(&zeta, &trig, &mut ws.dm0, &mut ws.dcm);
        let full = combine(&ws.plant.m0, &ws.plant.cm, self.payload);
        let mut d_joint = [SMatrix::<f64, NV, NV>::zeros(); NR];
        let mut d_modal_rr = [SMatrix::<f64, NR, NR>::zeros(); NF];
        let m = if M::BASE == 0 {
            for (k, dk) in d_joint.iter_mut().enumerate() {
                *dk = combine(&ws.dm0[k], &ws.dcm[k], self.payload)
                    .fixed_view::<NV, NV>(0, 0)
                    .into_owned();
            }
            for (i, di) in d_modal_rr.iter_mut().enumerate() {
                *di = combine(&ws.dm0[NR + i], &ws.dcm[NR + i], self.payload)
                    .fixed_view::<NR, NR>(0, 0)
                    .into_owned();
            }
            symmetrised(full.fixed_view::<NV, NV>(0, 0).into_owned())
        } else {
            self.eliminate_base(ws, &full, &mut d_joint, &mut d_modal_rr)?
        };
        let mut h = SMatrix::<f64, NV, NR>::zeros();
        for i in 0..NV {
            for j in 0..NR {
                let mut sum = 0.0;
                for k in 0..NR {
                    let third = if i < NR {
                        d_joint[i][(j, k)]
                    } else {
                        d_modal_rr[i - NR][(j, k)]
                    };
                    sum += 0.5 * (d_joint[k][(i, j)] + d_joint[j][(i, k)] - third) * theta_dot[k];
                }
                h[(i, j)] = sum;
            }
        }
        let n = Cholesky::new(m)
            .ok_or(PlantError::SingularMassMatrix)?
            .inverse();
        let k_min = (0..NF)
            .map(|i| M::STIFFNESS[M::BASE + NR + i])
            .fold(f64::INFINITY, f64::min);
        let mu = 1.0 / k_min.sqrt();
        let k_tilde = SMatrix::<f64, NF, NF>::from_fn(|i, j| {
            if i == j {
                mu * mu * M::STIFFNESS[M::BASE + NR + i]
            } else {
                0.0
            }
        });
        Ok(SingularPerturbation {
            mu,
            k_tilde,
            m_rr: m.fixed_view::<NR, NR>(0, 0).into_owned(),
            h_rr: h.fixed_view::<NR, NR>(0, 0).into_owned(),
            h_fr: h.fixed_view::<NF, NR>(NR, 0).into_owned(),
            n_rr: n.fixed_view::<NR, NR>(0, 0).into_owned(),
            n_rf: n.fixed_view::<NR, NF>(0, NR).into_owned(),
            n_fr: n.fixed_view::<NF, NR>(NR, 0).into_owned(),
            n_ff: n.fixed_view::<NF, NF>(NR, NR).into_owned(),
        })
    }
}

impl<M: GeneratedModel<N>, const N: usize, const NV: usize, const NR: usize, const NF: usize>
    JointSpaceModel<M, N, NV, NR, NF>
{
    /// M* of a free-floating model at q = 0 and the pieces of ∂M*/∂ν that H̄rr, H̄fr need:
    /// ∂M*/∂θk in full and the rr block of ∂M*/∂q.
    fn eliminate_base(
        &self,
        ws: &JointSpaceWorkspace<N>,
        full: &SMatrix<f64, N, N>,
        d_joint: &mut [SMatrix<f64, NV, NV>; NR],
        d_modal_rr: &mut [SMatrix<f64, NR, NR>; NF],
    ) -> Result<SMatrix<f64, NV, NV>, PlantError> {
        const B: usize = FREE_BASE;
        let mbb: SMatrix<f64, B, B> = full.fixed_view::<B, B>(0, 0).into_owned();
        let mbv: SMatrix<f64, B, NV> = full.fixed_view::<B, NV>(0, B).into_owned();
        let mvv: SMatrix<f64, NV, NV> = full.fixed_view::<NV, NV>(B, B).into_owned();
        let x = Cholesky::new(mbb)
            .ok_or(PlantError::SingularMassMatrix)?
            .solve(&mbv);
        let m = symmetrised(mvv - mbv.transpose() * x);
        let xr: SMatrix<f64, B, NR> = x.fixed_view::<B, NR>(0, 0).into_owned();
        for (k, dk) in d_joint.iter_mut().enumerate() {
            let d = combine(&ws.dm0[B + k], &ws.dcm[B + k], self.payload);
            let dbb: SMatrix<f64, B, B> = d.fixed_view::<B, B>(0, 0).into_owned();
            let dbv: SMatrix<f64, B, NV> = d.fixed_view::<B, NV>(0, B).into_owned();
            let cross = dbv.transpose() * x;
            *dk =
                d.fixed_view::<NV, NV>(B, B) - cross - cross.transpose() + x.transpose() * dbb * x;
        }
        for (i, di) in d_modal_rr.iter_mut().enumerate() {
            let d = combine(&ws.dm0[B + NR + i], &ws.dcm[B + NR + i], self.payload);
            let dbb: SMatrix<f64, B, B> = d.fixed_view::<B, B>(0, 0).into_owned();
            let dbr: SMatrix<f64, B, NR> = d.fixed_view::<B, NR>(0, B).into_owned();
            let cross = dbr.transpose() * xr;
            *di = d.fixed_view::<NR, NR>(B, B) - cross - cross.transpose()
                + xr.transpose() * dbb * xr;
        }
        Ok(m)
    }
}

fn symmetrised<const K: usize>(m: SMatrix<f64, K, K>) -> SMatrix<f64, K, K> {
    (m + m.transpose()) * 0.5
}
