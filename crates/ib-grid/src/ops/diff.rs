//! The MAC divergence (faces to cells) and gradient (cells to faces).
//!
//! ```text
//!   (D u)_i   = sum_d (u_d[i + e_d] - u_d[i]) / h      at cell centre i
//!   (G p)_d[i] = (p[i] - p[i - e_d]) / h               at face i of normal d
//! ```
//!
//! Face `i` of normal `d` is the lower face of cell `i`, so `u_d[i + e_d] - u_d[i]` is the
//! difference across cell `i` and `p[i] - p[i - e_d]` the difference across face `i`. The two
//! are negative adjoints, `<G p, u> = -<p, D u>`, and `D G` is the standard Laplacian.
//!
//! On a grid with a bounded axis the public functions run the index-based
//! [`general`](super::general) path: the divergence reads the stored boundary faces, the
//! gradient writes 0 at the boundary faces of prescribed sides and uses the pressure ghost
//! (`p = 0` on the boundary) at an outflow side.

use super::rows::{Rows, row_apply, unit};
use super::{check_cell, check_face, general};
use crate::field::{CellField, FaceVector};
use crate::grid::Grid;

/// The divergence along the row through `outer` into `orow`.
#[inline(always)]
fn divergence_row<const D: usize>(
    rows: &Rows<D>,
    u: &FaceVector<D>,
    outer: [usize; D],
    start: usize,
    ih: f64,
    orow: &mut [f64],
) {
    let b = rows.last_boundary();
    let n = rows.len();
    for d in 0..D {
        let ud = u.component(d).as_slice();
        let here = &ud[start..start + n];
        let kernel = |o: &mut f64, [p, m]: [f64; 2]| {
            if d == 0 {
                *o = (p - m) * ih;
            } else {
                *o += (p - m) * ih;
            }
        };
        if d == D - 1 {
            row_apply(b, orow, [(here, 1), (here, 0)], kernel);
        } else {
            let s = rows.start(outer, unit(d, 1));
            row_apply(b, orow, [(&ud[s..s + n], 0), (here, 0)], kernel);
        }
    }
}

/// Writes the divergence of `u` at the cell centres into `out`.
///
/// # Panics
/// If a field does not have the shape its location has on `grid`.
#[track_caller]
pub fn divergence<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, out: &mut CellField<D>) {
    if !grid.is_periodic() {
        return general::divergence(grid, u, out);
    }
    check_cell(grid, out);
    for d in 0..D {
        check_face(grid, u.component(d));
    }
    let rows = Rows::new(grid, out.shape());
    let ih = 1.0 / grid.h();
    rows.par_for_each_mut(out.as_mut_slice(), |outer, start, orow| {
        divergence_row(&rows, u, outer, start, ih, orow);
    });
}

/// Computes the divergence of `u` one cell row (a run along the last, contiguous axis) at a
/// time into `row` and calls `visit(start, row)` after each, `start` being the linear offset of
/// the row in a cell field. Rows come in memory order.
///
/// For reductions (the largest divergence, say) that need not store the whole field; it serves
/// the periodic (FFT) solver only.
///
/// # Panics
/// If some axis of `grid` is bounded (use [`divergence`] there), if a component of `u` does
/// not have the face shape of `grid` or if `row` is not as long as a row of cells.
#[track_caller]
pub fn divergence_rows<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    row: &mut [f64],
    mut visit: impl FnMut(usize, &mut [f64]),
) {
    assert!(
        grid.is_periodic(),
        "divergence_rows runs on fully periodic grids only; use divergence"
    );
    for d in 0..D {
        check_face(grid, u.component(d));
    }
    let rows = Rows::new(grid, grid.shape(crate::grid::Location::Cell));
    assert_eq!(row.len(), rows.len(), "divergence_rows: row buffer length");
    let ih = 1.0 / grid.h();
    rows.for_each(|outer, start| {
        divergence_row(&rows, u, outer, start, ih, row);
        visit(start, row);
    });
}

/// Writes the gradient of the cell field `p` on the faces into `out`.
///
/// Boundary faces of prescribed sides get 0; at an outflow side the boundary face gets the
/// gradient consistent with `p = 0` there, `-+2 p / h` from the adjacent cell.
///
/// # Panics
/// If a field does not have the shape its location has on `grid`.
#[track_caller]
pub fn gradient<const D: usize>(grid: &Grid<D>, p: &CellField<D>, out: &mut FaceVector<D>) {
    if !grid.is_periodic() {
        return general::gradient(grid, p, out);
    }
    check_cell(grid, p);
    for d in 0..D {
        check_face(grid, out.component(d));
    }
    let ih = 1.0 / grid.h();
    let ps = p.as_slice();
    for d in 0..D {
        let od = out.component_mut(d);
        let rows = Rows::new(grid, od.shape());
        let b = rows.last_boundary();
        let n = rows.len();
        let o = od.as_mut_slice();
        rows.for_each(|outer, start| {
            let orow = &mut o[start..start + n];
            let here = &ps[start..start + n];
            if d == D - 1 {
                row_apply(b, orow, [(here, 0), (here, -1)], |o, [c, m]| {
                    *o = (c - m) * ih
                });
            } else {
                let s = rows.start(outer, unit(d, -1));
                let down = &ps[s..s + n];
                row_apply(b, orow, [(here, 0), (down, 0)], |o, [c, m]| {
                    *o = (c - m) * ih
                });
            }
        });
    }
}
