//! One level of the hierarchy: its axes, coefficients and the stencil kernels (operator,
//! residual, red–black Gauss–Seidel), written over contiguous rows of the last axis.
//!
//! The core is dimension-agnostic (`nd <= 3` axes at run time), so that the const-generic
//! wrapper monomorphizes nothing heavy.

use super::tables::{Axis, Entry};

/// Points per chunk of a row (the kernels' stack buffer).
const CHUNK: usize = 256;

/// A stored coefficient.
#[derive(Clone, Debug)]
pub(crate) enum Coef {
    Uniform(f64),
    Field(Vec<f64>),
}

impl Coef {
    #[inline]
    pub fn at(&self, i: usize) -> f64 {
        match self {
            Coef::Uniform(v) => *v,
            Coef::Field(f) => f[i],
        }
    }
}

/// C-order strides of `shape` (first `nd` entries used).
pub(crate) fn strides(shape: &[usize; 3], nd: usize) -> [usize; 3] {
    let mut s = [0; 3];
    let mut acc = 1;
    for d in (0..nd).rev() {
        s[d] = acc;
        acc *= shape[d];
    }
    s
}

/// Visits every multi-index of `shape[..nd]` in C order with its flat index.
pub(crate) fn for_each_index(shape: &[usize; 3], nd: usize, mut f: impl FnMut(&[usize; 3], usize)) {
    let total: usize = shape[..nd].iter().product();
    let mut idx = [0usize; 3];
    for p in 0..total {
        f(&idx, p);
        for d in (0..nd).rev() {
            idx[d] += 1;
            if idx[d] < shape[d] {
                break;
            }
            idx[d] = 0;
        }
    }
}

/// One level.
#[derive(Clone, Debug)]
pub(crate) struct Level {
    pub nd: usize,
    pub shape: [usize; 3],
    pub strides: [usize; 3],
    pub len: usize,
    pub h2inv: f64,
    pub axes: Vec<Axis>,
    /// Shape and strides of the `beta` field of each axis.
    pub bshape: [[usize; 3]; 3],
    pub bstrides: [[usize; 3]; 3],
    pub diag: Coef,
    pub beta: Vec<Coef>,
    /// Full diagonal of the operator (1 on inactive slots).
    pub dtot: Vec<f64>,
}

impl Level {
    pub fn new(axes: Vec<Axis>, h: f64, diag: Coef, beta: Vec<Coef>) -> Self {
        let nd = axes.len();
        let mut shape = [1; 3];
        for d in 0..nd {
            shape[d] = axes[d].n;
        }
        let mut bshape = [[1; 3]; 3];
        let mut bstrides = [[0; 3]; 3];
        for b in 0..nd {
            bshape[b] = shape;
            bshape[b][b] = axes[b].m;
            bstrides[b] = strides(&bshape[b], nd);
        }
        let len = shape[..nd].iter().product();
        let mut lev = Self {
            nd,
            shape,
            strides: strides(&shape, nd),
            len,
            h2inv: 1.0 / (h * h),
            axes,
            bshape,
            bstrides,
            diag,
            beta,
            dtot: vec![0.0; len],
        };
        lev.update_dtot();
        lev
    }

    pub fn blen(&self, b: usize) -> usize {
        self.bshape[b][..self.nd].iter().product()
    }

    /// Whether the slot with multi-index `idx` is an unknown.
    pub fn active(&self, idx: &[usize; 3]) -> bool {
        (0..self.nd).all(|d| self.axes[d].tab[idx[d]].active)
    }

    /// Flat index into `beta[b]` of the point `idx` with its axis-`b` index replaced by `e`.
    #[inline]
    fn bindex(&self, b: usize, idx: &[usize; 3], e: usize) -> usize {
        let bs = &self.bstrides[b];
        let mut k = 0;
        for d in 0..self.nd {
            k += if d == b { e } else { idx[d] } * bs[d];
        }
        k
    }

