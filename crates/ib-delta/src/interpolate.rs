//! Interpolation `J`: grid values at Lagrangian points, `U_k = sum_x u(x) delta_h(x - X_k) h^D`.
//!
//! Every point's value is computed on its own, so large interpolations run on the rayon pool
//! in chunks of [`CHUNK`] points ([`in_chunks`]); each value is the same sum whichever task
//! computes it, so the result is bit-identical for any number of threads and to the serial
//! loop. The tasks run the loop with the instruction set choice of the calling thread
//! ([`Isa`]). In 3D, scattered points are visited in tile order ([`crate::bins`]), each
//! value written back to its own point: the same sums, the same bits. Within a chunk the
//! points go in blocks of eight whose stencils are computed together ([`crate::block`]), each
//! value again the same bits as the point's alone.

use crate::bins::with_outputs;
use crate::block::{blocks, each_lane, lane};
use crate::clearance::Geometry;
use crate::frame::{ScalarFrame, VectorFrame, VectorStencil};
use crate::kernel::Kernel;
use crate::kind::{KernelKind, dispatch};
use crate::simd::{Isa, Op};
use crate::stencil::gather;
use ib_grid::{CellField, FaceField, FaceVector, Grid, Location};
use rayon::prelude::*;
use std::marker::PhantomData;

/// Points per task of a parallel interpolation; at most this many run as one serial loop.
const CHUNK: usize = 1024;

/// Runs `body` on the points `x` and their outputs `out` (in tile order when they are
/// scattered, [`with_outputs`]): at once for up to [`CHUNK`] points, else in chunks of
/// [`CHUNK`] on the rayon pool.
fn in_chunks<T: Send + Copy + 'static, const D: usize>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    x: &[[f64; D]],
    out: &mut [T],
    body: impl Fn(&[[f64; D]], &mut [T]) + Sync,
) {
    with_outputs(grid, geo, x, out, |x, out| {
        if x.len() <= CHUNK {
            body(x, out);
        } else {
            x.par_chunks(CHUNK)
                .zip(out.par_chunks_mut(CHUNK))
                .for_each(|(x, out)| body(x, out));
        }
    });
}

/// Interpolates a face vector (velocity) at the points, **overwriting** `out`:
/// `out[k][d] = sum_faces u_d(x_face) delta_h(x_face - x[k]) h^D`, each component from its own
/// faces.
///
/// The adjoint of [`crate::spread_vector`]; constants are reproduced exactly by every kernel,
/// linear fields by the kernels whose first moment vanishes (all but the cosine kernel).
///
/// # Panics
/// If `x` and `out` differ in length, if `u` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know (see [`crate::check_support`]), or if a
/// point breaks the clearance rule along a bounded axis (closer than `W h / 2` to a wall,
/// outside the domain or non-finite there; [`crate::check_clearance`] reports such points as
/// an error and must be called first). Along periodic axes every position is accepted.
#[track_caller]
pub fn interpolate_vector<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    u: &FaceVector<D>,
    x: &[[f64; D]],
    out: &mut [[f64; D]],
) {
    dispatch!(kernel, interpolate_vector_with, D, (grid, u, x, out))
}

/// [`interpolate_vector`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`interpolate_vector`].
#[track_caller]
pub fn interpolate_vector_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    x: &[[f64; D]],
    out: &mut [[f64; D]],
) {
    assert_eq!(
        x.len(),
        out.len(),
        "interpolate_vector: {} points but {} outputs",
        x.len(),
        out.len()
    );
    let frame = VectorFrame::new(grid);
    frame.geo.assert_clear::<W>(K::NAME, x);
    for d in 0..D {
        assert_eq!(
            u.component(d).shape(),
            frame.shapes[d],
            "interpolate_vector: component {d} of the field is not shaped for this grid"
        );
    }
    let comps = u.components().each_ref().map(|c| c.as_slice());
    let isa = Isa::current();
    in_chunks(grid, &frame.geo, x, out, |x, out| {
        isa.run(InterpolateVector::<K, W, D> {
            frame: &frame,
            comps: &comps,
            x,
            out,
            kernel: PhantomData,
        })
    });
}

/// The point loop of [`interpolate_vector_with`] over any range of points.
struct InterpolateVector<'a, K, const W: usize, const D: usize> {
    frame: &'a VectorFrame<D>,
    comps: &'a [&'a [f64]; D],
    x: &'a [[f64; D]],
    out: &'a mut [[f64; D]],
    kernel: PhantomData<K>,
}

impl<K: Kernel<W>, const W: usize, const D: usize> Op for InterpolateVector<'_, K, W, D> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let Self {
            frame,
            comps,
            x,
            out,
            ..
        } = self;
        interpolate_vector_points::<K, W, D>(frame, comps, x, out);
    }
}

