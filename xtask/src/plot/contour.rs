//! Marching squares: the iso-lines of a cell-centred field as line segments.

use super::ScalarImage;

/// The segments of the contour `field == level`, in physical coordinates.
///
/// The field is sampled at cell centres; each square between four neighbouring centres is cut
/// by linear interpolation along its edges. A saddle (four crossed edges) is resolved by the
/// mean of the four corners. Squares with a non-finite corner are skipped. A point shared by
/// two squares is computed from the same two values in the same order, so the segments of a
/// closed contour join bit for bit.
///
/// # Panics
///
/// If `field.values` is not `nx * ny` long.
#[track_caller]
pub fn segments(field: &ScalarImage, level: f64) -> Vec<[[f64; 2]; 2]> {
    let (nx, ny) = (field.nx, field.ny);
    assert_eq!(field.values.len(), nx * ny, "values of a {nx}x{ny} field");
    let h = field.spacing();
    let centre = |i: usize, j: usize| {
        [
            field.lower[0] + (i as f64 + 0.5) * h[0],
            field.lower[1] + (j as f64 + 0.5) * h[1],
        ]
    };
    let mut out = Vec::new();
    for j in 0..ny.saturating_sub(1) {
        for i in 0..nx.saturating_sub(1) {
            // Corners counter-clockwise from bottom-left.
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let v = c.map(|(a, b)| field.values[a + nx * b]);
            if v.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let above = v.map(|x| x > level);
            // Edges bottom, right, top, left, each from its lower-index corner.
            const EDGES: [(usize, usize); 4] = [(0, 1), (1, 2), (3, 2), (0, 3)];
            let cross = |e: usize| {
                let (a, b) = EDGES[e];
                let t = (level - v[a]) / (v[b] - v[a]);
                let (pa, pb) = (centre(c[a].0, c[a].1), centre(c[b].0, c[b].1));
                [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])]
            };
            let cut: Vec<usize> = (0..4)
                .filter(|&e| above[EDGES[e].0] != above[EDGES[e].1])
                .collect();
            match cut.len() {
                2 => out.push([cross(cut[0]), cross(cut[1])]),
                4 => {
                    let mid = v.iter().sum::<f64>() / 4.0 > level;
                    if mid == above[0] {
                        // Corners 0 and 2 are joined through the centre: cut off 1 and 3.
                        out.push([cross(0), cross(1)]);
                        out.push([cross(2), cross(3)]);
                    } else {
                        out.push([cross(3), cross(0)]);
                        out.push([cross(1), cross(2)]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn sample(n: usize, f: impl Fn(f64, f64) -> f64) -> (Vec<f64>, f64) {
        let h = 4.0 / n as f64;
        let mut v = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                v.push(f(-2.0 + (i as f64 + 0.5) * h, -2.0 + (j as f64 + 0.5) * h));
            }
        }
        (v, h)
    }

    fn image(n: usize, values: &[f64]) -> ScalarImage<'_> {
        ScalarImage {
            nx: n,
            ny: n,
            values,
            lower: [-2.0, -2.0],
            upper: [2.0, 2.0],
        }
    }

    #[test]
    fn circle_points_lie_within_the_interpolation_error_bound() {
        let r = 1.3;
        for n in [32, 64, 128] {
            let (v, h) = sample(n, |x, y| x * x + y * y);
            let segs = segments(&image(n, &v), r * r);
            // Linear interpolation of x^2 across an edge errs by at most h^2/4 in value,
            // which moves the point off the circle by at most h^2 / (8 r).
            let bound = h * h / (8.0 * r) * 1.05;
            let worst = segs
                .iter()
                .flatten()
                .map(|p| (p[0].hypot(p[1]) - r).abs())
                .fold(0.0, f64::max);
            assert!(worst <= bound, "n={n}: {worst:e} > {bound:e}");
            assert!(worst > 0.05 * bound, "n={n}: suspiciously exact {worst:e}");
            // The contour is one closed loop: every end point is shared by exactly two segments.
            let mut count = HashMap::new();
            for p in segs.iter().flatten() {
                *count.entry((p[0].to_bits(), p[1].to_bits())).or_insert(0) += 1;
            }
            assert!(count.values().all(|&c| c == 2));
            let length: f64 = segs
                .iter()
                .map(|s| (s[1][0] - s[0][0]).hypot(s[1][1] - s[0][1]))
                .sum();
            let rel = (length - 2.0 * std::f64::consts::PI * r).abs() / (2.0 * r);
            assert!(rel < h * h, "n={n}: length error {rel:e}");
        }
    }

    #[test]
    fn linear_field_gives_the_exact_line() {
        let (v, _) = sample(16, |x, y| 2.0 * x - y);
        let segs = segments(&image(16, &v), 0.5);
        assert!(segs.len() > 16);
        for p in segs.iter().flatten() {
            assert!((2.0 * p[0] - p[1] - 0.5).abs() < 1e-12, "{p:?}");
        }
    }

    #[test]
    fn saddle_is_resolved_by_the_centre_value() {
        // One square, corners counter-clockwise from bottom-left: high at 0 and 2, mean 0.
        let ccw = [1.0, -1.0, 1.0, -1.0];
        let row_major = [ccw[0], ccw[1], ccw[3], ccw[2]];
        let img = ScalarImage {
            nx: 2,
            ny: 2,
            values: &row_major,
            lower: [0.0, 0.0],
            upper: [2.0, 2.0],
        };
        let corner = [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]];
        let cuts_off = |segs: &[[[f64; 2]; 2]], k: usize| {
            segs.iter().any(|s| {
                s.iter()
                    .all(|p| (p[0] - corner[k][0]).abs() < 0.5 && (p[1] - corner[k][1]).abs() < 0.5)
            })
        };
        // Level above the mean: the two high corners are separated from each other.
        let segs = segments(&img, 0.1);
        assert_eq!(segs.len(), 2);
        assert!(cuts_off(&segs, 0) && cuts_off(&segs, 2));
        // Level below the mean: the high corners are joined, the low ones cut off.
        let segs = segments(&img, -0.1);
        assert_eq!(segs.len(), 2);
        assert!(cuts_off(&segs, 1) && cuts_off(&segs, 3));
    }

    #[test]
    fn non_finite_squares_are_skipped() {
        let (mut v, _) = sample(8, |x, _| x);
        v[3 + 8 * 3] = f64::NAN;
        let segs = segments(&image(8, &v), 0.0);
        assert_eq!(segs.len(), 8 - 1 - 2);
        assert!(segs.iter().flatten().all(|p| p[0].abs() < 1e-12));
    }
}
