//! The advection term `N(u) ~ (u . grad) u` on the MAC grid: three centred second-order forms
//! and two upwind-biased ones.
//!
//! ## The centred forms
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
//!
//! ## The upwind-biased forms
//!
//! [`Upwind3`](AdvectionForm::Upwind3) is the conservative flux form with the advected
//! velocity at each control-volume face reconstructed by Leonard's QUICK (quadratic upstream
//! interpolation, Comput. Methods Appl. Mech. Eng. 19 (1979) 59): the quadratic through the two
//! samples beside the face and the next one upstream. Along `b` the samples `u_a[i + k e_b]`
//! are `h` apart and the b-faces of the a-control volumes lie midway between consecutive ones,
//! so one 1D reconstruction serves every pair `(a, b)`. For the face between the samples
//! `u_k = u_a[i + k e_b]` and `u_(k+1)` (the upper face of the control volume is `k = 0`, the
//! lower one `k = -1`), with the advecting velocity `V` of that face (`V+` or `V-` above, the
//! centred average):
//!
//! ```text
//!   F = V phi,    phi = (-u_(k-1) + 9 u_k + 9 u_(k+1) - u_(k+2)) / 16           centred cubic
//!                     + sign(V) (u_(k+2) - 3 u_(k+1) + 3 u_k - u_(k-1)) / 16    upwind bias
//!
//!   phi = (-u_(k-1) + 6 u_k + 3 u_(k+1)) / 8     if V > 0  (upstream is the lower side)
//!   phi = (3 u_k + 6 u_(k+1) - u_(k+2)) / 8      if V < 0
//!
//!   Upwind3   N_a[i] = sum_b (F(k = 0) - F(k = -1)) / h                      ~ div(u u_a)
//! ```
//!
//! `V` is positive when it points along `+e_b`; at `V = 0` the flux is 0 whatever `phi`. The
//! reconstruction is exact for quadratics and its error is `sign(V) h^3 u_a''' / 16`: third
//! order. The flux `V phi` is therefore `V` (a centred average, error `h^2 u_b'' / 8`) times a
//! third-order value, and its difference across the control volume is the midpoint rule; the
//! term as a whole is second-order accurate for `div(u u_a)`, like the centred forms, while the
//! upwind part adds the hyperviscosity `-(h^3 / 16) d_b(|V| d_b^3 u_a)` to `du/dt`, the only
//! dissipation of the form. Being a flux difference, the form conserves momentum exactly:
//! `sum N_a h^D = 0` on a periodic grid for any field.
//!
//! It is *not* energy conserving, and not strictly dissipative either. The upwind part
//! removes energy, most from the grid scales: for a constant `V` it adds exactly
//! `|V| / 16 sum (d^2 u)^2 h^(D-1)` to `<u, N(u)>` (`d^2` the undivided second difference
//! along `b`), `O(h^3)` on a smooth field. The centred cubic paired with the two-point average
//! `V` (no longer Morinishi's energy-conserving pair) leaves an exchange of either sign that is
//! odd in `u` and `O(h^2)`: it adds `-(h^2/16) sum_(a,b) int d_b u_b (d_b u_a)^2` to
//! `<u, N(u)>` in the continuum limit (checked to 0.4% at `256^2`). So grid-scale and
//! under-resolved fields lose energy (in the tests, every random divergence-free field and
//! every smooth one on coarse grids: relative rates
//! `-<u, N> / (|u|^2 max |u|)` from `-1e-4` to `-2`), while a well-resolved field can gain a
//! little (`+1e-4` for a field built on a wavevector triad at `256^2`, `+4e-6` for one of six
//! random smooth fields at `128^2`). In an under-resolved run, the case this form is for, the
//! dissipation dominates: the energy of the tests' double shear layer decreases in every step.
//!
//! [`Upwind3Limited`](AdvectionForm::Upwind3Limited) bounds QUICK to Sweby's TVD region: with
//! the upstream sample `uc`, the next one upstream `uu`, the downstream one `ud` and
//! `r = (ud - uc) / (uc - uu)`, `phi = uc + psi(r) (uc - uu) / 2` and
//! `psi(r) = max(0, min(2 r, (1 + 3 r) / 4, 2))` (QUICK is `psi = (1 + 3 r) / 4`, used for
//! `1/5 <= r <= 7/3`; this is the construction of Koren's limiter applied to QUICK). At an
//! extremum (`r <= 0`) it is first-order upwind, so a face value never leaves the range of its
//! two neighbours, at the price of clipping smooth peaks.
//!
//! ### Next to a bounded side
//!
//! The reconstruction needs two samples on each side of a face; the general path can read one
//! ghost beyond a bounded side (none beyond a boundary face of a prescribed normal velocity).
//! Where a face's stencil `k - 1 ..= k + 2` reaches further, that face takes the centred flux
//! `V (u_k + u_(k+1)) / 2` of the conservative form instead. These are, per bounded axis `b`:
//!
//! - for a tangential component, the face on the boundary itself: there
//!   `(u_(-1) + u_0) / 2` is exactly the boundary value the ghost closure stands for (0 at
//!   no-slip and inflow sides, `u_0` at free-slip and outflow ones), and `V` is the normal
//!   velocity of the side (0 at walls);
//! - for the normal component `u_b`, the faces at the first and last cell centres (between the
//!   boundary face and the first interior face), and on an outflow side the ghost cell beyond
//!   it, where the other forms also use the mirror `u[-1] = u[1]`.
//!
//! Why centred and not first-order upwind: the centred flux is second order, consistent with
//! the linear (second-order) ghost closures the face values come from; first-order upwind would
//! add an `O(h)` numerical viscosity `|V| h / 2` in the boundary rows, where an inflow profile
//! or the wall shear is to be kept; and the rows are one cell thick, so the upwinding of the
//! interior still controls the grid-scale modes. The price is a jump of the interpolation error
//! from `h^3` (QUICK faces) to `h^2 u''/8` (the fallback face), which the flux difference turns
//! into an `O(h)` local truncation error in the adjacent rows. At a no-slip wall the normal
//! velocity vanishes quadratically, so the flux through these faces is `O(h^2)` small and the
//! term stays second order up to the wall (measured); next to an inflow side (the first
//! interior face of the normal component) and an outflow side (the tangential components) it
//! is first order in max norm there, second order two rows away and `~1.8` in L2 (measured,
//! `tests/bounded_accuracy.rs`).
//!
//! ## Which form to use
//!
//! - `SkewSymmetric`: the default for resolved flows (cell Reynolds number `|u| h / nu` up to
//!   order 10): energy conserving for any field, no numerical dissipation, cheapest.
//! - `Upwind3`: under-resolved flows at high Reynolds number (cell Reynolds number in the
//!   hundreds, a heart at human Reynolds number on a coarse grid), where the centred forms grow
//!   grid-scale wiggles; it damps them with a third-order (`h^3 |V|`) hyperviscosity. About
//!   twice the cost of `SkewSymmetric` (the `grid_ops` bench). It does not lift the explicit
//!   time-step limit: the advective Courant number must stay small (0.2 for the initial
//!   speed is safe with Adams–Bashforth 2 in the tests' shear layer; at 0.3 the centred run
//!   blows up and `Upwind3` does not, at 0.4 both do on the thin layer at `64^2`).
//! - `Upwind3Limited`: sharp fronts where overshoots must not appear; it clips smooth extrema
//!   to first order (first order in max norm, `3/2` in L2 on smooth fields), so it is more
//!   dissipative than `Upwind3`, and about four times the cost of `SkewSymmetric`.
//! - `Advective` and `Conservative`: for comparisons; on a discretely divergence-free field the
//!   three centred forms coincide.

