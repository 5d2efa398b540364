//! The models checked in under `models/`, by name.

use crate::generated_model;

pub use flexarm_model_chain3;
pub use flexarm_model_chain4;
pub use flexarm_model_rigid2;
pub use flexarm_model_shen2023;

generated_model!(Shen2023, flexarm_model_shen2023, "shen2023");
generated_model!(Chain3, flexarm_model_chain3, "chain3");
generated_model!(Chain4, flexarm_model_chain4, "chain4");
generated_model!(Rigid2, flexarm_model_rigid2, "rigid2");

/// Names of the built-in models, as accepted by `--model`.
pub const NAMES: [&str; 4] = ["shen2023", "chain3", "chain4", "rigid2"];

/// Calls `$body` with `$m` bound to the model type named `$name` and `$n` its dimension;
/// evaluates to `None` for an unknown name.
#[macro_export]
macro_rules! with_model {
    ($name:expr, |$m:ident, $n:ident| $body:expr) => {
        match $name {
            "shen2023" => {
                type $m = $crate::models::Shen2023;
                const $n: usize = $crate::models::flexarm_model_shen2023::DOF;
                Some($body)
            }
            "chain3" => {
                type $m = $crate::models::Chain3;
                const $n: usize = $crate::models::flexarm_model_chain3::DOF;
                Some($body)
            }
            "chain4" => {
                type $m = $crate::models::Chain4;
                const $n: usize = $crate::models::flexarm_model_chain4::DOF;
                Some($body)
            }
            "rigid2" => {
                type $m = $crate::models::Rigid2;
                const $n: usize = $crate::models::flexarm_model_rigid2::DOF;
                Some($body)
            }
            _ => None,
        }
    };
}
