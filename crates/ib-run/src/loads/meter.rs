//! Flow meters: the volume flux `Q = int u.n dA` through a disc or a loop of structure points.
//!
//! The flux is a quadrature of the kernel-interpolated velocity `J u` at points spaced about
//! `h/2` (the spacing passed in), each carrying its vector weight `n dA`:
//!
//! - **Disc** (3D): `n_r = ceil(r / spacing)` rings at the midpoint radii
//!   `r_i = (i + 1/2) r / n_r`, ring `i` with `m_i = max(3, ceil(2 pi r_i / spacing))`
//!   equally spaced points of weight `2 pi r_i (r / n_r) / m_i`. The weights sum to `pi r^2`
//!   exactly and their first moment about the centre vanishes, so the rule is exact for a
//!   velocity linear in space. In 2D the disc is the segment of half-length `r` across
//!   `normal`, cut into `ceil(2 r / spacing)` equal pieces sampled at their midpoints.
//! - **Ring** (3D): the fan of triangles `(c, X_i, X_{i+1})` from the centroid `c` of the loop
//!   points (closing back to the first), each with vector area `(X_i - c) x (X_{i+1} - c) / 2`,
//!   so the normal follows the right-hand rule of the loop order. Each triangle is cut into
//!   `m^2` congruent triangles, `m = ceil(longest edge / spacing)`, sampled at their centroids
//!   (exact for linear velocities). In 2D the points form an open polyline; each piece
//!   `t = X_{i+1} - X_i` has the vector weight `(t_y, -t_x)` (to the right of the direction of
//!   travel), cut into `ceil(|t| / spacing)` pieces sampled at their midpoints.
//!
//! The sign: positive along `normal` for a disc, along the right-hand normal for a ring.
//!
//! **A ring measures the flow relative to itself**: `Q = int (u - w).n dA`, with `w` the
//! velocity of the moving surface, linear on each fan triangle (segment in 2D) between the
//! velocities `J u (X_i)` of its loop points and, at the centroid, their mean. The `w` part is
//! integrated exactly (`A . (w_c + w_i + w_{i+1}) / 3` per fan triangle). So a valve ring that
//! moves with the fluid, as the base of a contracting ventricle does, measures only the blood
//! that crosses it, and a cavity closed over the loop changes its volume by the measured
//! volumes (up to leaks through its walls).

use crate::simulation::Body;
use ib_delta::{KernelKind, interpolate_vector};
use ib_grid::{FaceVector, Grid};
use std::f64::consts::PI;

/// The surface a meter measures the flux through.
#[derive(Clone, Debug, PartialEq)]
pub enum MeterSurface<const D: usize> {
    /// A fixed flat disc (a segment in 2D).
    Disc {
        /// Centre.
        center: [f64; D],
        /// Unit normal.
        normal: [f64; D],
        /// Radius (half-length in 2D).
        radius: f64,
    },
    /// The surface spanned by structure points, moving with them.
    Ring {
        /// Index of the structure among the simulation's bodies.
        structure: usize,
        /// Point indices in loop order.
        points: Vec<usize>,
    },
}

/// A flow meter (diagnostics column `q_NAME`).
#[derive(Clone, Debug, PartialEq)]
pub struct Meter<const D: usize> {
    /// Name.
    pub name: String,
    /// The surface.
    pub surface: MeterSurface<D>,
}

impl<const D: usize> Meter<D> {
    /// A disc meter; `normal` is normalized.
    ///
    /// # Panics
    /// If `normal` is zero or not finite, or `radius` is not positive and finite.
    #[track_caller]
    pub fn disc(name: impl Into<String>, center: [f64; D], normal: [f64; D], radius: f64) -> Self {
        let len = normal.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(
            len.is_finite() && len > 0.0,
            "Meter::disc: the normal must be nonzero and finite"
        );
        assert!(
            radius.is_finite() && radius > 0.0,
            "Meter::disc: the radius must be positive and finite"
        );
        Self {
            name: name.into(),
            surface: MeterSurface::Disc {
                center,
                normal: normal.map(|v| v / len),
                radius,
            },
        }
    }

    /// A ring meter on the points `points` (loop order) of body `structure`.
    pub fn ring(name: impl Into<String>, structure: usize, points: Vec<usize>) -> Self {
        Self {
            name: name.into(),
            surface: MeterSurface::Ring { structure, points },
        }
    }

