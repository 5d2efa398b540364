//! Modal analysis of the joint-space model (docs/model.md §3.6): at a joint configuration θ
//! (q = 0) and payload m, the modes of the reduced model M*(ν; m) with the diagonal modal
//! stiffness K, in two boundary conditions at the joints:
//!
//! - **held** (joints clamped): K v = ω² M*_ff v;
//! - **free** (zero joint torque, the joints and the base free at zero momentum):
//!   K v = ω² S v, S = M*_ff − M*_fr M*_rr⁻¹ M*_rf.
//!
//! Both are symmetric-definite generalized eigenproblems, solved with faer as the standard
//! problem L⁻¹ K L⁻ᵀ u = ω² u, v = L⁻ᵀ u, for the Cholesky factor B = L Lᵀ of the mass. The
//! free problem's factor is the trailing block of the Cholesky factor of all of M* (ordered
//! joints first): S = L_ff L_ffᵀ without forming the difference S. Design-time code: small
//! (NF ≤ 8) and allocating, not for the control loop.

use super::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use super::plant::PlantError;
use crate::model::GeneratedModel;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatRef, Par, Side};
use nalgebra::SMatrix;
use serde::Serialize;

/// Why a modal analysis could not be done.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// The reduced mass matrix could not be formed, or M* (or its modal block) is not
    /// positive definite (`PlantError::SingularMassMatrix`), or θ is not finite.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// faer's symmetric eigensolver did not converge (not seen on finite input).
    #[error("the symmetric eigensolver did not converge")]
    NoConvergence,
    /// The model has no modal coordinates (rigid links only): there is no frequency.
    #[error("the model has no modal coordinates")]
    NoModes,
    /// No joint configuration was given.
    #[error("no joint configurations given")]
    EmptyPath,
    /// A joint configuration of the wrong length.
    #[error("{got} joint angles given, the model has {expected}")]
    Joints {
        /// The model's joints.
        expected: usize,
        /// Angles given.
        got: usize,
    },
}

/// The NF modes of one boundary condition at the joints, ascending in frequency.
///
/// Mode k, in ν = (θ, q), is φₖ = (joint_motion column k, shapes column k), scaled so that
/// φₖᵀ M* φₖ = 1 (unit modal mass) and φₖᵀ diag(0, K) φₖ = ωₖ²: with ν = φₖ ηₖ the mode's
/// kinetic energy is ½ η̇ₖ² and its strain energy ½ ωₖ² ηₖ², so the per-mode numbers below
/// compare across modes and models.
#[derive(Clone, Debug, PartialEq)]
pub struct Modes<const NR: usize, const NF: usize> {
    /// ωₖ (rad/s), ascending.
    pub frequencies: [f64; NF],
    /// Column k: vₖ, the modal-coordinate part of φₖ (the shape in q); the mass of the
    /// problem (M*_ff held, S free) is identity on them: VᵀBV = I, VᵀKV = diag(ω²). Each
    /// column's largest-magnitude entry is positive (a deterministic sign).
    pub shapes: SMatrix<f64, NF, NF>,
    /// Column k: the joint part θₖ of φₖ (rad per unit ηₖ). Zero for held modes (the joints
    /// are clamped); −M*_rr⁻¹ M*_rf vₖ for free modes (what the joints swing in the mode). For
    /// free modes it is also the torque's input gain, η̈ₖ + ωₖ² ηₖ = θₖᵀ τ, and θₖᵢ² is mode k's
    /// residue in joint i's collocated compliance θᵢ/τᵢ; Σₖ θₖθₖᵀ = N_rr − M*_rr⁻¹ with
    /// N = M*⁻¹ (the joints' high-frequency mobility is the rigid one plus every mode's).
    pub joint_motion: SMatrix<f64, NR, NF>,
    /// Column k: Γₖ = M*_rf vₖ (√(kg·m²)), the modal participation of
    /// the joints. For held modes it is what a joint controller meets: joint accelerations
    /// drive the mode, η̈ₖ + ωₖ² ηₖ = −Γₖᵀ θ̈, and the mode loads the joints with the torque
    /// Γₖ η̈ₖ; Γₖᵢ² is mode k's effective inertia at joint i (see [`Modes::effective_inertia`]).
    /// For free modes M*_rr θₖ + Γₖ = 0 (zero joint torque): Γₖ is the modes' inertial
    /// torque that the joints' own inertia balances.
    pub coupling: SMatrix<f64, NR, NF>,
}

