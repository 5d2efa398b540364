//! The full system as a plant: forward dynamics M ζ̈ = Q − Hζ̇ − Kζ − Dζ̇ (docs/model.md §2),
//! energy and, on a free-floating base, momenta. Parameters in [`Plant`], buffers in [`PlantWorkspace`];
//! no allocation per evaluation.

use crate::model::{GeneratedModel, Shape};
use crate::numerics::cholesky;
use nalgebra::{ArrayStorage, SMatrix, SVector};
use std::marker::PhantomData;

/// A square matrix of the model's dimension.
pub type Mat<const N: usize> = SMatrix<f64, N, N>;
/// A vector of the model's dimension.
pub type Vector<const N: usize> = SVector<f64, N>;

/// Joint disturbance ξ acting against the joint torques.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Disturbance {
    /// ξ = 0.
    None,
    /// The paper's ξᵢ = 0.3 θᵢ θ̇ᵢ sin t (docs/model.md §4).
    Paper,
}

impl Disturbance {
    /// ξ for joint `i` (1-based) at time `t`.
    pub fn value(self, t: f64, theta: f64, theta_dot: f64) -> f64 {
        match self {
            Disturbance::None => 0.0,
            Disturbance::Paper => 0.3 * theta * theta_dot * t.sin(),
        }
    }
}

/// Why the dynamics could not be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// Cholesky failed: M is not numerically positive definite.
    #[error("the mass matrix is not positive definite (singular or indefinite)")]
    SingularMassMatrix,
    /// A coordinate (index < N) or rate (index ≥ N) of the state is NaN or infinite.
    #[error("state entry {index} is not finite")]
    NonFiniteState {
        /// Index into (ζ, ζ̇).
        index: usize,
    },
}

/// Plant parameters: immutable within a run, except the payload mass at a payload event.
#[derive(Debug)]
pub struct Plant<M, const N: usize> {
    /// True payload mass (kg).
    pub payload: f64,
    /// Diagonal of the true K: the model's, each flexible link's modes times its stiffness scale.
    pub stiffness: [f64; N],
    /// Damping coefficients on the diagonal of D (zero on rigid coordinates).
    pub damping: [f64; N],
    /// Joint disturbance.
    pub disturbance: Disturbance,
    /// Positions in ζ of the joint angles θ1…θN (where the joint torques act).
    pub joints: Vec<usize>,
    _model: PhantomData<M>,
}

/// Per-evaluation buffers.
#[derive(Clone, Debug)]
pub struct PlantWorkspace<const N: usize> {
    /// M0, Cm.
    pub m0: [[f64; N]; N],
    /// Payload regressor of M.
    pub cm: [[f64; N]; N],
    /// H0.
    pub h0: [[f64; N]; N],
    /// Payload regressor of H.
    pub ch: [[f64; N]; N],
    /// H0·ζ̇.
    pub c0: [f64; N],
    /// CH·ζ̇.
    pub cc: [f64; N],
}

impl<const N: usize> Default for PlantWorkspace<N> {
    fn default() -> Self {
        PlantWorkspace {
            m0: [[0.0; N]; N],
            cm: [[0.0; N]; N],
            h0: [[0.0; N]; N],
            ch: [[0.0; N]; N],
            c0: [0.0; N],
            cc: [0.0; N],
        }
    }
}

impl<M, const N: usize> Clone for Plant<M, N> {
    fn clone(&self) -> Self {
        Plant {
            payload: self.payload,
            stiffness: self.stiffness,
            damping: self.damping,
            disturbance: self.disturbance,
            joints: self.joints.clone(),
            _model: PhantomData,
        }
    }
}

impl<M: GeneratedModel<N>, const N: usize> Plant<M, N> {
    /// A plant with payload mass `payload` and modal damping ratios `ratios`, one per modal
    /// coordinate in ζ order, on the model's stiffness.
    pub fn new(payload: f64, ratios: &[f64], disturbance: Disturbance) -> Self {
        Self::with_stiffness_scale(payload, ratios, &[], disturbance)
    }

