//! Generated models as the rest of the runtime uses them: [`AnyModel`], a model behind a
//! pointer that the CLI and the registry select by name, [`Types`] (`PlantOf<M>`,
//! `ControllerOf<M>`) and the macros that wire a generated crate to both, every const-generic
//! dimension derived in one place from the crate's own shape. The top of the runtime's layers.

use crate::control::design::Designer;
use crate::dynamics::batch::BatchDynamics;
use crate::dynamics::modal_analysis::{ModalError, ModeReport};
use crate::model::evaluation::{EvalError, Evaluation};
use crate::model::mode_convergence::ModeConvergence;
use crate::model::Shape;
use crate::sim::engine::{Outcome, Progress, RunConfig, SimError};

/// Held-joint and free mode reports, in that order.
pub type ModeReports = (Vec<ModeReport>, Vec<ModeReport>);

/// A registered model behind a pointer: what the CLI and other by-name users need, with the
/// dimensions fixed inside by [`generated_model!`](crate::generated_model).
pub trait AnyModel: Designer + BatchDynamics + Sync {
    /// Model name (the model file's stem).
    fn name(&self) -> &'static str;
    /// Coordinate names in ζ order.
    fn coordinates(&self) -> &'static [&'static str];
    /// The model's dimensions.
    fn shape(&self) -> Shape;
    /// The diagonal of K in ζ order (zero on rigid coordinates).
    fn stiffness(&self) -> &'static [f64];
    /// Modal coordinate `mode`'s shape φ at `x` m from its link's root (the exact
    /// eigenfunction; its link is [`Shape::modes_per_link`]'s).
    fn mode_shape(&self, mode: usize, x: f64) -> f64;
    /// M0, Cm, H0, CH, K, the payload point r_p and its Jacobian J_p at (ζ, ζ̇), and M, H at
    /// `payload` when given.
    fn evaluate(
        &self,
        zeta: &[f64],
        zeta_dot: &[f64],
        payload: Option<f64>,
    ) -> Result<Evaluation, EvalError>;
    /// Held-joint and free modes (held first) at joint angles `theta`, q = 0 and payload
    /// mass `payload` (docs/model.md §3.6).
    fn modes(&self, theta: &[f64], payload: f64) -> Result<ModeReports, ModalError>;
    /// Its frequencies at θ = 0 against a reference with more modes (docs/model.md §1.8).
    fn mode_convergence(&self) -> ModeConvergence;
    /// Runs a configuration (open or closed loop) on the full plant.
    fn run(&self, config: &RunConfig, progress: Progress) -> Result<Outcome, SimError>;
}

