//! Reading a case file: RON parsing with positions, then the checks across fields.

use super::error::CaseError;
use super::schema::Case;
use super::validate::{Problem, validate};
use std::path::Path;

/// Reads and checks the case file at `path`.
pub fn load(path: &Path) -> Result<Case, CaseError> {
    let text = std::fs::read_to_string(path).map_err(|source| CaseError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    parse(&text, path)
}

/// Parses and checks case text; `file` is only used in error messages.
pub fn parse(text: &str, file: &Path) -> Result<Case, CaseError> {
    let case: Case = ron::Options::default()
        .from_str(text)
        .map_err(|e| CaseError::Parse {
            file: file.to_path_buf(),
            line: e.span.start.line,
            col: e.span.start.col,
            message: e.code.to_string(),
        })?;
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

/// Line and column (1-based) of the problem's key: its first occurrence as a word after the
/// anchor (the n-th occurrence of the anchor key after the section key, or after the start),
/// ignoring `//` comments. Falls back to 1:1.
fn locate(text: &str, p: &Problem) -> (usize, usize) {
    let code = strip_comments(text);
    let mut from = 0;
    if let Some(section) = p.section {
        match find_word(&code, section, 0, 0) {
            Some(i) => from = i,
            None => return (1, 1),
        }
    }
    if let Some((akey, n)) = p.anchor {
        match find_word(&code, akey, from, n) {
            Some(i) => from = i,
            None => return (1, 1),
        }
    }
    let at = find_word(&code, p.key, from, 0).unwrap_or(from);
    let line = code[..at].matches('\n').count() + 1;
    let col = at - code[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// The text with `//` comments blanked out (same length, so offsets still match).
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        let mut in_str = false;
        let mut cut = line.len();
        let b = line.as_bytes();
        for i in 0..b.len() {
            match b[i] {
                b'"' => in_str = !in_str,
                b'/' if !in_str && i + 1 < b.len() && b[i + 1] == b'/' => {
                    cut = i;
                    break;
                }
                _ => {}
            }
        }
        out.push_str(&line[..cut]);
        out.extend(
            line[cut..]
                .chars()
                .map(|c| if c == '\n' { '\n' } else { ' ' }),
        );
    }
    out
}

/// Byte offset of the `skip`-th occurrence (0-based) of `key` as a whole word at or after `from`.
fn find_word(text: &str, key: &str, from: usize, skip: usize) -> Option<usize> {
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let b = text.as_bytes();
    let mut seen = 0;
    let mut start = from;
    while let Some(off) = text[start..].find(key) {
        let i = start + off;
        let before = i == 0 || !is_word(b[i - 1]);
        let after = i + key.len() >= b.len() || !is_word(b[i + key.len()]);
        if before && after {
            if seen == skip {
                return Some(i);
            }
            seen += 1;
        }
        start = i + key.len();
    }
    None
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
