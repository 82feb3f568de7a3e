//! Errors of the fluid solvers.

use ib_grid::Boundary;
use thiserror::Error;

/// Why a fluid solver could not be built or could not take a step.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum FluidError {
    /// The volume source does not sum to zero, so `D u = s` has no periodic solution.
    #[error(
        "the volume source sums to {total:e} (relative to sum |s| = {scale:e}); it must sum to zero on a periodic domain"
    )]
    UnbalancedSource {
        /// `sum s`.
        total: f64,
        /// `sum |s|`, the scale the total is compared with.
        scale: f64,
    },
    /// A non-finite number appeared (the step has diverged, or an input held NaN or infinity).
    #[error("non-finite {what}")]
    NonFinite {
        /// What was found non-finite.
        what: &'static str,
    },
    /// A parameter is out of range.
    #[error("{name} = {value} must be {requirement}")]
    BadParameter {
        /// Parameter name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// The solver cannot handle the boundary of an axis.
    #[error("the {solver} solver does not support a {boundary:?} boundary on axis {axis}")]
    UnsupportedBoundary {
        /// The solver.
        solver: &'static str,
        /// The axis.
        axis: usize,
        /// Its boundary.
        boundary: Boundary,
    },
}
