//! What the point loops need to know about the grid, gathered once per call.

use crate::block::{AxisBlock, LANES, lane};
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

    /// The stencil of the point `x` (see [`ScalarFrame::stencils`]).
    #[inline(always)]
    pub fn stencil<K: Kernel<W>, const W: usize>(&self, x: &[f64; D]) -> [AxisStencil<W>; D] {
        let mut c = [0.0; D];
        for e in 0..D {
            c[e] = self.geo.coordinate(x, e) - self.shift[e];
        }
        let (i0, w) = K::weights_lanes(c);
        let mut st = [AxisStencil::EMPTY; D];
        for e in 0..D {
            let mut we = [0.0; W];
            for j in 0..W {
                we[j] = w[j][e];
            }
            st[e] = AxisStencil::from_weights(i0[e], we, self.shape[e]);
        }
        st
    }

    /// The stencils of a block of [`LANES`] points, at the coordinates of
    /// `Grid::grid_coordinate` (up to rounding: the division by `h` is a multiplication by
    /// `1/h`). On a bounded axis the points must have passed [`Geometry::assert_clear`].
    #[inline(always)]
    pub fn stencils<K: Kernel<W>, const W: usize>(
        &self,
        x: &[[f64; D]; LANES],
    ) -> [AxisBlock<W>; D] {
        // Loops rather than `std::array::from_fn` here and below: that one, on arrays this
        // large, was left as calls (compiled for the baseline) and copies.
        let mut axes = [AxisBlock::EMPTY; D];
        for e in 0..D {
            let mut c = [0.0; LANES];
            for l in 0..LANES {
                c[l] = self.geo.coordinate(&x[l], e) - self.shift[e];
            }
            axes[e] = AxisBlock::new::<K>(c, self.shape[e]);
        }
        axes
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

/// The two stencils of a block of [`LANES`] points along every axis.
pub(crate) struct VectorBlock<const W: usize, const D: usize> {
    normal: [AxisBlock<W>; D],
    tangential: [AxisBlock<W>; D],
}

impl<const W: usize, const D: usize> VectorBlock<W, D> {
    /// The stencils of point `l` of the block.
    #[inline(always)]
    pub fn lane(&self, l: usize) -> VectorStencil<W, D> {
        VectorStencil {
            normal: lane(&self.normal, l),
            tangential: lane(&self.tangential, l),
        }
    }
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

    /// The stencils of the point `x` (see [`VectorFrame::stencils`]).
    #[inline(always)]
    pub fn stencil<K: Kernel<W>, const W: usize>(&self, x: &[f64; D]) -> VectorStencil<W, D> {
        // Lanes 0..D the normal stencils, D..2D the tangential ones, computed in one call
        // (padded to a fixed lane count: `2 * D` is not a constant expression here).
        let mut c = [0.0; MAX_LANES];
        for e in 0..D {
            let g = self.geo.coordinate(x, e);
            c[e] = g - self.normal_shift[e];
            c[D + e] = g - self.tangential_shift[e];
        }
        let (i0, w) = match D {
            2 => lanes::<K, W, 4>(&c),
            3 => lanes::<K, W, 6>(&c),
            _ => lanes::<K, W, MAX_LANES>(&c),
        };
        VectorStencil {
            normal: std::array::from_fn(|e| {
                AxisStencil::from_weights(i0[e], w[e], self.normal_n[e])
            }),
            tangential: std::array::from_fn(|e| {
                AxisStencil::from_weights(i0[D + e], w[D + e], self.tangential_n[e])
            }),
        }
    }

    /// The stencils of a block of [`LANES`] points, at the coordinates of
    /// `Grid::grid_coordinate` (up to rounding: the division by `h` is a multiplication by
    /// `1/h`). On a bounded axis the points must have passed [`Geometry::assert_clear`].
    #[inline(always)]
    pub fn stencils<K: Kernel<W>, const W: usize>(
        &self,
        x: &[[f64; D]; LANES],
    ) -> VectorBlock<W, D> {
        let mut block = VectorBlock {
            normal: [AxisBlock::EMPTY; D],
            tangential: [AxisBlock::EMPTY; D],
        };
        for e in 0..D {
            let (mut cn, mut ct) = ([0.0; LANES], [0.0; LANES]);
            for l in 0..LANES {
                let g = self.geo.coordinate(&x[l], e);
                cn[l] = g - self.normal_shift[e];
                ct[l] = g - self.tangential_shift[e];
            }
            block.normal[e] = AxisBlock::new::<K>(cn, self.normal_n[e]);
            block.tangential[e] = AxisBlock::new::<K>(ct, self.tangential_n[e]);
        }
        block
    }
}

/// Lanes of [`VectorFrame::stencil`]: two per axis, for up to three axes.
const MAX_LANES: usize = 6;

/// [`Kernel::weights_lanes`] of the first `L` of the lanes `c`, by coordinate; the others are
/// left zero.
#[inline(always)]
fn lanes<K: Kernel<W>, const W: usize, const L: usize>(
    c: &[f64; MAX_LANES],
) -> ([i64; MAX_LANES], [[f64; W]; MAX_LANES]) {
    let (i, w) = K::weights_lanes::<L>(std::array::from_fn(|l| c[l]));
    let mut i0 = [0; MAX_LANES];
    let mut ws = [[0.0; W]; MAX_LANES];
    i0[..L].copy_from_slice(&i);
    for l in 0..L {
        for j in 0..W {
            ws[l][j] = w[j][l];
        }
    }
    (i0, ws)
}
