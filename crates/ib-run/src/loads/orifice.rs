//! The geometric orifice of a ring: the area of the loop's disc that no other point of its
//! structure covers, seen along the loop's normal.
//!
//! For a valve whose ring is a loop of its own points (a ring [`super::Meter`]) this is the
//! opening an echocardiographer would trace: project the leaflets onto the ring's plane and
//! measure what they leave open. Here:
//!
//! - the plane passes through the centroid `c` of the loop points, normal to the loop's vector
//!   area `sum_i (X_i - c) x (X_{i+1} - c) / 2` (the fan of [`super::Meter`]'s ring);
//! - the disc is the loop projected onto that plane (a polygon, even-odd rule);
//! - every other point of the structure, at any height, covers the disc within `cover` of its
//!   projection (a line of sight along the normal closer than `cover` to a point is blocked);
//! - the disc is rasterized in square cells of side `cell`, whose centres are tested: the area
//!   is exact for the raster and within about `perimeter * cell` of the continuous one.
//!
//! The diagnostics take `cover = h / 2` (the leaflets' points are about `h / 2` apart, so a
//! sheet seen face on covers its whole projection) and `cell = h / 8`: a hole registers once it
//! is more than a grid cell across. A closed valve whose leaflets meet reads 0; the kernel
//! still smears holes up to about `2 h` across (its support), so a positive area with no flow
//! through it is a hole the kernel plugs, which refining the grid would open.

use super::meter::{cross, loop_centroid};
use std::collections::HashSet;

