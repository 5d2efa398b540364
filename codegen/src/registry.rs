//! The registry crate (`runtime/registry`): every model file under `models/` by name, so a
//! new model is wired by `cargo xtask regenerate` alone. This module names each model's
//! crate and type, refuses names that cannot be registered, and writes the crate's two
//! generated files; its `src/lib.rs` is written by hand.

use crate::model::{name_error, ModelError};
use std::fmt::Write as _;

/// Where the registry crate lives, relative to the workspace root.
pub const REGISTRY_DIR: &str = "runtime/registry";

/// Model names the registry refuses, and why.
const RESERVED: &[(&str, &str)] = &[(
    "registry",
    "reserved for the registry crate (flexarm-registry in runtime/registry)",
)];

/// Names of the standard prelude (Rust 2021): a model type of one of these names, glob
/// re-exported by the registry's `lib.rs`, would shadow it there and in every `use
/// flexarm_registry::*`.
const PRELUDE: &[&str] = &[
    "AsMut",
    "AsRef",
    "Box",
    "Clone",
    "Copy",
    "Default",
    "DoubleEndedIterator",
    "Drop",
    "Eq",
    "Err",
    "ExactSizeIterator",
    "Extend",
    "Fn",
    "FnMut",
    "FnOnce",
    "From",
    "FromIterator",
    "Into",
    "IntoIterator",
    "Iterator",
    "None",
    "Ok",
    "Option",
    "Ord",
    "PartialEq",
    "PartialOrd",
    "Result",
    "Send",
    "Sized",
    "Some",
    "String",
    "Sync",
    "ToOwned",
    "ToString",
    "TryFrom",
    "TryInto",
    "Unpin",
    "Vec",
];

/// The names of one registered model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    /// The model name: the model file's stem (`my_arm`).
    pub name: String,
    /// The unit struct implementing `GeneratedModel`: the name in UpperCamelCase (`MyArm`).
    pub type_name: String,
    /// The generated crate's package: `flexarm-model-my_arm`.
    pub package: String,
    /// The generated crate as a Rust path: `flexarm_model_my_arm`.
    pub crate_ident: String,
}

impl Entry {
    /// The names of the model `name` (a valid model name, see [`entries`]).
    pub fn new(name: &str) -> Entry {
        Entry {
            name: name.to_string(),
            type_name: type_name(name),
            package: format!("flexarm-model-{name}"),
            crate_ident: format!("flexarm_model_{}", name.replace('-', "_")),
        }
    }
}

/// `name` in UpperCamelCase: each `_`-separated part capitalised, the `_` dropped
/// (`my_arm` → `MyArm`, `shen2023` → `Shen2023`).
pub fn type_name(name: &str) -> String {
    name.split(['_', '-'])
        .flat_map(|part| {
            let mut chars = part.chars();
            chars
                .next()
                .map(|c| c.to_ascii_uppercase())
                .into_iter()
                .chain(chars)
        })
        .collect()
}

/// The registry's entries for `models`, `(file as shown, model name)` pairs, sorted by name;
/// or the first model that cannot be registered: a name that makes no crate name, a reserved
/// one, or one whose type name is a keyword, a prelude name, a name `taken` by the
/// registry's `lib.rs`, or another model's.
pub fn entries(models: &[(String, String)], taken: &[String]) -> Result<Vec<Entry>, ModelError> {
    let mut models: Vec<&(String, String)> = models.iter().collect();
    models.sort_by(|a, b| a.1.cmp(&b.1));
    let mut out: Vec<(Entry, &str)> = Vec::with_capacity(models.len());
    for (file, name) in models {
        let refuse = |message: String| ModelError {
            file: file.clone(),
            line: None,
            field: "<file name>".into(),
            message,
        };
        if let Some(why) = name_error(name) {
            return Err(refuse(why));
        }
        if let Some((_, why)) = RESERVED.iter().find(|(r, _)| r == name) {
            return Err(refuse(format!(
                "model name {name:?} is {why}; rename the file"
            )));
        }
        let entry = Entry::new(name);
        let ty = entry.type_name.as_str();
        let clash = if ty == "Self" {
            Some("a Rust keyword".to_string())
        } else if PRELUDE.contains(&ty) {
            Some("a name of Rust's prelude, which it would shadow in the registry".to_string())
        } else if taken.iter().any(|t| t == ty) {
            Some(format!("already used by {REGISTRY_DIR}/src/lib.rs"))
        } else {
            out.iter()
                .find(|(e, _)| e.type_name == ty)
                .map(|(_, other)| format!("also the type name of {other}"))
        };
        if let Some(why) = clash {
            return Err(refuse(format!(
                "model name {name:?} gives the registry type name {ty}, {why}; rename the file"
            )));
        }
        out.push((entry, file));
    }
    Ok(out.into_iter().map(|(e, _)| e).collect())
}

