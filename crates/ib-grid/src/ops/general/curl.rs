//! The vorticity on any grid, with the stencils of [`crate::ops::vorticity`].

use crate::field::{CellField, FaceVector};
use crate::grid::Grid;
use crate::ops::check_face;
use crate::ops::ghost::{Ghosted, for_each_index};
use crate::ops::rows::{add, unit};
use crate::ops::vorticity::{average_point, curl_axes, edge_point};

/// The vorticity of `u` at the cell centres, one field in 2D and three in 3D, with the
/// stencils of [`vorticity`](mod@crate::ops::vorticity) and the velocity ghost rules (the
/// edges on a bounded side use the mirrored tangential velocity).
///
/// Allocates its output: it is meant for diagnostics.
///
/// # Panics
/// If a component of `u` does not have the face shape of `grid`.
#[track_caller]
pub fn vorticity<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>) -> Vec<CellField<D>> {
    for d in 0..D {
        check_face(grid, u.component(d));
    }
    let ih = 1.0 / grid.h();
    curl_axes(D)
        .into_iter()
        .map(|(a, b)| {
            let (ua, ub) = (
                Ghosted::face(grid, u.component(a)),
                Ghosted::face(grid, u.component(b)),
            );
            let (ea, eb) = (unit(a, 1), unit(b, 1));
            let edge = |i| {
                let (ma, mb) = (add(i, unit(a, -1)), add(i, unit(b, -1)));
                edge_point(ub.get(i), ub.get(ma), ua.get(i), ua.get(mb), ih)
            };
            let mut out = CellField::zeros(grid);
            let o = out.as_mut_slice();
            for_each_index(grid.n(), |k, i| {
                let (ia, ib) = (add(i, ea), add(i, eb));
                o[k] = average_point(edge(i), edge(ia), edge(ib), edge(add(ia, eb)));
            });
            out
        })
        .collect()
}