/// The uncovered area of the disc spanned by the loop `ring` of points of `x` (see the module
/// documentation), with cover radius `cover` and raster cell `cell`. 0 for a loop of fewer
/// than 3 points or no area.
///
/// # Panics
/// If `cover` or `cell` is not positive and finite, or `ring` names a point that `x` lacks.
#[track_caller]
pub fn orifice_area(x: &[[f64; 3]], ring: &[usize], cover: f64, cell: f64) -> f64 {
    assert!(
        cover.is_finite() && cover > 0.0 && cell.is_finite() && cell > 0.0,
        "orifice_area: cover and cell must be positive and finite (got {cover}, {cell})"
    );
    let Some(frame) = Frame::of(x, ring) else {
        return 0.0;
    };
    let poly: Vec<[f64; 2]> = ring.iter().map(|&i| frame.project(x[i])).collect();
    let (lo, hi) = bounds(&poly);
    let nx = (((hi[0] - lo[0]) / cell).ceil() as usize).max(1);
    let ny = (((hi[1] - lo[1]) / cell).ceil() as usize).max(1);
    let centre = |i: usize, j: usize| {
        [
            lo[0] + (i as f64 + 0.5) * cell,
            lo[1] + (j as f64 + 0.5) * cell,
        ]
    };
    let mut covered = vec![false; nx * ny];
    let on_ring: HashSet<usize> = ring.iter().copied().collect();
    let span = |q: f64, lo: f64, n: usize| {
        let first = ((q - cover - lo) / cell - 0.5).ceil().max(0.0) as usize;
        let last = ((q + cover - lo) / cell - 0.5).floor();
        (
            first,
            if last < 0.0 {
                0
            } else {
                (last as usize + 1).min(n)
            },
        )
    };
    for (k, p) in x.iter().enumerate() {
        if on_ring.contains(&k) {
            continue;
        }
        let q = frame.project(*p);
        let (i0, i1) = span(q[0], lo[0], nx);
        let (j0, j1) = span(q[1], lo[1], ny);
        for j in j0..j1 {
            for i in i0..i1 {
                let c = centre(i, j);
                if (c[0] - q[0]).powi(2) + (c[1] - q[1]).powi(2) < cover * cover {
                    covered[j * nx + i] = true;
                }
            }
        }
    }
    // Scanlines: the polygon's crossings of each row of centres, filled pairwise.
    let mut open = 0usize;
    let mut xs = Vec::new();
    for j in 0..ny {
        let y = centre(0, j)[1];
        xs.clear();
        for (m, a) in poly.iter().enumerate() {
            let b = poly[(m + 1) % poly.len()];
            if (a[1] <= y) != (b[1] <= y) {
                xs.push(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
            }
        }
        xs.sort_by(f64::total_cmp);
        for pair in xs.chunks_exact(2) {
            for i in 0..nx {
                let cx = centre(i, j)[0];
                if cx >= pair[0] && cx < pair[1] && !covered[j * nx + i] {
                    open += 1;
                }
            }
        }
    }
    open as f64 * cell * cell
}

/// The loop's plane: centroid and an orthonormal basis of the plane.
struct Frame {
    c: [f64; 3],
    e1: [f64; 3],
    e2: [f64; 3],
}

impl Frame {
    fn of(x: &[[f64; 3]], ring: &[usize]) -> Option<Self> {
        if ring.len() < 3 {
            return None;
        }
        let c = loop_centroid(x, ring);
        let rel = |i: usize| [x[i][0] - c[0], x[i][1] - c[1], x[i][2] - c[2]];
        let mut area = [0.0; 3];
        for (m, &i) in ring.iter().enumerate() {
            let (a, b) = (rel(i), rel(ring[(m + 1) % ring.len()]));
            let w = cross(a, b);
            (0..3).for_each(|d| area[d] += 0.5 * w[d]);
        }
        let len = dot(area, area).sqrt();
        if !(len.is_finite() && len > 0.0) {
            return None;
        }
        let n = area.map(|v| v / len);
        // The axis least aligned with n, made orthogonal to it.
        let k = (0..3)
            .min_by(|&a, &b| n[a].abs().total_cmp(&n[b].abs()))
            .unwrap_or(0);
        let mut e1 = [0.0; 3];
        e1[k] = 1.0;
        let along = dot(e1, n);
        let e1 = [
            e1[0] - along * n[0],
            e1[1] - along * n[1],
            e1[2] - along * n[2],
        ];
        let l1 = dot(e1, e1).sqrt();
        let e1 = e1.map(|v| v / l1);
        Some(Self {
            c,
            e1,
            e2: cross(n, e1),
        })
    }

    fn project(&self, p: [f64; 3]) -> [f64; 2] {
        let r = [p[0] - self.c[0], p[1] - self.c[1], p[2] - self.c[2]];
        [dot(r, self.e1), dot(r, self.e2)]
    }
}

fn bounds(poly: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in poly {
        for d in 0..2 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    (lo, hi)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A loop of `n` points on the circle of radius `r` in the plane `z = 0.3`, then the points
    /// of a square lattice of spacing `s` over the disc of radius `r + s` (reaching past the
    /// ring, as leaflets hung from it do) whose distance from the centre is at least `hole`
    /// (at three heights, as leaflets at different levels).
    fn valve(n: usize, r: f64, s: f64, hole: f64) -> (Vec<[f64; 3]>, Vec<usize>) {
        let mut x: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / n as f64;
                [r * a.cos(), r * a.sin(), 0.3]
            })
            .collect();
        let m = (r / s).ceil() as i64;
        for i in -m..=m {
            for j in -m..=m {
                let (px, py) = (i as f64 * s, j as f64 * s);
                let d = px.hypot(py);
                if d < r + s && d >= hole {
                    x.push([px, py, 0.3 - 0.5 * ((i + j).rem_euclid(3)) as f64]);
                }
            }
        }
        (x, (0..n).collect())
    }

    fn rotate(x: &[[f64; 3]]) -> Vec<[f64; 3]> {
        // About the axis (1, 2, 2) / 3 by 0.9 rad, then shifted (Rodrigues).
        let k = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
        let (s, c) = 0.9f64.sin_cos();
        x.iter()
            .map(|&p| {
                let kxp = cross(k, p);
                let kp = dot(k, p);
                let r: Vec<f64> = (0..3)
                    .map(|d| p[d] * c + kxp[d] * s + k[d] * kp * (1.0 - c) + [4.0, -1.0, 2.5][d])
                    .collect();
                [r[0], r[1], r[2]]
            })
            .collect()
    }

    #[test]
    fn an_empty_ring_is_its_polygon() {
        let n = 256;
        let (x, ring) = valve(n, 1.0, 1.0, 10.0);
        assert_eq!(x.len(), n);
        let exact = 0.5 * n as f64 * (2.0 * PI / n as f64).sin();
        let cell = 0.005;
        let a = orifice_area(&x, &ring, 0.05, cell);
        assert!(
            (a - exact).abs() < 2.0 * PI * cell,
            "area {a} against the polygon's {exact}"
        );
        // Either direction of the loop, and any placement in space.
        let back: Vec<usize> = ring.iter().rev().copied().collect();
        assert!((orifice_area(&x, &back, 0.05, cell) - a).abs() < 1e-12);
        let b = orifice_area(&rotate(&x), &ring, 0.05, cell);
        assert!((b - exact).abs() < 2.0 * PI * cell, "rotated: {b}");
    }

    #[test]
    fn leaflets_that_cover_the_disc_leave_nothing_open() {
        let (x, ring) = valve(128, 1.0, 0.06, 0.0);
        assert_eq!(orifice_area(&x, &ring, 0.05, 0.01), 0.0);
        assert_eq!(orifice_area(&rotate(&x), &ring, 0.05, 0.01), 0.0);
        // With a cover smaller than half the lattice's diagonal, the gaps between points open.
        assert!(orifice_area(&x, &ring, 0.03, 0.005) > 0.1);
    }

    #[test]
    fn a_central_hole_is_measured_inside_the_cover() {
        // Lattice points at least 0.4 from the centre, spacing 0.02, cover 0.05: the hole's
        // open part is the disc of radius ~ 0.4 - 0.05 (the lattice's nearest points lie up to
        // half a spacing beyond 0.4).
        let (x, ring) = valve(128, 1.0, 0.02, 0.4);
        for pts in [x.clone(), rotate(&x)] {
            let a = orifice_area(&pts, &ring, 0.05, 0.002);
            let (inner, outer) = (PI * 0.35f64.powi(2), PI * 0.36f64.powi(2));
            assert!(
                a > 0.97 * inner && a < 1.03 * outer,
                "hole {a}, expected {inner}..{outer}"
            );
        }
    }

    #[test]
    fn degenerate_rings_have_no_orifice() {
        let x = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert_eq!(orifice_area(&x, &[0, 1], 0.1, 0.01), 0.0);
        assert_eq!(orifice_area(&x, &[0, 1, 2], 0.1, 0.01), 0.0);
    }
}
