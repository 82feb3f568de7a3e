//! [`DeltaError`]: why a kernel cannot be used on a grid, or a point set on a grid.

use crate::kind::KernelKind;
use ib_grid::Boundary;
use thiserror::Error;

/// Why a kernel cannot be used on a grid ([`crate::check_support`]) or a point set cannot be
/// spread on it ([`crate::check_clearance`]).
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum DeltaError {
    /// An axis is narrower than the kernel: on a periodic axis a point's stencil would overlap
    /// its own periodic image, on a bounded axis no point can keep the clearance from both
    /// boundaries.
    #[error(
        "grid axis {axis} has {cells} cells, fewer than the {width}-point support of kernel {kernel}"
    )]
    TooFewCells {
        /// The kernel.
        kernel: KernelKind,
        /// The axis.
        axis: usize,
        /// Cells along that axis.
        cells: usize,
        /// The kernel width.
        width: usize,
    },
    /// The axis has a boundary kind that spreading and interpolation do not handle yet.
    #[error("grid axis {axis} has boundary {boundary:?}, which ib-delta does not support yet")]
    UnsupportedBoundary {
        /// The axis.
        axis: usize,
        /// Its boundary.
        boundary: Boundary,
    },
    /// A point lies closer to a boundary of a bounded axis than the kernel's half-width (the
    /// clearance rule of the crate documentation).
    #[error(
        "point {point} at coordinate {coordinate} along bounded grid axis {axis} is {distance} \
         from the nearer boundary; the kernel support needs a clearance of at least {required}"
    )]
    TooCloseToBoundary {
        /// Index of the point in the slice given.
        point: usize,
        /// The axis.
        axis: usize,
        /// The point's coordinate along that axis.
        coordinate: f64,
        /// Distance to the nearer boundary of that axis, `min(g, n - g) h` with `g` the
        /// coordinate in grid units from the origin; negative outside the domain.
        distance: f64,
        /// The required clearance `W h / 2`.
        required: f64,
    },
    /// A point lies so far outside the box along a periodic axis (more than
    /// [`crate::MAX_PERIODIC_CELLS`] cells from the origin) that its position within a cell
    /// is lost to round-off and its stencil cannot be indexed.
    #[error(
        "point {point} at coordinate {coordinate} along periodic grid axis {axis} lies more \
         than {limit:e} cells from the grid origin: its position cannot be resolved"
    )]
    FarOutsidePeriodicBox {
        /// Index of the point in the slice given.
        point: usize,
        /// The axis.
        axis: usize,
        /// The point's coordinate along that axis.
        coordinate: f64,
        /// The limit in cells, [`crate::MAX_PERIODIC_CELLS`].
        limit: f64,
    },
    /// A point has a NaN or infinite coordinate.
    #[error("point {point} has the non-finite coordinate {coordinate} along grid axis {axis}")]
    NonFinitePosition {
        /// Index of the point in the slice given.
        point: usize,
        /// The axis.
        axis: usize,
        /// The coordinate.
        coordinate: f64,
    },
}
