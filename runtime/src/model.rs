//! The interface every generated model crate provides, as a trait over its dimension.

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
    /// Sines and cosines of the joint angles, computed once per state.
    type Trig: Copy;

    /// Evaluates the sines and cosines at ζ.
    fn trig(zeta: &[f64; N]) -> Self::Trig;
    /// `M0`, `Cm` with `M = M0 + m·Cm` (MODEL.md §2).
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

/// Implements [`GeneratedModel`] for a unit struct over a generated crate.
///
/// `generated_model!(MyArm, my_arm_crate, "my_arm");`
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
    };
}

/// Registers generated crates: one [`generated_model!`](crate::generated_model) type per
/// entry, the crates re-exported, and `NAMES` in the given order. Written by
/// `cargo xtask regenerate` into the registry crate.
#[macro_export]
macro_rules! register_models {
    ($($ty:ident => $krate:ident, $name:literal;)*) => {
        $(
            pub use $krate;
            $crate::generated_model!($ty, $krate, $name);
        )*
        /// Names of the registered models, as accepted by `--model`.
        pub const NAMES: &[&str] = &[$($name),*];
    };
}