    /// Calls `f(x, w)` for every quadrature point `x` with its vector weight `w = n dA`,
    /// points about `spacing` apart (see the module doc).
    ///
    /// # Panics
    /// If a ring names a body or a point that does not exist.
    #[track_caller]
    pub fn for_each_point(
        &self,
        spacing: f64,
        bodies: &[Body<D>],
        mut f: impl FnMut([f64; D], [f64; D]),
    ) {
        match &self.surface {
            MeterSurface::Disc {
                center,
                normal,
                radius,
            } => disc_points(*center, *normal, *radius, spacing, &mut f),
            MeterSurface::Ring { structure, points } => {
                let x = &bodies[*structure].x;
                if D == 2 {
                    polyline_points(x, points, spacing, &mut f);
                } else {
                    fan_points(x, points, spacing, &mut f);
                }
            }
        }
    }

    /// True if the meter has a geometric orifice ([`Meter::orifice_area`]): a ring in 3D.
    pub fn has_orifice(&self) -> bool {
        D == 3 && matches!(self.surface, MeterSurface::Ring { .. })
    }

    /// The geometric orifice of a ring in 3D (see [`super::orifice_area`]): the area of the
    /// loop's disc that no other point of its structure covers within `h / 2`, rasterized in
    /// cells of `h / 8`. `None` for a disc or in 2D.
    ///
    /// # Panics
    /// If a ring names a body or a point that does not exist, or `h` is not positive.
    #[track_caller]
    pub fn orifice_area(&self, h: f64, bodies: &[Body<D>]) -> Option<f64> {
        let MeterSurface::Ring { structure, points } = &self.surface else {
            return None;
        };
        if !self.has_orifice() {
            return None;
        }
        let x: Vec<[f64; 3]> = bodies[*structure]
            .x
            .iter()
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        Some(super::orifice_area(&x, points, 0.5 * h, 0.125 * h))
    }

    /// The flux `int u.n dA` of the face velocity `u` through the surface, with quadrature
    /// points `grid.h() / 2` apart. No allocation: the points are interpolated in batches.
    ///
    /// A ring whose structure has a point closer to a bounded side than the kernel allows
    /// gives NaN (the next step stops the run with that point's error); otherwise its surface
    /// lies in the convex hull of allowed points, which is allowed too.
    ///
    /// # Panics
    /// As [`Meter::for_each_point`], and if a disc's quadrature point breaks the kernel's
    /// clearance along a bounded axis (the case loader and the build check discs).
    #[track_caller]
    pub fn flux(
        &self,
        kernel: KernelKind,
        grid: &Grid<D>,
        u: &FaceVector<D>,
        bodies: &[Body<D>],
    ) -> f64 {
        if let MeterSurface::Ring { structure, .. } = &self.surface
            && !grid.is_periodic()
            && ib_delta::check_clearance(kernel, grid, &bodies[*structure].x).is_err()
        {
            return f64::NAN;
        }
        let mut batch = Batch::<D> {
            kernel,
            grid,
            u,
            x: [[0.0; D]; BATCH],
            w: [[0.0; D]; BATCH],
            out: [[0.0; D]; BATCH],
            len: 0,
            sum: 0.0,
        };
        self.for_each_point(0.5 * grid.h(), bodies, |x, w| batch.push(x, w));
        if let MeterSurface::Ring { structure, points } = &self.surface {
            // The moving surface's own flux, a weighted sum of the loop points' velocities.
            surface_weights(&bodies[*structure].x, points, |x, w| {
                batch.push(x, w.map(|v| -v));
            });
        }
        batch.flush();
        batch.sum
    }
}

