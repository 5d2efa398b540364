//! The interface every generated model crate provides: a typed trait over its dimension
//! ([`GeneratedModel`]), the object-safe [`AnyModel`] the CLI dispatches on by name, and the
//! macros that wire a generated crate to both with the crate's own dimensions.

pub mod evaluation;

use crate::sim::engine::{Outcome, Progress, RunConfig, SimError};
use evaluation::{EvalError, Evaluation};

/// A generated model: `N` coordinates, mass and Coriolis matrices split by payload mass.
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
}

/// The dimensions of a model, as the runtime needs them.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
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
    /// Free-floating base.
    pub free_floating: bool,
}

impl Shape {
    /// The shape of model `M`.
    pub fn of<M: GeneratedModel<N>, const N: usize>() -> Shape {
        Shape {
            dof: N,
            base: M::BASE,
            joints: M::JOINTS,
            modes: M::MODES,
            modes_per_link: M::MODES_PER_LINK,
            free_floating: M::FREE_FLOATING,
        }
    }

    /// Index of joint angle θ(i+1) in ζ.
    pub fn joint(&self, i: usize) -> usize {
        self.base + i
    }

    /// Index of modal coordinate `j` (in ζ order) in ζ.
    pub fn mode(&self, j: usize) -> usize {
        self.base + self.joints + j
    }
}

/// A registered model behind a pointer: what the CLI and other by-name users need, with the
/// dimensions fixed inside by [`generated_model!`](crate::generated_model).
pub trait AnyModel: Sync {
    /// Model name (the model file's stem).
    fn name(&self) -> &'static str;
    /// Coordinate names in ζ order.
    fn coordinates(&self) -> &'static [&'static str];
    /// The model's dimensions.
    fn shape(&self) -> Shape;
    /// M0, Cm, H0, CH, K at (ζ, ζ̇), and M, H at `payload` when given.
    fn evaluate(
        &self,
        zeta: &[f64],
        zeta_dot: &[f64],
        payload: Option<f64>,
    ) -> Result<Evaluation, EvalError>;
    /// Runs a configuration (open or closed loop) on the full plant.
    fn run(&self, config: &RunConfig, progress: Progress) -> Result<Outcome, SimError>;
}

