//! Pressure gauges and the pressure read at a point relative to the reference.

use ib_delta::{KernelKind, interpolate_cell};
use ib_grid::{CellField, Grid};

/// A pressure gauge at a fixed point (diagnostics column `p_NAME`).
#[derive(Clone, Debug, PartialEq)]
pub struct Gauge<const D: usize> {
    /// Name.
    pub name: String,
    /// Where the pressure is read.
    pub position: [f64; D],
}

/// The reference pressure: the mean of the cell pressure, `(1/N) sum_cells p`, which is the
/// pressure the uniform external sink sees (see [`crate::loads`]).
pub fn reference_pressure<const D: usize>(p: &CellField<D>) -> f64 {
    p.sum() / p.as_slice().len() as f64
}

/// The cell pressure interpolated at `x` with the kernel (the adjoint of spreading a source
/// there), minus `reference`.
///
/// # Panics
/// If `x` breaks the kernel's clearance along a bounded axis (the case loader checks gauges
/// and sources) or `p` is not shaped for `grid`.
#[track_caller]
pub fn pressure_at<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    p: &CellField<D>,
    x: [f64; D],
    reference: f64,
) -> f64 {
    let mut out = [0.0];
    interpolate_cell(kernel, grid, p, &[x], &mut out);
    out[0] - reference
}