/// The names a registry `lib.rs` defines or imports at its root (what a model type name must
/// not be), or why the file does not parse.
pub fn names_in_lib_rs(text: &str) -> Result<Vec<String>, String> {
    /// Names a use tree imports; `parent` is the module a `self` in it stands for.
    fn use_names(tree: &syn::UseTree, parent: Option<&syn::Ident>, out: &mut Vec<String>) {
        match tree {
            syn::UseTree::Path(p) => use_names(&p.tree, Some(&p.ident), out),
            syn::UseTree::Name(n) if n.ident == "self" => {
                out.extend(parent.map(|p| p.to_string()));
            }
            syn::UseTree::Name(n) => out.push(n.ident.to_string()),
            syn::UseTree::Rename(r) => out.push(r.rename.to_string()),
            syn::UseTree::Glob(_) => {}
            syn::UseTree::Group(g) => g.items.iter().for_each(|t| use_names(t, parent, out)),
        }
    }
    let file = syn::parse_file(text).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for item in &file.items {
        let ident = match item {
            syn::Item::Const(i) => &i.ident,
            syn::Item::Enum(i) => &i.ident,
            syn::Item::ExternCrate(i) => i.rename.as_ref().map_or(&i.ident, |r| &r.1),
            syn::Item::Fn(i) => &i.sig.ident,
            syn::Item::Mod(i) => &i.ident,
            syn::Item::Static(i) => &i.ident,
            syn::Item::Struct(i) => &i.ident,
            syn::Item::Trait(i) => &i.ident,
            syn::Item::TraitAlias(i) => &i.ident,
            syn::Item::Type(i) => &i.ident,
            syn::Item::Union(i) => &i.ident,
            syn::Item::Use(u) => {
                use_names(&u.tree, None, &mut out);
                continue;
            }
            _ => continue,
        };
        out.push(ident.to_string());
    }
    Ok(out)
}

/// The registry crate's generated files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegistryFiles {
    /// Contents of `Cargo.toml`.
    pub cargo_toml: String,
    /// Contents of `src/generated.rs`.
    pub generated_rs: String,
}