use super::check_face;
use super::rows::{Rows, add, row_apply, unit};
use super::upwind::{limited_quick_flux, quick_flux};
use crate::field::FaceVector;
use crate::grid::Grid;

/// Which discrete form of the advection term to use (see the [module docs](self), which also
/// say [when to use which](self#which-form-to-use)).
///
/// The three centred forms are second order and non-dissipative; for resolved flows use
/// `SkewSymmetric`. The upwind forms are second order too but damp the grid scales; use
/// `Upwind3` for under-resolved flows at high cell Reynolds number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AdvectionForm {
    /// `u . grad u`: interpolated advecting velocity times centred differences.
    Advective,
    /// `div(u u)`: differences of interpolated fluxes; conserves momentum exactly.
    Conservative,
    /// The mean of the two; conserves kinetic energy exactly for any field.
    SkewSymmetric,
    /// `div(u u)` with the advected velocity at each control-volume face reconstructed by
    /// QUICK (third-order upwind-biased interpolation, upstream side from the sign of the
    /// centred advecting velocity); conserves momentum exactly and damps the grid scales.
    /// Centred flux at the faces next to a bounded side where the stencil does not fit.
    Upwind3,
    /// `Upwind3` with the reconstruction bounded by a TVD limiter (first-order upwind at
    /// extrema): no overshoots of the face values, more dissipation.
    Upwind3Limited,
}

/// Writes the advection term `N(u)` in the chosen `form` into `out` (overwritten).
///
/// On a grid with a bounded axis this runs the index-based [`general`](super::general) path:
/// tangential components and the outflow normal component are read through their ghost rules,
/// the stored boundary faces are read as they are, and the boundary faces of prescribed sides
/// get 0; the upwind forms take the centred flux at the faces where their stencil would reach
/// beyond one ghost (see [next to a bounded side](self#next-to-a-bounded-side)).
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
/// `term(V-, V+, u-, u, u+)` of a centred form, or from the face flux `flux(V, [u; 4])` of an
/// upwind one (see the [module docs](self)). The row path and the [`general`](super::general)
/// path implement it, so the formulas of the forms are written once, in [`with_term`].
pub(crate) trait Sweep {
    /// Runs the loop with the point formula `term`.
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy + Sync);

    /// Runs the loop of a flux form: `N_a[i] = sum_b (flux(V+, [u_(-1), u_0, u_1, u_2]) -
    /// flux(V-, [u_(-2), u_(-1), u_0, u_1])) * ih` with `u_k = u_a[i + k e_b]`.
    fn run_flux(self, flux: impl Fn(f64, [f64; 4]) -> f64 + Copy + Sync, ih: f64);
}

