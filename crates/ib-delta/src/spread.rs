//! Spreading `S`: Lagrangian point values to a grid density, `f(x) += sum_k F_k delta_h(x - X_k)`.
//!
//! Large spreads run on the rayon pool, slab by slab of a fixed decomposition of the grid
//! ([`crate::slabs`]): the result is bit-identical for any number of threads. The point loop
//! is one, [`SlabLoop::run`], whether it covers all points on the whole field (the plain
//! serial loop, small problems) or one slab's points on that slab's window. Scattered points
//! are first copied, with their values, into tile order ([`crate::bins`]).

use crate::bins::with_values;
use crate::clearance::Geometry;
use crate::frame::{ScalarFrame, VectorFrame, VectorStencil};
use crate::kernel::Kernel;
use crate::kind::{KernelKind, dispatch};
use crate::simd::{Isa, Op};
use crate::slabs::{Placement, SlabLoop, Whole, with_plan};
use ib_grid::{CellField, FaceField, FaceVector, Grid, Location};
use std::marker::PhantomData;
use std::ops::Range;

/// Spreads point vectors (forces) onto the faces as a density (force per volume), **adding**
/// to `f`: for each component `d`, on the faces normal to `d`,
/// `f_d(x_face) += sum_k values[k][d] delta_h(x_face - x[k])`, with
/// `delta_h(y) = prod_e phi(y_e / h) / h`.
///
/// The adjoint of [`crate::interpolate_vector`]: `<S F, u>_h = sum_k F_k . (J u)_k` where
/// `<a, b>_h = sum_faces a . b h^D` is [`FaceVector::dot`] with the cell volume.
///
/// # Panics
/// If `x` and `values` differ in length, if `f` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know (see [`crate::check_support`]), or if a
/// point breaks the clearance rule along a bounded axis (closer than `W h / 2` to a wall,
/// outside the domain or non-finite there; [`crate::check_clearance`] reports such points as
/// an error and must be called first). Along periodic axes every position is accepted.
#[track_caller]
pub fn spread_vector<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[[f64; D]],
    f: &mut FaceVector<D>,
) {
    dispatch!(kernel, spread_vector_with, D, (grid, x, values, f))
}

/// [`spread_vector`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`spread_vector`].
#[track_caller]
pub fn spread_vector_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[[f64; D]],
    f: &mut FaceVector<D>,
) {
    assert_eq!(
        x.len(),
        values.len(),
        "spread_vector: {} points but {} values",
        x.len(),
        values.len()
    );
    let frame = VectorFrame::new(grid);
    frame.geo.assert_clear::<W>(K::NAME, x);
    for d in 0..D {
        assert_eq!(
            f.component(d).shape(),
            frame.shapes[d],
            "spread_vector: component {d} of the field is not shaped for this grid"
        );
    }
    let planes = frame.shapes.map(|s| s[0]);
    let comps = f.components_mut().each_mut().map(|c| c.as_mut_slice());
    with_values(grid, &frame.geo, x, values, |x, values| {
        let lp = SpreadVector::<K, W, D> {
            isa: Isa::current(),
            frame: &frame,
            x,
            values,
            scale: 1.0 / grid.cell_volume(),
            kernel: PhantomData,
        };
        run_slabs(grid, &frame.geo, W, x, comps, planes, &lp);
    });
}

/// Spreads the points `x` with `lp` into the `C` arrays `data` (`planes[c]` planes along axis
/// 0), slab by slab when [`with_plan`] gives a plan, else by the plain serial loop.
fn run_slabs<const D: usize, const C: usize, L: SlabLoop<C>>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    width: usize,
    x: &[[f64; D]],
    data: [&mut [f64]; C],
    planes: [usize; C],
    lp: &L,
) {
    with_plan(grid, geo, width, x, |plan| match plan {
        Some(plan) => plan.spread(data, planes, lp),
        None => lp.run(std::iter::once(0..x.len()), data, Whole),
    });
}

/// The point loop of [`spread_vector_with`]: the `D` output arrays are the components.
struct SpreadVector<'a, K, const W: usize, const D: usize> {
    isa: Isa,
    frame: &'a VectorFrame<D>,
    x: &'a [[f64; D]],
    values: &'a [[f64; D]],
    scale: f64,
    kernel: PhantomData<K>,
}

impl<K: Kernel<W>, const W: usize, const D: usize> SlabLoop<D> for SpreadVector<'_, K, W, D> {
    fn run<I: Iterator<Item = Range<usize>>, P: Placement>(
        &self,
        points: I,
        comps: [&mut [f64]; D],
        place: P,
    ) {
        self.isa.run(SpreadVectorOp {
            lp: self,
            points,
            comps,
            place,
        });
    }
}

/// [`SpreadVector`] over some points and arrays, as an [`Op`].
struct SpreadVectorOp<'a, 'b, K, I, P, const W: usize, const D: usize> {
    lp: &'a SpreadVector<'a, K, W, D>,
    points: I,
    comps: [&'b mut [f64]; D],
    place: P,
}

impl<K: Kernel<W>, I: Iterator<Item = Range<usize>>, P: Placement, const W: usize, const D: usize>
    Op for SpreadVectorOp<'_, '_, K, I, P, W, D>
{
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let Self {
            lp,
            points,
            mut comps,
            place,
        } = self;
        let (frame, scale) = (lp.frame, lp.scale);
        for (xk, vk) in points.flat_map(|r| lp.x[r.clone()].iter().zip(&lp.values[r])) {
            let st = frame.stencil::<K, W>(xk);
            // One call per component with a constant `d` (see `VectorStencil::component`).
            match D {
                2 => {
                    spread_component(frame, &st, &mut comps, vk, scale, place, 0);
                    spread_component(frame, &st, &mut comps, vk, scale, place, 1);
                }
                3 => {
                    spread_component(frame, &st, &mut comps, vk, scale, place, 0);
                    spread_component(frame, &st, &mut comps, vk, scale, place, 1);
                    spread_component(frame, &st, &mut comps, vk, scale, place, 2);
                }
                _ => (0..D)
                    .for_each(|d| spread_component(frame, &st, &mut comps, vk, scale, place, d)),
            }
        }
    }
}

