//! Structured lattices of points (solid regions).

use super::{Shape, finite_point, point_count};
use crate::error::{at_least, positive};
use crate::{StructureError, Topology};

/// The lattice `X_i = origin + i * spacing` (componentwise), `i` in
/// `0..dims[0] x ... x 0..dims[D-1]`, point index in C order (last axis fastest:
/// `(i0 dims[1] + i1) dims[2] + i2` in 3D). Its topology is [`Topology::Volume`] with the
/// dimensions padded by 1 to three axes; its edges link axis neighbours.
///
/// Errors: non-finite `origin`, spacings not finite and > 0, a dimension of 0, more than [`super::MAX_POINTS`] points, `D > 3`.
pub fn lattice<const D: usize>(
    origin: [f64; D],
    spacing: [f64; D],
    dims: [usize; D],
) -> Result<Shape<D>, StructureError> {
    finite_point("origin", &origin)?;
    for d in 0..D {
        positive(|| format!("spacing[{d}]"), spacing[d])?;
        at_least(|| format!("dims[{d}]"), dims[d], 1, "points")?;
    }
    if D > 3 {
        return Err(StructureError::InvalidCount {
            field: "D".into(),
            value: D,
            allowed: "a dimension of at most 3".into(),
        });
    }
    let dims3: [usize; 3] = std::array::from_fn(|d| if d < D { dims[d] } else { 1 });
    let total = point_count("dims", &dims3)?;
    let mut points = Vec::with_capacity(total);
    for p in 0..total {
        let idx = [
            p / (dims3[1] * dims3[2]),
            (p / dims3[2]) % dims3[1],
            p % dims3[2],
        ];
        points.push(std::array::from_fn(|d| {
            origin[d] + idx[d] as f64 * spacing[d]
        }));
    }
    Shape {
        points,
        topology: Topology::Volume { dims: dims3 },
    }
    .checked()
}
