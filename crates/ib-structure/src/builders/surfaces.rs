//! Open triangulated surfaces: cylindrical tubes and flat sheets.

use std::f64::consts::PI;

use super::{Shape, finite_point, point_count};
use crate::error::{at_least, positive};
use crate::vector::{cross, dot, norm};
use crate::{StructureError, Topology};

/// Two triangles `[A, B, C]`, `[A, C, D]` of the quad `A, B, C, D` (in this order around it).
fn quad(triangles: &mut Vec<[usize; 3]>, a: usize, b: usize, c: usize, d: usize) {
    triangles.push([a, b, c]);
    triangles.push([a, c, d]);
}

/// The open cylindrical surface of radius `radius` around the axis from `base` along
/// `direction` (normalized here), of length `length`:
///
/// ```text
/// X_{j,k} = base + s_j e + radius (cos phi_k e1 + sin phi_k e2),   point index j n_around + k
/// s_j = j length / (n_along - 1), j = 0..n_along;   phi_k = 2 pi k / n_around, k = 0..n_around
/// ```
///
/// with `e = direction / |direction|`, `e1` the unit vector orthogonal to `e` obtained from the
/// coordinate axis along which `e` has its smallest component, and `e2 = e x e1`. The two end
/// rings are open. Triangles have outward normals (away from the axis).
///
/// Errors: non-finite `base`, a zero or non-finite `direction`, `radius` or `length` not
/// finite and > 0, `n_around < 3`, `n_along < 2`, more than [`super::MAX_POINTS`] points.
pub fn tube(
    base: [f64; 3],
    direction: [f64; 3],
    radius: f64,
    length: f64,
    n_around: usize,
    n_along: usize,
) -> Result<Shape<3>, StructureError> {
    finite_point("base", &base)?;
    finite_point("direction", &direction)?;
    positive(|| "|direction|".into(), norm(&direction))?;
    positive(|| "radius".into(), radius)?;
    positive(|| "length".into(), length)?;
    at_least(|| "n_around".into(), n_around, 3, "points around")?;
    at_least(|| "n_along".into(), n_along, 2, "rings along the axis")?;
    point_count("n_around * n_along", &[n_around, n_along])?;
    let e = direction.map(|v| v / norm(&direction));
    let mut axis = 0;
    for d in 1..3 {
        if e[d].abs() < e[axis].abs() {
            axis = d;
        }
    }
    let mut u = [0.0; 3];
    u[axis] = 1.0;
    let ue = dot(&u, &e);
    let w: [f64; 3] = std::array::from_fn(|d| u[d] - ue * e[d]);
    let e1 = w.map(|v| v / norm(&w));
    let e2 = cross(e, e1);
    let mut points = Vec::with_capacity(n_around * n_along);
    for j in 0..n_along {
        let s = length * j as f64 / (n_along - 1) as f64;
        for k in 0..n_around {
            let phi = 2.0 * PI * k as f64 / n_around as f64;
            let (sn, cs) = phi.sin_cos();
            points.push(std::array::from_fn(|d| {
                base[d] + s * e[d] + radius * (cs * e1[d] + sn * e2[d])
            }));
        }
    }
    let mut triangles = Vec::with_capacity(2 * n_around * (n_along - 1));
    let id = |j: usize, k: usize| j * n_around + k % n_around;
    for j in 0..n_along - 1 {
        for k in 0..n_around {
            // (B - A) ~ e2, (D - A) ~ e at phi = 0, and e2 x e = e1 points outward.
            quad(
                &mut triangles,
                id(j, k),
                id(j, k + 1),
                id(j + 1, k + 1),
                id(j + 1, k),
            );
        }
    }
    Shape {
        points,
        topology: Topology::Surface {
            triangles,
            closed: false,
        },
    }
    .checked()
}

/// The flat parallelogram `origin + s e1 + u e2`, `s, u` in `[0, 1]`, sampled on an
/// `n1 x n2` grid:
///
/// ```text
/// X_{i,j} = origin + i/(n1 - 1) e1 + j/(n2 - 1) e2,   point index i n2 + j
/// ```
///
/// Each grid cell is split into two triangles whose normals point along `e1 x e2` (in 2D:
/// counterclockwise when `e1, e2` is a right-handed pair).
///
/// Errors: non-finite parameters, `e1` and `e2` parallel (or zero), `n1 < 2` or `n2 < 2`, more than [`super::MAX_POINTS`] points.
pub fn sheet<const D: usize>(
    origin: [f64; D],
    e1: [f64; D],
    e2: [f64; D],
    n1: usize,
    n2: usize,
) -> Result<Shape<D>, StructureError> {
    finite_point("origin", &origin)?;
    finite_point("e1", &e1)?;
    finite_point("e2", &e2)?;
    at_least(|| "n1".into(), n1, 2, "points along e1")?;
    at_least(|| "n2".into(), n2, 2, "points along e2")?;
    point_count("n1 * n2", &[n1, n2])?;
    // Gram determinant |e1|^2 |e2|^2 - (e1.e2)^2 = |e1 x e2|^2.
    let gram = dot(&e1, &e1) * dot(&e2, &e2) - dot(&e1, &e2).powi(2);
    if gram.is_nan() || gram <= 1e-14 * dot(&e1, &e1) * dot(&e2, &e2) {
        return Err(StructureError::InvalidValue {
            field: "|e1 x e2|^2 / (|e1|^2 |e2|^2)".into(),
            value: gram / (dot(&e1, &e1) * dot(&e2, &e2)),
            allowed: "edge vectors that span a parallelogram (not parallel, not zero)".into(),
        });
    }
    let mut points = Vec::with_capacity(n1 * n2);
    for i in 0..n1 {
        let s = i as f64 / (n1 - 1) as f64;
        for j in 0..n2 {
            let u = j as f64 / (n2 - 1) as f64;
            points.push(std::array::from_fn(|d| origin[d] + s * e1[d] + u * e2[d]));
        }
    }
    let mut triangles = Vec::with_capacity(2 * (n1 - 1) * (n2 - 1));
    let id = |i: usize, j: usize| i * n2 + j;
    for i in 0..n1 - 1 {
        for j in 0..n2 - 1 {
            quad(
                &mut triangles,
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1),
            );
        }
    }
    Shape {
        points,
        topology: Topology::Surface {
            triangles,
            closed: false,
        },
    }
    .checked()
}