    /// A plant whose k-th flexible link has its modal stiffness times `scale[k]` (empty: the
    /// model's K; else one per flexible link, or a panic), damped by dᵢ = 2 ratioᵢ √(kᵢ Mᵢᵢ(0))
    /// on that K. Exact for EI → s·EI on a uniform beam: the mode shapes and mass integrals
    /// stay, kᵢ = EI βᵢ⁴ l scales by s (docs/model.md §2.3).
    pub fn with_stiffness_scale(
        payload: f64,
        ratios: &[f64],
        scale: &[f64],
        disturbance: Disturbance,
    ) -> Self {
        let stiffness = scaled_stiffness::<M, N>(scale);
        let zero = [0.0; N];
        let m = mass_matrix::<M, N>(&zero, payload, &mut PlantWorkspace::default());
        let mut damping = [0.0; N];
        let modal: Vec<usize> = (0..N).filter(|&i| M::STIFFNESS[i] > 0.0).collect();
        for (&i, &r) in modal.iter().zip(ratios) {
            damping[i] = 2.0 * r * (stiffness[i] * m[(i, i)]).sqrt();
        }
        let joints = (M::BASE..M::BASE + M::JOINTS).collect();
        Plant {
            payload,
            stiffness,
            damping,
            disturbance,
            joints,
            _model: PhantomData,
        }
    }

    /// Number of joints (torque inputs).
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Generalized forces Q: τᵢ − ξᵢ on the joint angles, zero elsewhere (docs/model.md §2).
    pub fn generalized_forces(
        &self,
        t: f64,
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
        tau: &[f64],
    ) -> Vector<N> {
        let mut q = Vector::<N>::zeros();
        for (k, &i) in self.joints.iter().enumerate() {
            q[i] = tau[k] - self.disturbance.value(t, zeta[i], zeta_dot[i]);
        }
        q
    }

    /// ζ̈ from M ζ̈ = Q − Hζ̇ − Kζ − Dζ̇.
    pub fn accelerations(
        &self,
        ws: &mut PlantWorkspace<N>,
        t: f64,
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
        tau: &[f64],
    ) -> Result<Vector<N>, PlantError> {
        if let Some(index) = zeta.iter().chain(zeta_dot).position(|x| !x.is_finite()) {
            return Err(PlantError::NonFiniteState { index });
        }
        let trig = M::trig(zeta);
        M::mass_matrix(zeta, &trig, &mut ws.m0, &mut ws.cm);
        M::coriolis_forces(zeta, zeta_dot, &trig, &mut ws.c0, &mut ws.cc);
        let m = self.payload;
        let q = self.generalized_forces(t, zeta, zeta_dot, tau);
        let mut rhs = [0.0; N];
        for i in 0..N {
            rhs[i] = q[i]
                - (ws.c0[i] + m * ws.cc[i])
                - self.stiffness[i] * zeta[i]
                - self.damping[i] * zeta_dot[i];
        }
        factor_in_place(ws, m)?;
        cholesky::solve(&ws.m0, &mut rhs);
        Ok(Vector::<N>::from(rhs))
    }

    /// Kinetic energy ½ ζ̇ᵀ M ζ̇.
    pub fn kinetic_energy(
        &self,
        ws: &mut PlantWorkspace<N>,
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
    ) -> f64 {
        let m = mass_matrix::<M, N>(zeta, self.payload, ws);
        let v = Vector::<N>::from(*zeta_dot);
        0.5 * v.dot(&(m * v))
    }

    /// Total energy T + V.
    pub fn energy(&self, ws: &mut PlantWorkspace<N>, zeta: &[f64; N], zeta_dot: &[f64; N]) -> f64 {
        let kinetic = self.kinetic_energy(ws, zeta, zeta_dot);
        let potential: f64 = (0..N)
            .map(|i| 0.5 * self.stiffness[i] * zeta[i] * zeta[i])
            .sum();
        kinetic + potential
    }