/// Writes the registry's `Cargo.toml` and `src/generated.rs` for `entries`, in their order.
pub fn generate_registry(entries: &[Entry]) -> RegistryFiles {
    const HEADER: &str =
        "Generated by `cargo xtask regenerate` from models/*.toml. Do not edit by hand.";
    let mut cargo_toml = format!(
        "# {HEADER}\n\
[package]\n\
name = \"flexarm-registry\"\n\
description = \"Every model checked in under models/, by name (generated)\"\n\
version.workspace = true\n\
edition.workspace = true\n\
license.workspace = true\n\
rust-version.workspace = true\n\
publish = false\n\
\n\
# No tests of its own (tests/ checks every registered model): no test harness or doctest build.\n\
[lib]\n\
test = false\n\
doctest = false\n\
\n\
[dependencies]\n\
flexarm = {{ path = \"..\" }}\n"
    );
    let mut register = String::new();
    let mut each = String::new();
    for e in entries {
        let _ = writeln!(
            cargo_toml,
            "{} = {{ path = \"../../models/{}\" }}",
            e.package, e.name
        );
        let _ = writeln!(
            register,
            "    {} => {}, \"{}\";",
            e.type_name, e.crate_ident, e.name
        );
        let _ = writeln!(
            each,
            "        $mac!($crate::{}, \"{}\");",
            e.type_name, e.name
        );
    }
    let generated_rs = format!(
        "//! {HEADER}\n\
\n\
flexarm::register_models! {{\n\
{register}}}\n\
\n\
/// Calls `$mac!(Type, \"name\")` once for every registered model, in name order.\n\
#[macro_export]\n\
macro_rules! for_each_model {{\n\
\x20   ($mac:ident) => {{\n\
{each}\x20   }};\n\
}}\n"
    );
    RegistryFiles {
        cargo_toml,
        generated_rs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn models(names: &[&str]) -> Vec<(String, String)> {
        names
            .iter()
            .map(|n| (format!("models/{n}.toml"), n.to_string()))
            .collect()
    }

    fn refused(names: &[&str], taken: &[&str]) -> String {
        let taken: Vec<String> = taken.iter().map(|s| s.to_string()).collect();
        entries(&models(names), &taken)
            .expect_err("refused")
            .to_string()
    }

    #[test]
    fn names() {
        assert_eq!(type_name("my_arm"), "MyArm");
        assert_eq!(type_name("shen2023"), "Shen2023");
        assert_eq!(type_name("a_1b__c_"), "A1bC");
        let e = Entry::new("my_arm");
        assert_eq!(e.package, "flexarm-model-my_arm");
        assert_eq!(e.crate_ident, "flexarm_model_my_arm");
    }

    #[test]
    fn entries_are_sorted_by_name() {
        let e = entries(&models(&["shen2023", "chain3", "a_b", "a"]), &[]).expect("valid");
        let names: Vec<&str> = e.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(names, ["a", "a_b", "chain3", "shen2023"]);
    }

    #[test]
    fn refusals_name_the_file() {
        assert_eq!(
            refused(&["chain3", "my_arm", "myarm", "my__arm"], &[]),
            "models/my_arm.toml: <file name>: model name \"my_arm\" gives the registry type name \
             MyArm, also the type name of models/my__arm.toml; rename the file"
        );
        assert!(refused(&["My-Arm"], &[])
            .starts_with("models/My-Arm.toml: <file name>: model name \"My-Arm\" must be"));
        assert!(refused(&["registry"], &[]).contains("\"registry\" is reserved"));
        assert!(refused(&["self"], &[]).contains("type name Self, a Rust keyword"));
        assert!(refused(&["option"], &[]).contains("Option, a name of Rust's prelude"));
        assert!(refused(&["scenario"], &["find", "Scenario"])
            .contains("Scenario, already used by runtime/registry/src/lib.rs"));
    }

    #[test]
    fn lib_rs_names() {
        let names = names_in_lib_rs(
            "mod generated;\npub use generated::*;\nuse a::{b::C, D as E, self};\n\
             pub fn find() {}\nstruct S;\nmacro_rules! m { () => {} }\n",
        )
        .expect("parses");
        assert_eq!(names, ["generated", "C", "E", "a", "find", "S"]);
        assert!(names_in_lib_rs("fn (").is_err());
    }

    #[test]
    fn registry_files() {
        let e = entries(&models(&["b_arm", "a1"]), &[]).expect("valid");
        let files = generate_registry(&e);
        assert!(files.cargo_toml.ends_with(
            "flexarm = { path = \"..\" }\n\
             flexarm-model-a1 = { path = \"../../models/a1\" }\n\
             flexarm-model-b_arm = { path = \"../../models/b_arm\" }\n"
        ));
        assert!(files.generated_rs.contains(
            "flexarm::register_models! {\n    A1 => flexarm_model_a1, \"a1\";\n    \
             BArm => flexarm_model_b_arm, \"b_arm\";\n}\n"
        ));
        assert!(files.generated_rs.ends_with(
            "    ($mac:ident) => {\n        $mac!($crate::A1, \"a1\");\n        \
             $mac!($crate::BArm, \"b_arm\");\n    };\n}\n"
        ));
    }
}
