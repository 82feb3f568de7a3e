//! Curves: ellipses, circles and straight segments.

use std::f64::consts::PI;

use super::{Shape, finite_point, point_count};
use crate::error::{at_least, positive};
use crate::{StructureError, Topology};

/// The closed curve `X_k = center + (a cos theta_k, b sin theta_k)`,
/// `theta_k = 2 pi k / n`, `k = 0..n` (uniform in the parameter angle, counterclockwise,
/// starting on the positive x axis).
///
/// Its shoelace area is `(n/2) a b sin(2 pi / n)`, which tends to `pi a b`. For `n` a multiple
/// of 4 its extents are exactly `2a` and `2b` (up to round-off).
///
/// Errors: `n < 3` or above [`super::MAX_POINTS`], a non-finite centre, `a` or `b` not finite and > 0.
pub fn ellipse(center: [f64; 2], a: f64, b: f64, n: usize) -> Result<Shape<2>, StructureError> {
    finite_point("center", &center)?;
    positive(|| "a".into(), a)?;
    positive(|| "b".into(), b)?;
    at_least(|| "n".into(), n, 3, "points for a closed curve")?;
    point_count("n", &[n])?;
    let points = (0..n)
        .map(|k| {
            let theta = 2.0 * PI * k as f64 / n as f64;
            [center[0] + a * theta.cos(), center[1] + b * theta.sin()]
        })
        .collect();
    Shape {
        points,
        topology: Topology::ClosedCurve,
    }
    .checked()
}

/// The circle of radius `r`: [`ellipse`]`(center, r, r, n)`, a regular `n`-gon with
/// chord `2 r sin(pi / n)`.
pub fn circle(center: [f64; 2], r: f64, n: usize) -> Result<Shape<2>, StructureError> {
    positive(|| "r".into(), r)?;
    ellipse(center, r, r, n)
}

/// The open curve `X_k = (1 - s_k) start + s_k end`, `s_k = k/(n - 1)`, `k = 0..n`: `n`
/// equally spaced points from `start` to `end`, both included exactly, spacing
/// `|end - start| / (n - 1)`.
///
/// Errors: `n < 2` or above [`super::MAX_POINTS`], non-finite end points, `start == end`.
pub fn segment<const D: usize>(
    start: [f64; D],
    end: [f64; D],
    n: usize,
) -> Result<Shape<D>, StructureError> {
    finite_point("start", &start)?;
    finite_point("end", &end)?;
    at_least(|| "n".into(), n, 2, "points for an open curve")?;
    point_count("n", &[n])?;
    let length = crate::vector::norm(&crate::vector::sub(&end, &start));
    positive(|| "|end - start|".into(), length)?;
    let points = (0..n)
        .map(|k| {
            let s = k as f64 / (n - 1) as f64;
            std::array::from_fn(|d| (1.0 - s) * start[d] + s * end[d])
        })
        .collect();
    Shape {
        points,
        topology: Topology::OpenCurve,
    }
    .checked()
}
