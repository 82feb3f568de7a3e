//! The error type of the crate.

/// Why a structure, a force model or one of their parameters was rejected.
///
/// Every variant names the offending field (with its position, such as `links[3].stiffness`),
/// the value found and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StructureError {
    /// A real parameter lies outside its allowed set (non-finite, negative, zero...).
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    InvalidValue {
        /// The parameter, with its position.
        field: String,
        /// The value found.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// A count (number of points, refinement level, lattice size...) lies outside its allowed set.
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    InvalidCount {
        /// The parameter, with its position.
        field: String,
        /// The value found.
        value: usize,
        /// What is allowed.
        allowed: String,
    },
    /// An index refers to a point that does not exist.
    #[error("{field} = {index} is out of range: expected a point index < {len}")]
    IndexOutOfRange {
        /// The index field, with its position.
        field: String,
        /// The index found.
        index: usize,
        /// The number of points.
        len: usize,
    },
    /// A link, bend or triangle names the same point twice.
    #[error("{field} names point {index} twice: expected distinct points")]
    RepeatedIndex {
        /// The element, with its position.
        field: String,
        /// The repeated point index.
        index: usize,
    },
    /// A topology is inconsistent (for example a "closed" surface with a boundary edge).
    #[error("{field} is not allowed: {problem}")]
    InvalidTopology {
        /// The topology field.
        field: String,
        /// What is wrong and what is expected.
        problem: String,
    },
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: impl FnOnce() -> String, value: f64) -> Result<(), StructureError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(StructureError::InvalidValue {
            field: field(),
            value,
            allowed: "a finite number".into(),
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: impl FnOnce() -> String, value: f64) -> Result<(), StructureError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(StructureError::InvalidValue {
            field: field(),
            value,
            allowed: "a finite number > 0".into(),
        })
    }
}

/// Checks that `value` is finite and non-negative.
pub(crate) fn non_negative(
    field: impl FnOnce() -> String,
    value: f64,
) -> Result<(), StructureError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(StructureError::InvalidValue {
            field: field(),
            value,
            allowed: "a finite number >= 0".into(),
        })
    }
}

/// Checks that `index < len`.
pub(crate) fn in_range(
    field: impl FnOnce() -> String,
    index: usize,
    len: usize,
) -> Result<(), StructureError> {
    if index < len {
        Ok(())
    } else {
        Err(StructureError::IndexOutOfRange {
            field: field(),
            index,
            len,
        })
    }
}

/// Checks that `value >= min`.
pub(crate) fn at_least(
    field: impl FnOnce() -> String,
    value: usize,
    min: usize,
    what: &str,
) -> Result<(), StructureError> {
    if value >= min {
        Ok(())
    } else {
        Err(StructureError::InvalidCount {
            field: field(),
            value,
            allowed: format!("at least {min} {what}"),
        })
    }
}

/// Checks that the indices of one element are pairwise distinct.
pub(crate) fn distinct(
    field: impl FnOnce() -> String,
    idx: &[usize],
) -> Result<(), StructureError> {
    for (i, &a) in idx.iter().enumerate() {
        if idx[i + 1..].contains(&a) {
            return Err(StructureError::RepeatedIndex {
                field: field(),
                index: a,
            });
        }
    }
    Ok(())
}
