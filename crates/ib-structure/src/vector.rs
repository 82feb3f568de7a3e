//! Small helpers on `[f64; D]` points (crate-private).

/// `a - b`.
#[inline]
pub(crate) fn sub<const D: usize>(a: &[f64; D], b: &[f64; D]) -> [f64; D] {
    std::array::from_fn(|d| a[d] - b[d])
}

/// `a . b`.
#[inline]
pub(crate) fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    let mut s = 0.0;
    for d in 0..D {
        s += a[d] * b[d];
    }
    s
}

/// `|a|`.
#[inline]
pub(crate) fn norm<const D: usize>(a: &[f64; D]) -> f64 {
    dot(a, a).sqrt()
}

/// `f += c v`.
#[inline]
pub(crate) fn add_scaled<const D: usize>(f: &mut [f64; D], c: f64, v: &[f64; D]) {
    for d in 0..D {
        f[d] += c * v[d];
    }
}

/// The cross product of two 3-vectors.
#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Returns the first three coordinates of a point as a 3-vector (zero-padded when `D < 3`).
#[inline]
pub(crate) fn to3<const D: usize>(a: &[f64; D]) -> [f64; 3] {
    std::array::from_fn(|d| if d < D { a[d] } else { 0.0 })
}
