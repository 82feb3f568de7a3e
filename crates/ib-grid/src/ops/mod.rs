//! Finite-difference operators of the MAC scheme.
//!
//! Every operator writes into an output field supplied by the caller (no allocation, except the
//! diagnostic [`vorticity()`]), walks the arrays row by row along the contiguous last axis, and
//! asks the [`Boundary`](crate::Boundary) of each axis how to reach across the ends of the
//! domain (only periodic axes exist today). Fields must have the shape their location has on the
//! grid passed in; a mismatch is a programmer error and panics.
//!
//! | operator | from | to | stencil |
//! |---|---|---|---|
//! | [`divergence`] | faces | cells | `sum_d (u_d[i+e_d] - u_d[i]) / h` |
//! | [`gradient`] | cells | faces | `(p[i] - p[i-e_d]) / h` |
//! | [`laplacian_cell`], [`laplacian_face`], [`laplacian_vector`] | any | same | `sum_d (x[i+e_d] - 2x[i] + x[i-e_d]) / h^2` |
//! | [`advection()`] | faces | faces | see [`advection`](mod@advection) |
//! | [`vorticity()`] | faces | cells | edge curl averaged to cells, see [`vorticity`](mod@vorticity) |
//!
//! The discrete identities they satisfy exactly (to round-off) on periodic grids:
//! `D G = L` on cells, `<G p, u> = -<p, D u>`, `curl G = 0`, `D curl = 0`, and
//! `sum u . N(u) h^D = 0` for the skew-symmetric advection term.

pub mod advection;
mod average;
mod diff;
mod energy;
mod laplacian;
mod rows;
pub mod vorticity;

pub use advection::{AdvectionForm, advection};
pub use average::face_to_cell;
pub use diff::{divergence, divergence_rows, gradient};
pub use energy::kinetic_energy;
pub use laplacian::{laplacian_cell, laplacian_face, laplacian_face_rows, laplacian_vector};
pub use vorticity::{vorticity, vorticity_components};

use crate::field::{CellField, FaceField};
use crate::grid::{Grid, Location};

#[track_caller]
fn check_cell<const D: usize>(grid: &Grid<D>, f: &CellField<D>) {
    assert_eq!(
        f.shape(),
        grid.shape(Location::Cell),
        "cell field shape does not match the grid"
    );
}

#[track_caller]
fn check_face<const D: usize>(grid: &Grid<D>, f: &FaceField<D>) {
    assert_eq!(
        f.shape(),
        grid.face_shape(f.axis()),
        "face field of axis {} does not match the grid",
        f.axis()
    );
}
