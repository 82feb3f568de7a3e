//! The uniform Cartesian grid: cell counts, spacing, origin and the boundary kind of each axis.

use thiserror::Error;

/// Boundary of one axis of the grid.
///
/// A periodic axis wraps around (index `n` is index `0`); a bounded axis ends at two physical
/// boundaries, the faces of index `0` and `n` of the velocity component normal to it, so that
/// component has `n + 1` faces along the axis. The kind of each side ([`Side`]) says which
/// velocity and pressure conditions hold there; the grid only stores it and answers the
/// questions of [`Side`] (which quantities are prescribed, how ghost values mirror the
/// interior); the values of prescribed velocities belong to the fluid solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Boundary {
    /// Index `n` is index `0`: the axis wraps around.
    Periodic,
    /// The axis ends at a physical boundary on each side.
    Bounded {
        /// The side at the lower end (`x_d = origin_d`).
        lower: Side,
        /// The side at the upper end (`x_d = origin_d + n_d h`).
        upper: Side,
    },
}

impl Boundary {
    /// A bounded axis with the same kind of side at both ends.
    pub fn walls(side: Side) -> Self {
        Boundary::Bounded {
            lower: side,
            upper: side,
        }
    }

    /// The side at the lower (`upper = false`) or upper end, `None` on a periodic axis.
    pub fn side(self, upper: bool) -> Option<Side> {
        match self {
            Boundary::Periodic => None,
            Boundary::Bounded { lower, upper: u } => Some(if upper { u } else { lower }),
        }
    }

    /// True for a periodic axis.
    pub fn is_periodic(self) -> bool {
        self == Boundary::Periodic
    }
}

/// What holds at one end of a bounded axis.
///
/// Velocities are split into the *normal* component (the one whose faces lie on this boundary)
/// and the *tangential* ones. Prescribed values are zero except the normal velocity of an
/// inflow side, which the fluid solver takes from its boundary data.
///
/// | side | normal velocity | tangential velocity | pressure |
/// |---|---|---|---|
/// | `NoSlip` | 0 | 0 | zero normal gradient |
/// | `FreeSlip` | 0 | zero normal gradient (no shear) | zero normal gradient |
/// | `Inflow` | prescribed | 0 | zero normal gradient |
/// | `Outflow` | zero normal gradient | zero normal gradient | `p = 0` (traction free) |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Side {
    /// A solid wall at rest: the fluid sticks to it.
    NoSlip,
    /// A solid wall without friction: no flow through it, no shear stress on it.
    FreeSlip,
    /// Fluid enters with a prescribed normal velocity (and no tangential velocity).
    Inflow,
    /// Fluid leaves freely: zero pressure and zero normal derivative of the velocity.
    Outflow,
}

impl Side {
    /// Whether the normal velocity on this side is prescribed (a Dirichlet value stored in the
    /// boundary face), rather than an unknown (outflow).
    pub fn normal_velocity_prescribed(self) -> bool {
        !matches!(self, Side::Outflow)
    }

    /// How a ghost value of a tangential velocity component mirrors the interior value next to
    /// the boundary, for the linear (second-order) closure: `-1` where the tangential velocity
    /// vanishes on the boundary (`ghost = -interior`), `+1` where its normal derivative does.
    pub fn tangential_ghost_sign(self) -> f64 {
        match self {
            Side::NoSlip | Side::Inflow => -1.0,
            Side::FreeSlip | Side::Outflow => 1.0,
        }
    }

    /// How a ghost value of the pressure (or any cell quantity obeying the pressure condition)
    /// mirrors the interior value: `-1` where `p = 0` on the boundary (outflow), `+1` where
    /// its normal gradient vanishes.
    pub fn pressure_ghost_sign(self) -> f64 {
        match self {
            Side::Outflow => -1.0,
            Side::NoSlip | Side::FreeSlip | Side::Inflow => 1.0,
        }
    }
}

/// Where a discrete quantity lives on the staggered (MAC) grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Location {
    /// Cell centres: pressure, divergence, sources, mass density.
    Cell,
    /// Centres of the faces normal to `axis`: the `axis` component of velocity and force.
    Face(usize),
}

/// Error building a [`Grid`].
#[derive(Debug, Error, PartialEq)]
pub enum GridError {
    /// An axis has fewer cells than allowed.
    #[error("grid axis {axis} has {cells} cells; at least {min} are needed")]
    TooFewCells {
        /// The axis.
        axis: usize,
        /// Cells asked for.
        cells: usize,
        /// The minimum.
        min: usize,
    },
    /// The spacing is not a positive finite number.
    #[error("grid spacing h = {0} must be positive and finite")]
    BadSpacing(f64),
    /// The origin has a non-finite coordinate.
    #[error("grid origin coordinate {axis} = {value} must be finite")]
    BadOrigin {
        /// The axis.
        axis: usize,
        /// The value given.
        value: f64,
    },
}

