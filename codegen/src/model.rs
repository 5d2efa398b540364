//! Model files: a planar serial chain of beams on a base (docs/model.md §1), read from TOML.

use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Most modes a flexible link may carry.
pub const MAX_MODES: usize = 6;
/// Most links a chain may have.
pub const MAX_LINKS: usize = 8;
/// Shortest link accepted (m).
pub const MIN_LENGTH: f64 = 1e-3;
/// Longest link, and largest base joint offset, accepted (m).
pub const MAX_LENGTH: f64 = 1e3;
/// Largest base, hub or rated payload mass accepted (kg).
pub const MAX_MASS: f64 = 1e9;
/// Largest base moment of inertia accepted (kg·m²).
pub const MAX_INERTIA: f64 = 1e12;
/// Largest linear density accepted (kg/m).
pub const MAX_DENSITY: f64 = 1e6;
/// Largest flexural rigidity accepted (N·m²).
pub const MAX_FLEXURAL_RIGIDITY: f64 = 1e12;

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

/// Where link i+1's frame and joint sit on link i (docs/model.md §1.5).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NextFrame {
    /// The next motor is bolted to the deflected tip: link i+1's frame turns with link i's tip
    /// slope w′i(li), and the motor's reaction acts at that tip.
    TipTangent,
    /// Link i+1's angle is measured from link i's undeflected axis (its chord or root tangent).
    Undeflected,
}

impl NextFrame {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            NextFrame::TipTangent => "tip-tangent",
            NextFrame::Undeflected => "undeflected",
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
    /// How the next link's frame sits on this one's end (the last link's is `Undeflected`).
    pub next_frame: NextFrame,
    /// Axial shortening u(x) = −½∫₀ˣ (w′)² dξ kept in the positions (docs/model.md §1.7).
    pub foreshortening: bool,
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
    /// The arm's rated payload mass (kg), from the optional `[payload] max_mass`; `None`
    /// when the file sets no bound.
    pub max_payload: Option<f64>,
}

/// A model file that cannot be used, with where and why (`file:line: field: message`).
pub type ModelError = flexarm_input::InputError;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    description: Option<String>,
    base: RawBase,
    #[serde(default)]
    links: Vec<RawLink>,
    payload: Option<RawPayload>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPayload {
    max_mass: f64,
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
    next_frame: Option<NextFrame>,
    foreshortening: Option<bool>,
}

impl Model {
    /// Reads and validates a model file.
    pub fn from_file(path: &Path) -> Result<Model, ModelError> {
        Model::read(path, &path.display().to_string())
    }

    /// Reads and validates a model file, naming it `file` in errors.
    pub fn read(path: &Path, file: &str) -> Result<Model, ModelError> {
        let text = flexarm_input::read(path, file)?;
        // A stem that is not UTF-8 becomes lossy text, which the name check then rejects.
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Model::from_str(&text, file, &name, path)
    }

