//! The clearance rule on bounded axes: [`check_clearance`] and the geometry the point loops
//! test it with.
//!
//! Both use the same arithmetic, so a point set that [`check_clearance`] accepts never makes
//! spreading or interpolation panic: the grid coordinate of a point along axis `e` is
//! `g = (x_e - origin_e) * (1/h)` (the `1/h` computed once as `1.0 / h`), and the point keeps
//! the clearance when `W/2 <= g <= n_e - W/2`, both sides exact in floating point.

use crate::error::DeltaError;
use crate::kind::KernelKind;
use ib_grid::{Boundary, Grid};

/// Checks that every point of `x` can be spread and interpolated with `kernel` on `grid`: its
/// coordinates are finite, and along every bounded axis it keeps the **clearance** `W h / 2`
/// from both boundaries (`W = kernel.width()`):
///
/// ```text
///   origin_e + W h / 2  <=  x_e  <=  origin_e + n_e h - W h / 2
/// ```
///
/// (evaluated in grid units as `W/2 <= (x_e - origin_e) * (1/h) <= n_e - W/2`). A point exactly
/// at the limit is accepted; its stencil then ends on the boundary face with a zero weight.
/// Along periodic axes any finite coordinate within [`MAX_PERIODIC_CELLS`] cells of the
/// origin is accepted (a point and its periodic images spread identically). The clearance per kernel is
/// [`KernelKind::clearance`] cells: 1.5 for IB3 and the quadratic B-spline, 2 for IB4, the
/// cosine kernel and the cubic B-spline, 2.5 for the quartic and 3 for IB6 and the quintic
/// B-spline.
///
/// `Ok(())` guarantees that [`crate::spread_vector`], [`crate::interpolate_vector`] and the
/// scalar variants do not panic on account of these points (they panic on a point that breaks
/// the rule along a bounded axis; along periodic axes they tolerate non-finite coordinates and
/// return NaN, which this check reports).
///
/// # Errors
/// For the first point (then the first axis) at fault:
/// [`DeltaError::NonFinitePosition`] for a NaN or infinite coordinate,
/// [`DeltaError::TooCloseToBoundary`] for a point too close to, or beyond, a boundary of a
/// bounded axis; [`DeltaError::FarOutsidePeriodicBox`] for a point more than
/// [`MAX_PERIODIC_CELLS`] cells from the origin along a periodic axis; [`DeltaError::UnsupportedBoundary`] if the grid has a boundary kind this
/// crate does not know.
pub fn check_clearance<const D: usize>(
    kernel: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
) -> Result<(), DeltaError> {
    let geo = Geometry::new(grid)?;
    match x
        .iter()
        .enumerate()
        .find_map(|(k, xk)| geo.violation(kernel.width(), k, xk, true))
    {
        Some(err) => Err(err),
        None => Ok(()),
    }
}

/// How far from the grid origin, in cells, [`check_clearance`] accepts a point along a
/// periodic axis: `2^52`, where a coordinate still resolves a cell (farther, the stencil's
/// first index overflows and the weights turn NaN).
pub const MAX_PERIODIC_CELLS: f64 = 4_503_599_627_370_496.0;

/// The grid geometry of the clearance rule, shared by the spreading frames.
#[derive(Clone, Debug)]
pub(crate) struct Geometry<const D: usize> {
    origin: [f64; D],
    inv_h: f64,
    h: f64,
    /// Whether each axis is periodic (every other axis is bounded).
    periodic: [bool; D],
    /// Cells per axis.
    cells: [f64; D],
}

