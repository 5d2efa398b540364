//! Model files: a planar serial chain of beams on a base (MODEL.md §1), read from TOML.

use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// Most modes a flexible link may carry.
pub const MAX_MODES: usize = 6;
/// Most links a chain may have.
pub const MAX_LINKS: usize = 8;

/// How the base moves.
#[derive(Clone, Debug, PartialEq)]
pub enum BaseKind {
    /// Free-floating rigid body: coordinates x0, y0, θ0.
    FreeFloating {
        /// Mass m0 (kg).
        mass: f64,
        /// Moment of inertia J0 about the centre of mass (kg·m²).
        inertia: f64,
    },
    /// Clamped at the origin with zero attitude: no base coordinates.
    Fixed,
}

/// Boundary conditions of a link's beam model, which fix its mode shapes.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Boundary {
    /// Pinned at both ends: φj = √2 sin(jπx/l); the next joint sits on the chord.
    PinnedPinned,
    /// Cantilever: the next joint (or payload) sits at the deflected tip.
    ClampedFree,
    /// A uniform rod with no modes.
    Rigid,
}

impl Boundary {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Boundary::PinnedPinned => "pinned-pinned",
            Boundary::ClampedFree => "clamped-free",
            Boundary::Rigid => "rigid",
        }
    }
}

/// The base of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Base {
    /// Free-floating or fixed.
    pub kind: BaseKind,
    /// Distance from the base centre of mass to joint 1 along the base x-axis (m).
    pub joint_offset: f64,
}

/// One link of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Length l (m).
    pub length: f64,
    /// Linear density ρ (kg/m).
    pub density: f64,
    /// Flexural rigidity EI (N·m²); zero for a rigid link.
    pub flexural_rigidity: f64,
    /// Boundary conditions of the beam.
    pub boundary: Boundary,
    /// Number of retained modes.
    pub modes: usize,
    /// Point mass at the link's root joint (kg).
    pub hub_mass: f64,
}

/// A validated model.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Model name: the file stem, used for the generated crate.
    pub name: String,
    /// One-line description from the file.
    pub description: String,
    /// The file it was read from, as given.
    pub source: PathBuf,
    /// The base.
    pub base: Base,
    /// Links from the base outwards.
    pub links: Vec<Link>,
}

/// A model file that cannot be used, with where and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct ModelError {
    /// The file.
    pub file: String,
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// Dotted path of the offending field (`links[1].boundary`), or `<toml>` for syntax.
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                f,
                "{}:{}: {}: {}",
                self.file, line, self.field, self.message
            ),
            None => write!(f, "{}: {}: {}", self.file, self.field, self.message),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    description: Option<String>,
    base: RawBase,
    #[serde(default)]
    links: Vec<RawLink>,
}

