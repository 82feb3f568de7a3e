//! Centred cardinal B-spline kernels (IBAMR's `BSPLINE_N`).

use crate::kernel::{Kernel, floor_split};

/// The centred cardinal B-spline of order `N` (degree `N - 1`, support `|r| < N/2`), C^(N-2).
///
/// Satisfies, for every shift `x` (sums over integer `j` of `phi(x - j)`): `sum phi = 1`,
/// first moment `sum (x - j) phi = 0`, and every moment `M_k = sum (x - j)^k phi` of order
/// `k < N` is constant (B-splines of order `N` reproduce polynomials of degree `N - 1`):
/// - second moment `M2 = N/12` (1/4, 1/3, 5/12, 1/2 for N = 3..6);
/// - `M3 = 0` for `N >= 4` (not for `N = 3`).
///
/// Not satisfied: the even-odd condition; `sum phi^2` is *not* constant (0.5 to 0.594 for
/// N = 3, 0.460 to 0.5 for N = 4). The weights are all positive and cost `N(N-1)/2`
/// multiply-adds by the Cox-de Boor recursion (no square root).
///
/// `N = 2` is the hat function and `N = 1` the box; the named kernels are [`BSpline3`] to
/// [`BSpline6`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BSpline<const N: usize>;

/// Quadratic B-spline, 3 points, C^1; `M2 = 1/4`.
pub type BSpline3 = BSpline<3>;
/// Cubic B-spline, 4 points, C^2; `M2 = 1/3`, `M3 = 0`.
pub type BSpline4 = BSpline<4>;
/// Quartic B-spline, 5 points, C^3; `M2 = 5/12`, `M3 = 0`.
pub type BSpline5 = BSpline<5>;
/// Quintic B-spline, 6 points, C^4; `M2 = 1/2`, `M3 = 0`.
pub type BSpline6 = BSpline<6>;

/// `B_N(u + k)` for `k = 0..N`, `u` in `[0, 1]`, where `B_N` is the uncentred cardinal
/// B-spline on `[0, N]`, by `B_m(y) = (y B_{m-1}(y) + (m - y) B_{m-1}(y - 1)) / (m - 1)`.
#[inline(always)]
fn uncentred_values<const N: usize>(u: f64) -> [f64; N] {
    let mut b = [0.0; N];
    b[0] = 1.0;
    for m in 2..=N {
        let inv = 1.0 / (m - 1) as f64;
        // Descending k: b[k - 1] still holds B_{m-1}.
        for k in (0..m).rev() {
            let kf = k as f64;
            let left = if k + 1 < m { (u + kf) * b[k] } else { 0.0 };
            let right = if k >= 1 {
                (m as f64 - u - kf) * b[k - 1]
            } else {
                0.0
            };
            b[k] = (left + right) * inv;
        }
    }
    b
}

impl<const N: usize> Kernel<N> for BSpline<N> {
    const NAME: &'static str = match N {
        1 => "bspline1",
        2 => "bspline2",
        3 => "bspline3",
        4 => "bspline4",
        5 => "bspline5",
        6 => "bspline6",
        _ => "bspline",
    };

    /// Truncated-power form, written in `|r|` so that only terms of one sign appear near
    /// the edge of the support: `(1/(N-1)!) sum_k (-1)^k C(N, k) (N/2 - |r| - k)_+^(N-1)`.
    #[inline]
    fn phi(r: f64) -> f64 {
        const { assert!(N >= 1, "a B-spline has order at least 1") };
        let a = r.abs();
        let half = 0.5 * N as f64;
        if a >= half {
            return 0.0;
        }
        let mut sum = 0.0;
        let mut binom = 1.0;
        for k in 0..=N {
            let t = half - a - k as f64;
            if t <= 0.0 {
                break;
            }
            let term = binom * t.powi(N as i32 - 1);
            sum += if k % 2 == 0 { term } else { -term };
            binom = binom * (N - k) as f64 / (k + 1) as f64;
        }
        let fact: f64 = (1..N).map(|i| i as f64).product();
        sum / fact
    }

    #[inline(always)]
    fn weights(x: f64) -> (i64, [f64; N]) {
        const { assert!(N >= 1, "a B-spline has order at least 1") };
        let z = x - 0.5 * N as f64;
        let (fl, u) = floor_split(z);
        // Node i0 + j sits at offset x - i0 - j = u + N/2 - 1 - j, i.e. B_N(u + N - 1 - j).
        let mut b = uncentred_values::<N>(u);
        b.reverse();
        (fl.wrapping_add(1), b)
    }
}
