//! Fourier symbols of the periodic MAC operators and the per-mode Crank–Nicolson solve.
//!
//! With `w_d = exp(2 pi i k_d / n_d)` the shift along axis `d`, the operators of
//! [`ib_grid::ops`] are diagonal in the (index-based) discrete Fourier basis:
//!
//! ```text
//!   divergence, face d -> cell    delta_d = (w_d - 1) / h
//!   gradient,   cell -> face d    g_d     = (1 - conj(w_d)) / h
//!   Laplacian (any location)      -lambda,  lambda = sum_d 4 sin^2(pi k_d / n_d) / h^2
//! ```
//!
//! and `sum_d delta_d g_d = -lambda` (`D G = L`). For mode `k` the coupled system
//! `A u + g p = r`, `sum_d delta_d u_d = s` with `A = rho/dt + mu lambda / 2` is solved by
//!
//! ```text
//!   u*  = r / A
//!   phi = (sum_d delta_d u*_d - s) / (-lambda)      (k != 0; phi = 0 for k = 0)
//!   u_d = u*_d - g_d phi,    p = A phi
//! ```
//!
//! The `k = 0` mode keeps `u = r / (rho/dt)`: the mean velocity is never projected, it changes
//! only by the mean force, and the pressure has zero mean.

use rayon::prelude::*;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// Modes per block of the parallel solve (about 256 KiB of each spectrum).
const BLOCK_MODES: usize = 1 << 14;

/// A block of rows of the solve: its first row and its part of each spectrum.
type Block<'a, const D: usize> = (usize, [&'a mut [Complex<f64>]; D], &'a mut [Complex<f64>]);

/// Per-axis symbol tables over the half-spectrum index range of each axis.
pub(crate) struct Symbols<const D: usize> {
    half_shape: [usize; D],
    lambda: [Vec<f64>; D],
    div: [Vec<Complex<f64>>; D],
    grad: [Vec<Complex<f64>>; D],
}

/// The coefficients of the per-mode solve ([`Symbols::solve`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Coefficients {
    /// Whether `p` holds a source `s` on entry.
    pub with_source: bool,
    /// `rho/dt + drag/2`.
    pub a0: f64,
    /// `mu/2`.
    pub b: f64,
    /// Multiplies every output (the inverse-FFT normalization).
    pub scale: f64,
}

impl<const D: usize> Symbols<D> {
    /// Tables for a real grid of `n` cells of side `h` and the half spectrum of shape
    /// `half_shape`.
    pub(crate) fn new(n: [usize; D], h: f64, half_shape: [usize; D]) -> Self {
        let shift = |d: usize, k: usize| {
            // exp(2 pi i k / n), built from min(k, n - k) so that mode n - k is exactly the
            // conjugate of mode k.
            let nd = n[d];
            let kk = k.min(nd - k);
            let w = Complex::from_polar(1.0, 2.0 * PI * kk as f64 / nd as f64);
            if kk == k { w } else { w.conj() }
        };
        let one = Complex::new(1.0, 0.0);
        Self {
            half_shape,
            lambda: std::array::from_fn(|d| {
                (0..half_shape[d])
                    .map(|k| {
                        let s = (PI * k.min(n[d] - k) as f64 / n[d] as f64).sin();
                        4.0 * s * s / (h * h)
                    })
                    .collect()
            }),
            div: std::array::from_fn(|d| {
                (0..half_shape[d])
                    .map(|k| (shift(d, k) - one) / h)
                    .collect()
            }),
            grad: std::array::from_fn(|d| {
                (0..half_shape[d])
                    .map(|k| (one - shift(d, k).conj()) / h)
                    .collect()
            }),
        }
    }

    /// Solves every mode in place: `u[d]` holds `r_d` on entry and `u_d` on exit; `p` holds `s`
    /// on entry when `c.with_source` (anything otherwise) and `p` on exit.
    pub(crate) fn solve(
        &self,
        u: &mut [Vec<Complex<f64>>; D],
        p: &mut [Complex<f64>],
        c: Coefficients,
    ) {
        let hs = self.half_shape;
        let m = hs[D - 1];
        let rows: usize = hs[..D - 1].iter().product();
        // Blocks of whole rows, solved on the current rayon pool in any order: every mode is
        // solved by the same arithmetic whatever the split, so the result does not depend on
        // the number of threads.
        let block = BLOCK_MODES.div_ceil(m).max(1);
        let blocks = rows.div_ceil(block);
        let mut us = u.each_mut().map(|v| v.chunks_mut(block * m));
        let mut ps = p.chunks_mut(block * m);
        let items = (0..blocks).map(move |k| {
            let ub = us
                .each_mut()
                .map(|it| it.next().expect("one chunk per block"));
            (k * block, ub, ps.next().expect("one chunk per block"))
        });
        let solve = |(r0, ub, pb): Block<'_, D>| self.solve_rows(r0, ub, pb, c);
        if blocks > 1 {
            items.par_bridge().for_each(solve);
        } else {
            items.for_each(solve);
        }
    }

    /// [`solve`](Self::solve) for the rows `r0 ..` of the half spectrum that `u` and `p` hold.
    fn solve_rows(
        &self,
        r0: usize,
        mut u: [&mut [Complex<f64>]; D],
        p: &mut [Complex<f64>],
        c: Coefficients,
    ) {
        let Coefficients {
            with_source,
            a0,
            b,
            scale,
        } = c;
        let hs = self.half_shape;
        let m = hs[D - 1];
        let last = D - 1;
        let (lam_l, div_l, grad_l) = (
            &self.lambda[last][..m],
            &self.div[last][..m],
            &self.grad[last][..m],
        );
        let mut outer = [0usize; D];
        let mut rest = r0;
        for d in (0..last).rev() {
            outer[d] = rest % hs[d];
            rest /= hs[d];
        }
        for q in 0..p.len() / m {
            let r = r0 + q;
            let mut lam_o = 0.0;
            let mut dsym = [Complex::default(); D];
            let mut gsym = [Complex::default(); D];
            for d in 0..last {
                lam_o += self.lambda[d][outer[d]];
                dsym[d] = self.div[d][outer[d]];
                gsym[d] = self.grad[d][outer[d]];
            }
            let span = q * m..(q + 1) * m;
            let mut urow = u.each_mut().map(|v| &mut v[span.clone()]);
            let prow = &mut p[span.clone()];
            // The k = 0 mode (lambda = 0) only occurs at the start of row 0.
            let k0 = if r == 0 {
                for ud in urow.iter_mut() {
                    ud[0] *= scale / a0;
                }
                prow[0] = Complex::default();
                1
            } else {
                0
            };
            for k in k0..m {
                dsym[last] = div_l[k];
                gsym[last] = grad_l[k];
                let lam = lam_o + lam_l[k];
                let a = a0 + b * lam;
                let ia = scale / a;
                let mut ustar = [Complex::default(); D];
                let mut div = if with_source {
                    -prow[k] * scale
                } else {
                    Complex::default()
                };
                for d in 0..D {
                    ustar[d] = urow[d][k] * ia;
                    div += dsym[d] * ustar[d];
                }
                let phi = div * (-1.0 / lam);
                for d in 0..D {
                    urow[d][k] = ustar[d] - gsym[d] * phi;
                }
                prow[k] = phi * a;
            }
            for d in (0..last).rev() {
                outer[d] += 1;
                if outer[d] < hs[d] {
                    break;
                }
                outer[d] = 0;
            }
        }
    }
}
