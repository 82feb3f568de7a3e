//! The standard (2D + 1)-point Laplacian on cells, faces and face vectors.
//!
//! ```text
//!   (L x)[i] = sum_d (x[i + e_d] - 2 x[i] + x[i - e_d]) / h^2
//! ```
//!
//! On a periodic grid cells and faces have the same index space, so the stencil (and its
//! Fourier symbol `-sum_d 4 sin^2(pi k_d / n_d) / h^2`) is the same at every location. On the
//! cells `L = D G` exactly, on any grid.
//!
//! On a grid with a bounded axis the public functions run the index-based
//! [`general`](super::general) path: cells use the pressure ghost rule, velocity components the
//! velocity ghost rules, and the boundary faces of prescribed sides get 0.

use super::rows::{Rows, row_apply, unit};
use super::{check_cell, check_face, general};
use crate::field::{CellField, FaceField, FaceVector};
use crate::grid::Grid;

/// The Laplacian stencil: `v[K - 1]` is the centre, the others its `K - 1` neighbours.
#[inline(always)]
pub(crate) fn stencil<const K: usize>(v: [f64; K], ih2: f64) -> f64 {
    let (centre, neighbours) = (v[K - 1], &v[..K - 1]);
    (neighbours.iter().fold(0.0, |s, x| s + x) - (K - 1) as f64 * centre) * ih2
}

/// The Laplacian of `x` along the row through `outer`, written into `orow`.
#[inline(always)]
fn laplacian_row<const D: usize>(
    rows: &Rows<D>,
    x: &[f64],
    outer: [usize; D],
    start: usize,
    ih2: f64,
    orow: &mut [f64],
) {
    let n = rows.len();
    let b = rows.last_boundary();
    let here = (&x[start..start + n], 0);
    let (l, r) = ((here.0, -1), (here.0, 1));
    let row = |s| rows.row(x, outer, s);
    // One fused pass per row (a benchmark showed one pass per axis to be twice as slow).
    if D == 2 {
        let ins = [l, r, row(unit(0, -1)), row(unit(0, 1)), here];
        row_apply(b, orow, ins, |o, v| *o = stencil(v, ih2));
    } else {
        let ins = [
            l,
            r,
            row(unit(0, -1)),
            row(unit(0, 1)),
            row(unit(1, -1)),
            row(unit(1, 1)),
            here,
        ];
        row_apply(b, orow, ins, |o, v| *o = stencil(v, ih2));
    }
}

fn laplacian_slice<const D: usize>(grid: &Grid<D>, shape: [usize; D], x: &[f64], o: &mut [f64]) {
    let rows = Rows::new(grid, shape);
    let ih2 = 1.0 / (grid.h() * grid.h());
    rows.par_for_each_mut(o, |outer, start, orow| {
        laplacian_row(&rows, x, outer, start, ih2, orow);
    });
}

/// Writes the Laplacian of the cell field `x` into `out` (pressure ghost rule beyond bounded
/// sides: Neumann mirror `+x`, outflow Dirichlet `-x`).
///
/// # Panics
/// If a field does not have the cell shape of `grid`.
#[track_caller]
pub fn laplacian_cell<const D: usize>(grid: &Grid<D>, x: &CellField<D>, out: &mut CellField<D>) {
    if !grid.is_periodic() {
        return general::laplacian_cell(grid, x, out);
    }
    check_cell(grid, x);
    check_cell(grid, out);
    laplacian_slice(grid, x.shape(), x.as_slice(), out.as_mut_slice());
}

/// Writes the Laplacian of the velocity component `x` into `out` (same normal axis), with the
/// velocity ghost rules beyond bounded sides; the boundary faces of prescribed sides get 0.
///
/// # Panics
/// If the fields have different axes or do not have the face shape of `grid`.
#[track_caller]
pub fn laplacian_face<const D: usize>(grid: &Grid<D>, x: &FaceField<D>, out: &mut FaceField<D>) {
    if !grid.is_periodic() {
        return general::laplacian_face(grid, x, out);
    }
    assert_eq!(
        x.axis(),
        out.axis(),
        "laplacian_face: input and output axes differ"
    );
    check_face(grid, x);
    check_face(grid, out);
    laplacian_slice(grid, x.shape(), x.as_slice(), out.as_mut_slice());
}

/// Writes the Laplacian of every component of `u` into `out`.
///
/// # Panics
/// If a component does not have the face shape of `grid`.
#[track_caller]
pub fn laplacian_vector<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    out: &mut FaceVector<D>,
) {
    for d in 0..D {
        laplacian_face(grid, u.component(d), out.component_mut(d));
    }
}

/// Writes the Laplacian of the face field `x` along row `r` into `out`: the values at linear
/// offsets `r n .. (r + 1) n` of the field, `n` the length of the last (contiguous) axis.
///
/// This lets a caller consume the Laplacian while it is still in cache (a solver assembling a
/// right-hand side row by row, on several threads, say) instead of storing and re-reading a
/// whole field. It serves the periodic (FFT) solver only.
///
/// # Panics
/// If some axis of `grid` is bounded (use [`laplacian_face`] there), if `x` does not have the
/// face shape of `grid`, if `r` is not a row of it or if `out` is not as long as a row.
#[track_caller]
pub fn laplacian_face_row<const D: usize>(
    grid: &Grid<D>,
    x: &FaceField<D>,
    r: usize,
    out: &mut [f64],
) {
    assert!(
        grid.is_periodic(),
        "laplacian_face_row runs on fully periodic grids only; use laplacian_face"
    );
    check_face(grid, x);
    let rows = Rows::new(grid, x.shape());
    let n = rows.len();
    assert_eq!(out.len(), n, "laplacian_face_row: row buffer length");
    assert!(
        (r + 1) * n <= x.as_slice().len(),
        "laplacian_face_row: row {r} is not a row of the field"
    );
    let ih2 = 1.0 / (grid.h() * grid.h());
    laplacian_row(&rows, x.as_slice(), rows.outer_of(r), r * n, ih2, out);
}