impl<const NR: usize, const NF: usize> Modes<NR, NF> {
    /// Γₖᵢ² (kg·m²): mode k's effective (modal) inertia at joint i, the share of the joint's
    /// inertia that resonates at ωₖ. For held modes Σₖ ΓₖΓₖᵀ = M*_rf M*_ff⁻¹ M*_fr, so the
    /// effective inertias and the joints' high-frequency inertia
    /// M*_rr − M*_rf M*_ff⁻¹ M*_fr (the `S` of
    /// [`JointSpaceModel::joint_inverse_dynamics`]) add up to M*_rr: Γₖᵢ² / M*_rr,ii is how
    /// strongly joint i sees mode k (a mode with a tiny share is nearly uncontrollable and
    /// unobservable from that joint).
    pub fn effective_inertia(&self) -> SMatrix<f64, NR, NF> {
        self.coupling.component_mul(&self.coupling)
    }

    /// The highest frequency (rad/s); 0 without modes.
    pub fn highest(&self) -> f64 {
        self.frequencies.last().copied().unwrap_or(0.0)
    }
}

/// Held-joint and free modes at one configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalAnalysis<const NR: usize, const NF: usize> {
    /// Joints clamped: K v = ω² M*_ff v. Their frequencies are the transmission zeros of the
    /// collocated joint transfer τ → θ.
    pub held: Modes<NR, NF>,
    /// Joints free (zero torque): K v = ω² S v. Their frequencies are the open-loop poles of
    /// the torque-driven arm; ω_free,k ≥ ω_held,k (S ≤ M*_ff) and, where k + NR ≤ NF,
    /// ω_free,k ≤ ω_held,k+NR (S differs from M*_ff by rank NR).
    pub free: Modes<NR, NF>,
}

/// One mode as a report shows it (`flexarm modes`): its frequency and where it lives.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeReport {
    /// Mode number, counted from 1 in ascending frequency.
    pub mode: usize,
    /// ω (rad/s).
    pub frequency: f64,
    /// Each link's share of the mode's strain energy, Σ kᵢ vᵢ² over the link's modal
    /// coordinates / ω² (0 on a rigid link; the shares sum to 1).
    pub link_strain_energy: Vec<f64>,
    /// v, the mode's modal coordinates (unit modal mass, [`Modes::shapes`]'s column).
    pub shape: Vec<f64>,
    /// θ, the joints' motion in the mode (rad per unit modal amplitude; zero when held).
    pub joint_motion: Vec<f64>,
}

impl<const NR: usize, const NF: usize> Modes<NR, NF> {
    /// The modes as [`ModeReport`]s, with the modal stiffnesses `stiffness` and the link
    /// (0-based, of `links`) of each modal coordinate `mode_link`.
    pub fn report(
        &self,
        stiffness: &[f64; NF],
        mode_link: &[usize],
        links: usize,
    ) -> Vec<ModeReport> {
        (0..NF)
            .map(|k| {
                let omega_sq = self.frequencies[k] * self.frequencies[k];
                let mut share = vec![0.0; links];
                for (i, &link) in mode_link.iter().enumerate().take(NF) {
                    share[link] += stiffness[i] * self.shapes[(i, k)].powi(2) / omega_sq;
                }
                ModeReport {
                    mode: k + 1,
                    frequency: self.frequencies[k],
                    link_strain_energy: share,
                    shape: self.shapes.column(k).iter().copied().collect(),
                    joint_motion: self.joint_motion.column(k).iter().copied().collect(),
                }
            })
            .collect()
    }
}

