//! The `flexarm` command's tests, one module per command and the bad-input table, in one test
//! binary (each links the CLI library and every registered model once). One module alone:
//! `cargo test --workspace -- bad_input::`.

mod bad_input;
mod eval_cli;
mod modes_cli;
mod reproduce_cli;
mod simulate_cli;
mod sweep_cli;
