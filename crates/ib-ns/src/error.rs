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
    /// The solver cannot handle an input of the step.
    #[error("the {solver} solver does not support {what}")]
    Unsupported {
        /// The solver.
        solver: &'static str,
        /// What it does not support.
        what: &'static str,
    },
    /// A multigrid hierarchy could not be built or updated.
    #[error("multigrid: {0}")]
    Multigrid(String),
    /// A linear solve did not converge.
    #[error(
        "the {what} solve did not converge: relative residual {residual:e} after {iterations} iterations (tolerance {tolerance:e})"
    )]
    NotConverged {
        /// Which solve.
        what: &'static str,
        /// Iterations made.
        iterations: usize,
        /// Relative residual reached.
        residual: f64,
        /// Relative residual asked for.
        tolerance: f64,
    },
    /// The density is not positive and finite somewhere (too much negative excess mass).
    #[error(
        "the density {value} at a face of normal {axis} (index {index}) must be positive and finite, with rho/dt + drag/2 and 1/rho finite"
    )]
    BadDensity {
        /// Face normal.
        axis: usize,
        /// Linear index of the face.
        index: usize,
        /// The density found.
        value: f64,
    },
    /// On a bounded domain without outflow, the net inflow does not match the total source.
    #[error(
        "the net volume flux into the domain, {net:e}, does not balance (relative to {scale:e}); with no outflow side the inflow must equal the total sink"
    )]
    UnbalancedFlux {
        /// Net volume rate in (boundary inflow plus sources).
        net: f64,
        /// The scale it is compared with.
        scale: f64,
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