    /// Momenta of a free-floating system: (px, py, l0) with l0 about the inertial origin
    /// (docs/model.md §2); rows 0 and 1 of Mζ̇ and (Mζ̇)₂ + x0·py − y0·px. None on a fixed
    /// base, whose momentum the mounting absorbs.
    pub fn momentum(
        &self,
        ws: &mut PlantWorkspace<N>,
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
    ) -> Option<[f64; 3]> {
        self.momentum_and_scale(ws, zeta, zeta_dot).map(|(p, _)| p)
    }

    /// The momenta with the size of their terms: (px, py, l0) as [`Plant::momentum`] and, per
    /// component, Σⱼ |Mᵢⱼ ζ̇ⱼ| (l0's with |x0|·Σ|M₁ⱼζ̇ⱼ| + |y0|·Σ|M₀ⱼζ̇ⱼ|): what cancels to
    /// give the momentum, the scale its drift is judged against. None on a fixed base.
    pub fn momentum_and_scale(
        &self,
        ws: &mut PlantWorkspace<N>,
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
    ) -> Option<([f64; 3], [f64; 3])> {
        if !M::FREE_FLOATING {
            return None;
        }
        let m = mass_matrix::<M, N>(zeta, self.payload, ws);
        let p = m * Vector::<N>::from(*zeta_dot);
        let terms = |i: usize| (0..N).map(|j| (m[(i, j)] * zeta_dot[j]).abs()).sum::<f64>();
        let (sx, sy) = (terms(0), terms(1));
        Some((
            [p[0], p[1], p[2] + zeta[0] * p[1] - zeta[1] * p[0]],
            [sx, sy, terms(2) + zeta[0].abs() * sy + zeta[1].abs() * sx],
        ))
    }
}

/// The model's K with the modes of the k-th flexible link times `scale[k]` (empty: unscaled).
fn scaled_stiffness<M: GeneratedModel<N>, const N: usize>(scale: &[f64]) -> [f64; N] {
    let mut k = M::STIFFNESS;
    if scale.is_empty() {
        return k;
    }
    assert_eq!(
        scale.len(),
        Shape::of::<M, N>().flexible_links(),
        "{}: one stiffness scale per flexible link",
        M::NAME
    );
    let mut mode = M::BASE + M::JOINTS;
    for (&modes, &s) in M::MODES_PER_LINK.iter().filter(|&&m| m > 0).zip(scale) {
        for ki in &mut k[mode..mode + modes] {
            *ki *= s;
        }
        mode += modes;
    }
    k
}

/// M = M0 + m·Cm from the M0, Cm in `ws`, into m0's buffer (lower triangle), factored there
/// (LDLᵀ, for `cholesky::solve`).
pub(crate) fn factor_in_place<const N: usize>(
    ws: &mut PlantWorkspace<N>,
    payload: f64,
) -> Result<(), PlantError> {
    for i in 0..N {
        for j in 0..=i {
            ws.m0[i][j] += payload * ws.cm[i][j];
        }
    }
    cholesky::factor(&mut ws.m0).map_err(|_| PlantError::SingularMassMatrix)
}

/// M = M0 + m·Cm as a matrix (both are symmetric, so row- and column-major agree).
pub fn mass_matrix<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    payload: f64,
    ws: &mut PlantWorkspace<N>,
) -> Mat<N> {
    let trig = M::trig(zeta);
    M::mass_matrix(zeta, &trig, &mut ws.m0, &mut ws.cm);
    combine(&ws.m0, &ws.cm, payload)
}

/// `a + m·b` for symmetric arrays, as a matrix.
pub fn combine<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N], m: f64) -> Mat<N> {
    let mut out = [[0.0; N]; N];
    for (o, (ra, rb)) in out.iter_mut().zip(a.iter().zip(b)) {
        for (x, (p, q)) in o.iter_mut().zip(ra.iter().zip(rb)) {
            *x = p + m * q;
        }
    }
    Mat::<N>::from_data(ArrayStorage(out))
}
