//! Checking that a grid can carry a kernel: enough cells per axis, supported boundaries.

use crate::kind::KernelKind;
use ib_grid::{Boundary, Grid};
use thiserror::Error;

/// Why a kernel cannot be used on a grid.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum DeltaError {
    /// A periodic axis is narrower than the kernel: a point's stencil would overlap its own
    /// periodic image.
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
}

/// Checks that every axis of `grid` can carry `kernel`: its boundary is supported (periodic)
/// and it has at least `kernel.width()` cells. The first offending axis is reported.
///
/// Spreading and interpolation on a narrower periodic axis still compute the exact periodic
/// sum (indices are taken modulo `n`, so a stencil may hit a cell twice), but a point then
/// interacts with its own image; a simulation setup should refuse such a grid with this check.
pub fn check_support<const D: usize>(kernel: KernelKind, grid: &Grid<D>) -> Result<(), DeltaError> {
    let n = grid.n();
    for axis in 0..D {
        match grid.boundary(axis) {
            Boundary::Periodic => {
                let width = kernel.width();
                if n[axis] < width {
                    return Err(DeltaError::TooFewCells {
                        kernel,
                        axis,
                        cells: n[axis],
                        width,
                    });
                }
            }
            boundary => return Err(DeltaError::UnsupportedBoundary { axis, boundary }),
        }
    }
    Ok(())
}

/// Panics unless every axis is periodic (the wildcard arm covers boundary kinds that ib-grid
/// may add later).
#[track_caller]
pub(crate) fn assert_boundaries_supported<const D: usize>(grid: &Grid<D>) {
    for axis in 0..D {
        match grid.boundary(axis) {
            Boundary::Periodic => {}
            boundary => panic!(
                "ib-delta: grid axis {axis} has boundary {boundary:?}, which spreading does not \
                 support yet (check_support reports this as an error)"
            ),
        }
    }
}