#[inline(always)]
fn spread_component<P: Placement, const W: usize, const D: usize>(
    frame: &VectorFrame<D>,
    st: &VectorStencil<W, D>,
    comps: &mut [&mut [f64]; D],
    vk: &[f64; D],
    scale: f64,
    place: P,
    d: usize,
) {
    place.scatter(
        comps[d],
        &frame.shapes[d],
        st.component(d),
        vk[d] * scale,
        d,
    );
}

/// Spreads point scalars (masses, sources) onto the cell centres as a density, **adding** to
/// `f`: `f(x_cell) += sum_k values[k] delta_h(x_cell - x[k])`.
///
/// The adjoint of [`crate::interpolate_cell`] with the inner product `sum_cells a b h^D`.
///
/// # Panics
/// If `x` and `values` differ in length, if `f` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know, or if a point breaks the clearance
/// rule along a bounded axis (see [`crate::check_clearance`]).
#[track_caller]
pub fn spread_cell<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[f64],
    f: &mut CellField<D>,
) {
    dispatch!(kernel, spread_cell_with, D, (grid, x, values, f))
}

/// [`spread_cell`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`spread_cell`].
#[track_caller]
pub fn spread_cell_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[f64],
    f: &mut CellField<D>,
) {
    let shape = f.shape();
    spread_scalar::<K, W, D>(grid, Location::Cell, shape, x, values, f.as_mut_slice());
}

/// Spreads point scalars onto the faces normal to `f.axis()` as a density, **adding** to
/// `f`: `f(x_face) += sum_k values[k] delta_h(x_face - x[k])`.
///
/// The adjoint of [`crate::interpolate_face`] with the inner product `sum_faces a b h^D`.
///
/// # Panics
/// If `x` and `values` differ in length, if `f` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know, or if a point breaks the clearance
/// rule along a bounded axis (see [`crate::check_clearance`]).
#[track_caller]
pub fn spread_face<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[f64],
    f: &mut FaceField<D>,
) {
    dispatch!(kernel, spread_face_with, D, (grid, x, values, f))
}

/// [`spread_face`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`spread_face`].
#[track_caller]
pub fn spread_face_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    x: &[[f64; D]],
    values: &[f64],
    f: &mut FaceField<D>,
) {
    let (loc, shape) = (f.location(), f.shape());
    spread_scalar::<K, W, D>(grid, loc, shape, x, values, f.as_mut_slice());
}

#[track_caller]
fn spread_scalar<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    loc: Location,
    shape: [usize; D],
    x: &[[f64; D]],
    values: &[f64],
    data: &mut [f64],
) {
    assert_eq!(
        x.len(),
        values.len(),
        "spread: {} points but {} values",
        x.len(),
        values.len()
    );
    let frame = ScalarFrame::new(grid, loc);
    frame.geo.assert_clear::<W>(K::NAME, x);
    assert_eq!(
        shape, frame.shape,
        "spread: the {loc:?} field is not shaped for this grid"
    );
    with_values(grid, &frame.geo, x, values, |x, values| {
        let lp = SpreadScalar::<K, W, D> {
            isa: Isa::current(),
            frame: &frame,
            x,
            values,
            scale: 1.0 / grid.cell_volume(),
            kernel: PhantomData,
        };
        run_slabs(grid, &frame.geo, W, x, [data], [frame.shape[0]], &lp);
    });
}

/// The point loop of the scalar spreads: one output array.
struct SpreadScalar<'a, K, const W: usize, const D: usize> {
    isa: Isa,
    frame: &'a ScalarFrame<D>,
    x: &'a [[f64; D]],
    values: &'a [f64],
    scale: f64,
    kernel: PhantomData<K>,
}

impl<K: Kernel<W>, const W: usize, const D: usize> SlabLoop<1> for SpreadScalar<'_, K, W, D> {
    fn run<I: Iterator<Item = Range<usize>>, P: Placement>(
        &self,
        points: I,
        [data]: [&mut [f64]; 1],
        place: P,
    ) {
        self.isa.run(SpreadScalarOp {
            lp: self,
            points,
            data,
            place,
        });
    }
}

/// [`SpreadScalar`] over some points and one array, as an [`Op`].
struct SpreadScalarOp<'a, 'b, K, I, P, const W: usize, const D: usize> {
    lp: &'a SpreadScalar<'a, K, W, D>,
    points: I,
    data: &'b mut [f64],
    place: P,
}

impl<K: Kernel<W>, I: Iterator<Item = Range<usize>>, P: Placement, const W: usize, const D: usize>
    Op for SpreadScalarOp<'_, '_, K, I, P, W, D>
{
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let Self {
            lp,
            points,
            data,
            place,
        } = self;
        let frame = lp.frame;
        for (xk, vk) in points.flat_map(|r| lp.x[r.clone()].iter().zip(&lp.values[r])) {
            let st = frame.stencil::<K, W>(xk);
            place.scatter(data, &frame.shape, st.each_ref(), vk * lp.scale, 0);
        }
    }
}
