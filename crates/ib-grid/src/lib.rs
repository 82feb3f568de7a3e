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
//! This crate knows nothing of Lagrangian points, structures or time stepping.
//!
//! ```
//! use ib_grid::{CellField, Grid};
//! let grid = Grid::<2>::periodic([8, 8], 1.0 / 8.0, [0.0, 0.0]).unwrap();
//! let p = CellField::from_fn(&grid, |x| x[0]);
//! assert_eq!(p.shape(), [8, 8]);
//! ```
#![forbid(unsafe_code)]

mod field;
mod grid;

pub use field::{CellField, FaceField, FaceVector};
pub use grid::{Boundary, Grid, GridError, Location, linear_index, multi_index, strides};
