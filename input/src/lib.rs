//! Reading TOML input files (model files, scenario files) with errors that name the file, the
//! line and the field, on one line.

use serde::de::DeserializeOwned;
use std::fmt;
use std::path::Path;

/// An input file that cannot be used, with where and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct InputError {
    /// The file.
    pub file: String,
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// Dotted path of the field (`plant.payload`, `input.amplitude[1]`), or `<toml>`.
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for InputError {
    /// `file:line: field: message` on one line: line breaks inside the parts (a quoted key
    /// holding a newline, say) are written as escapes.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (file, field, message) = (
            single_line(&self.file),
            single_line(&self.field),
            single_line(&self.message),
        );
        match self.line {
            Some(line) => write!(f, "{file}:{line}: {field}: {message}"),
            None => write!(f, "{file}: {field}: {message}"),
        }
    }
}

/// `s` with every line break written as an escape, so a message stays on one line.
fn single_line(s: &str) -> std::borrow::Cow<'_, str> {
    let breaks = |c: char| {
        matches!(
            c,
            '\n' | '\r' | '\u{b}' | '\u{c}' | '\u{85}' | '\u{2028}' | '\u{2029}'
        )
    };
    if !s.contains(breaks) {
        return s.into();
    }
    s.chars()
        .map(|c| {
            if breaks(c) {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect::<String>()
        .into()
}

/// A parsed file's text, for locating fields in later validation errors.
pub struct Source<'a> {
    /// File name as given.
    pub file: &'a str,
    /// Contents.
    pub text: &'a str,
}

impl Source<'_> {
    /// Deserializes the text, unknown keys and wrong types reported with their path.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, InputError> {
        serde_path_to_error::deserialize(toml::Deserializer::new(self.text)).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            let line = inner
                .span()
                .map(|s| line_of(self.text, s.start))
                .or_else(|| self.locate(&path));
            let (field, message) = schema_field(&path, one_line(inner.message()));
            InputError {
                file: self.file.to_string(),
                line,
                field,
                message,
            }
        })
    }

    /// An error about `field`, located in the text.
    pub fn error(&self, field: &str, message: impl Into<String>) -> InputError {
        InputError {
            file: self.file.to_string(),
            line: self.locate(field),
            field: field.to_string(),
            message: message.into(),
        }
    }

    /// Line of a dotted field path (`a.b[2].c`), from the document's spans: the field
    /// itself, else the nearest enclosing table or array element that exists.
    pub fn locate(&self, field: &str) -> Option<usize> {
        let doc = toml_edit::ImDocument::parse(self.text).ok()?;
        let mut item = doc.as_item();
        let mut last_span = None;
        'path: for segment in field.split('.') {
            let (key, indices) = match segment.find('[') {
                Some(p) => (&segment[..p], &segment[p..]),
                None => (segment, ""),
            };
            if !key.is_empty() {
                item = match item.get(key) {
                    Some(i) => i,
                    None => break,
                };
                last_span = item.span().or(last_span);
            }
            for idx in indices.split('[').filter(|s| !s.is_empty()) {
                let Ok(i) = idx.trim_end_matches(']').parse::<usize>() else {
                    break 'path;
                };
                item = match item.get(i) {
                    Some(x) => x,
                    None => break 'path,
                };
                last_span = item.span().or(last_span);
            }
        }
        last_span.map(|s| line_of(self.text, s.start))
    }
}

/// A multi-line message of the TOML parser as one line, its lines joined by "; ".
fn one_line(message: &str) -> String {
    message
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

/// The field and message of a deserialization error at serde path `path`: a missing key is
/// named itself (serde reports it at its table), an error at the root is a syntax error
/// (`<toml>`).
fn schema_field(path: &str, message: String) -> (String, String) {
    let root = path.is_empty() || path == ".";
    let missing = message
        .strip_prefix("missing field `")
        .and_then(|m| m.split('`').next())
        .map(str::to_string);
    match missing {
        Some(key) if root => (key, message),
        Some(key) => (format!("{path}.{key}"), message),
        None if root => ("<toml>".to_string(), format!("invalid TOML: {message}")),
        None => (path.to_string(), message),
    }
}

/// 1-based line of a byte offset (offsets inside a character count as that character's line).
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// A number for messages: as written (2000, 0.05), or in exponent form when that would run
/// past 16 characters (1e300, 5e-324).
pub fn number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() > 16 {
        format!("{v:e}")
    } else {
        plain
    }
}

/// The text of the input file at `path`, named `file` in the error when it cannot be read
/// (field `<file>`, no line).
pub fn read(path: &Path, file: &str) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|e| InputError {
        file: file.to_string(),
        line: None,
        field: "<file>".into(),
        message: format!("cannot read: {e}"),
    })
}

/// Why `dir`, named on a command line, cannot be an output directory (created if missing)
/// without even trying: it, or the nearest of its ancestors that exists, is not a directory.
pub fn unusable_out_dir(dir: &Path) -> Option<String> {
    let existing = dir.ancestors().find(|a| a.exists())?;
    if existing.is_dir() {
        None
    } else if existing == dir {
        Some("exists and is not a directory".into())
    } else {
        Some(format!("{} is not a directory", existing.display()))
    }
}
