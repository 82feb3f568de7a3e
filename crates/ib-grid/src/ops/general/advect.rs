//! The advection term on any grid, with the point formulas of [`crate::ops::advection`].
//!
//! The upwind forms read two samples beyond the control volume along each direction; where
//! that reaches past the one ghost a bounded side provides ([`Ghosted::reach`]) the face takes
//! the centred flux, as the [advection docs](mod@crate::ops::advection#next-to-a-bounded-side)
//! describe.

use crate::field::FaceVector;
use crate::grid::Grid;
use crate::ops::advection::{AdvectionForm, Sweep, check_pair, mean, with_term};
use crate::ops::ghost::{Ghosted, for_each_index};
use crate::ops::rows::{add, unit};

#[track_caller]
/// Writes the advection term `N(u)` in the chosen `form` into `out` (overwritten), with the
/// stencils of [`advection`](mod@crate::ops::advection) and the velocity ghost rules; the
/// boundary faces of prescribed sides get 0, and the upwind forms take the centred flux at the
/// faces where their stencil would reach beyond one ghost.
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
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy + Sync) {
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

    fn run_flux(self, flux: impl Fn(f64, [f64; 4]) -> f64 + Copy + Sync, ih: f64) {
        let grid = self.grid;
        let us: [Ghosted<D>; D] = std::array::from_fn(|d| Ghosted::face(grid, self.u.component(d)));
        for (a, oa) in self.out.components_mut().iter_mut().enumerate() {
            let shape = oa.shape();
            let o = oa.as_mut_slice();
            let ua = us[a];
            let reach: [Option<[isize; 2]>; D] = std::array::from_fn(|b| ua.reach(b));
            for_each_index(shape, |k, i| {
                if grid.prescribed_face(a, i[a] as usize) {
                    o[k] = 0.0;
                    return;
                }
                o[k] = (0..D).fold(0.0, |acc, b| {
                    let at = |s: isize| ua.get(add(i, unit(b, s)));
                    // Whether the stencil s - 1 ..= s + 2 (along b, from i) of the face between
                    // the samples s and s + 1 can be read.
                    let fits = |s: isize| {
                        let (first, last) = (i[b] + s - 1, i[b] + s + 2);
                        reach[b].is_none_or(|[lo, hi]| first >= lo && last <= hi)
                    };
                    let (pb, ma) = (add(i, unit(b, 1)), unit(a, -1));
                    let (m1, u0, p1) = (at(-1), at(0), at(1));
                    let (vm, vp) = if b == a {
                        (mean(m1, u0), mean(u0, p1))
                    } else {
                        let ub = us[b];
                        let vm = mean(ub.get(i), ub.get(add(i, ma)));
                        (vm, mean(ub.get(pb), ub.get(add(pb, ma))))
                    };
                    let fm = if fits(-1) {
                        flux(vm, [at(-2), m1, u0, p1])
                    } else {
                        vm * mean(m1, u0)
                    };
                    let fp = if fits(0) {
                        flux(vp, [m1, u0, p1, at(2)])
                    } else {
                        vp * mean(u0, p1)
                    };
                    acc + (fp - fm) * ih
                });
            });
        }
    }
}