    /// Recomputes the full diagonal after a coefficient change.
    pub fn update_dtot(&mut self) {
        let mut dtot = std::mem::take(&mut self.dtot);
        for_each_index(&self.shape, self.nd, |idx, p| {
            dtot[p] = if self.active(idx) {
                let mut s = self.diag.at(p);
                for b in 0..self.nd {
                    for &(e, f) in self.axes[b].tab[idx[b]].diag.as_slice() {
                        s += f * self.beta[b].at(self.bindex(b, idx, e)) * self.h2inv;
                    }
                }
                s
            } else {
                1.0
            };
        });
        self.dtot = dtot;
    }

    /// Off-diagonal entries of row `p` (multi-index `idx`): calls `f(q, w)` with `A_pq = -w`
    /// (entries to the same `q` may repeat and add up).
    pub fn offdiag_at(&self, idx: &[usize; 3], mut f: impl FnMut(usize, f64)) {
        if !self.active(idx) {
            return;
        }
        let p: usize = (0..self.nd).map(|d| idx[d] * self.strides[d]).sum();
        for b in 0..self.nd {
            let e = &self.axes[b].tab[idx[b]];
            for nb in e.neighbours() {
                let mut w = 0.0;
                for &(edge, fac) in nb.terms.as_slice() {
                    w += fac * self.beta[b].at(self.bindex(b, idx, edge));
                }
                f(
                    p + nb.j * self.strides[b] - idx[b] * self.strides[b],
                    w * self.h2inv,
                );
            }
        }
    }

    /// Visits the rows (all axes but the last): `f(outer index, base flat index, row active)`.
    fn for_each_row(&self, mut f: impl FnMut(&[usize; 3], usize, bool)) {
        let last = self.nd - 1;
        let mut outer_shape = self.shape;
        outer_shape[last] = 1;
        for_each_index(&outer_shape, self.nd, |idx, _| {
            let base: usize = (0..last).map(|d| idx[d] * self.strides[d]).sum();
            let active = (0..last).all(|d| self.axes[d].tab[idx[d]].active);
            f(idx, base, active);
        });
    }

    /// Off-diagonal sums `sum_q w_pq x_q` for the points `k = start, start + step, ... < k1` of
    /// the row at `outer` (`base` its flat start), into `buf[k - k0]`.
    #[inline]
    fn row_off(
        &self,
        x: &[f64],
        outer: &[usize; 3],
        base: usize,
        (k0, start, k1, step): (usize, usize, usize, usize),
        buf: &mut [f64; CHUNK],
    ) {
        let last = self.nd - 1;
        let h2inv = self.h2inv;
        for k in (start..k1).step_by(step) {
            buf[k - k0] = 0.0;
        }
        for b in 0..last {
            let e = &self.axes[b].tab[outer[b]];
            let sb = self.strides[b];
            for nb in e.neighbours() {
                let xb = base + nb.j * sb - outer[b] * sb;
                let xr = &x[xb..xb + self.shape[last]];
                match &self.beta[b] {
                    Coef::Uniform(v) => {
                        let sumf: f64 = nb.terms.as_slice().iter().map(|t| t.1).sum();
                        let c = v * sumf * h2inv;
                        for k in (start..k1).step_by(step) {
                            buf[k - k0] += c * xr[k];
                        }
                    }
                    Coef::Field(fld) => {
                        for &(edge, fac) in nb.terms.as_slice() {
                            let fb = self.bindex(b, outer, edge);
                            let fr = &fld[fb..fb + self.shape[last]];
                            let c = fac * h2inv;
                            for k in (start..k1).step_by(step) {
                                buf[k - k0] += c * fr[k] * xr[k];
                            }
                        }
                    }
                }
            }
        }
        // The last axis: neighbours within the row.
        let ax = &self.axes[last];
        let xr = &x[base..base + self.shape[last]];
        let general = |e: &Entry, beta: &dyn Fn(usize) -> f64| -> f64 {
            let mut s = 0.0;
            for nb in e.neighbours() {
                let mut w = 0.0;
                for &(edge, fac) in nb.terms.as_slice() {
                    w += fac * beta(edge);
                }
                s += w * xr[nb.j];
            }
            s * h2inv
        };
        match &self.beta[last] {
            Coef::Uniform(v) => {
                let c = v * h2inv;
                let bfun = |_: usize| *v;
                for k in (start..k1).step_by(step) {
                    let e = &ax.tab[k];
                    buf[k - k0] += if e.standard {
                        c * (xr[k - 1] + xr[k + 1])
                    } else if e.active {
                        general(e, &bfun)
                    } else {
                        0.0
                    };
                }
            }
            Coef::Field(fld) => {
                let fb = self.bindex(last, outer, 0);
                let fr = &fld[fb..fb + ax.m];
                let eo = ax.eo;
                let bfun = |edge: usize| fr[edge];
                for k in (start..k1).step_by(step) {
                    let e = &ax.tab[k];
                    buf[k - k0] += if e.standard {
                        h2inv * (fr[k - eo] * xr[k - 1] + fr[k - eo + 1] * xr[k + 1])
                    } else if e.active {
                        general(e, &bfun)
                    } else {
                        0.0
                    };
                }
            }
        }
    }