/// What a controller's design rules need over a path: the lowest held-joint frequency (the
/// slow loop's bandwidth stays below it) and the highest frequency of the retained modes in
/// either boundary condition (the sample rate resolves it; by interlacing it is a free one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyRange {
    /// min over the configurations of ω_held,1 (rad/s).
    pub lowest_held: f64,
    /// Index of the configuration where it occurs (the first, on ties).
    pub lowest_held_at: usize,
    /// max over the configurations of the highest held or free frequency (rad/s).
    pub highest: f64,
    /// Index of the configuration where it occurs (the first, on ties).
    pub highest_at: usize,
}

/// Held-joint and free modes of the reduced mass `mass` (M*, NV = NR + NF, joints first) with
/// the modal stiffnesses `stiffness` (the diagonal of K_ff, N/m). Errors: M* (held: its modal
/// block) not positive definite → `PlantError::SingularMassMatrix`.
pub fn modes<const NV: usize, const NR: usize, const NF: usize>(
    mass: &SMatrix<f64, NV, NV>,
    stiffness: &[f64; NF],
) -> Result<ModalAnalysis<NR, NF>, ModalError> {
    Ok(ModalAnalysis {
        held: held_modes::<NV, NR, NF>(mass, stiffness)?,
        free: free_modes::<NV, NR, NF>(mass, stiffness)?,
    })
}

/// The held-joint modes alone (see [`modes`]): K v = ω² M*_ff v.
pub fn held_modes<const NV: usize, const NR: usize, const NF: usize>(
    mass: &SMatrix<f64, NV, NV>,
    stiffness: &[f64; NF],
) -> Result<Modes<NR, NF>, ModalError> {
    assert!(NV == NR + NF, "dimensions: NV = NR + NF");
    let mff = Mat::<f64>::from_fn(NF, NF, |i, j| mass[(NR + i, NR + j)]);
    let llt = mff.llt(Side::Lower).map_err(|_| not_definite())?;
    let (frequencies, shapes) = reduced_eigen(llt.L(), stiffness)?;
    let coupling = coupling::<NV, NR, NF>(mass, &shapes);
    Ok(Modes {
        frequencies,
        shapes,
        joint_motion: SMatrix::zeros(),
        coupling,
    })
}

/// The free (zero joint torque) modes alone (see [`modes`]): K v = ω² S v.
pub fn free_modes<const NV: usize, const NR: usize, const NF: usize>(
    mass: &SMatrix<f64, NV, NV>,
    stiffness: &[f64; NF],
) -> Result<Modes<NR, NF>, ModalError> {
    assert!(NV == NR + NF, "dimensions: NV = NR + NF");
    let m = Mat::<f64>::from_fn(NV, NV, |i, j| mass[(i, j)]);
    let llt = m.llt(Side::Lower).map_err(|_| not_definite())?;
    // M* = [L_rr 0; L_fr L_ff][L_rr 0; L_fr L_ff]ᵀ: S = L_ff L_ffᵀ, M*_rr⁻¹ M*_rf = L_rr⁻ᵀ L_frᵀ.
    let l = llt.L();
    let (frequencies, shapes) = reduced_eigen(l.submatrix(NR, NR, NF, NF), stiffness)?;
    let v = Mat::<f64>::from_fn(NF, NF, |i, j| shapes[(i, j)]);
    let mut theta = l.submatrix(NR, 0, NF, NR).transpose() * &v;
    solve_upper_triangular_in_place(
        l.submatrix(0, 0, NR, NR).transpose(),
        theta.as_mut(),
        Par::Seq,
    );
    let coupling = coupling::<NV, NR, NF>(mass, &shapes);
    Ok(Modes {
        frequencies,
        shapes,
        joint_motion: SMatrix::from_fn(|i, j| -theta[(i, j)]),
        coupling,
    })
}

fn not_definite() -> ModalError {
    ModalError::Plant(PlantError::SingularMassMatrix)
}