/// A uniform Cartesian grid of `n[0] x ... x n[D-1]` cells of side `h`, lower corner `origin`.
///
/// Axis `d` of a field array is spatial axis `d` (x, y, z); arrays are in C order, so the last
/// axis is contiguous in memory. Cell `i` has its centre at `origin + (i + 1/2) h`; the face of
/// normal `d` with index `i` sits at `origin_d + i_d h` along `d` and at cell-centre positions
/// along the other axes (it is the *lower* face of cell `i`):
///
/// ```text
///        y
///        ^   +-------+-------+
///        |   |       |       |        p  cell centre (i, j)
///        |   u   p   u   p   |        u  x-face (i, j): x = i h,       y = (j + 1/2) h
///        |   |       |       |        v  y-face (i, j): x = (i + 1/2) h, y = j h
///        |   +---v---+---v---+
///        +------------------------> x
/// ```
///
/// `D` must be 2 or 3; any other value fails to compile when a grid is built.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid<const D: usize> {
    n: [usize; D],
    h: f64,
    origin: [f64; D],
    boundary: [Boundary; D],
}

impl<const D: usize> Grid<D> {
    /// The smallest number of cells allowed on an axis.
    pub const MIN_CELLS: usize = 2;

    /// A grid with the given boundary on each axis.
    pub fn new(
        n: [usize; D],
        h: f64,
        origin: [f64; D],
        boundary: [Boundary; D],
    ) -> Result<Self, GridError> {
        const { assert!(D == 2 || D == 3, "the grid supports D = 2 and D = 3 only") };
        for (axis, &cells) in n.iter().enumerate() {
            if cells < Self::MIN_CELLS {
                return Err(GridError::TooFewCells {
                    axis,
                    cells,
                    min: Self::MIN_CELLS,
                });
            }
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(GridError::BadSpacing(h));
        }
        for (axis, &value) in origin.iter().enumerate() {
            if !value.is_finite() {
                return Err(GridError::BadOrigin { axis, value });
            }
        }
        Ok(Self {
            n,
            h,
            origin,
            boundary,
        })
    }

    /// A grid periodic along every axis.
    pub fn periodic(n: [usize; D], h: f64, origin: [f64; D]) -> Result<Self, GridError> {
        Self::new(n, h, origin, [Boundary::Periodic; D])
    }

    /// Cells per axis.
    pub fn n(&self) -> [usize; D] {
        self.n
    }

    /// Grid spacing.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Lower corner of the domain.
    pub fn origin(&self) -> [f64; D] {
        self.origin
    }

    /// Domain length along each axis, `n h`.
    pub fn lengths(&self) -> [f64; D] {
        std::array::from_fn(|d| self.n[d] as f64 * self.h)
    }

    /// Boundary of axis `d`.
    pub fn boundary(&self, d: usize) -> Boundary {
        self.boundary[d]
    }

    /// Boundaries of all axes.
    pub fn boundaries(&self) -> [Boundary; D] {
        self.boundary
    }

    /// True when every axis is periodic.
    pub fn is_periodic(&self) -> bool {
        self.boundary.iter().all(|b| *b == Boundary::Periodic)
    }

    /// Volume (area in 2D) of one cell, `h^D`.
    pub fn cell_volume(&self) -> f64 {
        self.h.powi(D as i32)
    }

    /// Number of cells.
    pub fn cell_count(&self) -> usize {
        self.n.iter().product()
    }

    /// Array shape of the quantities living at `loc`.
    ///
    /// On a periodic axis there are as many faces as cells; a bounded axis has one more (the
    /// faces on both boundaries).
    pub fn shape(&self, loc: Location) -> [usize; D] {
        match loc {
            Location::Cell => self.n,
            Location::Face(axis) => self.face_shape(axis),
        }
    }

    /// Array shape of the faces normal to `axis`.
    ///
    /// # Panics
    /// If `axis >= D`.
    #[track_caller]
    pub fn face_shape(&self, axis: usize) -> [usize; D] {
        assert!(axis < D, "face axis {axis} out of range for D = {D}");
        let mut s = self.n;
        s[axis] = match self.boundary[axis] {
            Boundary::Periodic => self.n[axis],
            Boundary::Bounded { .. } => self.n[axis] + 1,
        };
        s
    }