    /// Parses and validates model text; `file` names it in errors.
    pub fn from_str(
        text: &str,
        file: &str,
        name: &str,
        source: &Path,
    ) -> Result<Model, ModelError> {
        let src = flexarm_input::Source { file, text };
        let raw: RawModel = src.parse()?;
        let err = |field: String, message: String| src.error(&field, message);
        if let Some(why) = name_error(name) {
            return Err(err("<file name>".into(), why));
        }
        // Finite and bounded: beyond these bounds the derived constants (β⁴, ρl³, …)
        // overflow. `strict`: the lower bound itself is excluded.
        let bounded = |field: &str, v: f64, lo: f64, strict: bool, hi: f64, unit: &str| {
            let low_ok = if strict { v > lo } else { v >= lo };
            if v.is_finite() && low_ok && v <= hi {
                Ok(v)
            } else {
                let op = if strict { ">" } else { ">=" };
                let lo = if lo == 0.0 {
                    "0".to_string()
                } else {
                    format!("{lo:e}")
                };
                Err(err(
                    field.into(),
                    format!("must be a finite number {op} {lo} and <= {hi:e} ({unit}), got {v:?}"),
                ))
            }
        };
        let positive =
            |field: &str, v: f64, hi: f64, unit: &str| bounded(field, v, 0.0, true, hi, unit);
        let non_negative =
            |field: &str, v: f64, hi: f64, unit: &str| bounded(field, v, 0.0, false, hi, unit);
        if let Some(d) = &raw.description {
            if let Some(c) = d.chars().find(|&c| breaks_a_line(c)) {
                return Err(err(
                    "description".into(),
                    format!(
                        "must be one line of text without control characters, found U+{:04X}",
                        c as u32
                    ),
                ));
            }
        }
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
                    mass: positive("base.mass", mass, MAX_MASS, "kg")?,
                    inertia: positive("base.inertia", inertia, MAX_INERTIA, "kg·m²")?,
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
            joint_offset: non_negative(
                "base.joint_offset",
                raw.base.joint_offset,
                MAX_LENGTH,
                "m",
            )?,
        };
        if raw.links.is_empty() {
            return Err(err(
                "links".into(),
                format!("the chain is empty; give 1 to {MAX_LINKS} [[links]] tables"),
            ));
        }
        if raw.links.len() > MAX_LINKS {
            return Err(ModelError {
                // The first table past the limit.
                line: src.locate(&format!("links[{MAX_LINKS}]")),
                ..err(
                    "links".into(),
                    format!("{} links; at most {MAX_LINKS} are allowed", raw.links.len()),
                )
            });
        }
        let mut links = Vec::with_capacity(raw.links.len());
        for (i, l) in raw.links.iter().enumerate() {
            let f = |name: &str| format!("links[{i}].{name}");
            let length = bounded(&f("length"), l.length, MIN_LENGTH, false, MAX_LENGTH, "m")?;
            let density = positive(&f("density"), l.density, MAX_DENSITY, "kg/m")?;
            let hub_mass = non_negative(&f("hub_mass"), l.hub_mass.unwrap_or(0.0), MAX_MASS, "kg")?;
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
                    let ei = positive(&f("flexural_rigidity"), ei, MAX_FLEXURAL_RIGIDITY, "N·m²")?;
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
            let last = i + 1 == raw.links.len();
            let next_frame = match (l.next_frame, l.boundary) {
                (Some(_), _) if last => {
                    return Err(err(
                        f("next_frame"),
                        "the last link has no next joint; remove it".into(),
                    ))
                }
                (Some(NextFrame::TipTangent), Boundary::PinnedPinned | Boundary::Rigid) => {
                    return Err(err(
                        f("next_frame"),
                        format!(
                            "\"tip-tangent\" needs a clamped-free link; a {} link's next frame is \
                             \"undeflected\" (remove it)",
                            l.boundary.name()
                        ),
                    ))
                }
                (Some(frame), _) => frame,
                (None, Boundary::ClampedFree) if !last => NextFrame::TipTangent,
                (None, _) => NextFrame::Undeflected,
            };
            let foreshortening = l.foreshortening.unwrap_or(false);
            if foreshortening && (l.boundary == Boundary::Rigid || modes == 0) {
                return Err(err(
                    f("foreshortening"),
                    "needs a flexible link with modes (a link without modes does not shorten); \
                     remove it"
                        .into(),
                ));
            }
            links.push(Link {
                length,
                density,
                flexural_rigidity,
                boundary: l.boundary,
                modes,
                hub_mass,
                next_frame,
                foreshortening,
            });
        }
        let max_payload = match &raw.payload {
            Some(p) => Some(positive("payload.max_mass", p.max_mass, MAX_MASS, "kg")?),
            None => None,
        };
        Ok(Model {
            name: name.to_string(),
            description: raw.description.unwrap_or_default(),
            source: source.to_path_buf(),
            base,
            links,
            max_payload,
        })
    }

    /// True for a free-floating base.
    pub fn is_free_floating(&self) -> bool {
        matches!(self.base.kind, BaseKind::FreeFloating { .. })
    }

    /// Where each kind of coordinate sits in ζ.
    pub fn layout(&self) -> Layout {
        Layout {
            base: if self.is_free_floating() { 3 } else { 0 },
            modes_per_link: self.links.iter().map(|l| l.modes).collect(),
        }
    }

    /// Names of the generalized coordinates in docs/model.md's order (see [`Layout`]).
    pub fn coordinate_names(&self) -> Vec<String> {
        let layout = self.layout();
        let mut names = Vec::with_capacity(layout.dof());
        if layout.base > 0 {
            names.extend(["x0", "y0", "theta0"].map(String::from));
        }
        for i in 1..=layout.joints() {
            names.push(format!("theta{i}"));
        }
        for (i, &modes) in layout.modes_per_link.iter().enumerate() {
            for j in 1..=modes {
                names.push(format!("q{}{}", i + 1, j));
            }
        }
        debug_assert_eq!(names.len(), layout.dof());
        names
    }

    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.layout().dof()
    }
}