/// Γ = M*_rf V.
fn coupling<const NV: usize, const NR: usize, const NF: usize>(
    mass: &SMatrix<f64, NV, NV>,
    shapes: &SMatrix<f64, NF, NF>,
) -> SMatrix<f64, NR, NF> {
    mass.fixed_view::<NR, NF>(0, NR) * shapes
}

/// ω (ascending) and B-orthonormal V of K v = ω² B v for B = L Lᵀ, K = diag(stiffness): the
/// self-adjoint eigendecomposition of L⁻¹ K L⁻ᵀ = U Λ Uᵀ, V = L⁻ᵀ U.
fn reduced_eigen<const NF: usize>(
    l: MatRef<'_, f64>,
    stiffness: &[f64; NF],
) -> Result<([f64; NF], SMatrix<f64, NF, NF>), ModalError> {
    if NF == 0 {
        return Ok(([0.0; NF], SMatrix::zeros()));
    }
    // X = L⁻¹ K, then A = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ.
    let mut x = Mat::<f64>::from_fn(NF, NF, |i, j| if i == j { stiffness[i] } else { 0.0 });
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    let a = Mat::<f64>::from_fn(NF, NF, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ModalError::NoConvergence)?;
    let mut v = evd.U().to_owned();
    solve_upper_triangular_in_place(l.transpose(), v.as_mut(), Par::Seq);
    let s = evd.S().column_vector();
    // faer sorts the eigenvalues nondecreasing; ω = √λ (λ ≥ 0 up to rounding, K ≥ 0).
    let frequencies = std::array::from_fn(|k| s[k].max(0.0).sqrt());
    let mut shapes = SMatrix::<f64, NF, NF>::from_fn(|i, j| v[(i, j)]);
    for mut column in shapes.column_iter_mut() {
        let largest = column
            .iter()
            .fold(0.0f64, |m, &x| if x.abs() > m.abs() { x } else { m });
        if largest < 0.0 {
            column.neg_mut();
        }
    }
    Ok((frequencies, shapes))
}

