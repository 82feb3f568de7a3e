//! Upwind-biased reconstruction of the advected velocity at a control-volume face: the point
//! formulas of the [`Upwind3`](super::AdvectionForm::Upwind3) and
//! [`Upwind3Limited`](super::AdvectionForm::Upwind3Limited) forms (derivation in the
//! [`advection`](mod@super::advection) docs).
//!
//! Both take the advecting velocity `v` at a face and the four samples `[a, b, c, d]` of the
//! advected component at `k - 1, k, k + 1, k + 2` along the flux direction, the face lying
//! midway between `b` (index `k`) and `c` (index `k + 1`), and return the flux `v * phi`.

/// The QUICK flux: `v` times the quadratic through the three upwind-biased samples,
///
/// ```text
///   phi = (-a + 9 b + 9 c - d) / 16 + sign(v) (d - 3 c + 3 b - a) / 16
///       = (-a + 6 b + 3 c) / 8  (v > 0),   (3 b + 6 c - d) / 8  (v < 0),
/// ```
///
/// written as the centred cubic plus `|v|` times the third difference, so there is no branch
/// and `v = 0` gives 0 whatever the samples.
#[inline(always)]
pub(crate) fn quick_flux(v: f64, [a, b, c, d]: [f64; 4]) -> f64 {
    const SIXTEENTH: f64 = 1.0 / 16.0;
    let centred = 9.0 * (b + c) - (a + d);
    let third = (d - a) - 3.0 * (c - b);
    (v * centred + v.abs() * third) * SIXTEENTH
}

/// The TVD-limited QUICK flux: `v * (uc + psi(r) (uc - uu) / 2)` with the upwind sample `uc`,
/// the far-upwind one `uu`, the downwind one `ud`, `r = (ud - uc) / (uc - uu)` and
///
/// ```text
///   psi(r) = max(0, min(2 r, (1 + 3 r) / 4, 2))
/// ```
///
/// QUICK is `psi = (1 + 3 r) / 4`; the bounds `2 r` and `2` are Sweby's TVD region (the
/// construction of Koren's limiter, here around QUICK instead of the `kappa = 1/3` scheme).
/// Evaluated without the division: `psi(r) (uc - uu)` is a min/max of multiples of the two
/// differences, 0 when `uc = uu`.
#[inline(always)]
pub(crate) fn limited_quick_flux(v: f64, [a, b, c, d]: [f64; 4]) -> f64 {
    // Selects rather than a branch on a tuple, so that the row loop vectorizes.
    let pos = v >= 0.0;
    let uu = if pos { a } else { d };
    let (uc, ud) = if pos { (b, c) } else { (c, b) };
    v * (uc + 0.5 * limited_slope(uc - uu, ud - uc))
}

/// `psi(r) du` for `r = dd / du`, division-free: with `s = sign(du)`, `p = s du >= 0` and
/// `q = s dd`, it is `s max(0, min(2 q, (p + 3 q) / 4, 2 p))`.
#[inline(always)]
fn limited_slope(du: f64, dd: f64) -> f64 {
    let s = 1.0f64.copysign(du);
    let (p, q) = (s * du, s * dd);
    let quick = 0.25 * (p + 3.0 * q);
    s * (2.0 * q).min(quick).min(2.0 * p).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples(f: impl Fn(f64) -> f64, h: f64) -> [f64; 4] {
        // The face is at x = 0, the samples at -3h/2, -h/2, h/2, 3h/2.
        std::array::from_fn(|q| f((q as f64 - 1.5) * h))
    }

    #[test]
    fn quick_weights_are_leonards() {
        let s = [1.0, 10.0, 100.0, 1000.0];
        let (pos, neg) = (quick_flux(1.0, s), quick_flux(-1.0, s));
        assert!((pos - (-1.0 + 60.0 + 300.0) / 8.0).abs() < 1e-12, "{pos}");
        assert!((neg + (30.0 + 600.0 - 1000.0) / 8.0).abs() < 1e-12, "{neg}");
        assert_eq!(quick_flux(0.0, s), 0.0);
    }

    #[test]
    fn the_reconstructions_are_exact_for_quadratics_and_third_order() {
        let q = |x: f64| 2.0 - 3.0 * x + 5.0 * x * x;
        for v in [1.5, -0.5] {
            let s = samples(q, 0.1);
            assert!((quick_flux(v, s) - v * q(0.0)).abs() < 1e-13);
            // Monotone samples with r = 3/4 (v > 0) and 3/2 (v < 0): the limiter is off.
            assert!((limited_quick_flux(v, s) - v * q(0.0)).abs() < 1e-13);
        }
        // The interpolation error of a smooth function is sign(v) h^3 u''' / 16 + O(h^4).
        let f = |x: f64| (x + 0.3).sin();
        let third = -(0.3f64).cos();
        for v in [1.0, -1.0] {
            let errs: Vec<f64> = [0.1, 0.05, 0.025]
                .iter()
                .map(|&h| quick_flux(v, samples(f, h)) / v - f(0.0))
                .collect();
            for (e, h) in errs.iter().zip([0.1, 0.05, 0.025]) {
                let lead = v.signum() * h * h * h * third / 16.0;
                assert!((e / lead - 1.0).abs() < 0.1 * h / 0.1, "{e} {lead}");
            }
        }
    }

    #[test]
    fn the_limiter_bounds_the_face_value_by_its_neighbours() {
        // At an extremum the limited value is the upwind sample (first-order upwind).
        let s = [0.0, 1.0, 0.5, 0.0];
        assert_eq!(limited_quick_flux(2.0, s), 2.0);
        assert_eq!(limited_quick_flux(-2.0, [0.0, 0.5, 1.0, 0.0]), -2.0);
        // Across a step, QUICK over- and undershoots; the limited value stays between uc, ud.
        for s in [
            [0.0, 0.0, 1.0, 1.0],
            [0.0, 1.0, 1.0, 1.0],
            [1.0, 1.0, 0.0, 0.0],
        ] {
            for v in [1.0, -1.0] {
                let phi = limited_quick_flux(v, s) / v;
                let (lo, hi) = (s[1].min(s[2]), s[1].max(s[2]));
                assert!(phi >= lo && phi <= hi, "{s:?} {v} {phi}");
            }
        }
        assert_eq!(quick_flux(1.0, [0.0, 1.0, 1.0, 1.0]), 9.0 / 8.0);
        assert_eq!(quick_flux(-1.0, [0.0, 0.0, 0.0, 1.0]), 1.0 / 8.0);
        // Equal samples on the upwind side: no slope, the upwind value.
        assert_eq!(limited_quick_flux(1.0, [3.0, 3.0, 5.0, 7.0]), 3.0);
    }
}
