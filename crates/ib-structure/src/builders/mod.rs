//! Builders of common shapes: points in a reference configuration plus their [`Topology`].
//!
//! | builder | D | topology | points |
//! |---|---|---|---|
//! | [`ellipse`], [`circle`] | 2 | closed curve | `n`, uniform in the parameter angle, counterclockwise |
//! | [`segment`] | any | open curve | `n`, uniform, both ends included |
//! | [`sphere`], [`ellipsoid`] | 3 | closed surface | icosphere: `10 4^m + 2` points, `20 4^m` outward triangles |
//! | [`tube`] | 3 | open surface | `n_around x n_along` rings, outward triangles |
//! | [`sheet`] | any | open surface | `n1 x n2` grid of a parallelogram |
//! | [`lattice`] | any | volume | `dims[0] x ... x dims[D-1]` points |
//! | [`left_heart`] | 3 | six parts of open surfaces | Peskin's left heart, see [`heart`] |
//!
//! Point counts are chosen by the caller; for example IBAMR's ellipse-to-circle test uses a
//! closed curve of `N_b ~ 3 x 2 pi R / h` points so that the spacing is about `h/3`.
//! Every builder validates its parameters and returns a [`StructureError`] that names the
//! offending one; a builder asked for more than [`MAX_POINTS`] points refuses before it
//! allocates.

mod curves;
pub mod heart;
mod icosphere;
mod lattice;
mod surfaces;

pub use curves::{circle, ellipse, segment};
pub use heart::{LeftHeart, LeftHeartParams, left_heart};
pub use icosphere::{MAX_REFINEMENT, ellipsoid, sphere};
pub use lattice::lattice;
pub use surfaces::{sheet, tube};

use crate::{StructureError, Topology};

/// A built shape: reference positions and their topology, ready for
/// [`Structure::from_shape`](crate::Structure::from_shape).
#[derive(Debug, Clone, PartialEq)]
pub struct Shape<const D: usize> {
    /// Reference positions.
    pub points: Vec<[f64; D]>,
    /// How the points are connected.
    pub topology: Topology,
}

impl<const D: usize> Shape<D> {
    /// The shape, or an error if finite parameters overflowed into a point that is not
    /// finite (a centre of 1e308 plus a radius, say).
    fn checked(self) -> Result<Self, StructureError> {
        for (k, p) in self.points.iter().enumerate() {
            if let Some(d) = (0..D).find(|&d| !p[d].is_finite()) {
                return Err(StructureError::InvalidValue {
                    field: format!("points[{k}][{d}]"),
                    value: p[d],
                    allowed: "parameters whose points are finite (these overflow f64)".into(),
                });
            }
        }
        Ok(self)
    }

    /// The topology's undirected links ([`Topology::edges`]).
    pub fn edges(&self) -> Vec<[usize; 2]> {
        self.topology.edges(self.points.len())
    }
}

/// Most points one builder places, `2^24` (about 16.8 million): a larger count is taken for a
/// mistake and refused rather than allocated. The icosphere's [`MAX_REFINEMENT`] stays below.
pub const MAX_POINTS: usize = 1 << 24;

/// The product of `counts` (points along each direction), refused above [`MAX_POINTS`] or
/// when it overflows.
fn point_count(field: &str, counts: &[usize]) -> Result<usize, StructureError> {
    match counts.iter().try_fold(1usize, |a, &n| a.checked_mul(n)) {
        Some(total) if total <= MAX_POINTS => Ok(total),
        total => Err(StructureError::InvalidCount {
            field: field.into(),
            value: total.unwrap_or(usize::MAX),
            allowed: format!("at most {MAX_POINTS} points in all"),
        }),
    }
}

/// Checks that every coordinate of a point parameter is finite.
fn finite_point<const D: usize>(field: &str, p: &[f64; D]) -> Result<(), StructureError> {
    for d in 0..D {
        crate::error::finite(|| format!("{field}[{d}]"), p[d])?;
    }
    Ok(())
}
