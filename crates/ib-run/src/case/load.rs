//! Reading a case file: RON parsing with positions, then the checks across fields.

use super::error::CaseError;
use super::schema::Case;
use super::text;
use super::validate::{Problem, validate};
use std::path::Path;

/// Reads and checks the case file at `path`.
///
/// A time step past [`WARN_MARGIN`](crate::stability::WARN_MARGIN) times the explicit
/// elastic estimate is allowed but logged as a warning ([`crate::stability`]).
pub fn load(path: &Path) -> Result<Case, CaseError> {
    let text = std::fs::read_to_string(path).map_err(|source| CaseError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    let case = parse(&text, path)?;
    if let Some(w) = crate::stability::check(&case).and_then(|c| c.warning()) {
        tracing::warn!("{}: {w}", path.display());
    }
    Ok(case)
}

/// Parses and checks case text; `file` is only used in error messages.
///
/// Three stages, each error naming the field: the RON parse against the schema (syntax,
/// types, the checked numbers), the rule that every number is finite (a `NaN`, `inf` or
/// overflowing literal anywhere, also in fields the schema takes as plain numbers), then the
/// checks across fields ([`validate`]).
pub fn parse(text: &str, file: &Path) -> Result<Case, CaseError> {
    let case: Case = ron::Options::default().from_str(text).map_err(|e| {
        let (line, col) = (e.span.start.line, e.span.start.col);
        CaseError::Parse {
            file: file.to_path_buf(),
            line,
            col,
            field: text::field_path(text, text::offset_of(text, line, col)),
            message: e.code.to_string(),
        }
    })?;
    if let Some((at, value)) = text::first_non_finite(text) {
        let (line, col) = text::line_col(text, at);
        return Err(CaseError::Invalid {
            file: file.to_path_buf(),
            line,
            col,
            field: text::field_path(text, at),
            message: format!(
                "value {value} is not allowed: every number in a case file must be finite"
            ),
        });
    }
    validate(&case).map_err(|p| invalid(text, file, p))?;
    Ok(case)
}

fn invalid(text: &str, file: &Path, p: Problem) -> CaseError {
    let (line, col) = locate(text, &p);
    CaseError::Invalid {
        file: file.to_path_buf(),
        line,
        col,
        field: p.field,
        message: p.message,
    }
}

/// Line and column (1-based) of the problem's key: its first occurrence as an identifier
/// after the anchor (the n-th occurrence of the anchor key after the section key, or after
/// the start), outside comments and strings. Falls back to 1:1.
fn locate(text: &str, p: &Problem) -> (usize, usize) {
    let mut from = 0;
    if let Some(section) = p.section {
        match text::find_ident(text, section, 0, 0) {
            Some(i) => from = i,
            None => return (1, 1),
        }
    }
    if let Some((akey, n)) = p.anchor {
        match text::find_ident(text, akey, from, n) {
            Some(i) => from = i,
            None => return (1, 1),
        }
    }
    text::line_col(text, text::find_ident(text, p.key, from, 0).unwrap_or(from))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_skips_comments_and_finds_anchored_keys() {
        let text =
            "// cells: no\n(\n  a: (name: \"x\", points: 1),\n  b: (name: \"y\", points: 2),\n)";
        let p = Problem {
            field: "b.points".into(),
            key: "points",
            anchor: Some(("name", 1)),
            section: None,
            message: String::new(),
        };
        assert_eq!(locate(text, &p), (4, 18));
        let q = Problem {
            field: "cells".into(),
            key: "cells",
            anchor: None,
            section: None,
            message: String::new(),
        };
        assert_eq!(locate(text, &q), (1, 1));
    }
}
