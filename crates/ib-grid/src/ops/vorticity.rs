//! Vorticity `curl u`, from the natural MAC curl stencil, averaged to cell centres.
//!
//! Component `c` of the curl, with `(a, b)` the two other axes in cyclic order
//! (`(1, 2)`, `(2, 0)`, `(0, 1)` for `c = 0, 1, 2`; in 2D the single component is `c = 2`,
//! `(a, b) = (0, 1)`), is first computed where the MAC differences of the two face components
//! meet: on the edge (the node in 2D) at the lower corner of cell `i` in `a` and `b`,
//!
//! ```text
//!   w_c[i] = (u_b[i] - u_b[i - e_a]) / h - (u_a[i] - u_a[i - e_b]) / h
//! ```
//!
//! and then averaged to the cell centre from the four edges around it:
//!
//! ```text
//!   omega_c(cell i) = (w_c[i] + w_c[i + e_a] + w_c[i + e_b] + w_c[i + e_a + e_b]) / 4
//! ```
//!
//! Both steps are second-order accurate, and the curl of a discrete gradient [`super::gradient`]
//! is zero to round-off (already on the edges).

use super::check_face;
use super::rows::{Rows, add, row_apply, unit};
use crate::field::{CellField, FaceVector};
use crate::grid::Grid;

/// Number of vorticity components in `D` dimensions: 1 in 2D, 3 in 3D.
pub const fn vorticity_components(d: usize) -> usize {
    if d == 2 { 1 } else { 3 }
}

/// The vorticity of `u` at the cell centres: one field in 2D (`dv/dx - du/dy`), three in 3D.
///
/// Allocates its output (and one temporary): it is meant for diagnostics, not per-step loops.
///
/// # Panics
/// If a component of `u` does not have the face shape of `grid`.
#[track_caller]
pub fn vorticity<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>) -> Vec<CellField<D>> {
    for d in 0..D {
        check_face(grid, u.component(d));
    }
    let axes: Vec<(usize, usize)> = if D == 2 {
        vec![(0, 1)]
    } else {
        vec![(1, 2), (2, 0), (0, 1)]
    };
    let mut edge = CellField::zeros(grid);
    axes.into_iter()
        .map(|(a, b)| {
            edge_curl(grid, u, a, b, edge.as_mut_slice());
            let mut out = CellField::zeros(grid);
            average_edges_to_cells(grid, a, b, edge.as_slice(), out.as_mut_slice());
            out
        })
        .collect()
}

fn edge_curl<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, a: usize, b: usize, o: &mut [f64]) {
    let rows = Rows::new(grid, grid.n());
    let bnd = rows.last_boundary();
    let n = rows.len();
    let ih = 1.0 / grid.h();
    let (ua, ub) = (u.component(a).as_slice(), u.component(b).as_slice());
    rows.for_each(|outer, start| {
        let row = |x, s| rows.row(x, outer, s);
        let ins = [
            row(ub, [0; D]),
            row(ub, unit(a, -1)),
            row(ua, [0; D]),
            row(ua, unit(b, -1)),
        ];
        row_apply(bnd, &mut o[start..start + n], ins, |o, [b0, bm, a0, am]| {
            *o = ((b0 - bm) - (a0 - am)) * ih;
        });
    });
}

fn average_edges_to_cells<const D: usize>(
    grid: &Grid<D>,
    a: usize,
    b: usize,
    e: &[f64],
    o: &mut [f64],
) {
    let rows = Rows::new(grid, grid.n());
    let bnd = rows.last_boundary();
    let n = rows.len();
    let (pa, pb) = (unit(a, 1), unit(b, 1));
    rows.for_each(|outer, start| {
        let row = |s| rows.row(e, outer, s);
        let ins = [row([0; D]), row(pa), row(pb), row(add(pa, pb))];
        row_apply(
            bnd,
            &mut o[start..start + n],
            ins,
            |o, [w0, wa, wb, wab]| {
                *o = 0.25 * (w0 + wa + wb + wab);
            },
        );
    });
}