/// Implements [`GeneratedModel`] and [`AnyModel`] for a unit struct over a generated crate;
/// every const-generic dimension the runtime uses is derived here from the crate's own
/// constants, so a user writes only
///
/// `flexarm::generated_model!(MyArm, flexarm_model_my_arm, "my_arm");`
#[macro_export]
macro_rules! generated_model {
    ($ty:ident, $krate:ident, $name:literal) => {
        #[doc = concat!("The generated model `", $name, "`.")]
        #[derive(Copy, Clone, Debug, Default)]
        pub struct $ty;

        impl $crate::model::GeneratedModel<{ $krate::DOF }> for $ty {
            const NAME: &'static str = $name;
            const COORDINATES: [&'static str; $krate::DOF] = $krate::COORDINATES;
            const STIFFNESS: [f64; $krate::DOF] = $krate::STIFFNESS;
            const FREE_FLOATING: bool = $krate::FREE_FLOATING;
            const BASE: usize = $krate::BASE_COORDINATES;
            const JOINTS: usize = $krate::JOINTS;
            const MODES: usize = $krate::MODES;
            const MODES_PER_LINK: &'static [usize] = &$krate::MODES_PER_LINK;
            type Trig = $krate::Trig;

            #[inline]
            fn trig(zeta: &[f64; $krate::DOF]) -> Self::Trig {
                $krate::Trig::new(zeta)
            }
            #[inline]
            fn mass_matrix(
                zeta: &[f64; $krate::DOF],
                trig: &Self::Trig,
                m0: &mut [[f64; $krate::DOF]; $krate::DOF],
                cm: &mut [[f64; $krate::DOF]; $krate::DOF],
            ) {
                $krate::mass_matrix(zeta, trig, m0, cm)
            }
            #[inline]
            fn coriolis_matrix(
                zeta: &[f64; $krate::DOF],
                zeta_dot: &[f64; $krate::DOF],
                trig: &Self::Trig,
                h0: &mut [[f64; $krate::DOF]; $krate::DOF],
                ch: &mut [[f64; $krate::DOF]; $krate::DOF],
            ) {
                $krate::coriolis_matrix(zeta, zeta_dot, trig, h0, ch)
            }
            #[inline]
            fn coriolis_forces(
                zeta: &[f64; $krate::DOF],
                zeta_dot: &[f64; $krate::DOF],
                trig: &Self::Trig,
                h0v: &mut [f64; $krate::DOF],
                chv: &mut [f64; $krate::DOF],
            ) {
                $krate::coriolis_forces(zeta, zeta_dot, trig, h0v, chv)
            }
            #[inline]
            fn mass_matrix_partials(
                zeta: &[f64; $krate::DOF],
                trig: &Self::Trig,
                dm0: &mut [[[f64; $krate::DOF]; $krate::DOF]; $krate::DOF],
                dcm: &mut [[[f64; $krate::DOF]; $krate::DOF]; $krate::DOF],
            ) {
                $krate::mass_matrix_partials(zeta, trig, dm0, dcm)
            }
        }

        impl $crate::model::Types for $ty {
            type Plant = $crate::dynamics::plant::Plant<$ty, { $krate::DOF }>;
            type JointSpace = $crate::dynamics::joint_space::JointSpaceModel<
                $ty,
                { $krate::DOF },
                { $krate::JOINTS + $krate::MODES },
                { $krate::JOINTS },
                { $krate::MODES },
            >;
            type Controller = $crate::control::composite::CompositeController<
                $ty,
                { $krate::DOF },
                { $krate::JOINTS + $krate::MODES },
                { $krate::JOINTS },
                { $krate::MODES },
                { 2 * $krate::MODES },
            >;
            type State = $crate::numerics::integrator::State<{ $krate::DOF }>;
        }

        impl $crate::model::AnyModel for $ty {
            fn name(&self) -> &'static str {
                $name
            }
            fn coordinates(&self) -> &'static [&'static str] {
                &$krate::COORDINATES
            }
            fn shape(&self) -> $crate::model::Shape {
                $crate::model::Shape::of::<$ty, { $krate::DOF }>()
            }
            fn evaluate(
                &self,
                zeta: &[f64],
                zeta_dot: &[f64],
                payload: Option<f64>,
            ) -> Result<$crate::model::evaluation::Evaluation, $crate::model::evaluation::EvalError>
            {
                $crate::model::evaluation::evaluate::<$ty, { $krate::DOF }>(zeta, zeta_dot, payload)
            }
            fn run(
                &self,
                config: &$crate::sim::engine::RunConfig,
                progress: $crate::sim::engine::Progress,
            ) -> Result<$crate::sim::engine::Outcome, $crate::sim::engine::SimError> {
                $crate::sim::closed_loop::run::<
                    $ty,
                    { $krate::DOF },
                    { $krate::JOINTS + $krate::MODES },
                    { $krate::JOINTS },
                    { $krate::MODES },
                    { 2 * $krate::MODES },
                >(config, progress)
            }
        }
    };
}

/// The runtime's types at a model's dimensions, so users name them without writing numbers:
/// `PlantOf<MyArm>`, `ControllerOf<MyArm>`.
pub trait Types {
    /// The full plant.
    type Plant;
    /// The joint-space (reduced) model.
    type JointSpace;
    /// The composite controller of the paper.
    type Controller;
    /// The state (ζ, ζ̇).
    type State;
}

/// The plant of model `M`.
pub type PlantOf<M> = <M as Types>::Plant;
/// The joint-space model of model `M`.
pub type JointSpaceOf<M> = <M as Types>::JointSpace;
/// The composite controller on model `M`.
pub type ControllerOf<M> = <M as Types>::Controller;
/// The state of model `M`.
pub type StateOf<M> = <M as Types>::State;

/// Registers generated crates: one [`generated_model!`](crate::generated_model) type per
/// entry, the crates re-exported, `NAMES` and `MODELS` in the given order, and [`find`]-style
/// lookup. Written by `cargo xtask regenerate` into the registry crate.
#[macro_export]
macro_rules! register_models {
    ($($ty:ident => $krate:ident, $name:literal;)*) => {
        $(
            pub use $krate;
            $crate::generated_model!($ty, $krate, $name);
        )*
        /// Names of the registered models, as accepted by `--model`.
        pub const NAMES: &[&str] = &[$($name),*];
        /// Every registered model, in name order.
        pub static MODELS: &[&dyn $crate::model::AnyModel] = &[$(&$ty),*];
    };
}
