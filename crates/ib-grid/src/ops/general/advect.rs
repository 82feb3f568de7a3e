//! The advection term on any grid, with the point formulas of [`crate::ops::advection`].

use crate::field::FaceVector;
use crate::grid::Grid;
use crate::ops::advection::{AdvectionForm, Sweep, check_pair, mean, with_term};
use crate::ops::ghost::{Ghosted, for_each_index};
use crate::ops::rows::{add, unit};

#[track_caller]
/// Writes the advection term `N(u)` in the chosen `form` into `out` (overwritten), with the
/// stencils of [`advection`](mod@crate::ops::advection) and the velocity ghost rules; the
/// boundary faces of prescribed sides get 0.
///
/// # Panics
/// If a component of `u` or `out` does not have the face shape of `grid`.
pub fn advection<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    form: AdvectionForm,
    out: &mut FaceVector<D>,
) {
    check_pair(grid, u, out);
    with_term(form, grid.h(), IndexSweep { grid, u, out });
}

/// The index-based sweep.
struct IndexSweep<'a, const D: usize> {
    grid: &'a Grid<D>,
    u: &'a FaceVector<D>,
    out: &'a mut FaceVector<D>,
}

impl<const D: usize> Sweep for IndexSweep<'_, D> {
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy) {
        let grid = self.grid;
        let us: [Ghosted<D>; D] = std::array::from_fn(|d| Ghosted::face(grid, self.u.component(d)));
        for (a, oa) in self.out.components_mut().iter_mut().enumerate() {
            let shape = oa.shape();
            let o = oa.as_mut_slice();
            let ua = us[a];
            for_each_index(shape, |k, i| {
                if grid.prescribed_face(a, i[a] as usize) {
                    o[k] = 0.0;
                    return;
                }
                o[k] = (0..D).fold(0.0, |acc, b| {
                    let (pb, mb) = (add(i, unit(b, 1)), add(i, unit(b, -1)));
                    let (um, u0, up) = (ua.get(mb), ua.get(i), ua.get(pb));
                    let (vm, vp) = if b == a {
                        (mean(um, u0), mean(u0, up))
                    } else {
                        let (ub, ma) = (us[b], unit(a, -1));
                        let vm = mean(ub.get(i), ub.get(add(i, ma)));
                        (vm, mean(ub.get(pb), ub.get(add(pb, ma))))
                    };
                    acc + term(vm, vp, um, u0, up)
                });
            });
        }
    }
}
