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

use crate::spectral::LineBlock;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// Modes whose real factors [`Symbols::solve_lines`] computes together.
const CHUNK: usize = 64;

/// Per-axis symbol tables over the half-spectrum index range of each axis.
pub(crate) struct Symbols<const D: usize> {
    half_shape: [usize; D],
    lambda: [Vec<f64>; D],
    div: [Vec<Complex<f64>>; D],
    grad: [Vec<Complex<f64>>; D],
}

/// The coefficients of the per-mode solve ([`Symbols::solve_lines`]).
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

    /// Solves the modes of one block of lines of a fused pass in place
    /// ([`RealFftNd::fused`](crate::spectral::RealFftNd::fused) along axis `D - 2`): spectrum
    /// `d < D` holds `r_d` on entry and `u_d` on exit; a spectrum `D`, when the block has one,
    /// holds `s` on entry when `c.with_source` (anything otherwise) and `p` on exit. Without
    /// it the pressure is not computed (and there must be no source).
    pub(crate) fn solve_lines(&self, block: LineBlock<'_>, c: Coefficients) {
        let Coefficients {
            with_source,
            a0,
            b,
            scale,
        } = c;
        let LineBlock {
            slab,
            col0,
            width,
            n,
            lines,
        } = block;
        let hs = self.half_shape;
        let (a, last) = (D - 2, D - 1);
        assert_eq!(n, hs[a], "the lines run along axis D - 2");
        let len = width * n;
        let with_p = lines.len() == (D + 1) * len;
        assert!(with_p || (lines.len() == D * len && !with_source));
        let (us, ps) = lines.split_at_mut(D * len);
        // The symbols of the axes before `a`, fixed in the slab.
        let mut lam_o = 0.0;
        let mut dsym = [Complex::default(); D];
        let mut gsym = [Complex::default(); D];
        let mut rest = slab;
        let mut outer = [0usize; D];
        for d in (0..a).rev() {
            outer[d] = rest % hs[d];
            rest /= hs[d];
        }
        for d in 0..a {
            lam_o += self.lambda[d][outer[d]];
            dsym[d] = self.div[d][outer[d]];
            gsym[d] = self.grad[d][outer[d]];
        }
        let mut comps = us.chunks_exact_mut(len);
        let mut comps: [&mut [Complex<f64>]; D] =
            std::array::from_fn(|_| comps.next().expect("D velocity spectra"));
        for t in 0..width {
            let kl = col0 + t;
            dsym[last] = self.div[last][kl];
            gsym[last] = self.grad[last][kl];
            let lam_t = lam_o + self.lambda[last][kl];
            let line = t * n..(t + 1) * n;
            let mut ul = comps.each_mut().map(|c| &mut c[line.clone()]);
            let pl = &mut ps[if with_p { line } else { 0..0 }];
            // The k = 0 mode (lambda = 0): the mean velocity changes by the mean force only.
            let first = if slab == 0 && kl == 0 {
                for u in ul.iter_mut() {
                    u[0] *= scale / a0;
                }
                if with_p {
                    pl[0] = Complex::default();
                }
                1
            } else {
                0
            };
            // The real factors of a chunk of modes first (their divisions vectorize), then the
            // complex arithmetic.
            let mut i0 = first;
            while i0 < n {
                let i1 = (i0 + CHUNK).min(n);
                let (mut am, mut ia, mut il) = ([0.0; CHUNK], [0.0; CHUNK], [0.0; CHUNK]);
                for (j, &l) in self.lambda[a][i0..i1].iter().enumerate() {
                    let lam = lam_t + l;
                    am[j] = a0 + b * lam;
                    ia[j] = scale / am[j];
                    il[j] = -1.0 / lam;
                }
                for i in i0..i1 {
                    let j = i - i0;
                    dsym[a] = self.div[a][i];
                    gsym[a] = self.grad[a][i];
                    let mut ustar = [Complex::default(); D];
                    let mut div = if with_source {
                        -pl[i] * scale
                    } else {
                        Complex::default()
                    };
                    for d in 0..D {
                        ustar[d] = ul[d][i] * ia[j];
                        div += dsym[d] * ustar[d];
                    }
                    let phi = div * il[j];
                    for d in 0..D {
                        ul[d][i] = ustar[d] - gsym[d] * phi;
                    }
                    if with_p {
                        pl[i] = phi * am[j];
                    }
                }
                i0 = i1;
            }
        }
    }
}