#[derive(Deserialize, Copy, Clone, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawBaseKind {
    FreeFloating,
    Fixed,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBase {
    kind: RawBaseKind,
    mass: Option<f64>,
    inertia: Option<f64>,
    joint_offset: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLink {
    length: f64,
    density: f64,
    flexural_rigidity: Option<f64>,
    boundary: Boundary,
    modes: Option<i64>,
    hub_mass: Option<f64>,
}

impl Model {
    /// Reads and validates a model file.
    pub fn from_file(path: &Path) -> Result<Model, ModelError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError {
            file: file.clone(),
            line: None,
            field: "<file>".into(),
            message: format!("cannot read: {e}"),
        })?;
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("model")
            .to_string();
        Model::from_str(&text, &file, &name, path)
    }

    /// Parses and validates model text; `file` names it in errors.
    pub fn from_str(
        text: &str,
        file: &str,
        name: &str,
        source: &Path,
    ) -> Result<Model, ModelError> {
        let raw: RawModel = serde_path_to_error::deserialize(toml::Deserializer::new(text))
            .map_err(|e| {
                let path = e.path().to_string();
                let inner = e.into_inner();
                let line = inner.span().map(|s| line_of(text, s.start));
                let syntax = path.is_empty() || path == ".";
                let message = one_line(inner.message());
                ModelError {
                    file: file.to_string(),
                    line,
                    field: if syntax { "<toml>".to_string() } else { path },
                    message: if syntax {
                        format!("invalid TOML: {message}")
                    } else {
                        message
                    },
                }
            })?;
        let err = |field: String, message: String| ModelError {
            line: locate(text, &field),
            file: file.to_string(),
            field,
            message,
        };
        if !is_valid_name(name) {
            return Err(err(
                "<file name>".into(),
                format!("model name {name:?} must be lowercase letters, digits and '_', starting with a letter"),
            ));
        }
        let positive = |field: &str, v: f64| -> Result<f64, ModelError> {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(err(
                    field.into(),
                    format!("must be a finite number > 0, got {v}"),
                ))
            }
        };
        let non_negative = |field: &str, v: f64| -> Result<f64, ModelError> {
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(err(
                    field.into(),
                    format!("must be a finite number >= 0, got {v}"),
                ))
            }
        };
        let kind = match raw.base.kind {
            RawBaseKind::FreeFloating => {
                let mass = raw.base.mass.ok_or_else(|| {
                    err(
                        "base.mass".into(),
                        "required for a free-floating base (kg, > 0)".into(),
                    )
                })?;
                let inertia = raw.base.inertia.ok_or_else(|| {
                    err(
                        "base.inertia".into(),
                        "required for a free-floating base (kg·m², > 0)".into(),
                    )
                })?;
                BaseKind::FreeFloating {
                    mass: positive("base.mass", mass)?,
                    inertia: positive("base.inertia", inertia)?,
                }
            }
            RawBaseKind::Fixed => {
                for (field, v) in [
                    ("base.mass", raw.base.mass),
                    ("base.inertia", raw.base.inertia),
                ] {
                    if v.is_some() {
                        return Err(err(
                            field.into(),
                            "not used by a fixed base; remove it".into(),
                        ));
                    }
                }
                BaseKind::Fixed
            }
        };
        let base = Base {
            kind,
            joint_offset: non_negative("base.joint_offset", raw.base.joint_offset)?,
        };
        if raw.links.is_empty() {
            return Err(err(
                "links".into(),
                format!("the chain is empty; give 1 to {MAX_LINKS} [[links]] tables"),
            ));
        }
        if raw.links.len() > MAX_LINKS {
            return Err(err(
                "links".into(),
                format!("{} links; at most {MAX_LINKS} are allowed", raw.links.len()),
            ));
        }
        let mut links = Vec::with_capacity(raw.links.len());
        for (i, l) in raw.links.iter().enumerate() {
            let f = |name: &str| format!("links[{i}].{name}");
            let length = positive(&f("length"), l.length)?;
            let density = positive(&f("density"), l.density)?;
            let hub_mass = non_negative(&f("hub_mass"), l.hub_mass.unwrap_or(0.0))?;
            let (flexural_rigidity, modes) = match l.boundary {
                Boundary::Rigid => {
                    if l.flexural_rigidity.is_some() {
                        return Err(err(
                            f("flexural_rigidity"),
                            "not used by a rigid link; remove it".into(),
                        ));
                    }
                    if l.modes.unwrap_or(0) != 0 {
                        return Err(err(
                            f("modes"),
                            "a rigid link has no modes; use 0 or remove it".into(),
                        ));
                    }
                    (0.0, 0)
                }
                Boundary::PinnedPinned | Boundary::ClampedFree => {
                    let ei = l.flexural_rigidity.ok_or_else(|| {
                        err(
                            f("flexural_rigidity"),
                            "required for a flexible link (N·m², > 0)".into(),
                        )
                    })?;
                    let ei = positive(&f("flexural_rigidity"), ei)?;
                    let modes = l.modes.ok_or_else(|| {
                        err(
                            f("modes"),
                            format!("required for a flexible link (0 to {MAX_MODES})"),
                        )
                    })?;
                    if !(0..=MAX_MODES as i64).contains(&modes) {
                        return Err(err(
                            f("modes"),
                            format!("must be an integer from 0 to {MAX_MODES}, got {modes}"),
                        ));
                    }
                    (ei, modes as usize)
                }
            };
            links.push(Link {
                length,
                density,
                flexural_rigidity,
                boundary: l.boundary,
                modes,
                hub_mass,
            });
        }
        Ok(Model {
            name: name.to_string(),
            description: raw.description.unwrap_or_default(),
            source: source.to_path_buf(),
            base,
            links,
        })
    }

    /// True for a free-floating base.
    pub fn is_free_floating(&self) -> bool {
        matches!(self.base.kind, BaseKind::FreeFloating { .. })
    }

    /// Names of the generalized coordinates in MODEL.md's order.
    pub fn coordinate_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        if self.is_free_floating() {
            names.extend(["x0", "y0", "theta0"].map(String::from));
        }
        for i in 1..=self.links.len() {
            names.push(format!("theta{i}"));
        }
        for (i, l) in self.links.iter().enumerate() {
            for j in 1..=l.modes {
                names.push(format!("q{}{}", i + 1, j));
            }
        }
        names
    }

    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.coordinate_names().len()
    }
}

fn is_valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Best-effort line of a dotted field path such as `links[1].density`.
fn locate(text: &str, field: &str) -> Option<usize> {
    let (table, key) = match field.split_once('.') {
        Some((t, k)) => (t, k),
        None => (field, ""),
    };
    let (table, index) = match table.split_once('[') {
        Some((t, rest)) => (t, rest.trim_end_matches(']').parse::<usize>().ok()),
        None => (table, None),
    };
    let lines: Vec<&str> = text.lines().collect();
    let header = |l: &str| {
        let t = l.trim();
        match index {
            Some(_) => {
                t.starts_with("[[")
                    && t.trim_start_matches('[').trim_end_matches(']').trim() == table
            }
            None => {
                t.starts_with('[')
                    && t.trim_start_matches('[').trim_end_matches(']').trim() == table
            }
        }
    };
    let mut start = None;
    let mut seen = 0;
    for (n, l) in lines.iter().enumerate() {
        if header(l) {
            if index.is_none_or(|i| i == seen) {
                start = Some(n);
                break;
            }
            seen += 1;
        }
    }
    let start = start?;
    if key.is_empty() {
        return Some(start + 1);
    }
    for (n, l) in lines.iter().enumerate().skip(start + 1) {
        let t = l.trim();
        if t.starts_with('[') {
            break;
        }
        if t.split('=').next().map(str::trim) == Some(key) {
            return Some(n + 1);
        }
    }
    Some(start + 1)
}