    /// `y = A x` (0 on inactive slots).
    pub fn apply(&self, x: &[f64], y: &mut [f64]) {
        self.residual_like(None, x, y);
    }

    /// `r = b - A x` (0 on inactive slots).
    pub fn residual(&self, b: &[f64], x: &[f64], r: &mut [f64]) {
        self.residual_like(Some(b), x, r);
    }

    fn residual_like(&self, b: Option<&[f64]>, x: &[f64], out: &mut [f64]) {
        assert_eq!(x.len(), self.len);
        assert_eq!(out.len(), self.len);
        let nl = self.shape[self.nd - 1];
        let tab = &self.axes[self.nd - 1].tab;
        let mut buf = [0.0; CHUNK];
        self.for_each_row(|outer, base, active| {
            let o = &mut out[base..base + nl];
            if !active {
                o.fill(0.0);
                return;
            }
            for k0 in (0..nl).step_by(CHUNK) {
                let k1 = (k0 + CHUNK).min(nl);
                self.row_off(x, outer, base, (k0, k0, k1, 1), &mut buf);
                let xr = &x[base..base + nl];
                let dr = &self.dtot[base..base + nl];
                match b {
                    None => {
                        for k in k0..k1 {
                            o[k] = dr[k] * xr[k] - buf[k - k0];
                        }
                    }
                    Some(b) => {
                        let br = &b[base..base + nl];
                        for k in k0..k1 {
                            o[k] = br[k] - (dr[k] * xr[k] - buf[k - k0]);
                        }
                    }
                }
                for k in k0..k1 {
                    if !tab[k].active {
                        o[k] = 0.0;
                    }
                }
            }
        });
    }

    /// One Gauss–Seidel half-sweep over the points of `color` (parity of the index sum).
    pub fn smooth_color(&self, b: &[f64], x: &mut [f64], color: usize, omega: f64) {
        let last = self.nd - 1;
        let nl = self.shape[last];
        let tab = &self.axes[last].tab;
        let mut buf = [0.0; CHUNK];
        let mut outer_shape = self.shape;
        outer_shape[last] = 1;
        for_each_index(&outer_shape, self.nd, |outer, _| {
            if !(0..last).all(|d| self.axes[d].tab[outer[d]].active) {
                return;
            }
            let base: usize = (0..last).map(|d| outer[d] * self.strides[d]).sum();
            let parity = ((0..last).map(|d| outer[d]).sum::<usize>() + color) % 2;
            for k0 in (0..nl).step_by(CHUNK) {
                let k1 = (k0 + CHUNK).min(nl);
                let start = k0 + (parity + 2 - k0 % 2) % 2;
                self.row_off(x, outer, base, (k0, start, k1, 2), &mut buf);
                for k in (start..k1).step_by(2) {
                    if tab[k].active {
                        let p = base + k;
                        x[p] += omega * ((b[p] + buf[k - k0]) / self.dtot[p] - x[p]);
                    }
                }
            }
        });
    }
}
