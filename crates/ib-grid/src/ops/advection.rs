//! The second-order centred advection term `N(u) ~ (u . grad) u` on the MAC grid.
//!
//! The three forms are those of Morinishi et al. (J. Comput. Phys. 143 (1998) 90). For the face
//! component `a` at face `i`, each direction `b` contributes one term built from two averages,
//! both located on the *b-faces of the a-control volume* (the cell around face `i`):
//!
//! ```text
//!   V-(b) = (u_b[i] + u_b[i - e_a]) / 2              u_b averaged along a
//!   V+(b) = (u_b[i + e_b] + u_b[i + e_b - e_a]) / 2
//!   W-(b) = (u_a[i] + u_a[i - e_b]) / 2              u_a averaged along b
//!   W+(b) = (u_a[i + e_b] + u_a[i]) / 2
//! ```
//!
//! For `b != a` these sit on the edges (nodes in 2D) through face `i` and face `i + e_b`'s
//! lower corner; for `b = a` they are both the cell-centre average of `u_a` in cells
//! `i - e_a` and `i`. With `u = u_a[i]`, `u+- = u_a[i +- e_b]`:
//!
//! ```text
//!   Conservative   sum_b (V+ W+ - V- W-) / h                              ~ div(u u_a)
//!   Advective      sum_b (V+ (u+ - u) + V- (u - u-)) / (2 h)             ~ (u . grad) u_a
//!   SkewSymmetric  (Conservative + Advective) / 2 = sum_b (V+ u+ - V- u-) / (2 h)
//! ```
//!
//! Summation by parts makes the conservative operator `v -> Div(u) v` the negative adjoint of
//! the advective one, so the skew-symmetric form satisfies `sum u . N(u) h^D = 0` exactly (to
//! round-off) for *any* field, and the discrete kinetic energy is untouched by advection. The
//! three forms differ by `u_a` times the divergence `D u` averaged to face `a`, so for a
//! discretely divergence-free field they coincide and all conserve energy. Each is second-order
//! accurate for its continuum target: `(u . grad) u` (advective), `div(u u)` (conservative),
//! their mean (skew-symmetric); these agree when `div u = 0`.

use super::check_face;
use super::rows::{Rows, add, row_apply, unit};
use crate::field::FaceVector;
use crate::grid::Grid;

/// Which discrete form of the advection term to use (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AdvectionForm {
    /// `u . grad u`: interpolated advecting velocity times centred differences.
    Advective,
    /// `div(u u)`: differences of interpolated fluxes; conserves momentum exactly.
    Conservative,
    /// The mean of the two; conserves kinetic energy exactly for any field.
    SkewSymmetric,
}

/// Writes the advection term `N(u)` in the chosen `form` into `out` (overwritten).
///
/// On a grid with a bounded axis this runs the index-based [`general`](super::general) path:
/// tangential components and the outflow normal component are read through their ghost rules,
/// the stored boundary faces are read as they are, and the boundary faces of prescribed sides
/// get 0.
///
/// # Panics
/// If a component of `u` or `out` does not have the face shape of `grid`.
#[track_caller]
pub fn advection<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    form: AdvectionForm,
    out: &mut FaceVector<D>,
) {
    if !grid.is_periodic() {
        return super::general::advection(grid, u, form, out);
    }
    check_pair(grid, u, out);
    with_term(form, grid.h(), RowSweep { grid, u, out });
}

/// Checks that every component of the input and output has the face shape of `grid`.
#[track_caller]
pub(crate) fn check_pair<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, out: &FaceVector<D>) {
    for d in 0..D {
        check_face(grid, u.component(d));
        check_face(grid, out.component(d));
    }
}

/// A loop over the output faces that evaluates the advection term from a point formula
/// `term(V-, V+, u-, u, u+)` (see the [module docs](self)). The row path and the
/// [`general`](super::general) path implement it, so the formulas of the forms are written
/// once, in [`with_term`].
pub(crate) trait Sweep {
    /// Runs the loop with the point formula `term`.
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy);
}

/// Runs `sweep` with the point formula of `form` on a grid of spacing `h`.
pub(crate) fn with_term(form: AdvectionForm, h: f64, sweep: impl Sweep) {
    let half_ih = 0.5 * (1.0 / h);
    match form {
        AdvectionForm::Conservative => {
            sweep.run(|vm, vp, um, u0, up| (vp * (up + u0) - vm * (u0 + um)) * half_ih)
        }
        AdvectionForm::Advective => {
            sweep.run(|vm, vp, um, u0, up| (vp * (up - u0) + vm * (u0 - um)) * half_ih)
        }
        AdvectionForm::SkewSymmetric => {
            sweep.run(|vm, vp, um, _u0, up| (vp * up - vm * um) * half_ih)
        }
    }
}

/// The mean of two values: the interpolation of the advecting velocities `V` and `W`.
#[inline(always)]
pub(crate) fn mean(a: f64, b: f64) -> f64 {
    0.5 * (a + b)
}

/// The row-wise sweep of a periodic grid.
struct RowSweep<'a, const D: usize> {
    grid: &'a Grid<D>,
    u: &'a FaceVector<D>,
    out: &'a mut FaceVector<D>,
}

impl<const D: usize> Sweep for RowSweep<'_, D> {
    #[inline(always)]
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy) {
        advect(self.grid, self.u, self.out, term);
    }
}

#[inline(always)]
fn advect<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    out: &mut FaceVector<D>,
    term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy,
) {
    // All components share one shape on a periodic grid; one sweep over the rows computes every
    // output component, so each input row is brought into cache once per sweep.
    let rows = Rows::new(grid, out.component(0).shape());
    let bnd = rows.last_boundary();
    let n = rows.len();
    let outs = out.components_mut();
    rows.for_each(|outer, start| {
        let row = |x, s| rows.row(x, outer, s);
        for (a, oa) in outs.iter_mut().enumerate() {
            let ua = u.component(a).as_slice();
            let orow = &mut oa.as_mut_slice()[start..start + n];
            orow.fill(0.0);
            let (zero, ma) = ([0; D], unit(a, -1));
            for b in 0..D {
                let (pb, mb) = (unit(b, 1), unit(b, -1));
                let ins = [row(ua, mb), row(ua, zero), row(ua, pb)];
                if b == a {
                    row_apply(bnd, orow, ins, |o, [um, u0, up]| {
                        let (vm, vp) = (mean(um, u0), mean(u0, up));
                        *o += term(vm, vp, um, u0, up);
                    });
                } else {
                    let ub = u.component(b).as_slice();
                    let ins = [
                        ins[0],
                        ins[1],
                        ins[2],
                        row(ub, zero),
                        row(ub, ma),
                        row(ub, pb),
                        row(ub, add(pb, ma)),
                    ];
                    row_apply(bnd, orow, ins, |o, [um, u0, up, v0, vma, vb, vbma]| {
                        let (vm, vp) = (mean(v0, vma), mean(vb, vbma));
                        *o += term(vm, vp, um, u0, up);
                    });
                }
            }
        }
    });
}
