//! The physics, closed-loop, profile, guard, layout and fuzz tests of flexarm, one module per
//! family, in one test binary: the families share the runtime, the CLI library and every
//! registered model, which one binary compiles and links once. A family alone:
//! `cargo test --workspace -- plant::`.

mod actuators;
mod beam_frequencies;
mod capture_profile;
mod closed_loop;
mod deflection;
mod estimators;
mod examples;
mod from_model_design;
mod fuzz_model;
mod fuzz_scenarios;
mod generated_code;
mod guards;
mod improved_profile;
mod joint_space;
mod kinetic_energy;
mod layout;
mod mass_matrix;
mod modal_analysis;
mod payload_events;
mod payload_point;
mod plant;
mod real_arm_physics;
mod registry;
mod reproducibility;
mod riccati;
mod rigid_limit;
mod sensors;
mod sin_cos;
mod stiffness_scale;
