//! Icospheres: closed triangulated spheres and ellipsoids by icosahedron subdivision.

use std::collections::HashMap;

use super::{Shape, finite_point};
use crate::error::positive;
use crate::{StructureError, Topology};

/// Largest refinement level accepted (`20 4^10 ~ 2e7` triangles).
pub const MAX_REFINEMENT: usize = 10;

/// The closed sphere of radius `r`: a regular icosahedron inscribed in the sphere, each
/// triangle split `refinement` times into four through its edge midpoints, new points
/// projected radially onto the sphere.
///
/// Level `m` has `10 4^m + 2` points, `30 4^m` edges and `20 4^m` triangles, all oriented
/// counterclockwise seen from outside (outward normals), so the enclosed volume
/// ([`Structure::enclosed_measure`](crate::Structure::enclosed_measure)) is positive. All points
/// lie on the sphere, the polyhedron is inscribed and its volume approaches
/// `4/3 pi r^3` from below, with an error `O(4^-m)` (second order in the edge length).
///
/// Errors: non-finite centre, `r` not finite and > 0, `refinement > MAX_REFINEMENT`.
pub fn sphere(center: [f64; 3], r: f64, refinement: usize) -> Result<Shape<3>, StructureError> {
    positive(|| "r".into(), r)?;
    ellipsoid(center, [r; 3], refinement)
}

/// The closed ellipsoid with semi-axes `radii` along x, y, z: the unit [`sphere`] of the same
/// refinement scaled by `radii` and moved to `center` (the scaling keeps the orientation).
///
/// Errors: non-finite centre, radii not finite and > 0, `refinement > MAX_REFINEMENT`.
pub fn ellipsoid(
    center: [f64; 3],
    radii: [f64; 3],
    refinement: usize,
) -> Result<Shape<3>, StructureError> {
    finite_point("center", &center)?;
    for (d, &r) in radii.iter().enumerate() {
        positive(|| format!("radii[{d}]"), r)?;
    }
    if refinement > MAX_REFINEMENT {
        return Err(StructureError::InvalidCount {
            field: "refinement".into(),
            value: refinement,
            allowed: format!("at most {MAX_REFINEMENT}"),
        });
    }
    let (unit, triangles) = unit_icosphere(refinement);
    let points = unit
        .iter()
        .map(|p| std::array::from_fn(|d| center[d] + radii[d] * p[d]))
        .collect();
    Shape {
        points,
        topology: Topology::Surface {
            triangles,
            closed: true,
        },
    }
    .checked()
}

fn normalized(p: [f64; 3]) -> [f64; 3] {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p.map(|v| v / n)
}

/// Unit icosphere of level `m`: points and outward triangles.
fn unit_icosphere(m: usize) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut points: Vec<[f64; 3]> = [
        [-1.0, g, 0.0],
        [1.0, g, 0.0],
        [-1.0, -g, 0.0],
        [1.0, -g, 0.0],
        [0.0, -1.0, g],
        [0.0, 1.0, g],
        [0.0, -1.0, -g],
        [0.0, 1.0, -g],
        [g, 0.0, -1.0],
        [g, 0.0, 1.0],
        [-g, 0.0, -1.0],
        [-g, 0.0, 1.0],
    ]
    .into_iter()
    .map(normalized)
    .collect();
    // Counterclockwise seen from outside.
    let mut triangles: Vec<[usize; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..m {
        let mut midpoints: HashMap<(usize, usize), usize> = HashMap::new();
        let mut mid = |i: usize, j: usize, points: &mut Vec<[f64; 3]>| -> usize {
            *midpoints.entry((i.min(j), i.max(j))).or_insert_with(|| {
                let (p, q) = (points[i], points[j]);
                points.push(normalized(std::array::from_fn(|d| 0.5 * (p[d] + q[d]))));
                points.len() - 1
            })
        };
        let mut next = Vec::with_capacity(4 * triangles.len());
        for &[a, b, c] in &triangles {
            let ab = mid(a, b, &mut points);
            let bc = mid(b, c, &mut points);
            let ca = mid(c, a, &mut points);
            next.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        triangles = next;
    }
    (points, triangles)
}
