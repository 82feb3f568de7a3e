//! Peskin's four-point kernel (IB4), Roma, Peskin and Berger's three-point kernel (IB3) and
//! the four-point cosine kernel.

use crate::kernel::{Kernel, floor_split, floor_split_lanes};
use std::f64::consts::FRAC_PI_2;

/// Peskin's four-point kernel `IB_4` (Peskin 2002, Acta Numerica 11:479-517). C^1.
///
/// ```text
/// phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4r^2)) / 8     |r| <= 1
///          (5 - 2|r| - sqrt(-7 + 12|r| - 4r^2)) / 8   1 <= |r| <= 2
///          0                                          otherwise
/// ```
///
/// Satisfies, for every shift `x` (sums over integer `j` of `phi(x - j)`):
/// - `sum phi = 1`; `sum_{j even} phi = sum_{j odd} phi = 1/2`;
/// - first moment `sum (x - j) phi = 0` (linear fields interpolate exactly);
/// - `sum phi^2 = 3/8` (constant).
///
/// Not satisfied: the second moment varies with the shift (0.5 to 0.5429); `M3 != 0`.
/// `phi(0) = 1/2`, `phi(+-1) = 1/4`. The weights cost one square root per axis per point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Peskin4;

impl Kernel<4> for Peskin4 {
    const NAME: &'static str = "IB4";

    #[inline]
    fn phi(r: f64) -> f64 {
        let a = r.abs();
        if a < 1.0 {
            // 1 + 4a - 4a^2 = 2 - (2a - 1)^2, never below 1 on [0, 1].
            let t = 2.0 * a - 1.0;
            (3.0 - 2.0 * a + (2.0 - t * t).sqrt()) * 0.125
        } else if a < 2.0 {
            // -7 + 12a - 4a^2 = 2 - (2a - 3)^2, never below 1 on [1, 2].
            let t = 2.0 * a - 3.0;
            (5.0 - 2.0 * a - (2.0 - t * t).sqrt()) * 0.125
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn weights(x: f64) -> (i64, [f64; 4]) {
        let (fl, r) = floor_split(x);
        (fl.wrapping_sub(1), peskin4_weights(r, peskin4_root(r)))
    }

    #[inline(always)]
    fn weights_lanes<const L: usize>(x: [f64; L]) -> ([i64; L], [[f64; L]; 4]) {
        let (i0, r) = floor_split_lanes(x, -1);
        let mut q = [0.0; L];
        for l in 0..L {
            q[l] = peskin4_root(r[l]);
        }
        let mut w = [[0.0; L]; 4];
        for l in 0..L {
            let wl = peskin4_weights(r[l], q[l]);
            for j in 0..4 {
                w[j][l] = wl[j];
            }
        }
        (i0, w)
    }
}

/// The one square root of IB4's weights at fraction `r`: `sqrt(1 + 4r - 4r^2)`.
#[inline(always)]
fn peskin4_root(r: f64) -> f64 {
    let t = 2.0 * r - 1.0;
    (2.0 - t * t).sqrt()
}

/// IB4's four weights at fraction `r` from `q = peskin4_root(r)`.
#[inline(always)]
fn peskin4_weights(r: f64, q: f64) -> [f64; 4] {
    [
        (3.0 - 2.0 * r - q) * 0.125,
        (3.0 - 2.0 * r + q) * 0.125,
        (1.0 + 2.0 * r + q) * 0.125,
        (1.0 + 2.0 * r - q) * 0.125,
    ]
}

/// Roma, Peskin and Berger's three-point kernel `IB_3` (JCP 153 (1999) 509-534). C^1.
///
/// ```text
/// phi(r) = (1 + sqrt(1 - 3r^2)) / 3                     |r| <= 1/2
///          (5 - 3|r| - sqrt(1 - 3(1 - |r|)^2)) / 6      1/2 <= |r| <= 3/2
///          0                                            otherwise
/// ```
///
/// Satisfies, for every shift: `sum phi = 1`; first moment `sum (x - j) phi = 0`;
/// `sum phi^2 = 1/2` (constant).
///
/// Not satisfied: the even-odd condition (a three-point kernel cannot meet it: the even sum
/// ranges over [1/3, 2/3]); the second moment varies (0.25 to 0.333); `M3 != 0`.
/// `phi(0) = 2/3`. The weights cost one square root per axis per point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Roma3;

impl Kernel<3> for Roma3 {
    const NAME: &'static str = "IB3";

    #[inline]
    fn phi(r: f64) -> f64 {
        let a = r.abs();
        if a <= 0.5 {
            (1.0 + (1.0 - 3.0 * a * a).sqrt()) / 3.0
        } else if a < 1.5 {
            let b = 1.0 - a;
            (5.0 - 3.0 * a - (1.0 - 3.0 * b * b).max(0.0).sqrt()) / 6.0
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn weights(x: f64) -> (i64, [f64; 3]) {
        // Nearest node c, offset r in [-1/2, 1/2]; the nodes are c - 1, c, c + 1.
        let (c, _) = floor_split(x + 0.5);
        let r = x - c as f64;
        let s = (1.0 - 3.0 * r * r).sqrt();
        const SIXTH: f64 = 1.0 / 6.0;
        let w = [
            (2.0 - 3.0 * r - s) * SIXTH,
            (1.0 + s) * (2.0 * SIXTH),
            (2.0 + 3.0 * r - s) * SIXTH,
        ];
        (c.wrapping_sub(1), w)
    }
}

/// The four-point cosine kernel (Peskin 1977, 2002): `phi(r) = (1 + cos(pi r / 2)) / 4` for
/// `|r| <= 2`, zero otherwise. C^1.
///
/// Satisfies, for every shift: `sum phi = 1`; `sum_{j even} phi = sum_{j odd} phi = 1/2`;
/// `sum phi^2 = 3/8` (constant).
///
/// **Not** satisfied: the first moment. `M1(r) = r - 1/2 + (cos(pi r/2) - sin(pi r/2))/2`
/// for the fractional shift `r`, with `|M1| <= 0.02109`, so linear fields are not interpolated
/// exactly and the first moment (torque) of spread forces is not conserved exactly. Second
/// moment not constant; `M3 != 0`. The weights cost one `sin_cos` per axis per point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Cosine4;

impl Kernel<4> for Cosine4 {
    const NAME: &'static str = "cosine4";

    #[inline]
    fn phi(r: f64) -> f64 {
        let a = r.abs();
        if a < 2.0 {
            0.25 * (1.0 + (FRAC_PI_2 * a).cos())
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn weights(x: f64) -> (i64, [f64; 4]) {
        let (fl, r) = floor_split(x);
        // cos(pi (r + 1)/2) = -sin, cos(pi (r - 1)/2) = sin, cos(pi (r - 2)/2) = -cos.
        let (s, c) = (FRAC_PI_2 * r).sin_cos();
        let w = [
            0.25 * (1.0 - s),
            0.25 * (1.0 + c),
            0.25 * (1.0 + s),
            0.25 * (1.0 - c),
        ];
        (fl.wrapping_sub(1), w)
    }
}