    /// True when the faces of normal `axis` with index `i` along `axis` lie on a bounded side
    /// whose normal velocity is prescribed ([`Side::normal_velocity_prescribed`]): index 0 with
    /// such a lower side, index `n` with such an upper side. Their values are boundary data,
    /// not unknowns; operators producing face values write 0 there.
    ///
    /// # Panics
    /// If `axis >= D`.
    #[track_caller]
    pub fn prescribed_face(&self, axis: usize, i: usize) -> bool {
        assert!(axis < D, "face axis {axis} out of range for D = {D}");
        let b = self.boundary[axis];
        let prescribed = |upper| b.side(upper).is_some_and(Side::normal_velocity_prescribed);
        (i == 0 && prescribed(false)) || (i == self.n[axis] && prescribed(true))
    }

    /// Offset, in grid units from the origin, of index 0 of the quantities living at `loc`:
    /// 1/2 on every axis for cells; 0 along `axis` and 1/2 elsewhere for faces.
    pub fn stagger(&self, loc: Location) -> [f64; D] {
        std::array::from_fn(|d| match loc {
            Location::Face(axis) if axis == d => 0.0,
            _ => 0.5,
        })
    }

    /// Physical position of index `idx` at location `loc`.
    pub fn position(&self, loc: Location, idx: [usize; D]) -> [f64; D] {
        let s = self.stagger(loc);
        std::array::from_fn(|d| self.origin[d] + (idx[d] as f64 + s[d]) * self.h)
    }

    /// Position `x` in grid units relative to the index-0 point of location `loc`:
    /// `(x - origin) / h - stagger`. Index `i` of `loc` sits at grid coordinate `i`.
    pub fn grid_coordinate(&self, loc: Location, x: [f64; D]) -> [f64; D] {
        let s = self.stagger(loc);
        std::array::from_fn(|d| (x[d] - self.origin[d]) / self.h - s[d])
    }

    /// True when `x` lies inside the domain, boundaries included (along periodic axes any
    /// finite coordinate is inside).
    pub fn contains(&self, x: [f64; D]) -> bool {
        (0..D).all(|d| match self.boundary[d] {
            Boundary::Periodic => x[d].is_finite(),
            Boundary::Bounded { .. } => {
                x[d] >= self.origin[d] && x[d] <= self.origin[d] + self.n[d] as f64 * self.h
            }
        })
    }
}

/// C-order strides of an array of the given shape (last axis contiguous).
pub fn strides<const D: usize>(shape: [usize; D]) -> [usize; D] {
    let mut s = [1usize; D];
    for d in (0..D.saturating_sub(1)).rev() {
        s[d] = s[d + 1] * shape[d + 1];
    }
    s
}

/// Linear (C-order) offset of `idx` in an array of the given shape.
#[inline]
pub fn linear_index<const D: usize>(shape: [usize; D], idx: [usize; D]) -> usize {
    let mut k = 0;
    for d in 0..D {
        k = k * shape[d] + idx[d];
    }
    k
}

/// Inverse of [`linear_index`].
#[inline]
pub fn multi_index<const D: usize>(shape: [usize; D], mut k: usize) -> [usize; D] {
    let mut idx = [0; D];
    for d in (0..D).rev() {
        idx[d] = k % shape[d];
        k /= shape[d];
    }
    idx
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_follow_the_stagger_diagram() {
        let g = Grid::<2>::periodic([4, 8], 0.25, [1.0, 2.0]).unwrap();
        assert_eq!(g.position(Location::Cell, [0, 0]), [1.125, 2.125]);
        assert_eq!(g.position(Location::Face(0), [1, 0]), [1.25, 2.125]);
        assert_eq!(g.position(Location::Face(1), [0, 1]), [1.125, 2.25]);
        assert_eq!(g.lengths(), [1.0, 2.0]);
        let x = g.position(Location::Face(1), [3, 5]);
        let c = g.grid_coordinate(Location::Face(1), x);
        assert!((c[0] - 3.0).abs() < 1e-14 && (c[1] - 5.0).abs() < 1e-14);
    }

    #[test]
    fn bad_grids_are_refused() {
        assert_eq!(
            Grid::<3>::periodic([4, 1, 4], 1.0, [0.0; 3]),
            Err(GridError::TooFewCells {
                axis: 1,
                cells: 1,
                min: 2
            })
        );
        assert_eq!(
            Grid::<2>::periodic([4, 4], -1.0, [0.0; 2]),
            Err(GridError::BadSpacing(-1.0))
        );
    }

    #[test]
    fn linear_and_multi_index_are_inverse() {
        let shape = [3, 5, 7];
        for k in 0..105 {
            assert_eq!(linear_index(shape, multi_index(shape, k)), k);
        }
        assert_eq!(strides(shape), [35, 7, 1]);
    }
}
