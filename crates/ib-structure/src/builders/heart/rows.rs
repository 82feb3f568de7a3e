//! Row meshing helpers: strips and zippers between rows of points, fans, resampling at equal
//! arclength, per-point areas and nearest-point search.

use std::collections::HashMap;

use crate::vector::{cross, norm, sub};

pub(crate) fn dist(x: &[[f64; 3]], a: usize, b: usize) -> f64 {
    norm(&sub(&x[a], &x[b]))
}

/// Triangles between two closed rows of equal length, `b` above `a` (both counterclockwise
/// about the upward direction, so that the triangles face outward): quad
/// `a_m, a_m+1, b_m+1, b_m` split along its shorter diagonal.
pub(crate) fn strip(a: &[usize], b: &[usize], x: &[[f64; 3]]) -> Vec<[usize; 3]> {
    let n = a.len();
    debug_assert_eq!(n, b.len());
    let mut tris = Vec::with_capacity(2 * n);
    for m in 0..n {
        let (a0, a1, b0, b1) = (a[m], a[(m + 1) % n], b[m], b[(m + 1) % n]);
        if dist(x, a0, b1) <= dist(x, a1, b0) {
            tris.push([a0, a1, b1]);
            tris.push([a0, b1, b0]);
        } else {
            tris.push([a0, a1, b0]);
            tris.push([a1, b1, b0]);
        }
    }
    tris
}

/// Triangles between two rows of any lengths (a row of one point is a pole), `b` above `a`,
/// advancing along whichever row gives the shorter new link. Closed rows start at `a_0` and
/// the point of `b` nearest to it.
pub(crate) fn zip(a: &[usize], b: &[usize], x: &[[f64; 3]], closed: bool) -> Vec<[usize; 3]> {
    let (na, nb) = (a.len(), b.len());
    let steps = |n: usize| {
        if n == 1 {
            0
        } else if closed {
            n
        } else {
            n - 1
        }
    };
    let (sa, sb) = (steps(na), steps(nb));
    let mut j0 = 0;
    if closed {
        let mut best = f64::INFINITY;
        for (j, &bj) in b.iter().enumerate() {
            let d = dist(x, a[0], bj);
            if d < best {
                best = d;
                j0 = j;
            }
        }
    }
    let (mut i, mut j) = (0, 0);
    let ai = |i: usize| a[i % na];
    let bj = |j: usize| b[(j0 + j) % nb];
    let mut tris = Vec::with_capacity(sa + sb);
    while i < sa || j < sb {
        let advance_a = if i == sa {
            false
        } else if j == sb {
            true
        } else {
            dist(x, ai(i + 1), bj(j)) <= dist(x, ai(i), bj(j + 1))
        };
        if advance_a {
            tris.push([ai(i), ai(i + 1), bj(j)]);
            i += 1;
        } else {
            tris.push([ai(i), bj(j + 1), bj(j)]);
            j += 1;
        }
    }
    tris
}

/// The largest gap between two rows of in-row chords `d_a`, `d_b` for which every zipper link
/// stays below `0.98 s`: a point of one row links to points of the other up to about
/// `(d_a + d_b)/2` away along the rows.
pub(crate) fn zip_gap(d_a: f64, d_b: f64, s: f64) -> f64 {
    ((0.98 * s).powi(2) - (0.5 * (d_a + d_b)).powi(2))
        .max(0.09 * s * s)
        .sqrt()
}

/// In-row spacing and row gap of zipper meshes (caps, cusps, leaflets), in spacings:
/// `zip_gap(0.7 s, 0.7 s, s) = 0.686 s`.
pub(crate) const ZIP_ROW: f64 = 0.7;
pub(crate) const ZIP_GAP: f64 = 0.68;

/// `n >= 2` points at equal arclength along the open curve `f(t)`, `t` in `[0, 1]`, with
/// `n - 1` the smallest number of pieces of length `<= step`.
pub(crate) fn resample(f: impl Fn(f64) -> [f64; 3], step: f64) -> Vec<[f64; 3]> {
    const M: usize = 512;
    let pts: Vec<[f64; 3]> = (0..=M).map(|i| f(i as f64 / M as f64)).collect();
    let mut cum = vec![0.0; M + 1];
    for i in 1..=M {
        cum[i] = cum[i - 1] + norm(&sub(&pts[i], &pts[i - 1]));
    }
    let n = ((cum[M] / step).ceil() as usize + 1).max(2);
    let mut i = 0;
    (0..n)
        .map(|q| {
            let target = cum[M] * q as f64 / (n - 1) as f64;
            while i + 1 < M && cum[i + 1] < target {
                i += 1;
            }
            let seg = cum[i + 1] - cum[i];
            let frac = if seg > 0.0 {
                ((target - cum[i]) / seg).clamp(0.0, 1.0)
            } else {
                0.0
            };
            f((i as f64 + frac) / M as f64)
        })
        .collect()
}

/// A fan over a closed loop from its first point: `[l0, l_i, l_i+1]`, or reversed.
pub(crate) fn fan(lp: &[usize], reverse: bool) -> Vec<[usize; 3]> {
    (1..lp.len() - 1)
        .map(|i| {
            if reverse {
                [lp[0], lp[i + 1], lp[i]]
            } else {
                [lp[0], lp[i], lp[i + 1]]
            }
        })
        .collect()
}

