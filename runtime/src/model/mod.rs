//! The interface every generated model crate provides, as a typed trait over its dimension
//! ([`GeneratedModel`]), and the model's [`Shape`]; the bottom of the runtime's layers.

pub mod deflection;
pub mod evaluation;
pub mod mode_convergence;

/// A generated model: `N` coordinates, mass and Coriolis matrices split by payload mass, the
/// payload point with its Jacobian (Cm = J_pᵀ J_p, docs/model.md §2), and the mode shapes that
/// turn modal coordinates into link deflection.
///
/// Implemented for each checked-in model by [`generated_model!`](crate::generated_model);
/// a user's own generated crate gets the same with one macro line.
pub trait GeneratedModel<const N: usize> {
    /// Model name (the model file's stem).
    const NAME: &'static str;
    /// Coordinate names in ζ order.
    const COORDINATES: [&'static str; N];
    /// Diagonal of the stiffness matrix K.
    const STIFFNESS: [f64; N];
    /// True when ζ starts with the free-floating base's x0, y0, θ0.
    const FREE_FLOATING: bool;
    /// Base coordinates at the start of ζ (3 free-floating, 0 fixed).
    const BASE: usize;
    /// Joint angles, after the base coordinates.
    const JOINTS: usize;
    /// Modal coordinates, after the joint angles.
    const MODES: usize;
    /// Modal coordinates of each link, in link order.
    const MODES_PER_LINK: &'static [usize];
    /// Link lengths l (m), in link order.
    const LINK_LENGTHS: &'static [f64];
    /// Link (0-based) of each modal coordinate, in ζ order (`MODES` entries).
    const MODE_LINK: &'static [usize];
    /// Largest payload mass the model file allows (kg); infinite when it sets none.
    const MAX_PAYLOAD: f64;
    /// Its frequencies at θ = 0 against a reference with more modes (docs/model.md §1.8).
    const MODE_CONVERGENCE: mode_convergence::ModeConvergence;
    /// Sines and cosines of the joint angles, computed once per state.
    type Trig: Copy;

    /// Evaluates the sines and cosines at ζ.
    fn trig(zeta: &[f64; N]) -> Self::Trig;
    /// `M0`, `Cm` with `M = M0 + m·Cm` (docs/model.md §2).
    fn mass_matrix(
        zeta: &[f64; N],
        trig: &Self::Trig,
        m0: &mut [[f64; N]; N],
        cm: &mut [[f64; N]; N],
    );
    /// `H0`, `CH` with `H = H0 + m·CH`, the Christoffel Coriolis matrices.
    fn coriolis_matrix(
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
        trig: &Self::Trig,
        h0: &mut [[f64; N]; N],
        ch: &mut [[f64; N]; N],
    );
    /// `H0·ζ̇`, `CH·ζ̇`: the Coriolis and centrifugal forces without forming H.
    fn coriolis_forces(
        zeta: &[f64; N],
        zeta_dot: &[f64; N],
        trig: &Self::Trig,
        h0v: &mut [f64; N],
        chv: &mut [f64; N],
    );
    /// `∂M0/∂ζk`, `∂Cm/∂ζk` indexed `[k][i][j]`.
    fn mass_matrix_partials(
        zeta: &[f64; N],
        trig: &Self::Trig,
        dm0: &mut [[[f64; N]; N]; N],
        dcm: &mut [[[f64; N]; N]; N],
    );
    /// Payload point r_p(ζ) (m).
    fn payload_position(zeta: &[f64; N], trig: &Self::Trig) -> [f64; 2];
    /// J_p = ∂r_p/∂ζ, `jp[axis][coordinate]`.
    fn payload_jacobian(zeta: &[f64; N], trig: &Self::Trig, jp: &mut [[f64; N]; 2]);
    /// φ of modal coordinate `mode` (0-based among the modes, ζ order) at `x` (m) from the
    /// root of its link `MODE_LINK[mode]`, 0 ≤ x ≤ l, normalised to ∫₀ˡ φ² dx = l
    /// (docs/model.md §1.4); 0.0 for `mode ≥ MODES`. The link deflects by u(x) = Σ φ(x) q.
    fn mode_shape(mode: usize, x: f64) -> f64;
}

/// The dimensions of a model, as the runtime needs them.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Shape {
    /// Coordinates N.
    pub dof: usize,
    /// Base coordinates at the start of ζ (3 free-floating, 0 fixed).
    pub base: usize,
    /// Joint angles (torque inputs).
    pub joints: usize,
    /// Modal coordinates.
    pub modes: usize,
    /// Modal coordinates per link.
    pub modes_per_link: &'static [usize],
    /// Link lengths (m).
    pub link_lengths: &'static [f64],
    /// Free-floating base.
    pub free_floating: bool,
    /// Largest payload mass the model file allows (kg); infinite when it sets none.
    pub max_payload: f64,
}

impl Shape {
    /// Links with modes, the ones `plant.stiffness_scale` scales.
    pub fn flexible_links(&self) -> usize {
        self.modes_per_link.iter().filter(|&&m| m > 0).count()
    }

    /// The shape of model `M`.
    pub fn of<M: GeneratedModel<N>, const N: usize>() -> Shape {
        Shape {
            dof: N,
            base: M::BASE,
            joints: M::JOINTS,
            modes: M::MODES,
            modes_per_link: M::MODES_PER_LINK,
            link_lengths: M::LINK_LENGTHS,
            free_floating: M::FREE_FLOATING,
            max_payload: M::MAX_PAYLOAD,
        }
    }
}