/// `int w.n dA` over a ring's surface moving with its loop points, written as
/// `sum_i w_i . W_i` with `w_i = J u (X_i)`: calls `f(X_i, W_i)`. In 3D, with `A_i` the
/// vector area of fan triangle `(c, X_i, X_{i+1})` and the centroid's velocity the mean of
/// the `w_i`, `sum_i A_i . (w_c + w_i + w_{i+1}) / 3` gives
/// `W_i = (A_{i-1} + A_i + sum_j A_j / k) / 3`; in 2D each segment's normal weight
/// `n_s = (t_y, -t_x)` is shared by its ends, `W_i = (n_{i-1} + n_i) / 2`.
fn surface_weights<const D: usize>(
    x: &[[f64; D]],
    idx: &[usize],
    mut f: impl FnMut([f64; D], [f64; D]),
) {
    let k = idx.len();
    if D == 2 {
        let normal = |s: usize| -> [f64; D] {
            let t: [f64; D] = std::array::from_fn(|d| x[idx[s + 1]][d] - x[idx[s]][d]);
            std::array::from_fn(|d| if d == 0 { t[1] } else { -t[0] })
        };
        for i in 0..k {
            let w: [f64; D] = std::array::from_fn(|d| {
                let before = if i > 0 { normal(i - 1)[d] } else { 0.0 };
                let after = if i + 1 < k { normal(i)[d] } else { 0.0 };
                0.5 * (before + after)
            });
            f(x[idx[i]], w);
        }
        return;
    }
    let c = loop_centroid(x, idx);
    let area = |i: usize| -> [f64; D] {
        let (p, q) = (x[idx[i]], x[idx[(i + 1) % k]]);
        let a: [f64; D] = std::array::from_fn(|d| p[d] - c[d]);
        let b: [f64; D] = std::array::from_fn(|d| q[d] - c[d]);
        cross(a, b).map(|v| 0.5 * v)
    };
    let mut total = [0.0; D];
    for i in 0..k {
        let a = area(i);
        for d in 0..D {
            total[d] += a[d];
        }
    }
    for i in 0..k {
        let (before, here) = (area((i + k - 1) % k), area(i));
        let w: [f64; D] =
            std::array::from_fn(|d| (before[d] + here[d] + total[d] / k as f64) / 3.0);
        f(x[idx[i]], w);
    }
}

const BATCH: usize = 64;

/// Quadrature points waiting for one interpolation call.
struct Batch<'a, const D: usize> {
    kernel: KernelKind,
    grid: &'a Grid<D>,
    u: &'a FaceVector<D>,
    x: [[f64; D]; BATCH],
    w: [[f64; D]; BATCH],
    out: [[f64; D]; BATCH],
    len: usize,
    sum: f64,
}

impl<const D: usize> Batch<'_, D> {
    fn push(&mut self, x: [f64; D], w: [f64; D]) {
        if self.len == BATCH {
            self.flush();
        }
        self.x[self.len] = x;
        self.w[self.len] = w;
        self.len += 1;
    }

    fn flush(&mut self) {
        let n = self.len;
        interpolate_vector(
            self.kernel,
            self.grid,
            self.u,
            &self.x[..n],
            &mut self.out[..n],
        );
        for (u, w) in self.out[..n].iter().zip(&self.w[..n]) {
            self.sum += (0..D).map(|d| u[d] * w[d]).sum::<f64>();
        }
        self.len = 0;
    }
}

fn disc_points<const D: usize>(
    c: [f64; D],
    n: [f64; D],
    r: f64,
    spacing: f64,
    f: &mut impl FnMut([f64; D], [f64; D]),
) {
    if D == 2 {
        let e: [f64; D] = std::array::from_fn(|d| if d == 0 { -n[1] } else { n[0] });
        let m = (2.0 * r / spacing).ceil().max(1.0) as usize;
        let len = 2.0 * r / m as f64;
        for j in 0..m {
            let s = -r + (j as f64 + 0.5) * len;
            f(std::array::from_fn(|d| c[d] + s * e[d]), n.map(|v| v * len));
        }
        return;
    }
    // An orthonormal basis (e1, e2) of the disc's plane.
    let a = (0..D)
        .min_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(0);
    let mut axis = [0.0; D];
    axis[a] = 1.0;
    let e1 = normalized(cross(n, axis));
    let e2 = cross(n, e1);
    let nr = (r / spacing).ceil().max(1.0) as usize;
    let dr = r / nr as f64;
    for i in 0..nr {
        let ri = (i as f64 + 0.5) * dr;
        let m = ((2.0 * PI * ri / spacing).ceil() as usize).max(3);
        let w = 2.0 * PI * ri * dr / m as f64;
        for j in 0..m {
            let th = 2.0 * PI * j as f64 / m as f64;
            let (s, co) = th.sin_cos();
            f(
                std::array::from_fn(|d| c[d] + ri * (co * e1[d] + s * e2[d])),
                n.map(|v| v * w),
            );
        }
    }
}

fn polyline_points<const D: usize>(
    x: &[[f64; D]],
    idx: &[usize],
    spacing: f64,
    f: &mut impl FnMut([f64; D], [f64; D]),
) {
    for pair in idx.windows(2) {
        let (a, b) = (x[pair[0]], x[pair[1]]);
        let t: [f64; D] = std::array::from_fn(|d| b[d] - a[d]);
        let len = t.iter().map(|v| v * v).sum::<f64>().sqrt();
        let m = (len / spacing).ceil().max(1.0) as usize;
        let w: [f64; D] = std::array::from_fn(|d| (if d == 0 { t[1] } else { -t[0] }) / m as f64);
        for j in 0..m {
            let s = (j as f64 + 0.5) / m as f64;
            f(std::array::from_fn(|d| a[d] + s * t[d]), w);
        }
    }
}

