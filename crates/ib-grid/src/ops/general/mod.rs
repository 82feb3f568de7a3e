//! The reference, index-based path of every operator, for any mix of periodic and bounded axes.
//!
//! Each function here loops over the output indices and reads its inputs through the ghost
//! rules of the grid's boundaries (see the table in the [`ops`](super) docs): one index past a
//! periodic end wraps, one index past a bounded side mirrors the interior value with the sign
//! the [`Side`](crate::Side) gives. The public operators of [`ops`](super) call these functions
//! whenever some axis is bounded, and the faster row-wise path on fully periodic grids; calling
//! them directly on a periodic grid gives the same values to round-off (the point formulas are
//! shared), which is how the tests check the row path.
//!
//! Boundary faces: on a bounded axis `d` the component `u_d` has `n + 1` faces, 0 and `n` on
//! the boundaries. Where the normal velocity is prescribed ([`Grid::prescribed_face`]) those
//! faces hold boundary data, and every operator that *produces* face values (the gradient, the
//! face Laplacians, advection) writes 0 there; the fluid solver overwrites them with its
//! boundary values. On an outflow side the boundary face is an unknown and gets the stencil
//! value, with the mirror `u[n + 1] = u[n - 1]` (and `u[-1] = u[1]`) beyond it. Operators that
//! *read* faces (divergence, advection, vorticity, averages) use the stored boundary faces.

mod advect;
mod curl;

pub use advect::advection;
pub use curl::vorticity;

use super::ghost::{Ghosted, for_each_index};
use super::laplacian::stencil;
use super::rows::{add, unit};
use super::{check_cell, check_face};
use crate::field::{CellField, FaceField, FaceVector};
use crate::grid::Grid;

/// Writes the divergence of `u` at the cell centres into `out`:
/// `sum_d (u_d[i + e_d] - u_d[i]) / h`, reading the stored boundary faces.
///
/// # Panics
/// If a field does not have the shape its location has on `grid`.
#[track_caller]
pub fn divergence<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, out: &mut CellField<D>) {
    check_cell(grid, out);
    let us: [Ghosted<D>; D] = std::array::from_fn(|d| {
        check_face(grid, u.component(d));
        Ghosted::face(grid, u.component(d))
    });
    let ih = 1.0 / grid.h();
    let o = out.as_mut_slice();
    for_each_index(grid.n(), |k, i| {
        o[k] = (0..D).fold(0.0, |acc, d| {
            acc + (us[d].get(add(i, unit(d, 1))) - us[d].get(i)) * ih
        });
    });
}

/// Writes the gradient of the cell field `p` on the faces into `out`:
/// `(p[i] - p[i - e_d]) / h`, with the pressure ghost beyond a bounded side. Boundary faces of
/// prescribed sides get 0; at an outflow side the ghost `-p` makes the boundary value
/// `-+2 p / h`, the gradient consistent with `p = 0` on the boundary.
///
/// # Panics
/// If a field does not have the shape its location has on `grid`.
#[track_caller]
pub fn gradient<const D: usize>(grid: &Grid<D>, p: &CellField<D>, out: &mut FaceVector<D>) {
    check_cell(grid, p);
    let pg = Ghosted::cell(grid, p);
    let ih = 1.0 / grid.h();
    for d in 0..D {
        let od = out.component_mut(d);
        check_face(grid, od);
        let shape = od.shape();
        let o = od.as_mut_slice();
        for_each_index(shape, |k, i| {
            o[k] = if grid.prescribed_face(d, i[d] as usize) {
                0.0
            } else {
                (pg.get(i) - pg.get(add(i, unit(d, -1)))) * ih
            };
        });
    }
}

/// The (2D + 1)-point Laplacian of `x` at every index of `out`, 0 where `skip(i)`.
fn laplacian_ghosted<const D: usize>(
    grid: &Grid<D>,
    x: Ghosted<D>,
    shape: [usize; D],
    out: &mut [f64],
    skip: impl Fn([isize; D]) -> bool,
) {
    let ih2 = 1.0 / (grid.h() * grid.h());
    let l = D - 1;
    for_each_index(shape, |k, i| {
        let v = |d: usize, s: isize| x.get(add(i, unit(d, s)));
        // The neighbours in the order of the row path: last axis first, then the outer ones.
        out[k] = if skip(i) {
            0.0
        } else if D == 2 {
            stencil([v(l, -1), v(l, 1), v(0, -1), v(0, 1), x.get(i)], ih2)
        } else {
            let (a, b) = (v(l, -1), v(l, 1));
            stencil([a, b, v(0, -1), v(0, 1), v(1, -1), v(1, 1), x.get(i)], ih2)
        };
    });
}

/// Writes the Laplacian of the cell field `x` into `out`, with the pressure ghost rule
/// (Neumann mirror `+x`, outflow Dirichlet `-x`) beyond bounded sides.
///
/// # Panics
/// If a field does not have the cell shape of `grid`.
#[track_caller]
pub fn laplacian_cell<const D: usize>(grid: &Grid<D>, x: &CellField<D>, out: &mut CellField<D>) {
    check_cell(grid, x);
    check_cell(grid, out);
    let xg = Ghosted::cell(grid, x);
    laplacian_ghosted(grid, xg, x.shape(), out.as_mut_slice(), |_| false);
}

/// Writes the Laplacian of the velocity component `x` into `out` (same axis), with the
/// velocity ghost rules; 0 at the boundary faces of prescribed sides.
///
/// # Panics
/// If the fields have different axes or do not have the face shape of `grid`.
#[track_caller]
pub fn laplacian_face<const D: usize>(grid: &Grid<D>, x: &FaceField<D>, out: &mut FaceField<D>) {
    let a = x.axis();
    assert_eq!(
        a,
        out.axis(),
        "laplacian_face: input and output axes differ"
    );
    check_face(grid, x);
    check_face(grid, out);
    let xg = Ghosted::face(grid, x);
    laplacian_ghosted(grid, xg, x.shape(), out.as_mut_slice(), |i| {
        grid.prescribed_face(a, i[a] as usize)
    });
}

/// Writes [`laplacian_face`] of every component of `u` into `out`: each component with its own
/// ghost rules (tangential across the other axes, the outflow mirror along its own).
///
/// # Panics
/// As [`laplacian_face`], for any component.
#[track_caller]
pub fn laplacian_vector<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    out: &mut FaceVector<D>,
) {
    let pairs = u.components().iter().zip(out.components_mut());
    pairs.for_each(|(x, o)| laplacian_face(grid, x, o));
}

/// Writes into `out` the average of the two faces of each cell normal to the field's axis,
/// `(f[i] + f[i + e_d]) / 2`; on a bounded axis these are stored faces (no ghost).
///
/// # Panics
/// If the fields are not shaped for `grid`.
#[track_caller]
pub fn face_to_cell<const D: usize>(grid: &Grid<D>, f: &FaceField<D>, out: &mut CellField<D>) {
    check_face(grid, f);
    check_cell(grid, out);
    let (d, fg) = (f.axis(), Ghosted::face(grid, f));
    let o = out.as_mut_slice();
    for_each_index(grid.n(), |k, i| {
        o[k] = 0.5 * (fg.get(i) + fg.get(add(i, unit(d, 1))));
    });
}
