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
//! is zero to round-off (already on the edges) on a periodic grid.
//!
//! On a grid with a bounded axis the [`general`] path reads the velocity
//! through its ghost rules: the edges on a boundary (`i_a = 0` or `n_a`) use the mirrored
//! tangential velocity, so at a no-slip wall `w` is the one-sided wall vorticity `2 u_t / h`.
//! There the curl of a gradient vanishes only on the edges not lying on a no-slip, inflow or
//! outflow side (a gradient does not satisfy those sides' tangential conditions); with
//! free-slip walls it vanishes everywhere.

use super::rows::{Rows, add, row_apply, unit};
use super::{check_face, general};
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
    if !grid.is_periodic() {
        return general::vorticity(grid, u);
    }
    for d in 0..D {
        check_face(grid, u.component(d));
    }
    let mut edge = CellField::zeros(grid);
    curl_axes(D)
        .into_iter()
        .map(|(a, b)| {
            edge_curl(grid, u, a, b, edge.as_mut_slice());
            let mut out = CellField::zeros(grid);
            average_edges_to_cells(grid, a, b, edge.as_slice(), out.as_mut_slice());
            out
        })
        .collect()
}

/// The axes `(a, b)` of each vorticity component, in output order.
pub(crate) fn curl_axes(d: usize) -> Vec<(usize, usize)> {
    if d == 2 {
        vec![(0, 1)]
    } else {
        vec![(1, 2), (2, 0), (0, 1)]
    }
}

/// The edge curl `((u_b[i] - u_b[i - e_a]) - (u_a[i] - u_a[i - e_b])) / h`.
#[inline(always)]
pub(crate) fn edge_point(b0: f64, bm: f64, a0: f64, am: f64, ih: f64) -> f64 {
    ((b0 - bm) - (a0 - am)) * ih
}

/// The average of the four edges around a cell.
#[inline(always)]
pub(crate) fn average_point(w0: f64, wa: f64, wb: f64, wab: f64) -> f64 {
    0.25 * (w0 + wa + wb + wab)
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
            *o = edge_point(b0, bm, a0, am, ih);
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
                *o = average_point(w0, wa, wb, wab);
            },
        );
    });
}
