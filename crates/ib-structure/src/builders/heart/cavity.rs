//! Cavity volumes: the volume enclosed by a closed triangle list, its gradient, and the exact
//! volume of the truncated spheroid the ventricular cavity discretizes.

use std::f64::consts::PI;

use super::LeftHeartParams;
use crate::vector::cross;

/// The volume enclosed by the closed, outward-oriented triangles over the points `x` (for
/// example [`LeftHeart::ventricle_cavity`](super::LeftHeart::ventricle_cavity) over the
/// ventricle's current positions): [`closed_surface_volume`](crate::closed_surface_volume).
///
/// # Panics
///
/// If a triangle refers to a point outside `x`.
#[track_caller]
pub fn cavity_volume(x: &[[f64; 3]], triangles: &[[usize; 3]]) -> f64 {
    crate::closed_surface_volume(x, triangles)
}

/// The gradient `dV/dX_k` of [`cavity_volume`] with respect to every point (zero for the
/// points the triangles do not use): `dV/dX_a = (X_b x X_c) / 6` summed over the triangles
/// `[a, b, c]` that contain `a` (and cyclically). For a closed surface it does not depend on
/// the origin. `sum_k F_k . dV/dX_k` is the rate of change of the volume when the points move
/// with velocities `F_k`: negative forces-times-gradient means the forces squeeze the cavity.
///
/// # Panics
///
/// If a triangle refers to a point outside `x`.
#[track_caller]
pub fn cavity_volume_gradient(x: &[[f64; 3]], triangles: &[[usize; 3]]) -> Vec<[f64; 3]> {
    let mut g = vec![[0.0; 3]; x.len()];
    for &[a, b, c] in triangles {
        for (i, j, k) in [(a, b, c), (b, c, a), (c, a, b)] {
            let n = cross(x[j], x[k]);
            for d in 0..3 {
                g[i][d] += n[d] / 6.0;
            }
        }
    }
    g
}

/// The volume of the prolate spheroid `(x^2 + y^2)/a^2 + z^2/c^2 <= 1` below the plane
/// `z = z_base` (`-c <= z_base <= c`):
///
/// ```text
/// V = pi a^2 int_{-c}^{z_base} (1 - z^2/c^2) dz = pi a^2 (z_base + c - (z_base^3 + c^3) / (3 c^2))
/// ```
///
/// (`4/3 pi a^2 c` for `z_base = c`, half of it for `z_base = 0`).
pub fn truncated_spheroid_volume(a: f64, c: f64, z_base: f64) -> f64 {
    PI * a * a * (z_base + c - (z_base.powi(3) + c.powi(3)) / (3.0 * c * c))
}

impl LeftHeartParams {
    /// The exact ventricular cavity volume of these parameters, mL (cm^3): the endocardial
    /// spheroid below the base plane, [`truncated_spheroid_volume`]`(a, c, xi c)`. The
    /// polyhedral [`cavity_volume`] of the built heart is inscribed in it and approaches it
    /// as `O(spacing^2)`.
    pub fn ventricle_cavity_volume(&self) -> f64 {
        let v = &self.ventricle;
        truncated_spheroid_volume(v.radius, v.half_length, v.base_fraction * v.half_length)
    }
}