impl<M: GeneratedModel<N>, const N: usize, const NV: usize, const NR: usize, const NF: usize>
    JointSpaceModel<M, N, NV, NR, NF>
{
    /// The modal stiffnesses (diagonal of K_ff, N/m).
    fn modal_stiffness() -> [f64; NF] {
        std::array::from_fn(|i| M::STIFFNESS[M::BASE + NR + i])
    }

    /// M*(θ, q = 0), θ checked finite.
    fn mass_at(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64; NR],
    ) -> Result<SMatrix<f64, NV, NV>, ModalError> {
        if let Some(i) = theta.iter().position(|t| !t.is_finite()) {
            return Err(PlantError::NonFiniteState { index: M::BASE + i }.into());
        }
        let mut nu = [0.0; NV];
        nu[..NR].copy_from_slice(theta);
        Ok(self.mass(ws, &nu)?)
    }

    /// Held-joint and free modes at joint angles θ (q = 0) and this model's payload.
    pub fn modal_analysis(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64; NR],
    ) -> Result<ModalAnalysis<NR, NF>, ModalError> {
        modes::<NV, NR, NF>(&self.mass_at(ws, theta)?, &Self::modal_stiffness())
    }

    /// Held-joint and free modes at θ (q = 0) as reports, held first.
    pub fn modal_report(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64],
    ) -> Result<(Vec<ModeReport>, Vec<ModeReport>), ModalError> {
        if NF == 0 {
            return Err(ModalError::NoModes);
        }
        let theta: &[f64; NR] = theta.try_into().map_err(|_| ModalError::Joints {
            expected: NR,
            got: theta.len(),
        })?;
        let modal = self.modal_analysis(ws, theta)?;
        let k = Self::modal_stiffness();
        let links = M::LINK_LENGTHS.len();
        Ok((
            modal.held.report(&k, M::MODE_LINK, links),
            modal.free.report(&k, M::MODE_LINK, links),
        ))
    }

    /// The held-joint modes alone at θ (q = 0): K_ff v = ω² M*_ff v.
    pub fn held_modes(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64; NR],
    ) -> Result<Modes<NR, NF>, ModalError> {
        held_modes::<NV, NR, NF>(&self.mass_at(ws, theta)?, &Self::modal_stiffness())
    }

    /// Frequencies (rad/s, ascending) of the modes with the joints held at θ and q = 0: the
    /// generalized eigenvalues of (K_ff, M*_ff), from [`JointSpaceModel::held_modes`]. The
    /// eigensolver's non-convergence (not seen on finite input) is reported as
    /// `SingularMassMatrix`.
    pub fn held_joint_frequencies(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        theta: &[f64; NR],
    ) -> Result<[f64; NF], PlantError> {
        match self.held_modes(ws, theta) {
            Ok(modes) => Ok(modes.frequencies),
            Err(ModalError::Plant(e)) => Err(e),
            Err(_) => Err(PlantError::SingularMassMatrix),
        }
    }

    /// The lowest held-joint frequency and the highest held or free frequency over the joint
    /// configurations `path` (q = 0; a desired path sampled at, say, 64 instants), with where
    /// they occur. Errors: no modes, no configuration, or the first failing configuration's.
    pub fn frequency_range_along(
        &self,
        ws: &mut JointSpaceWorkspace<N>,
        path: &[[f64; NR]],
    ) -> Result<FrequencyRange, ModalError> {
        if NF == 0 {
            return Err(ModalError::NoModes);
        }
        if path.is_empty() {
            return Err(ModalError::EmptyPath);
        }
        let mut range = FrequencyRange {
            lowest_held: f64::INFINITY,
            lowest_held_at: 0,
            highest: 0.0,
            highest_at: 0,
        };
        for (at, theta) in path.iter().enumerate() {
            let modal = self.modal_analysis(ws, theta)?;
            let lowest = modal.held.frequencies[0];
            let highest = modal.held.highest().max(modal.free.highest());
            if lowest < range.lowest_held {
                range.lowest_held = lowest;
                range.lowest_held_at = at;
            }
            if highest > range.highest {
                range.highest = highest;
                range.highest_at = at;
            }
        }
        Ok(range)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_joint_one_mode_in_closed_form() {
        // M* = [a b; b c], K = k: held ω² = k/c, free ω² = k/(c − b²/a), free joint motion
        // θ = −(b/a) v with v = (c − b²/a)^(−1/2), coupling Γ = b v.
        let (a, b, c, k) = (3.0, 1.2, 2.0, 50.0);
        let m = SMatrix::<f64, 2, 2>::new(a, b, b, c);
        let modal = modes::<2, 1, 1>(&m, &[k]).expect("definite");
        let s = c - b * b / a;
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-14 * y.abs();
        assert!(close(modal.held.frequencies[0], (k / c).sqrt()));
        assert!(close(modal.held.shapes[(0, 0)], 1.0 / c.sqrt()));
        assert!(close(modal.held.coupling[(0, 0)], b / c.sqrt()));
        assert!(close(modal.held.effective_inertia()[(0, 0)], b * b / c));
        assert_eq!(modal.held.joint_motion[(0, 0)], 0.0);
        assert!(close(modal.free.frequencies[0], (k / s).sqrt()));
        assert!(close(modal.free.shapes[(0, 0)], 1.0 / s.sqrt()));
        assert!(close(modal.free.joint_motion[(0, 0)], -b / a / s.sqrt()));
        assert!(close(modal.free.coupling[(0, 0)], b / s.sqrt()));
    }

    #[test]
    fn no_modes_is_empty_not_an_error() {
        let modal = modes::<2, 2, 0>(&SMatrix::identity(), &[]).expect("nothing to solve");
        assert_eq!(modal.held.highest(), 0.0);
        assert_eq!(modal.free.frequencies, [0.0; 0]);
    }
}