/// Implements [`GeneratedModel`](crate::model::GeneratedModel) and [`AnyModel`] for a unit struct over a generated crate;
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
            const LINK_LENGTHS: &'static [f64] = &$krate::LINK_LENGTHS;
            const MODE_LINK: &'static [usize] = &$krate::MODE_LINK;
            const MAX_PAYLOAD: f64 = $krate::MAX_PAYLOAD;
            const MODE_CONVERGENCE: $crate::model::mode_convergence::ModeConvergence =
                $crate::model::mode_convergence::ModeConvergence {
                    reference_modes_per_link: $krate::REFERENCE_MODES_PER_LINK,
                    tolerance: $krate::CONVERGENCE_TOLERANCE,
                    held: &$krate::HELD_FREQUENCIES,
                    held_reference: &$krate::HELD_FREQUENCIES_REFERENCE,
                    free: &$krate::FREE_FREQUENCIES,
                    free_reference: &$krate::FREE_FREQUENCIES_REFERENCE,
                };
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
            #[inline]
            fn payload_position(zeta: &[f64; $krate::DOF], trig: &Self::Trig) -> [f64; 2] {
                $krate::payload_position(zeta, trig)
            }
            #[inline]
            fn payload_jacobian(
                zeta: &[f64; $krate::DOF],
                trig: &Self::Trig,
                jp: &mut [[f64; $krate::DOF]; 2],
            ) {
                $krate::payload_jacobian(zeta, trig, jp)
            }
            #[inline]
            fn mode_shape(mode: usize, x: f64) -> f64 {
                $krate::mode_shape(mode, x)
            }
        }

        impl $crate::catalog::Types for $ty {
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

        impl $crate::control::design::Designer for $ty {
            fn design(
                &self,
                request: &$crate::control::design::DesignRequest,
            ) -> Result<$crate::control::design::Design, $crate::control::design::DesignError> {
                $crate::control::design::design::<
                    $ty,
                    { $krate::DOF },
                    { $krate::JOINTS + $krate::MODES },
                    { $krate::JOINTS },
                    { $krate::MODES },
                    { 2 * $krate::MODES },
                >(request)
            }
        }

        impl $crate::dynamics::batch::BatchDynamics for $ty {
            fn mass_matrix(&self, zeta: &[f64], out: $crate::dynamics::batch::Parts<'_>) {
                $crate::dynamics::batch::mass_matrix::<$ty, { $krate::DOF }>(zeta, out)
            }
            fn coriolis_matrix(
                &self,
                zeta: &[f64],
                zeta_dot: &[f64],
                out: $crate::dynamics::batch::Parts<'_>,
            ) {
                $crate::dynamics::batch::coriolis_matrix::<$ty, { $krate::DOF }>(
                    zeta, zeta_dot, out,
                )
            }
            fn coriolis_forces(
                &self,
                zeta: &[f64],
                zeta_dot: &[f64],
                out: $crate::dynamics::batch::Parts<'_>,
            ) {
                $crate::dynamics::batch::coriolis_forces::<$ty, { $krate::DOF }>(
                    zeta, zeta_dot, out,
                )
            }
            fn mass_matrix_partials(&self, zeta: &[f64], out: $crate::dynamics::batch::Parts<'_>) {
                $crate::dynamics::batch::mass_matrix_partials::<$ty, { $krate::DOF }>(zeta, out)
            }
            fn payload_position(&self, zeta: &[f64], out: &mut [f64]) {
                $crate::dynamics::batch::payload_position::<$ty, { $krate::DOF }>(zeta, out)
            }
            fn payload_jacobian(&self, zeta: &[f64], out: &mut [f64]) {
                $crate::dynamics::batch::payload_jacobian::<$ty, { $krate::DOF }>(zeta, out)
            }
            fn forward_dynamics(
                &self,
                zeta: &[f64],
                zeta_dot: &[f64],
                tau: &[f64],
                payload: f64,
                out: &mut [f64],
            ) -> Result<(), $crate::dynamics::batch::BatchError> {
                $crate::dynamics::batch::forward_dynamics::<$ty, { $krate::DOF }>(
                    zeta, zeta_dot, tau, payload, out,
                )
            }
            fn joint_space(
                &self,
                zeta: &[f64],
                zeta_dot: &[f64],
                payload: f64,
            ) -> Result<
                $crate::dynamics::batch::JointSpaceValues,
                $crate::dynamics::plant::PlantError,
            > {
                let z: &[f64; $krate::DOF] = zeta.try_into().expect("ζ has N values");
                let zd: &[f64; $krate::DOF] = zeta_dot.try_into().expect("ζ̇ has N values");
                $crate::dynamics::batch::joint_space::<
                    $ty,
                    { $krate::DOF },
                    { $krate::JOINTS + $krate::MODES },
                    { $krate::JOINTS },
                    { $krate::MODES },
                    { 2 * $krate::MODES },
                >(z, zd, payload)
            }
        }

        impl $crate::catalog::AnyModel for $ty {
            fn name(&self) -> &'static str {
                $name
            }
            fn coordinates(&self) -> &'static [&'static str] {
                &$krate::COORDINATES
            }
            fn shape(&self) -> $crate::model::Shape {
                $crate::model::Shape::of::<$ty, { $krate::DOF }>()
            }
            fn stiffness(&self) -> &'static [f64] {
                &$krate::STIFFNESS
            }
            fn mode_shape(&self, mode: usize, x: f64) -> f64 {
                $krate::mode_shape(mode, x)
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
            fn modes(
                &self,
                theta: &[f64],
                payload: f64,
            ) -> Result<$crate::catalog::ModeReports, $crate::dynamics::modal_analysis::ModalError>
            {
                let model = $crate::dynamics::joint_space::JointSpaceModel::<
                    $ty,
                    { $krate::DOF },
                    { $krate::JOINTS + $krate::MODES },
                    { $krate::JOINTS },
                    { $krate::MODES },
                >::new(payload);
                let mut ws = $crate::dynamics::joint_space::JointSpaceWorkspace::default();
                model.modal_report(&mut ws, theta)
            }
            fn mode_convergence(&self) -> $crate::model::mode_convergence::ModeConvergence {
                <$ty as $crate::model::GeneratedModel<{ $krate::DOF }>>::MODE_CONVERGENCE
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
        pub static MODELS: &[&dyn $crate::catalog::AnyModel] = &[$(&$ty),*];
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
