//! The case text as tokens, for error positions: the path of the field at a byte offset, the
//! offset of a field's key, and the numbers that are not finite.
//!
//! The tokenizer knows just enough RON to stay in step with the parser: strings (plain and
//! raw), characters, `//` and nested `/* */` comments, identifiers, number literals and
//! punctuation. It never fails: text it does not understand becomes single-character
//! punctuation, so any byte sequence (a mutated or truncated file) is walked to its end.

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// An identifier (field name, enum variant, `true`, `inf`, `NaN`...).
    Ident,
    /// A number literal starting with a digit, a sign or a point.
    Number,
    /// A string or character literal.
    Str,
    /// Any other character.
    Punct(char),
}

/// One token: its kind and byte range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Token {
    pub kind: Kind,
    pub start: usize,
    pub end: usize,
}

/// The tokens of `text`, comments and whitespace left out.
pub(crate) fn tokens(text: &str) -> Vec<Token> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let ident_char = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let number_char = |c: u8| c.is_ascii_alphanumeric() || matches!(c, b'_' | b'.');
    while i < b.len() {
        let c = b[i];
        let start = i;
        let kind = match c {
            _ if c.is_ascii_whitespace() => {
                i += 1;
                continue;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let mut depth = 0usize;
                while i < b.len() {
                    if b[i..].starts_with(b"/*") {
                        depth += 1;
                        i += 2;
                    } else if b[i..].starts_with(b"*/") {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'"' | b'\'' => {
                i += 1;
                while i < b.len() && b[i] != c {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i = (i + 1).min(b.len());
                Kind::Str
            }
            b'r' if matches!(b.get(i + 1), Some(b'"' | b'#')) => {
                let hashes = b[i + 1..].iter().take_while(|&&h| h == b'#').count();
                if b.get(i + 1 + hashes) == Some(&b'"') {
                    let close: Vec<u8> = std::iter::once(b'"')
                        .chain(std::iter::repeat_n(b'#', hashes))
                        .collect();
                    i += 2 + hashes;
                    i = match b[i..].windows(close.len()).position(|w| w == close) {
                        Some(k) => i + k + close.len(),
                        None => b.len(),
                    };
                    Kind::Str
                } else {
                    i += 1;
                    Kind::Ident
                }
            }
            _ if c.is_ascii_digit()
                || (matches!(c, b'+' | b'-' | b'.')
                    && b.get(i + 1).is_some_and(|&n| n.is_ascii_alphanumeric())) =>
            {
                i += 1;
                while i < b.len() {
                    let exponent_sign = matches!(b[i], b'+' | b'-')
                        && matches!(b[i - 1], b'e' | b'E')
                        && !text[start..i].starts_with("0x");
                    if number_char(b[i]) || exponent_sign {
                        i += 1;
                    } else {
                        break;
                    }
                }
                Kind::Number
            }
            _ if ident_char(c) => {
                while i < b.len() && ident_char(b[i]) {
                    i += 1;
                }
                Kind::Ident
            }
            _ => {
                // One character (a whole UTF-8 sequence, so slices stay on boundaries).
                let ch = text[i..].chars().next().unwrap_or('?');
                i += ch.len_utf8();
                Kind::Punct(ch)
            }
        };
        out.push(Token {
            kind,
            start,
            end: i,
        });
    }
    out
}

/// Whether token `k` is a field key: an identifier followed by a single `:`.
fn is_key(toks: &[Token], k: usize) -> bool {
    toks[k].kind == Kind::Ident
        && toks.get(k + 1).is_some_and(|t| t.kind == Kind::Punct(':'))
        && !toks.get(k + 2).is_some_and(|t| t.kind == Kind::Punct(':'))
}

/// The field path (`structures[0].shape.radius`) of the value at byte offset `at`: the keys of
/// the enclosing structs and the indices of the enclosing lists. Empty at the top level.
pub(crate) fn field_path(text: &str, at: usize) -> String {
    enum Frame {
        /// `(..)` or `{..}`: the current key, if any.
        Struct(Option<String>),
        /// `[..]`: the index of the current element.
        List(usize),
    }
    let toks = tokens(text);
    let mut stack: Vec<Frame> = Vec::new();
    for (k, t) in toks.iter().enumerate() {
        if t.start >= at {
            break;
        }
        match t.kind {
            Kind::Punct('(' | '{') => stack.push(Frame::Struct(None)),
            Kind::Punct('[') => stack.push(Frame::List(0)),
            Kind::Punct(')' | '}' | ']') => {
                stack.pop();
            }
            Kind::Punct(',') => match stack.last_mut() {
                Some(Frame::List(i)) => *i += 1,
                Some(Frame::Struct(key)) => *key = None,
                None => {}
            },
            Kind::Ident if is_key(&toks, k) => {
                if let Some(Frame::Struct(key)) = stack.last_mut() {
                    *key = Some(text[t.start..t.end].to_string());
                }
            }
            _ => {}
        }
    }
    let mut path = String::new();
    for f in &stack {
        match f {
            Frame::Struct(Some(key)) => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(key);
            }
            Frame::Struct(None) => {}
            Frame::List(i) => path.push_str(&format!("[{i}]")),
        }
    }
    path
}

/// The first number literal of `text` that is NaN or infinite (`NaN`, `inf`, `-inf`, or a
/// literal too large for `f64` such as `1e999`): its byte offset and text.
pub(crate) fn first_non_finite(text: &str) -> Option<(usize, &str)> {
    let toks = tokens(text);
    toks.iter().enumerate().find_map(|(k, t)| {
        let s = &text[t.start..t.end];
        let digits: String = s.chars().filter(|&c| c != '_').collect();
        let digits = digits
            .strip_suffix("f64")
            .or_else(|| digits.strip_suffix("f32"))
            .unwrap_or(&digits);
        let radix = ["0x", "0b", "0o"].iter().any(|p| s.starts_with(p));
        let bad = match t.kind {
            Kind::Ident => !is_key(&toks, k) && matches!(digits, "inf" | "NaN"),
            Kind::Number => !radix && digits.parse::<f64>().is_ok_and(|v| !v.is_finite()),
            _ => false,
        };
        bad.then_some((t.start, s))
    })
}

/// Byte offset of the `skip`-th occurrence (0-based) of the identifier `key` at or after
/// byte `from`, outside comments and strings.
pub(crate) fn find_ident(text: &str, key: &str, from: usize, skip: usize) -> Option<usize> {
    tokens(text)
        .into_iter()
        .filter(|t| t.start >= from && t.kind == Kind::Ident && &text[t.start..t.end] == key)
        .nth(skip)
        .map(|t| t.start)
}

/// Line and column (1-based, the column in characters) of byte offset `at` (clamped to the
/// text and to the start of the character it falls in).
pub(crate) fn line_col(text: &str, at: usize) -> (usize, usize) {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before[before.rfind('\n').map_or(0, |i| i + 1)..]
        .chars()
        .count()
        + 1;
    (line, col)
}

/// Byte offset of line `line`, column `col` (1-based, the column in characters), clamped to
/// the text.
pub(crate) fn offset_of(text: &str, line: usize, col: usize) -> usize {
    let mut off = 0;
    for (k, l) in text.split_inclusive('\n').enumerate() {
        if k + 1 == line {
            return off
                + l.char_indices()
                    .nth(col.saturating_sub(1))
                    .map_or(l.len(), |(i, _)| i);
        }
        off += l.len();
    }
    text.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_follow_structs_and_lists() {
        let text = "Case(\n  grid: (cells: [4, 8]),\n  structures: [(name: \"a\"), (name: \"b\", shape: Circle(center: [0.5, 0.5], radius: -1.0))],\n)";
        let at = text.find("-1.0").unwrap();
        assert_eq!(field_path(text, at), "structures[1].shape.radius");
        let at = text.find("8]").unwrap();
        assert_eq!(field_path(text, at), "grid.cells[1]");
        assert_eq!(field_path(text, 0), "");
    }

    #[test]
    fn non_finite_numbers_are_found_outside_strings_and_comments() {
        let text = "(a: 1.0, // inf\n b: \"NaN\", c: [1e3, -inf])";
        assert_eq!(
            first_non_finite(text),
            Some((text.find("-inf").unwrap(), "-inf"))
        );
        assert_eq!(first_non_finite("(a: 1e999)"), Some((4, "1e999")));
        assert_eq!(first_non_finite("(a: NaN)"), Some((4, "NaN")));
        assert_eq!(first_non_finite("(a: 1_000.5e-3, b: 0x1f, inf: 2)"), None);
    }

    #[test]
    fn any_bytes_are_walked_to_the_end() {
        for text in ["\"open", "r#\"raw", "/* /* */", "(a: -", "é: [", "'"] {
            let _ = field_path(text, text.len());
            let _ = first_non_finite(text);
        }
        assert_eq!(line_col("ab\ncé\nd", 6), (2, 3));
        assert_eq!(
            line_col("ab\ncé\nd", 5),
            (2, 2),
            "inside a character: its start"
        );
        assert_eq!(offset_of("ab\ncé\nd", 2, 3), 6);
    }
}
