//! Prescribed velocities on the inflow sides of bounded axes.

use ib_grid::{Grid, Location, Side};

/// The normal velocity prescribed on every [`Side::Inflow`] of a grid, one value per boundary
/// face.
///
/// The plane of side `(axis, upper)` holds the faces of normal `axis` with index `0` (lower)
/// or `n_axis` (upper), in C order over the other axes. A value is the velocity component
/// `u_axis` itself, not an inward speed: fluid entering through an upper side has a negative
/// value. Tangential velocities on inflow sides are zero (see [`Side`]). Planes exist only for
/// inflow sides and start at zero.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryVelocity<const D: usize> {
    planes: [[Option<Vec<f64>>; 2]; D],
}

impl<const D: usize> BoundaryVelocity<D> {
    /// Zero normal velocity on every inflow side of `grid`.
    pub fn zeros(grid: &Grid<D>) -> Self {
        let planes = std::array::from_fn(|axis| {
            std::array::from_fn(|s| {
                (grid.boundary(axis).side(s == 1) == Some(Side::Inflow))
                    .then(|| vec![0.0; plane_len(grid, axis)])
            })
        });
        Self { planes }
    }

    /// True if `grid` has at least one inflow side.
    pub fn any_inflow(grid: &Grid<D>) -> bool {
        (0..D).any(|a| {
            [false, true]
                .iter()
                .any(|&u| grid.boundary(a).side(u) == Some(Side::Inflow))
        })
    }

    /// The values on side `(axis, upper)`, if it is an inflow side.
    pub fn plane(&self, axis: usize, upper: bool) -> Option<&[f64]> {
        self.planes[axis][upper as usize].as_deref()
    }

    /// Sets every value of side `(axis, upper)` to `f(x)` at the face centre `x`.
    ///
    /// # Panics
    /// If that side is not an inflow side of `grid` (a programmer error: check the grid).
    #[track_caller]
    pub fn set_fn(
        &mut self,
        grid: &Grid<D>,
        axis: usize,
        upper: bool,
        mut f: impl FnMut([f64; D]) -> f64,
    ) {
        let plane = self.planes[axis][upper as usize]
            .as_mut()
            .unwrap_or_else(|| panic!("side ({axis}, upper = {upper}) is not an inflow side"));
        let shape = grid.face_shape(axis);
        let index = if upper { shape[axis] - 1 } else { 0 };
        for (k, v) in plane.iter_mut().enumerate() {
            *v = f(grid.position(Location::Face(axis), plane_index(shape, axis, index, k)));
        }
    }

    /// The net volume rate entering the domain through the inflow sides,
    /// `sum (+-u) h^(D-1)` (positive in).
    pub fn net_inflow(&self, grid: &Grid<D>) -> f64 {
        self.sum_planes(grid, |v, sign| sign * v)
    }

    /// `sum |u| h^(D-1)` over the inflow faces: the scale `net_inflow` is compared with.
    pub fn abs_inflow(&self, grid: &Grid<D>) -> f64 {
        self.sum_planes(grid, |v, _| v.abs())
    }

    fn sum_planes(&self, grid: &Grid<D>, term: impl Fn(f64, f64) -> f64) -> f64 {
        let area = grid.h().powi(D as i32 - 1);
        let mut q = 0.0;
        for axis in 0..D {
            for (s, sign) in [(0, 1.0), (1, -1.0)] {
                if let Some(p) = &self.planes[axis][s] {
                    q += p.iter().map(|&v| term(v, sign)).sum::<f64>() * area;
                }
            }
        }
        q
    }
}

/// Number of faces on a boundary plane normal to `axis`.
pub(crate) fn plane_len<const D: usize>(grid: &Grid<D>, axis: usize) -> usize {
    let n = grid.n();
    (0..D).filter(|&d| d != axis).map(|d| n[d]).product()
}

/// The full face index of entry `k` (C order over the other axes) of the plane `idx_axis`.
pub(crate) fn plane_index<const D: usize>(
    shape: [usize; D],
    axis: usize,
    idx_axis: usize,
    mut k: usize,
) -> [usize; D] {
    let mut idx = [0; D];
    for d in (0..D).rev() {
        if d == axis {
            idx[d] = idx_axis;
        } else {
            idx[d] = k % shape[d];
            k /= shape[d];
        }
    }
    idx
}
