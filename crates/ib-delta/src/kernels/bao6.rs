//! Bao, Kaye and Peskin's six-point C^3 kernel (IB6).

use crate::kernel::{Kernel, floor_split, floor_split_lanes};

/// `K = 59/60 - sqrt(29)/20`, the constant second moment of [`Bao6`].
///
/// IBAMR writes the same value as `(59/60)(1 - sqrt(1 - 3220/3481))`.
pub const BAO6_K: f64 = 0.714_075_092_976_608_1;

/// Coefficient of `r^4` in `gamma`: `(-109/24 + 5K)/12`.
const G4: f64 = (-109.0 / 24.0 + 5.0 * BAO6_K) / 12.0;
/// Coefficient of `r^6` in `gamma`: `5/72`.
const G6: f64 = 5.0 / 72.0;
/// `(3K - 1)/12`.
const C1: f64 = (3.0 * BAO6_K - 1.0) / 12.0;
/// `(4 - 3K)/6`.
const C2: f64 = (4.0 - 3.0 * BAO6_K) / 6.0;
/// `22/3 - 7K`.
const CB: f64 = 22.0 / 3.0 - 7.0 * BAO6_K;

/// The six weights `phi_k(r)` of Bao et al. at grid offsets `(3 - k) - r`, `k = 0..6`, for
/// `r` in `[0, 1]`, all from one shared `phi_0` (one square root).
#[inline(always)]
pub(crate) fn bao6_phis(r: f64) -> [f64; 6] {
    bao6_from_phi0(r, bao6_phi0(r))
}

/// `phi_0(r)`, the root of the quadratic of Bao et al.
#[inline(always)]
fn bao6_phi0(r: f64) -> f64 {
    let r2 = r * r;
    let r3 = r2 * r;
    let kr2 = BAO6_K + r2;
    // alpha phi0^2 + beta phi0 + gamma = 0 with alpha = 28.
    let beta = 2.25 - 1.5 * kr2 + CB * r - (7.0 / 3.0) * r3;
    // gamma = (1/4)[(161/36 - 59K/6 + 5K^2) r^2/2 + (-109/24 + 5K) r^4/3 + 5 r^6/18]. The r^2
    // coefficient is zero: K is the root 59/60 - sqrt(29)/20 of 5K^2 - 59K/6 + 161/36 = 0.
    let gamma = r2 * r2 * (G4 + G6 * r2);
    let disc = (beta * beta - 112.0 * gamma).max(0.0);
    let s = disc.sqrt();
    // phi0 = (-beta + sgn(3/2 - K) sqrt(disc)) / (2 alpha), with sgn(3/2 - K) = +1, written
    // without cancellation on either sign of beta.
    if beta > 0.0 {
        -2.0 * gamma / (beta + s)
    } else {
        (s - beta) / 56.0
    }
}

/// The six weights `phi_k(r)` from `p0 = phi_0(r)`.
#[inline(always)]
fn bao6_from_phi0(r: f64, p0: f64) -> [f64; 6] {
    let r2 = r * r;
    let r3 = r2 * r;
    let kr2 = BAO6_K + r2;
    let a = 0.125 * kr2 - 0.0625;
    let b = C1 * r + r3 / 12.0;
    let c = C2 * r - r3 / 6.0;
    [
        p0,
        -3.0 * p0 + a + b,
        2.0 * p0 + 0.25 + c,
        2.0 * p0 + 0.625 - 0.25 * kr2,
        -3.0 * p0 + 0.25 - c,
        p0 + a - b,
    ]
}

/// Bao, Kaye and Peskin's six-point kernel `IB_6` (JCP 316 (2016) 139-144). C^3.
///
/// Defined piecewise by the weights of REFERENCES 6.1: with `K = 59/60 - sqrt(29)/20`
/// ([`BAO6_K`]), `phi_0` is the root `(-beta + sqrt(beta^2 - 4 alpha gamma)) / (2 alpha)` of a
/// quadratic in the offset `r`, and the other five weights are `phi_0` plus cubics in `r`.
///
/// Satisfies, for every shift `x` (sums over integer `j` of `phi(x - j)`):
/// - `sum phi = 1`; `sum_{j even} phi = sum_{j odd} phi = 1/2`;
/// - first moment `sum (x - j) phi = 0`; second moment `sum (x - j)^2 phi = K` (constant);
///   third moment `sum (x - j)^3 phi = 0`;
/// - `sum phi^2 = 5431/19200 + 51 sqrt(29)/6400 = 0.3257776...` (constant).
///
/// Its translation invariance is about 26 times better than [`crate::Peskin4`]'s
/// (REFERENCES 6.2). `phi(0) = 0.446481...`. The six weights cost one square root per axis
/// per point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Bao6;

impl Kernel<6> for Bao6 {
    const NAME: &'static str = "IB6";

    #[inline]
    fn phi(r: f64) -> f64 {
        let a = r.abs();
        if a < 3.0 {
            // Distance a = k + f: the node of weight phi_{3 + k} at offset -(k + f).
            let k = a.floor();
            let f = a - k;
            bao6_phis(f)[3 + k as usize]
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn weights(x: f64) -> (i64, [f64; 6]) {
        let (fl, r) = floor_split(x);
        let p = bao6_phis(r);
        // Node floor(x) - 2 + j sits at offset (3 - k) - r with k = 5 - j.
        (fl.wrapping_sub(2), [p[5], p[4], p[3], p[2], p[1], p[0]])
    }

    #[inline(always)]
    fn weights_lanes<const L: usize>(x: [f64; L]) -> ([i64; L], [[f64; L]; 6]) {
        let (i0, r) = floor_split_lanes(x, -2);
        // The steps of `bao6_phis`, each over all lanes.
        let mut p0 = [0.0; L];
        for l in 0..L {
            p0[l] = bao6_phi0(r[l]);
        }
        let mut w = [[0.0; L]; 6];
        for l in 0..L {
            let p = bao6_from_phi0(r[l], p0[l]);
            for j in 0..6 {
                w[j][l] = p[5 - j];
            }
        }
        (i0, w)
    }
}