fn fan_points<const D: usize>(
    x: &[[f64; D]],
    idx: &[usize],
    spacing: f64,
    f: &mut impl FnMut([f64; D], [f64; D]),
) {
    let c = loop_centroid(x, idx);
    for (i, &p) in idx.iter().enumerate() {
        let q = idx[(i + 1) % idx.len()];
        let a: [f64; D] = std::array::from_fn(|d| x[p][d] - c[d]);
        let b: [f64; D] = std::array::from_fn(|d| x[q][d] - c[d]);
        let ab: [f64; D] = std::array::from_fn(|d| b[d] - a[d]);
        let longest = [a, b, ab]
            .iter()
            .map(|e| e.iter().map(|v| v * v).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        let m = (longest / spacing).ceil().max(1.0) as usize;
        let area = cross(a, b);
        let w: [f64; D] = area.map(|v| 0.5 * v / (m * m) as f64);
        let mf = m as f64;
        let mut at = |s: f64, t: f64| f(std::array::from_fn(|d| c[d] + s * a[d] + t * b[d]), w);
        for i in 0..m {
            for j in 0..m - i {
                at((i as f64 + 1.0 / 3.0) / mf, (j as f64 + 1.0 / 3.0) / mf);
                if i + j + 2 <= m {
                    at((i as f64 + 2.0 / 3.0) / mf, (j as f64 + 2.0 / 3.0) / mf);
                }
            }
        }
    }
}

/// The centroid of the loop points `idx` of `x`: the fan's apex.
pub(super) fn loop_centroid<const D: usize>(x: &[[f64; D]], idx: &[usize]) -> [f64; D] {
    let k = idx.len() as f64;
    std::array::from_fn(|d| idx.iter().map(|&i| x[i][d]).sum::<f64>() / k)
}

/// The cross product of two 3-vectors (only called with `D = 3`).
pub(super) fn cross<const D: usize>(a: [f64; D], b: [f64; D]) -> [f64; D] {
    std::array::from_fn(|d| {
        let (i, j) = ((d + 1) % 3, (d + 2) % 3);
        a[i] * b[j] - a[j] * b[i]
    })
}

fn normalized<const D: usize>(v: [f64; D]) -> [f64; D] {
    let len = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.map(|x| x / len)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moments<const D: usize>(
        m: &Meter<D>,
        bodies: &[Body<D>],
        spacing: f64,
    ) -> (usize, [f64; D], [[f64; D]; D]) {
        let mut count = 0;
        let mut w0 = [0.0; D];
        let mut w1 = [[0.0; D]; D];
        m.for_each_point(spacing, bodies, |x, w| {
            count += 1;
            for d in 0..D {
                w0[d] += w[d];
                for e in 0..D {
                    w1[d][e] += w[d] * x[e];
                }
            }
        });
        (count, w0, w1)
    }

    #[test]
    fn disc_weights_sum_to_the_area_with_the_centre_as_first_moment() {
        let c = [0.3, -0.2, 0.7];
        let m = Meter::<3>::disc("d", c, [1.0, 2.0, -2.0], 0.37);
        let (count, w0, w1) = moments(&m, &[], 0.02);
        let n = [1.0 / 3.0, 2.0 / 3.0, -2.0 / 3.0];
        let area = PI * 0.37 * 0.37;
        assert!(
            count > (area / (0.02 * 0.02)) as usize / 2,
            "{count} points"
        );
        for d in 0..3 {
            assert!((w0[d] - area * n[d]).abs() < 1e-13, "{w0:?}");
            for e in 0..3 {
                assert!((w1[d][e] - area * n[d] * c[e]).abs() < 1e-13);
            }
        }
        let s = Meter::<2>::disc("s", [0.1, 0.2], [0.0, -3.0], 0.25);
        let (_, w0, w1) = moments(&s, &[], 0.02);
        assert!((w0[0]).abs() < 1e-15 && (w0[1] + 0.5).abs() < 1e-14);
        assert!((w1[1][0] + 0.05).abs() < 1e-14 && (w1[1][1] + 0.1).abs() < 1e-14);
    }
}
