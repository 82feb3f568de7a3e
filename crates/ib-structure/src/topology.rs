//! How the points of a structure are connected.

use crate::StructureError;
use crate::error::{at_least, distinct, in_range};

/// The connectivity of a structure's points, as far as its energies and diagnostics need it.
///
/// ```text
/// OpenCurve:    0 - 1 - 2 - ... - (n-1)
/// ClosedCurve:  0 - 1 - 2 - ... - (n-1) - 0
/// Surface:      triangles [i, j, k]; on a closed surface counterclockwise seen from outside
/// Volume:       lattice of dims[0] x dims[1] x dims[2] points, point (i, j, k) at index
///               (i dims[1] + j) dims[2] + k (C order); in 2D dims[2] = 1
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub enum Topology {
    /// Unconnected points.
    Points,
    /// A curve through the points in index order, at least 2 points.
    OpenCurve,
    /// A closed curve through the points in index order, at least 3 points.
    ClosedCurve,
    /// A triangulated surface.
    Surface {
        /// Triangles as point-index triples.
        triangles: Vec<[usize; 3]>,
        /// True if the surface is closed and consistently oriented: every directed edge
        /// `(i, j)` of a triangle appears in exactly one triangle, and so does `(j, i)`.
        closed: bool,
    },
    /// A structured lattice of points (a solid region).
    Volume {
        /// Points per axis; the product is the point count. `dims[2] = 1` in 2D.
        dims: [usize; 3],
    },
}

impl Topology {
    /// A short name for plans and logs.
    pub fn name(&self) -> &'static str {
        match self {
            Topology::Points => "points",
            Topology::OpenCurve => "open curve",
            Topology::ClosedCurve => "closed curve",
            Topology::Surface { closed: true, .. } => "closed surface",
            Topology::Surface { closed: false, .. } => "open surface",
            Topology::Volume { .. } => "volume",
        }
    }

    /// The unique undirected links `[i, j]` between neighbouring points of a structure of
    /// `n_points` points: consecutive points of curves (in order, with `[n - 1, 0]` last for a
    /// closed curve), triangle edges of surfaces (as `[min, max]`, sorted), axis neighbours
    /// of lattices (`[p, p + stride]`, by point then axis).
    pub fn edges(&self, n_points: usize) -> Vec<[usize; 2]> {
        match self {
            Topology::Points => Vec::new(),
            Topology::OpenCurve => (1..n_points).map(|i| [i - 1, i]).collect(),
            Topology::ClosedCurve => {
                let mut e: Vec<[usize; 2]> = (1..n_points).map(|i| [i - 1, i]).collect();
                if n_points >= 3 {
                    e.push([n_points - 1, 0]);
                }
                e
            }
            Topology::Surface { triangles, .. } => {
                let mut e: Vec<[usize; 2]> = triangles
                    .iter()
                    .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
                    .map(|[i, j]| [i.min(j), i.max(j)])
                    .collect();
                e.sort_unstable();
                e.dedup();
                e
            }
            Topology::Volume { dims } => {
                let strides = [dims[1] * dims[2], dims[2], 1];
                let mut e = Vec::new();
                for i in 0..dims[0] {
                    for j in 0..dims[1] {
                        for k in 0..dims[2] {
                            let p = (i * dims[1] + j) * dims[2] + k;
                            let idx = [i, j, k];
                            for ax in 0..3 {
                                if idx[ax] + 1 < dims[ax] {
                                    e.push([p, p + strides[ax]]);
                                }
                            }
                        }
                    }
                }
                e
            }
        }
    }

    /// Checks the topology against a structure of `n_points` points in dimension `dim`:
    /// curve lengths, triangle indices (in range, distinct), the closedness and orientation
    /// of a surface marked closed, lattice sizes.
    pub fn validate(&self, n_points: usize, dim: usize) -> Result<(), StructureError> {
        match self {
            Topology::Points => Ok(()),
            Topology::OpenCurve => at_least(
                || "points.len()".into(),
                n_points,
                2,
                "points for an open curve",
            ),
            Topology::ClosedCurve => at_least(
                || "points.len()".into(),
                n_points,
                3,
                "points for a closed curve",
            ),
            Topology::Surface { triangles, closed } => {
                for (t, tri) in triangles.iter().enumerate() {
                    for (v, &i) in tri.iter().enumerate() {
                        in_range(|| format!("triangles[{t}][{v}]"), i, n_points)?;
                    }
                    distinct(|| format!("triangles[{t}]"), tri)?;
                }
                if *closed {
                    check_closed_oriented(triangles)?;
                }
                Ok(())
            }
            Topology::Volume { dims } => {
                for (ax, &n) in dims.iter().enumerate() {
                    at_least(|| format!("dims[{ax}]"), n, 1, "points")?;
                }
                if dim < 3 && dims[2] != 1 {
                    return Err(StructureError::InvalidCount {
                        field: "dims[2]".into(),
                        value: dims[2],
                        allowed: format!("1 for a lattice in {dim}D"),
                    });
                }
                let total = dims[0] * dims[1] * dims[2];
                if total != n_points {
                    return Err(StructureError::InvalidCount {
                        field: "dims[0] * dims[1] * dims[2]".into(),
                        value: total,
                        allowed: format!("the number of points, {n_points}"),
                    });
                }
                Ok(())
            }
        }
    }
}

/// Every directed edge appears once, and its reverse once.
fn check_closed_oriented(triangles: &[[usize; 3]]) -> Result<(), StructureError> {
    let mut directed: Vec<[usize; 2]> = triangles
        .iter()
        .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
        .collect();
    directed.sort_unstable();
    let fail = |problem: String| {
        Err(StructureError::InvalidTopology {
            field: "Surface.triangles (closed: true)".into(),
            problem,
        })
    };
    if triangles.is_empty() {
        return fail("a closed surface needs triangles, got none".into());
    }
    for w in directed.windows(2) {
        if w[0] == w[1] {
            return fail(format!(
                "directed edge ({}, {}) is used by two triangles; a closed, consistently \
                 oriented surface uses each directed edge once",
                w[0][0], w[0][1]
            ));
        }
    }
    for &[i, j] in &directed {
        if directed.binary_search(&[j, i]).is_err() {
            return fail(format!(
                "edge ({i}, {j}) has no neighbour triangle using ({j}, {i}); a closed, \
                 consistently oriented surface has none on its boundary"
            ));
        }
    }
    Ok(())
}
