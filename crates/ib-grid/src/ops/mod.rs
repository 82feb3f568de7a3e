//! Finite-difference operators of the MAC scheme.
//!
//! Every operator writes into an output field supplied by the caller (no allocation, except the
//! diagnostic [`vorticity()`]). Fields must have the shape their location has on the grid passed
//! in; a mismatch is a programmer error and panics.
//!
//! Two paths compute the same stencils from shared point formulas. On a grid periodic along
//! every axis the public functions walk the arrays row by row along the contiguous last axis
//! (the fast path). As soon as one axis is bounded they call the index-based
//! [`general`] path, which works for any mix of periodic and bounded axes and reads values one
//! index beyond the stored range through the *ghost rules* below. [`general`] can be called
//! directly too: it is the reference path for any boundary.
//!
//! | operator | from | to | stencil |
//! |---|---|---|---|
//! | [`divergence`] | faces | cells | `sum_d (u_d[i+e_d] - u_d[i]) / h` |
//! | [`gradient`] | cells | faces | `(p[i] - p[i-e_d]) / h` |
//! | [`laplacian_cell`], [`laplacian_face`], [`laplacian_vector`] | any | same | `sum_d (x[i+e_d] - 2x[i] + x[i-e_d]) / h^2` |
//! | [`advection()`] | faces | faces | centred (Morinishi) or upwind-biased (QUICK), see [`advection`](mod@advection) |
//! | [`vorticity()`] | faces | cells | edge curl averaged to cells, see [`vorticity`](mod@vorticity) |
//! | [`face_to_cell`] | faces | cells | `(f[i] + f[i+e_d]) / 2` |
//! | [`kinetic_energy`], [`inner_product`] | faces | number | `sum_faces w u . v h^D` |
//!
//! ## Bounded axes
//!
//! On a bounded axis `d` of `n` cells the normal component `u_d` has `n + 1` faces (0 and `n`
//! on the boundaries); cells and the other components have `n`. Ghost rules (linear,
//! second-order closure, homogeneous), applied axis by axis:
//!
//! | quantity beyond a bounded side | ghost |
//! |---|---|
//! | cell quantity (pressure, and the Laplacian's input on cells) | [`pressure_ghost_sign`](crate::Side::pressure_ghost_sign)` * interior`: `+` Neumann, `-` outflow (`p = 0`) |
//! | tangential velocity component | [`tangential_ghost_sign`](crate::Side::tangential_ghost_sign)` * interior`: `-` no-slip and inflow, `+` free-slip and outflow |
//! | normal component beyond an outflow face | the mirror `u[n + 1] = u[n - 1]`, `u[-1] = u[1]` |
//!
//! What is written at the boundary faces of `u_d`: where the normal velocity is prescribed
//! ([`Grid::prescribed_face`](crate::Grid::prescribed_face)) the face is boundary data, and the
//! gradient, the face Laplacians and advection write 0 there (the fluid solver overwrites it with
//! its boundary value); at an outflow side the face is an unknown and gets its stencil value
//! (the gradient `-+2 p / h`, consistent with `p = 0` on the boundary). The divergence,
//! advection, the vorticity and [`face_to_cell`] read the stored boundary faces. The energy and
//! inner product weigh those faces 1/2 (trapezoid rule). [`divergence_rows`] and
//! [`laplacian_face_row`] serve the periodic FFT solver and panic on a bounded grid.
//!
//! ## Identities
//!
//! Exact (to round-off) on periodic grids: `D G = L` on cells, `<G p, u> = -<p, D u>`,
//! `curl G = 0`, `D curl = 0`, `sum u . N(u) h^D = 0` for the skew-symmetric advection
//! term, and `sum N_a(u) = 0` (momentum) for the conservative and upwind forms. On grids with
//! bounded axes: `D G = L` on cells for every kind of side; `<G p, u> = -<p, D u>` with the
//! weights of [`inner_product`] for every `u` whose boundary faces of prescribed sides are zero
//! (outflow faces may hold anything); `sum w u . N(u) h^D = 0` for the skew-symmetric term
//! when the normal velocity vanishes on every bounded side (no-slip and free-slip walls, any
//! tangential ghost); `curl G = 0` on the edges not lying on a no-slip, inflow or outflow side.

pub mod advection;
mod average;
mod diff;
mod energy;
pub mod general;
mod ghost;
mod laplacian;
mod rows;
mod upwind;
pub mod vorticity;

pub use advection::{AdvectionForm, advection};
pub use average::face_to_cell;
pub use diff::{divergence, divergence_rows, gradient};
pub use energy::{inner_product, kinetic_energy, momentum};
pub use laplacian::{laplacian_cell, laplacian_face, laplacian_face_row, laplacian_vector};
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