impl<const D: usize> Geometry<D> {
    /// The geometry of `grid`.
    ///
    /// # Errors
    /// [`DeltaError::UnsupportedBoundary`] for a boundary kind that is neither periodic nor
    /// bounded (kinds ib-grid may add later).
    pub fn new(grid: &Grid<D>) -> Result<Self, DeltaError> {
        let mut periodic = [true; D];
        for (axis, p) in periodic.iter_mut().enumerate() {
            *p = match grid.boundary(axis) {
                Boundary::Periodic => true,
                Boundary::Bounded { .. } => false,
                boundary => return Err(DeltaError::UnsupportedBoundary { axis, boundary }),
            };
        }
        Ok(Self {
            origin: grid.origin(),
            inv_h: 1.0 / grid.h(),
            h: grid.h(),
            periodic,
            cells: grid.n().map(|n| n as f64),
        })
    }

    /// [`Geometry::new`] for the spreading calls, where a boundary kind this crate does not
    /// know is a programmer error ([`crate::check_support`] reports it).
    ///
    /// # Panics
    /// If an axis has such a boundary.
    #[track_caller]
    pub fn for_spreading(grid: &Grid<D>) -> Self {
        match Self::new(grid) {
            Ok(geo) => geo,
            Err(err) => panic!("ib-delta: {err} (check_support reports this as an error)"),
        }
    }

    /// The grid coordinate `g = (x_e - origin_e) / h` of `x` along `e`, relative to the
    /// origin (not to a staggered location), as a multiplication by `1/h`.
    #[inline(always)]
    pub fn coordinate(&self, x: &[f64; D], e: usize) -> f64 {
        (x[e] - self.origin[e]) * self.inv_h
    }

    /// Whether the grid coordinate `g` along the bounded axis `e` keeps the clearance of a
    /// kernel of half-width `half`: `half <= g <= n_e - half` (both sides exact); false for NaN.
    fn clear(&self, e: usize, g: f64, half: f64) -> bool {
        g >= half && g <= self.cells[e] - half
    }

    /// The first rule that point `k` at `x` breaks for a kernel of `width` points, if any,
    /// along every axis (`all_axes`) or along the bounded axes only.
    fn violation(
        &self,
        width: usize,
        k: usize,
        x: &[f64; D],
        all_axes: bool,
    ) -> Option<DeltaError> {
        let half = 0.5 * width as f64;
        (0..D).find_map(|e| {
            if self.periodic[e] && !all_axes {
                return None;
            }
            if !x[e].is_finite() {
                return Some(DeltaError::NonFinitePosition {
                    point: k,
                    axis: e,
                    coordinate: x[e],
                });
            }
            let g = self.coordinate(x, e);
            if self.periodic[e] {
                return (g.abs() > MAX_PERIODIC_CELLS).then_some(
                    DeltaError::FarOutsidePeriodicBox {
                        point: k,
                        axis: e,
                        coordinate: x[e],
                        limit: MAX_PERIODIC_CELLS,
                    },
                );
            }
            (!self.clear(e, g, half)).then(|| DeltaError::TooCloseToBoundary {
                point: k,
                axis: e,
                coordinate: x[e],
                distance: g.min(self.cells[e] - g) * self.h,
                required: half * self.h,
            })
        })
    }

    /// Panics on the first point of `x` that breaks the clearance rule of the `W`-point
    /// kernel `name` along a bounded axis; returns at once on a periodic grid. The spreading
    /// calls run this pass before their point loop, which then builds every stencil as on a
    /// periodic axis (see the stencil module).
    ///
    /// # Panics
    /// On such a point.
    #[track_caller]
    pub fn assert_clear<const W: usize>(&self, name: &str, x: &[[f64; D]]) {
        if self.periodic.iter().all(|&p| p) {
            return;
        }
        for (k, xk) in x.iter().enumerate() {
            if let Some(err) = self.violation(W, k, xk, false) {
                refuse(name, &err);
            }
        }
    }
}

#[cold]
#[inline(never)]
#[track_caller]
fn refuse(name: &str, err: &DeltaError) -> ! {
    panic!(
        "ib-delta: {err} (kernel {name}); on a bounded axis every point must keep the \
         clearance: check the points with check_clearance before spreading or interpolating"
    )
}
