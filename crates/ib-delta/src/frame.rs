//! What the point loops need to know about the grid, gathered once per call.

use crate::clearance::Geometry;
use crate::kernel::Kernel;
use crate::stencil::AxisStencil;
use ib_grid::{Grid, Location};

/// Grid geometry for quantities at one [`Location`].
#[derive(Clone, Debug)]
pub(crate) struct ScalarFrame<const D: usize> {
    /// Origin, spacing and boundary kinds (the clearance test).
    pub geo: Geometry<D>,
    /// `grid.stagger(loc)`.
    shift: [f64; D],
    /// Array shape of `loc`.
    pub shape: [usize; D],
}

impl<const D: usize> ScalarFrame<D> {
    /// The frame of `loc` on `grid`.
    ///
    /// # Panics
    /// If an axis of `grid` has a boundary kind this crate does not know.
    #[track_caller]
    pub fn new(grid: &Grid<D>, loc: Location) -> Self {
        Self {
            geo: Geometry::for_spreading(grid),
            shift: grid.stagger(loc),
            shape: grid.shape(loc),
        }
    }

    /// The stencil of the point `x`, at the coordinates of `Grid::grid_coordinate` (up to
    /// rounding: the division by `h` is a multiplication by `1/h`). On a bounded axis the
    /// point must have passed [`Geometry::assert_clear`].
    #[inline(always)]
    pub fn stencil<K: Kernel<W>, const W: usize>(&self, x: &[f64; D]) -> [AxisStencil<W>; D] {
        let mut st = [AxisStencil::EMPTY; D];
        for e in 0..D {
            let g = self.geo.coordinate(x, e);
            st[e] = AxisStencil::new::<K>(g - self.shift[e], self.shape[e]);
        }
        st
    }
}

/// Grid geometry for a [`ib_grid::FaceVector`]: component `d` on the faces normal to `d`.
///
/// Along axis `e`, component `e` sits at face positions and every other component at
/// cell-centre positions, so a point needs only two stencils per axis, shared by the
/// components.
#[derive(Clone, Debug)]
pub(crate) struct VectorFrame<const D: usize> {
    /// Origin, spacing and boundary kinds (the clearance test).
    pub geo: Geometry<D>,
    /// `grid.stagger(Face(e))[e]`.
    normal_shift: [f64; D],
    /// `grid.stagger(Face(d))[e]` for `d != e` (the cell-centre stagger).
    tangential_shift: [f64; D],
    /// `grid.face_shape(e)[e]`.
    normal_n: [usize; D],
    /// `grid.face_shape(d)[e]` for `d != e`.
    tangential_n: [usize; D],
    /// `grid.face_shape(d)`.
    pub shapes: [[usize; D]; D],
}

/// The two stencils of one point along every axis.
pub(crate) struct VectorStencil<const W: usize, const D: usize> {
    normal: [AxisStencil<W>; D],
    tangential: [AxisStencil<W>; D],
}

impl<const W: usize, const D: usize> VectorStencil<W, D> {
    /// The stencil of component `d`: the normal stencil along `d`, tangential elsewhere.
    ///
    /// Callers pass a constant `d` (a `match` on `D` with one call per component: the
    /// compiler does not unroll a component loop by itself) so that the choice folds away after
    /// inlining instead of costing a select per weight load.
    #[inline(always)]
    pub fn component(&self, d: usize) -> [&AxisStencil<W>; D] {
        let mut st = [&self.tangential[0]; D];
        for e in 0..D {
            st[e] = if e == d {
                &self.normal[e]
            } else {
                &self.tangential[e]
            };
        }
        st
    }
}

impl<const D: usize> VectorFrame<D> {
    /// The frame of the face vectors of `grid`.
    ///
    /// # Panics
    /// If an axis of `grid` has a boundary kind this crate does not know.
    #[track_caller]
    pub fn new(grid: &Grid<D>) -> Self {
        let geo = Geometry::for_spreading(grid);
        let shapes: [[usize; D]; D] = std::array::from_fn(|d| grid.face_shape(d));
        let staggers: [[f64; D]; D] = std::array::from_fn(|d| grid.stagger(Location::Face(d)));
        let tangential_shift = std::array::from_fn(|e| staggers[(e + 1) % D][e]);
        let tangential_n = std::array::from_fn(|e| shapes[(e + 1) % D][e]);
        for d in 0..D {
            for e in (0..D).filter(|&e| e != d) {
                assert!(
                    staggers[d][e] == tangential_shift[e] && shapes[d][e] == tangential_n[e],
                    "ib-delta assumes the MAC layout: face components agree along tangential axes"
                );
            }
        }
        Self {
            geo,
            normal_shift: std::array::from_fn(|e| staggers[e][e]),
            tangential_shift,
            normal_n: std::array::from_fn(|e| shapes[e][e]),
            tangential_n,
            shapes,
        }
    }

    /// The stencils of the point `x`, at the coordinates of `Grid::grid_coordinate` (up to
    /// rounding: the division by `h` is a multiplication by `1/h`). On a bounded axis the
    /// point must have passed [`Geometry::assert_clear`].
    #[inline(always)]
    pub fn stencil<K: Kernel<W>, const W: usize>(&self, x: &[f64; D]) -> VectorStencil<W, D> {
        let mut st = VectorStencil {
            normal: [AxisStencil::EMPTY; D],
            tangential: [AxisStencil::EMPTY; D],
        };
        for e in 0..D {
            let g = self.geo.coordinate(x, e);
            st.normal[e] = AxisStencil::new::<K>(g - self.normal_shift[e], self.normal_n[e]);
            st.tangential[e] =
                AxisStencil::new::<K>(g - self.tangential_shift[e], self.tangential_n[e]);
        }
        st
    }
}