#[inline(always)]
fn interpolate_vector_points<K: Kernel<W>, const W: usize, const D: usize>(
    frame: &VectorFrame<D>,
    comps: &[&[f64]; D],
    x: &[[f64; D]],
    out: &mut [[f64; D]],
) {
    for (k, block, count) in blocks(x) {
        let st = frame.stencils::<K, W>(&block);
        let out = &mut out[k..][..count];
        each_lane!(count, |l| {
            let (st, ok) = (&st.lane(l), &mut out[l]);
            // One call per component with a constant `d` (see `VectorStencil::component`).
            match D {
                2 => {
                    ok[0] = gather_component(frame, st, comps, 0);
                    ok[1] = gather_component(frame, st, comps, 1);
                }
                3 => {
                    ok[0] = gather_component(frame, st, comps, 0);
                    ok[1] = gather_component(frame, st, comps, 1);
                    ok[2] = gather_component(frame, st, comps, 2);
                }
                _ => (0..D).for_each(|d| ok[d] = gather_component(frame, st, comps, d)),
            }
        });
    }
}

#[inline(always)]
fn gather_component<const W: usize, const D: usize>(
    frame: &VectorFrame<D>,
    st: &VectorStencil<W, D>,
    comps: &[&[f64]; D],
    d: usize,
) -> f64 {
    gather(comps[d], &frame.shapes[d], st.component(d))
}

/// Interpolates a cell-centred scalar at the points, **overwriting** `out`:
/// `out[k] = sum_cells c(x_cell) delta_h(x_cell - x[k]) h^D`. The adjoint of
/// [`crate::spread_cell`].
///
/// # Panics
/// If `x` and `out` differ in length, if `c` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know, or if a point breaks the clearance
/// rule along a bounded axis (see [`crate::check_clearance`]).
#[track_caller]
pub fn interpolate_cell<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    c: &CellField<D>,
    x: &[[f64; D]],
    out: &mut [f64],
) {
    dispatch!(kernel, interpolate_cell_with, D, (grid, c, x, out))
}

/// [`interpolate_cell`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`interpolate_cell`].
#[track_caller]
pub fn interpolate_cell_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    c: &CellField<D>,
    x: &[[f64; D]],
    out: &mut [f64],
) {
    interpolate_scalar::<K, W, D>(grid, Location::Cell, c.shape(), c.as_slice(), x, out);
}

/// Interpolates a scalar on the faces normal to `u.axis()` at the points, **overwriting**
/// `out`: `out[k] = sum_faces u(x_face) delta_h(x_face - x[k]) h^D`. The adjoint of
/// [`crate::spread_face`].
///
/// # Panics
/// If `x` and `out` differ in length, if `u` is not shaped for `grid`, or if an axis of
/// `grid` has a boundary kind this crate does not know, or if a point breaks the clearance
/// rule along a bounded axis (see [`crate::check_clearance`]).
#[track_caller]
pub fn interpolate_face<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    u: &FaceField<D>,
    x: &[[f64; D]],
    out: &mut [f64],
) {
    dispatch!(kernel, interpolate_face_with, D, (grid, u, x, out))
}

/// [`interpolate_face`] with the kernel chosen at compile time.
///
/// # Panics
/// As [`interpolate_face`].
#[track_caller]
pub fn interpolate_face_with<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    u: &FaceField<D>,
    x: &[[f64; D]],
    out: &mut [f64],
) {
    interpolate_scalar::<K, W, D>(grid, u.location(), u.shape(), u.as_slice(), x, out);
}

#[track_caller]
fn interpolate_scalar<K: Kernel<W>, const W: usize, const D: usize>(
    grid: &Grid<D>,
    loc: Location,
    shape: [usize; D],
    data: &[f64],
    x: &[[f64; D]],
    out: &mut [f64],
) {
    assert_eq!(
        x.len(),
        out.len(),
        "interpolate: {} points but {} outputs",
        x.len(),
        out.len()
    );
    let frame = ScalarFrame::new(grid, loc);
    frame.geo.assert_clear::<W>(K::NAME, x);
    assert_eq!(
        shape, frame.shape,
        "interpolate: the {loc:?} field is not shaped for this grid"
    );
    let isa = Isa::current();
    in_chunks(grid, &frame.geo, x, out, |x, out| {
        isa.run(InterpolateScalar::<K, W, D> {
            frame: &frame,
            data,
            x,
            out,
            kernel: PhantomData,
        })
    });
}

/// The point loop of the scalar interpolations.
struct InterpolateScalar<'a, K, const W: usize, const D: usize> {
    frame: &'a ScalarFrame<D>,
    data: &'a [f64],
    x: &'a [[f64; D]],
    out: &'a mut [f64],
    kernel: PhantomData<K>,
}

impl<K: Kernel<W>, const W: usize, const D: usize> Op for InterpolateScalar<'_, K, W, D> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let Self {
            frame,
            data,
            x,
            out,
            ..
        } = self;
        for (k, block, count) in blocks(x) {
            let st = frame.stencils::<K, W>(&block);
            let out = &mut out[k..][..count];
            each_lane!(count, |l| {
                out[l] = gather(data, &frame.shape, lane(&st, l).each_ref());
            });
        }
    }
}
