//! Reading TOML input files with errors that name the file, the line and the field.

use serde::de::DeserializeOwned;
use std::fmt;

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
            let syntax = path.is_empty() || path == ".";
            let message = inner
                .message()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ");
            InputError {
                file: self.file.to_string(),
                line: inner
                    .span()
                    .map(|s| line_of(self.text, s.start))
                    .or_else(|| self.locate(&path)),
                field: if syntax { "<toml>".to_string() } else { path },
                message: if syntax {
                    format!("invalid TOML: {message}")
                } else {
                    message
                },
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

    /// Line of a dotted field path (`a.b[2].c`), from the document's spans.
    pub fn locate(&self, field: &str) -> Option<usize> {
        let doc = toml_edit::ImDocument::parse(self.text).ok()?;
        let mut item = doc.as_item();
        let mut last_span = None;
        for segment in field.split('.') {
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
                    break;
                };
                item = match item.get(i) {
                    Some(x) => x,
                    None => break,
                };
                last_span = item.span().or(last_span);
            }
        }
        last_span.map(|s| line_of(self.text, s.start))
    }
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}