/// The order of ζ, the one place it is defined: the base coordinates (x0, y0, θ0 when
/// free-floating, none when fixed), then one joint angle per link (θ1 … θN), then the modal
/// coordinates link by link from the base outwards (q11 … q1n1, q21 …).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Base coordinates at the start of ζ: 3 free-floating, 0 fixed.
    pub base: usize,
    /// Modal coordinates of each link, from the base outwards.
    pub modes_per_link: Vec<usize>,
}

impl Layout {
    /// Number of links.
    pub fn links(&self) -> usize {
        self.modes_per_link.len()
    }

    /// Number of joint angles θ1 … θN (one per link; θ0 is a base coordinate).
    pub fn joints(&self) -> usize {
        self.links()
    }

    /// Number of modal coordinates, all links together.
    pub fn modes(&self) -> usize {
        self.modes_per_link.iter().sum()
    }

    /// Index in ζ of θ1.
    pub fn joint_start(&self) -> usize {
        self.base
    }

    /// Index in ζ of the first modal coordinate.
    pub fn mode_start(&self) -> usize {
        self.base + self.joints()
    }

    /// Index in ζ of θi, i = 1 … N.
    pub fn joint(&self, i: usize) -> usize {
        assert!((1..=self.joints()).contains(&i), "joint θ{i} out of range");
        self.joint_start() + i - 1
    }

    /// Index in ζ of the first mode of link `link` (0-based).
    pub fn link_mode_start(&self, link: usize) -> usize {
        self.mode_start() + self.modes_per_link[..link].iter().sum::<usize>()
    }

    /// Positions in ζ of the angles whose sines and cosines the dynamics take: θ0 (when
    /// free-floating, just before θ1), θ1, …, θN.
    pub fn angle_indices(&self) -> std::ops::Range<usize> {
        let theta0 = usize::from(self.base > 0);
        self.joint_start() - theta0..self.mode_start()
    }

    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.mode_start() + self.modes()
    }
}

/// Why `name` (a model file's stem) cannot name a generated crate `flexarm-model-<name>`,
/// or `None` when it can: lowercase ASCII letters, digits and '_', starting with a letter.
pub fn name_error(name: &str) -> Option<String> {
    let mut chars = name.chars();
    let valid = matches!(chars.next(), Some(c) if c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    (!valid).then(|| {
        format!(
            "model name {name:?} must be lowercase letters, digits and '_', starting with a letter"
        )
    })
}

/// Characters that would end or garble a `//!` line of the generated crate: control
/// characters, Unicode line and paragraph separators, and bidirectional overrides (which
/// rustc rejects in comments).
fn breaks_a_line(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{2028}' | '\u{2029}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}
