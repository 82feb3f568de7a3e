//! Discrete kinetic energy of a face velocity field.

use crate::field::FaceVector;
use crate::grid::Grid;

/// Kinetic energy `rho / 2 sum_faces |u|^2 h^D` of a uniform-density fluid.
///
/// Each face component contributes `u_d^2` on its own faces, so this is the energy norm in
/// which the skew-symmetric advection term and the exact MAC projection are energy-neutral.
pub fn kinetic_energy<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, rho: f64) -> f64 {
    0.5 * rho * u.dot(u, grid.cell_volume())
}
