//! # ib-grid: the staggered (MAC) grid of the immersed boundary method
//!
//! A uniform Cartesian [`Grid`] in D = 2 or 3 dimensions, scalar fields at cell centres
//! ([`CellField`]) and on faces ([`FaceField`]), velocity-like vectors with one face field per
//! component ([`FaceVector`]), and the finite-difference operators of the MAC scheme.
//!
//! ## Conventions
//!
//! - Axis `d` of every array is spatial axis `d`; arrays are C order (last axis contiguous).
//! - Cell `i` is centred at `origin + (i + 1/2) h`. Face `i` of normal `d` is the *lower* face
//!   of cell `i`: at `origin_d + i_d h` along `d`, at cell-centre positions along the others.
//! - Indices start at 0. On a periodic axis index `n` is index `0`.
//! - Boundaries are chosen per axis ([`Boundary`]): periodic, or bounded with a [`Side`] at
//!   each end (no-slip, free-slip, inflow, outflow). On a bounded axis `d` of `n` cells the
//!   component `u_d` has `n + 1` faces, 0 and `n` on the boundaries ([`Grid::face_shape`]);
//!   cells and the other components have `n`.
//! - Beyond a bounded side operators read ghost values, linear and homogeneous: a cell quantity
//!   mirrors with [`Side::pressure_ghost_sign`] (`+` Neumann, `-` outflow `p = 0`), a tangential
//!   velocity with [`Side::tangential_ghost_sign`] (`-` no-slip and inflow, `+` free-slip and
//!   outflow), and the normal velocity beyond an outflow face mirrors about it
//!   (`u[n + 1] = u[n - 1]`).
//! - Boundary faces of sides with a prescribed normal velocity ([`Grid::prescribed_face`]) hold
//!   boundary data: operators producing face values write 0 there and the fluid solver writes
//!   its boundary values. Outflow boundary faces are unknowns like interior faces.
//! - Fully periodic grids take a fast row-wise path; any bounded axis switches to the
//!   index-based [`ops::general`] path (callable directly, the reference for any boundary).
//!
//! - Operators ([`ops`]) write into caller-owned outputs; the divergence is `D u` from faces to
//!   cells, the gradient `G p` from cells to faces, `D G = L` and `G = -D^T`.
//! - Error norms against exact solutions ([`norms`]), the energy and the inner product of face
//!   vectors ([`ops::inner_product`]) are weighted with the cell volume `h^D`, half of it on the
//!   boundary faces of the normal component of a bounded axis (trapezoid rule).
//!
//! This crate knows nothing of Lagrangian points, structures or time stepping.
//!
//! ```
//! use ib_grid::{CellField, Grid};
//! let grid = Grid::<2>::periodic([8, 8], 1.0 / 8.0, [0.0, 0.0]).unwrap();
//! let p = CellField::from_fn(&grid, |x| (2.0 * std::f64::consts::PI * x[0]).sin());
//! assert_eq!(p.shape(), [8, 8]);
//!
//! // D G = L holds exactly on the MAC grid.
//! let mut gp = ib_grid::FaceVector::zeros(&grid);
//! let (mut dgp, mut lp) = (CellField::zeros(&grid), CellField::zeros(&grid));
//! ib_grid::ops::gradient(&grid, &p, &mut gp);
//! ib_grid::ops::divergence(&grid, &gp, &mut dgp);
//! ib_grid::ops::laplacian_cell(&grid, &p, &mut lp);
//! assert!(dgp.as_slice().iter().zip(lp.as_slice()).all(|(a, b)| (a - b).abs() < 1e-10));
//!
//! // A channel: walls in y, periodic in x. v has 8 + 1 faces along y.
//! use ib_grid::{Boundary, Side};
//! let channel = Grid::<2>::new(
//!     [8, 8],
//!     1.0 / 8.0,
//!     [0.0, 0.0],
//!     [Boundary::Periodic, Boundary::walls(Side::NoSlip)],
//! )
//! .unwrap();
//! assert_eq!(channel.face_shape(1), [8, 9]);
//! let q = CellField::from_fn(&channel, |x| (std::f64::consts::PI * x[1]).cos());
//! let mut gq = ib_grid::FaceVector::zeros(&channel);
//! ib_grid::ops::gradient(&channel, &q, &mut gq);
//! assert_eq!(gq.component(1).get([3, 0]), 0.0); // wall face: boundary data, written 0
//! ```
#![forbid(unsafe_code)]

mod field;
mod grid;
pub mod norms;
pub mod ops;
pub mod par;

pub use field::{CellField, FaceField, FaceVector};
pub use grid::{Boundary, Grid, GridError, Location, Side, linear_index, multi_index, strides};
pub use ops::AdvectionForm;
