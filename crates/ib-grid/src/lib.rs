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
//! - Boundaries are chosen per axis ([`Boundary`]); every operator asks the boundary of the axis
//!   it differentiates along how to treat the ends.
//!
//! - Operators ([`ops`]) write into caller-owned outputs; the divergence is `D u` from faces to
//!   cells, the gradient `G p` from cells to faces, `D G = L` and `G = -D^T`.
//! - Error norms against exact solutions ([`norms`]) are weighted with the cell volume `h^D`.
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
//! ```
#![forbid(unsafe_code)]

mod field;
mod grid;
pub mod norms;
pub mod ops;

pub use field::{CellField, FaceField, FaceVector};
pub use grid::{Boundary, Grid, GridError, Location, linear_index, multi_index, strides};
pub use ops::AdvectionForm;