/// Runs `sweep` with the point formula of `form` on a grid of spacing `h`.
pub(crate) fn with_term(form: AdvectionForm, h: f64, sweep: impl Sweep) {
    let half_ih = 0.5 * (1.0 / h);
    match form {
        AdvectionForm::Upwind3 => sweep.run_flux(quick_flux, 1.0 / h),
        AdvectionForm::Upwind3Limited => sweep.run_flux(limited_quick_flux, 1.0 / h),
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

/// How the term of direction `b` enters an output value: the first (`b = 0`) is written, the
/// others are added, so the output needs no zeroing pass.
#[inline(always)]
fn accumulate(b: usize) -> impl Fn(&mut f64, f64) + Copy {
    let first = b == 0;
    move |o, t| *o = if first { t } else { *o + t }
}

/// The row-wise sweep of a periodic grid.
struct RowSweep<'a, const D: usize> {
    grid: &'a Grid<D>,
    u: &'a FaceVector<D>,
    out: &'a mut FaceVector<D>,
}

impl<const D: usize> Sweep for RowSweep<'_, D> {
    #[inline(always)]
    fn run(self, term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy + Sync) {
        advect(self.grid, self.u, self.out, term);
    }

    #[inline(always)]
    fn run_flux(self, flux: impl Fn(f64, [f64; 4]) -> f64 + Copy + Sync, ih: f64) {
        advect_flux(self.grid, self.u, self.out, flux, ih);
    }
}

#[inline(always)]
fn advect<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    out: &mut FaceVector<D>,
    term: impl Fn(f64, f64, f64, f64, f64) -> f64 + Copy + Sync,
) {
    // All components share one shape on a periodic grid; each output component is one
    // parallel sweep over its rows.
    let rows = Rows::new(grid, out.component(0).shape());
    let bnd = rows.last_boundary();
    for (a, oa) in out.components_mut().iter_mut().enumerate() {
        let ua = u.component(a).as_slice();
        rows.par_for_each_mut(oa.as_mut_slice(), |outer, _, orow| {
            let row = |x, s| rows.row(x, outer, s);
            let (zero, ma) = ([0; D], unit(a, -1));
            for b in 0..D {
                let put = accumulate(b);
                let (pb, mb) = (unit(b, 1), unit(b, -1));
                let ins = [row(ua, mb), row(ua, zero), row(ua, pb)];
                if b == a {
                    row_apply(bnd, orow, ins, |o, [um, u0, up]| {
                        let (vm, vp) = (mean(um, u0), mean(u0, up));
                        put(o, term(vm, vp, um, u0, up));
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
                        put(o, term(vm, vp, um, u0, up));
                    });
                }
            }
        });
    }
}

/// The row sweep of a flux form: five samples of `u_a` along each direction `b`.
#[inline(always)]
fn advect_flux<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    out: &mut FaceVector<D>,
    flux: impl Fn(f64, [f64; 4]) -> f64 + Copy + Sync,
    ih: f64,
) {
    let rows = Rows::new(grid, out.component(0).shape());
    let bnd = rows.last_boundary();
    for (a, oa) in out.components_mut().iter_mut().enumerate() {
        let ua = u.component(a).as_slice();
        rows.par_for_each_mut(oa.as_mut_slice(), |outer, _, orow| {
            let row = |x, s| rows.row(x, outer, s);
            let (zero, ma) = ([0; D], unit(a, -1));
            for b in 0..D {
                let put = accumulate(b);
                let s: [_; 5] = std::array::from_fn(|q| row(ua, unit(b, q as isize - 2)));
                let pb = unit(b, 1);
                let diff = move |vm, vp, [m2, m1, u0, p1, p2]: [f64; 5]| {
                    (flux(vp, [m1, u0, p1, p2]) - flux(vm, [m2, m1, u0, p1])) * ih
                };
                if b == a {
                    row_apply(bnd, orow, s, |o, us: [f64; 5]| {
                        put(o, diff(mean(us[1], us[2]), mean(us[2], us[3]), us));
                    });
                } else {
                    let ub = u.component(b).as_slice();
                    let ins = [
                        s[0],
                        s[1],
                        s[2],
                        s[3],
                        s[4],
                        row(ub, zero),
                        row(ub, ma),
                        row(ub, pb),
                        row(ub, add(pb, ma)),
                    ];
                    row_apply(
                        bnd,
                        orow,
                        ins,
                        |o, [m2, m1, u0, p1, p2, v0, vma, vb, vbma]| {
                            put(o, diff(mean(v0, vma), mean(vb, vbma), [m2, m1, u0, p1, p2]));
                        },
                    );
                }
            }
        });
    }
}
