//! Checking that a grid can carry a kernel: enough cells per axis, supported boundaries.

use crate::error::DeltaError;
use crate::kind::KernelKind;
use ib_grid::{Boundary, Grid};

/// Checks that every axis of `grid` can carry `kernel`: its boundary is supported (periodic or
/// bounded) and it has at least `kernel.width()` cells. The first offending axis is reported.
///
/// - On a periodic axis, fewer cells than the width would let a point's stencil overlap its
///   own periodic image. Spreading and interpolation on such an axis still compute the exact
///   periodic sum (indices are taken modulo `n`, so a stencil may hit a cell twice), but a
///   point then interacts with itself; a simulation setup should refuse such a grid.
/// - On a bounded axis of `n` cells the clearance rule (crate documentation) allows grid
///   coordinates `W/2 <= g <= n - W/2`, a non-empty range exactly when `n >= W`.
///
/// This checks the grid only; [`crate::check_clearance`] checks the points.
pub fn check_support<const D: usize>(kernel: KernelKind, grid: &Grid<D>) -> Result<(), DeltaError> {
    let n = grid.n();
    let width = kernel.width();
    for axis in 0..D {
        match grid.boundary(axis) {
            Boundary::Periodic | Boundary::Bounded { .. } => {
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
