//! The fluid's global integrals: discrete kinetic energy, momentum and the inner product of
//! face velocity fields.

use crate::field::{FaceField, FaceVector};
use crate::grid::{Boundary, Grid, strides};

/// Calls `f(range)` for the two slabs of boundary faces (index 0 and `n` along the field's
/// own axis) of a face field whose axis is bounded; nothing on a periodic axis.
pub(crate) fn for_each_boundary_slab<const D: usize>(
    grid: &Grid<D>,
    f: &FaceField<D>,
    mut visit: impl FnMut(std::ops::Range<usize>),
) {
    let d = f.axis();
    if let Boundary::Bounded { .. } = grid.boundary(d) {
        let shape = f.shape();
        let inner = strides(shape)[d];
        let block = inner * shape[d];
        let outer: usize = shape[..d].iter().product();
        for o in 0..outer {
            for i in [0, shape[d] - 1] {
                let start = o * block + i * inner;
                visit(start..start + inner);
            }
        }
    }
}

/// The discrete inner product `<u, v> = sum_faces w u . v h^D` of two face vectors.
///
/// The weight `w` is 1, except on the two boundary faces of the normal component along a
/// bounded axis, where it is 1/2 (the trapezoid rule: those faces stand for half a control
/// volume). On a periodic grid this is [`FaceVector::dot`] with `dv = h^D`. With these weights
/// `<G p, u> = -<p, D u>` holds for every `u` whose boundary faces of prescribed sides are zero
/// (outflow faces included, see the [`ops`](super) docs).
///
/// # Panics
/// If a component does not have the face shape of `grid`.
#[track_caller]
pub fn inner_product<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, v: &FaceVector<D>) -> f64 {
    let mut sum = u.dot(v, 1.0);
    for d in 0..D {
        let (a, b) = (u.component(d), v.component(d));
        super::check_face(grid, a);
        super::check_face(grid, b);
        let (xa, xb) = (a.as_slice(), b.as_slice());
        for_each_boundary_slab(grid, a, |r| {
            sum -= 0.5
                * xa[r.clone()]
                    .iter()
                    .zip(&xb[r])
                    .map(|(x, y)| x * y)
                    .sum::<f64>();
        });
    }
    sum * grid.cell_volume()
}

/// Kinetic energy `rho / 2 <u, u>` of a uniform-density fluid, with the face weights of
/// [`inner_product`] (1/2 on the boundary faces of the normal component of a bounded axis).
///
/// Each face component contributes `u_d^2` on its own faces, so this is the energy norm in
/// which the skew-symmetric advection term and the exact MAC projection are energy-neutral.
///
/// # Panics
/// If a component does not have the face shape of `grid`.
#[track_caller]
pub fn kinetic_energy<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, rho: f64) -> f64 {
    0.5 * rho * inner_product(grid, u, u)
}

/// Momentum `rho sum_faces w u_d h^D` of a uniform-density fluid, per axis, with the face
/// weights of [`inner_product`].
///
/// On a periodic grid the conservative and upwind advection forms and the projection leave it
/// unchanged, so it changes only by the net force on the fluid: the sum of the Lagrangian forces
/// (internal elastic forces cancel; tethers and gravity do not) and the body force.
///
/// # Panics
/// If a component does not have the face shape of `grid`.
#[track_caller]
pub fn momentum<const D: usize>(grid: &Grid<D>, u: &FaceVector<D>, rho: f64) -> [f64; D] {
    std::array::from_fn(|d| {
        let a = u.component(d);
        super::check_face(grid, a);
        let x = a.as_slice();
        let mut sum: f64 = x.iter().sum();
        for_each_boundary_slab(grid, a, |r| sum -= 0.5 * x[r].iter().sum::<f64>());
        rho * sum * grid.cell_volume()
    })
}
