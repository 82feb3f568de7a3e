//! Errors of case files: each names the file, the line and column, the field and the value.

use std::path::PathBuf;
use thiserror::Error;

/// A case file that cannot be used.
#[derive(Debug, Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{file}: cannot read the case file: {source}")]
    Read {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The RON text does not fit the schema (syntax, unknown field, wrong type, bad number).
    #[error("{file}:{line}:{col}: {}{message}", in_field(field))]
    Parse {
        /// The file.
        file: PathBuf,
        /// Line (1-based).
        line: usize,
        /// Column (1-based).
        col: usize,
        /// Path of the field the parser stopped in, e.g. `time.dt` (empty at the top level).
        field: String,
        /// What is wrong, as the parser says it.
        message: String,
    },
    /// The case parsed but a value is not allowed (a check across fields).
    #[error("{file}:{line}:{col}: field `{field}`: {message}")]
    Invalid {
        /// The file.
        file: PathBuf,
        /// Line (1-based) of the field, as far as it can be located.
        line: usize,
        /// Column (1-based).
        col: usize,
        /// Path of the field, e.g. `structures[0].shape.points`.
        field: String,
        /// The bad value and what is allowed.
        message: String,
    },
}

/// `field `PATH`: ` before a message, or nothing at the top level.
fn in_field(field: &str) -> String {
    if field.is_empty() {
        String::new()
    } else {
        format!("field `{field}`: ")
    }
}
