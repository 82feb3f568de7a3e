//! # ib-delta: regularized delta kernels, spreading and interpolation
//!
//! The only layer of the immersed boundary method that touches both descriptions: Lagrangian
//! points `X_k` (plain `[f64; D]` arrays) and the staggered grid of [`ib_grid`].
//!
//! - [`Kernel`]: a one-dimensional kernel `phi(r)` of width `W` as a zero-sized type
//!   ([`Peskin4`], [`Roma3`], [`Bao6`], [`Cosine4`], [`BSpline3`] to [`BSpline6`]), each
//!   documenting the moment conditions it meets; [`KernelKind`] picks one at run time and has
//!   the property table.
//! - Spreading `S` ([`spread_vector`], [`spread_cell`], [`spread_face`]) and interpolation `J`
//!   ([`interpolate_vector`], [`interpolate_cell`], [`interpolate_face`]), dispatching on
//!   [`KernelKind`] to loops monomorphized per kernel (also callable directly as
//!   [`spread_vector_with`] and friends).
//! - [`check_support`]: refuses grids narrower than the kernel; [`check_clearance`]: refuses
//!   points too close to a wall (or non-finite), the clearance rule below.
//!
//! ## Conventions
//!
//! **Kernel.** `phi` takes `r` in grid units and vanishes for `|r| >= W/2`; the
//! D-dimensional kernel is the tensor product
//!
//! ```text
//! delta_h(y) = prod_e phi(y_e / h) / h          so that   sum_x delta_h(x - X) h^D = 1.
//! ```
//!
//! **Where things live.** Component `d` of a vector uses its own faces (normal to `d`); a
//! scalar uses the one location of its field. A point `X` has the grid coordinate
//! `(X - origin)/h - stagger` of that location (as `Grid::grid_coordinate`), and
//! [`Kernel::weights`] turns it into the first index `i0` and `W` weights per axis:
//!
//! ```text
//!   faces normal to x:   |      |      |   X  |      |      |
//!   index along x:      i0    i0+1   i0+2   i0+3            (IB4: W = 4 points)
//!   weight:          phi(c-i0)  ...                 phi(c-i0-3),  c = grid coordinate of X
//! ```
//!
//! **Spreading adds a density.** `S` turns point forces `F_k` (force, not force density)
//! into a force density on the grid, *adding* to the output:
//! `f(x) += sum_k F_k delta_h(x - X_k)`. Spreading masses `M_k` the same way gives a mass
//! density. The caller zeroes the field when it wants `S F` alone.
//!
//! **Interpolation weighs by the cell volume.** `J` *overwrites* its output with
//! `U_k = sum_x u(x) delta_h(x - X_k) h^D`: a weighted average (the weights sum to 1).
//!
//! **Adjointness.** With `<f, u>_h = sum_x f(x) u(x) h^D` ([`ib_grid::FaceVector::dot`] with
//! [`ib_grid::Grid::cell_volume`]) and `<F, U> = sum_k F_k . U_k`,
//! `<S F, u>_h = <F, J u>` holds exactly (to round-off) for every kernel, field and point
//! set. Hence the power `<F, J u>` the structure puts into the fluid is the power the spread
//! force does, and total force `sum_x (S F) h^D = sum_k F_k` is conserved. Kernels with a
//! vanishing first moment (all but [`Cosine4`]) also conserve the first moment
//! `sum_x x (S F) h^D = sum_k X_k F_k`, hence torque.
//!
//! **Periodic axes wrap.** Along a periodic axis of `n` cells the support indices are taken
//! modulo `n`; points may lie anywhere, also outside `[origin, origin + n h)`, and a point and
//! its periodic images spread identically. Non-finite positions give NaN values there, not a
//! panic.
//!
//! **Bounded axes: the clearance rule.** Along a bounded axis (`ib_grid::Boundary::Bounded`,
//! `n` cells, the normal velocity component on the `n + 1` faces `0..=n` with `0` and `n` on
//! the walls) nothing wraps and nothing is mirrored. Instead every Lagrangian point must keep
//! the **clearance** `W h / 2` from both walls, `W` the kernel width
//! ([`KernelKind::clearance`] cells: IB3 1.5, IB4 2, IB6 3, `BSpline<N>` `N/2`, cosine 2):
//!
//! ```text
//!   wall                                                           wall
//!    |<-- W h/2 -->|<------------ allowed X (limits included) ------>|<-- W h/2 -->|
//!  face 0                                                                       face n
//! ```
//!
//! Then the support of every location (cells, every face component) lies inside the array,
//! touches no ghost value and reaches a wall face only with weight zero at the exact limit
//! (the derivation is in the source of the stencil module), so the sums above are plain sums
//! over the interior: spreading stays the exact adjoint of interpolation, and the force and
//! first moment are conserved unchanged. The rule is checked in grid units, as
//! `W/2 <= (X_e - origin_e) * (1/h) <= n_e - W/2`; a point exactly at the limit is accepted.
//! [`check_clearance`] reports the first point that breaks it
//! ([`DeltaError::TooCloseToBoundary`], or [`DeltaError::NonFinitePosition`]); callers
//! (the time stepper, each step before spreading) must check, and the spread and interpolate
//! calls **panic** on a point that breaks the rule along a bounded axis. Mixed grids (say
//! periodic in x, bounded in y) apply each rule along its own axes. Boundary kinds this crate
//! does not know are refused (panics in the spread/interpolate calls,
//! [`DeltaError::UnsupportedBoundary`] from [`check_support`] and [`check_clearance`]).
//!
//! **Threads.** Large calls run on the current rayon pool, with results bit-identical for any
//! number of threads: interpolation in chunks of points, spreading slab by slab of a fixed
//! decomposition of the grid along axis 0 (the slabs of one colour in parallel, then those of
//! the other; see the source of the `slabs` module). Which calls run that way depends on the
//! point count and the grid only (at least 2048 points, and room for four slabs: 64 cells
//! along axis 0 for IB3 and IB4, 80 for IB6); a spread slab by slab differs from the serial
//! loop at round-off, an interpolation does not.
//!
//! **Cost.** No allocation per point (spreading slab by slab keeps its bucket arrays, and
//! sorting its permutation and copies, in thread-local buffers reused from call to call);
//! per point and axis, one evaluation of [`Kernel::weights`] (one square root for IB3, IB4
//! and IB6), and for a face vector only two weight sets per axis
//! (normal and tangential stagger) shared by the `D` components. The inner loop runs over
//! contiguous rows of the last axis. Point order matters for speed: points stored in spatial
//! order (neighbours next to each other) keep the stencil rows in cache. Large calls on
//! scattered points (a Fibonacci sphere, a shuffled list; judged from a sample of
//! consecutive pairs) visit them tile by tile of the grid instead, through sorted copies in
//! reused thread-local buffers: every spread, and the interpolations in 3D (see the source of
//! the `bins` module). The grid coordinate is computed as `(X - origin) * (1/h) - stagger`, equal to
//! `Grid::grid_coordinate` up to rounding.
//!
//! ## Example
//!
//! ```
//! use ib_delta::{KernelKind, check_support, interpolate_vector, spread_vector};
//! use ib_grid::{FaceVector, Grid};
//!
//! let grid = Grid::<2>::periodic([16, 16], 1.0 / 16.0, [0.0, 0.0]).unwrap();
//! let kernel = KernelKind::Ib4;
//! check_support(kernel, &grid).unwrap();
//!
//! // Two point forces, one of them across the periodic boundary.
//! let x = [[0.30, 0.55], [0.99, -0.02]];
//! let forces = [[1.0, -2.0], [0.5, 0.25]];
//! let mut f = FaceVector::zeros(&grid);
//! spread_vector(kernel, &grid, &x, &forces, &mut f);
//!
//! // Total force is conserved: sum over faces of f h^2 = sum of the point forces.
//! let dv = grid.cell_volume();
//! let fx = f.component(0).sum() * dv;
//! assert!((fx - 1.5).abs() < 1e-14);
//!
//! // Interpolation is the adjoint: <S F, u>_h = <F, J u>.
//! let u = FaceVector::from_fn(&grid, |p| [p[1].sin(), (2.0 * p[0]).cos()]);
//! let mut ux = [[0.0; 2]; 2];
//! interpolate_vector(kernel, &grid, &u, &x, &mut ux);
//! let power: f64 = (0..2).map(|k| forces[k][0] * ux[k][0] + forces[k][1] * ux[k][1]).sum();
//! assert!((f.dot(&u, dv) - power).abs() < 1e-13);
//! ```
//!
//! A channel, periodic in x with walls in y: points must keep `W h / 2` from the walls.
//!
//! ```
//! use ib_delta::{DeltaError, KernelKind, check_clearance, check_support, spread_vector};
//! use ib_grid::{Boundary, FaceVector, Grid, Side};
//!
//! let h = 1.0 / 16.0;
//! let walls = Boundary::walls(Side::NoSlip);
//! let grid = Grid::<2>::new([32, 16], h, [0.0, 0.0], [Boundary::Periodic, walls]).unwrap();
//! let kernel = KernelKind::Ib4; // clearance 2 h
//! check_support(kernel, &grid).unwrap();
//!
//! let x = [[1.99, 2.0 * h], [0.5, 0.5]]; // the first one exactly at the limit
//! check_clearance(kernel, &grid, &x).unwrap();
//! let mut f = FaceVector::zeros(&grid);
//! spread_vector(kernel, &grid, &x, &[[1.0, 0.0], [0.0, 1.0]], &mut f);
//! assert!((f.component(1).sum() * grid.cell_volume() - 1.0).abs() < 1e-14);
//!
//! let err = check_clearance(kernel, &grid, &[[0.5, 0.5], [0.5, 0.1]]).unwrap_err();
//! assert!(matches!(err, DeltaError::TooCloseToBoundary { point: 1, axis: 1, .. }));
//! ```
#![forbid(unsafe_code)]

mod bins;
mod block;
mod clearance;
mod error;
mod frame;
mod interpolate;
mod kernel;
mod kernels;
mod kind;
mod scratch;
mod simd;
mod slabs;
mod spread;
mod stencil;
mod support;

#[doc(hidden)]
pub use bins::sorted_calls;
pub use clearance::{MAX_PERIODIC_CELLS, check_clearance};
pub use error::DeltaError;
pub use interpolate::{
    interpolate_cell, interpolate_cell_with, interpolate_face, interpolate_face_with,
    interpolate_vector, interpolate_vector_with,
};
pub use kernel::Kernel;
pub use kernels::{
    BAO6_K, BSpline, BSpline3, BSpline4, BSpline5, BSpline6, Bao6, Cosine4, Peskin4, Roma3,
};
pub use kind::KernelKind;
#[doc(hidden)]
pub use simd::{instruction_set, on_baseline};
pub use spread::{
    spread_cell, spread_cell_with, spread_face, spread_face_with, spread_vector, spread_vector_with,
};
pub use support::check_support;
