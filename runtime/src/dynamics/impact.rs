//! What happens at the payload point when the payload changes (docs/model.md §8): the
//! perfectly inelastic capture of a point-mass target, the momentum a released payload carries
//! away, and the closed form of the energy a capture dissipates.

use super::plant::{factor_in_place, PlantError, PlantWorkspace};
use crate::model::GeneratedModel;
use crate::numerics::cholesky;
use nalgebra::{Matrix2, Vector2};

/// The payload point's position r_p and velocity J_p ζ̇ at a state.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct PayloadPoint {
    /// r_p (m).
    pub position: [f64; 2],
    /// J_p ζ̇ (m/s).
    pub velocity: [f64; 2],
}

/// r_p and J_p ζ̇ at (ζ, ζ̇); `jp` receives J_p.
pub fn payload_point<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    zeta_dot: &[f64; N],
    jp: &mut [[f64; N]; 2],
) -> PayloadPoint {
    let trig = M::trig(zeta);
    M::payload_jacobian(zeta, &trig, jp);
    let velocity = [0, 1].map(|a| (0..N).map(|j| jp[a][j] * zeta_dot[j]).sum());
    PayloadPoint {
        position: M::payload_position(zeta, &trig),
        velocity,
    }
}

/// Linear and angular momentum (px, py, l0 about the inertial origin) of a point mass `mass`
/// at `position` moving at `velocity`.
pub fn point_momentum(mass: f64, position: [f64; 2], velocity: [f64; 2]) -> [f64; 3] {
    let [px, py] = velocity.map(|v| mass * v);
    [px, py, position[0] * py - position[1] * px]
}

/// The velocities just after a target of `mass` moving at `velocity` sticks to the payload
/// point of an arm carrying `carried`: M(m⁺) ζ̇⁺ = M(m⁻) ζ̇⁻ + J_pᵀ m_t v_t, m⁺ = m⁻ + m_t,
/// solved as ζ̇⁺ = ζ̇⁻ + m_t M(m⁺)⁻¹ J_pᵀ (v_t − J_p ζ̇⁻) with one LDLᵀ factorization.
pub fn capture<M: GeneratedModel<N>, const N: usize>(
    ws: &mut PlantWorkspace<N>,
    zeta: &[f64; N],
    zeta_dot: &mut [f64; N],
    carried: f64,
    mass: f64,
    velocity: [f64; 2],
) -> Result<(), PlantError> {
    let mut jp = [[0.0; N]; 2];
    let point = payload_point::<M, N>(zeta, zeta_dot, &mut jp);
    let relative = [0, 1].map(|a| velocity[a] - point.velocity[a]);
    let mut dv = [0.0; N];
    for (j, d) in dv.iter_mut().enumerate() {
        *d = mass * (jp[0][j] * relative[0] + jp[1][j] * relative[1]);
    }
    factor_mass_matrix::<M, N>(ws, zeta, carried + mass)?;
    cholesky::solve(&ws.m0, &mut dv);
    for (v, d) in zeta_dot.iter_mut().zip(dv) {
        *v += d;
    }
    Ok(())
}

/// The kinetic energy a capture dissipates, in closed form (docs/model.md §8):
/// ½ uᵀ (I/m_t + J_p M(m⁻)⁻¹ J_pᵀ)⁻¹ u with u = v_t − J_p ζ̇⁻, the relative velocity of the
/// impact and the reduced mass of target and arm at the payload point.
pub fn capture_energy_loss<M: GeneratedModel<N>, const N: usize>(
    ws: &mut PlantWorkspace<N>,
    zeta: &[f64; N],
    zeta_dot: &[f64; N],
    carried: f64,
    mass: f64,
    velocity: [f64; 2],
) -> Result<f64, PlantError> {
    let mut jp = [[0.0; N]; 2];
    let point = payload_point::<M, N>(zeta, zeta_dot, &mut jp);
    let u = [0, 1].map(|a| velocity[a] - point.velocity[a]);
    factor_mass_matrix::<M, N>(ws, zeta, carried)?;
    // B = J_p M⁻¹ J_pᵀ (2 × 2), the arm's inverse inertia seen at the payload point.
    let mut b = Matrix2::zeros();
    for a in 0..2 {
        let mut x = jp[a];
        cholesky::solve(&ws.m0, &mut x);
        for c in 0..2 {
            b[(c, a)] = (0..N).map(|j| jp[c][j] * x[j]).sum();
        }
    }
    let reduced = Matrix2::identity() / mass + b.symmetric_part();
    let u = Vector2::from(u);
    let w = reduced
        .cholesky()
        .ok_or(PlantError::SingularMassMatrix)?
        .solve(&u);
    Ok(0.5 * u.dot(&w))
}

/// M(m) = M0 + m·Cm at ζ, factored (LDLᵀ) in `ws.m0`.
fn factor_mass_matrix<M: GeneratedModel<N>, const N: usize>(
    ws: &mut PlantWorkspace<N>,
    zeta: &[f64; N],
    payload: f64,
) -> Result<(), PlantError> {
    let trig = M::trig(zeta);
    M::mass_matrix(zeta, &trig, &mut ws.m0, &mut ws.cm);
    factor_in_place(ws, payload)
}
