//! The [`Kernel`] trait: a one-dimensional regularized delta function in grid units.

/// A one-dimensional regularized delta function `phi(r)`, `r` in grid units, with support
/// `|r| < W/2` (W grid points carry weight for any position).
///
/// The D-dimensional kernel is the tensor product `delta_h(y) = prod_e phi(y_e / h) / h`.
/// Implementors are zero-sized marker types; all methods are associated functions so that the
/// spreading loops monomorphize to straight-line code.
pub trait Kernel<const W: usize>: Copy + Default + Send + Sync + 'static {
    /// Short name, as in [`crate::KernelKind::name`].
    const NAME: &'static str;

    /// The kernel `phi(r)`; zero for `|r| >= W/2`.
    fn phi(r: f64) -> f64;

    /// The support of a point at `x` and its weights.
    ///
    /// `x` is a position in grid units relative to index 0 of the staggered location (see
    /// `ib_grid::Grid::grid_coordinate`). Returns `i0 = floor(x - W/2) + 1`, the first grid
    /// index of the support, and the `W` weights `phi(x - (i0 + j))`, `j = 0..W`. Every index
    /// outside `i0..i0 + W` has `phi = 0`. Where `x - W/2` is an integer up to round-off the
    /// choice of `i0` may differ by one from the exact formula; the weights are then those of
    /// the chosen window (the dropped end weight is zero to round-off), so sums over the support
    /// are unaffected.
    fn weights(x: f64) -> (i64, [f64; W]);

    /// [`Kernel::weights`] of `L` coordinates at once, bit-identical to `L` separate calls,
    /// with the weights **by lane**: `w[j][l]` is weight `j` of coordinate `l`.
    ///
    /// The interpolations ask for the stencils of a block of eight points along one axis in
    /// one call, the spreads for all the stencils of one point (four in 2D, six in 3D: the
    /// normal and the tangential stagger per axis). The provided method loops over
    /// [`Kernel::weights`]; kernels override it with loops over the lanes that the compiler
    /// turns into vector instructions (one vector square root for all the lanes). The layout
    /// by lane is what lets those loops vectorize: each weight is a contiguous array of lanes
    /// (with the weights by coordinate, `[[f64; W]; L]`, a 2D scalar IB4 interpolation loop
    /// in blocks of eight points ran at 82 against 118 M points/s).
    #[inline(always)]
    fn weights_lanes<const L: usize>(x: [f64; L]) -> ([i64; L], [[f64; L]; W]) {
        let mut i0 = [0; L];
        let mut w = [[0.0; L]; W];
        for l in 0..L {
            let (i, wl) = Self::weights(x[l]);
            i0[l] = i;
            for j in 0..W {
                w[j][l] = wl[j];
            }
        }
        (i0, w)
    }
}

/// `floor_split` of every lane: the first indices `floor(x) + offset` and the fractions.
#[inline(always)]
pub(crate) fn floor_split_lanes<const L: usize>(x: [f64; L], offset: i64) -> ([i64; L], [f64; L]) {
    let mut i0 = [0; L];
    let mut r = [0.0; L];
    for l in 0..L {
        let (fl, rl) = floor_split(x[l]);
        i0[l] = fl.wrapping_add(offset);
        r[l] = rl;
    }
    (i0, r)
}

/// `1.5 * 2^52`: adding it to `|x| < 2^51` rounds `x` to the nearest integer and leaves that
/// integer in the low bits of the sum.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

/// `(floor(x), x - floor(x))` with `floor(x)` as an integer, in a few instructions: without a
/// call to libm's `floor` (which `f64::floor` is on the x86-64 baseline) and without the
/// saturation checks of an `as` cast.
///
/// Exact for `|x| < 2^51`. Beyond that (positions more than 2^51 grid units away, where an
/// `f64` cannot even resolve a grid cell) the integer is meaningless but finite, so callers
/// still index in bounds after wrapping; NaN and infinite `x` give a NaN fraction.
#[inline(always)]
pub(crate) fn floor_split(x: f64) -> (i64, f64) {
    let s = x + ROUND_MAGIC;
    let k = s - ROUND_MAGIC;
    let ki = (s.to_bits() as i64).wrapping_sub(ROUND_MAGIC.to_bits() as i64);
    let above = k > x;
    // Branch-free (`k - 0.0 == k`), so that loops over lanes vectorize.
    let fl = k - f64::from(u8::from(above));
    (ki.wrapping_sub(i64::from(above)), x - fl)
}

#[cfg(test)]
mod tests {
    use super::floor_split;

    #[test]
    fn floor_split_matches_floor() {
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            2.5,
            -2.5,
            1e-300,
            -1e-300,
            1.0 - f64::EPSILON,
            -1.0 + f64::EPSILON / 2.0,
            2f64.powi(50) + 0.5,
            -(2f64.powi(50) + 0.5),
        ];
        for i in -2000..=2000 {
            let x = i as f64 * 0.0137;
            let ulp_below = |y: f64| y - y.abs() * f64::EPSILON;
            xs.extend([
                x,
                x * (1.0 + f64::EPSILON),
                ulp_below(x),
                ulp_below(i as f64),
            ]);
        }
        for x in xs {
            let (i, r) = floor_split(x);
            assert_eq!(i as f64, x.floor(), "floor of {x}");
            assert_eq!(r, x - x.floor(), "fraction of {x}");
        }
        assert!(floor_split(f64::NAN).1.is_nan());
        assert!(floor_split(f64::INFINITY).1.is_nan());
        assert!(floor_split(f64::NEG_INFINITY).1.is_nan());
    }
}
