//! The checked-in generated files are fresh (rust-analyzer's `generate(check)` pattern):
//! every model crate and the registry crate are generated in memory, by the same code as
//! `cargo xtask regenerate`, and compared with the files on disk.

#[test]
fn generated_files_are_fresh() {
    let root = xtask::workspace_root();
    let generation = xtask::workspace(&root).unwrap_or_else(|e| panic!("error: {e}"));
    let stale = generation.stale();
    assert!(
        stale.is_empty(),
        "the generated files differ from what the model files give:\n{}\nrun `cargo xtask regenerate` to update them",
        stale.lines().join("\n")
    );
}