/// Area associated with each point: a third of the area of every triangle that touches it.
pub(crate) fn vertex_areas(x: &[[f64; 3]], triangles: &[[usize; 3]]) -> HashMap<usize, f64> {
    let mut area = HashMap::new();
    for &[a, b, c] in triangles {
        let n = cross(sub(&x[b], &x[a]), sub(&x[c], &x[a]));
        let third = norm(&n) / 6.0;
        for v in [a, b, c] {
            *area.entry(v).or_insert(0.0) += third;
        }
    }
    area
}

/// For each point of `from`, the nearest point of `to`, searched in shells of a dense grid of
/// cells of side `cell` over the bounding box of `to`.
pub(crate) fn nearest(
    x: &[[f64; 3]],
    from: &[usize],
    to: &[usize],
    cell: f64,
) -> Vec<(usize, usize)> {
    if to.is_empty() {
        return Vec::new();
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &t in to {
        for d in 0..3 {
            lo[d] = lo[d].min(x[t][d]);
            hi[d] = hi[d].max(x[t][d]);
        }
    }
    let dims: [i64; 3] = std::array::from_fn(|d| ((hi[d] - lo[d]) / cell).floor() as i64 + 1);
    let cell_of = |p: &[f64; 3]| -> [i64; 3] {
        std::array::from_fn(|d| ((p[d] - lo[d]) / cell).floor() as i64)
    };
    let flat = |c: [i64; 3]| ((c[0] * dims[1] + c[1]) * dims[2] + c[2]) as usize;
    // Counting sort of `to` by cell: the points of cell `k` are `sorted[start[k]..start[k + 1]]`.
    let n_cells = (dims[0] * dims[1] * dims[2]) as usize;
    let mut start = vec![0usize; n_cells + 1];
    for &t in to {
        start[flat(cell_of(&x[t])) + 1] += 1;
    }
    for k in 0..n_cells {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut sorted = vec![0usize; to.len()];
    for &t in to {
        let k = flat(cell_of(&x[t]));
        sorted[fill[k]] = t;
        fill[k] += 1;
    }
    let mut out = Vec::with_capacity(from.len());
    for &f in from {
        let c = cell_of(&x[f]);
        let (mut best, mut best_d) = (usize::MAX, f64::INFINITY);
        let max_r =
            dims.iter().copied().max().unwrap_or(1) + c.iter().map(|v| v.abs()).max().unwrap_or(0);
        // After shell r every point within r * cell has been seen.
        let mut r: i64 = 0;
        while r <= max_r && (best == usize::MAX || ((r - 1) as f64) * cell < best_d) {
            for i in (c[0] - r).max(0)..=(c[0] + r).min(dims[0] - 1) {
                for j in (c[1] - r).max(0)..=(c[1] + r).min(dims[1] - 1) {
                    // Inside the shell's columns only the two end cells are new.
                    let on_face = (i - c[0]).abs() == r || (j - c[1]).abs() == r;
                    let step = if on_face { 1 } else { 2 * r };
                    let mut k = c[2] - r;
                    while k <= c[2] + r {
                        if (0..dims[2]).contains(&k) {
                            let q = flat([i, j, k]);
                            for &t in &sorted[start[q]..start[q + 1]] {
                                let d = dist(x, f, t);
                                if d < best_d {
                                    best_d = d;
                                    best = t;
                                }
                            }
                        }
                        k += step;
                    }
                }
            }
            r += 1;
        }
        if best != usize::MAX {
            out.push((f, best));
        }
    }
    out
}

/// Parameters `t_0 = t0 < ... < t_K = t1` at equal arclength of a curve of speed
/// `speed(t)`, with `K` the smallest count such that the arclength step is `<= step`.
pub(crate) fn arclength_rows(speed: impl Fn(f64) -> f64, t0: f64, t1: f64, step: f64) -> Vec<f64> {
    const N: usize = 4096;
    let dt = (t1 - t0) / N as f64;
    let mut cum = vec![0.0; N + 1];
    let mut prev = speed(t0);
    for i in 1..=N {
        let v = speed(t0 + i as f64 * dt);
        cum[i] = cum[i - 1] + 0.5 * (prev + v) * dt;
        prev = v;
    }
    let total = cum[N];
    let k = ((total / step).ceil() as usize).max(1);
    let mut out = Vec::with_capacity(k + 1);
    let mut i = 0;
    for r in 0..=k {
        let target = total * r as f64 / k as f64;
        while i + 1 < N && cum[i + 1] < target {
            i += 1;
        }
        let seg = cum[i + 1] - cum[i];
        let f = if seg > 0.0 {
            ((target - cum[i]) / seg).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(t0 + (i as f64 + f) * dt);
    }
    out[0] = t0;
    out[k] = t1;
    out
}

/// `int_t0^t1 f(t) dt` by composite Simpson with 32 intervals.
pub(crate) fn integrate(f: impl Fn(f64) -> f64, t0: f64, t1: f64) -> f64 {
    const N: usize = 32;
    let h = (t1 - t0) / N as f64;
    let mut s = f(t0) + f(t1);
    for i in 1..N {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(t0 + i as f64 * h);
    }
    s * h / 3.0
}
