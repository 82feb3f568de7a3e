//! One level of the hierarchy: its axes, coefficients and the stencil kernels (operator,
//! residual, red–black Gauss–Seidel), written over contiguous rows of the last axis.
//!
//! The core is dimension-agnostic (`nd <= 3` axes at run time), so that the const-generic
//! wrapper monomorphizes nothing heavy.

use super::tables::Axis;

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
    /// `1 / dtot` (the smoother multiplies by it).
    pub dinv: Vec<f64>,
    /// Galerkin coarse levels: the operator as a full `3^nd`-point stencil per point (see
    /// `galerkin`); `diag` and `beta` are then unused.
    pub stencil: Option<Vec<f64>>,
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
            dinv: vec![0.0; len],
            stencil: None,
        };
        lev.update_dtot();
        lev
    }

    /// Number of colours of the smoother: red–black (2) for the rediscretized 5/7-point
    /// operator, `2^nd` parity classes for a Galerkin stencil.
    pub fn colors(&self) -> usize {
        if self.stencil.is_some() {
            1 << self.nd
        } else {
            2
        }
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
        if self.stencil.is_some() {
            return; // Set with the stencil (Transfer::galerkin).
        }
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
        for (i, d) in self.dinv.iter_mut().zip(&dtot) {
            *i = 1.0 / d;
        }
        self.dtot = dtot;
    }

    /// Off-diagonal entries of row `p` (multi-index `idx`): calls `f(q, w)` with `A_pq = -w`
    /// (entries to the same `q` may repeat and add up).
    pub fn offdiag_at(&self, idx: &[usize; 3], mut f: impl FnMut(usize, f64)) {
        if !self.active(idx) {
            return;
        }
        let p: usize = (0..self.nd).map(|d| idx[d] * self.strides[d]).sum();
        if let Some(st) = &self.stencil {
            self.stencil_offdiag(st, idx, p, f);
            return;
        }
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

    /// The transverse neighbour rows of the row at `outer` (`base` its flat start), in the
    /// order the off-diagonal sum adds them up.
    fn row_terms(&self, outer: &[usize; 3], base: usize) -> ([Term; MAX_TERMS], usize) {
        let mut terms = [Term::default(); MAX_TERMS];
        let mut len = 0;
        for b in 0..self.nd - 1 {
            let sb = self.strides[b];
            for nb in self.axes[b].tab[outer[b]].neighbours() {
                let x = base - outer[b] * sb + nb.j * sb;
                match &self.beta[b] {
                    Coef::Uniform(v) => {
                        let sumf: f64 = nb.terms.as_slice().iter().map(|t| t.1).sum();
                        terms[len] = Term {
                            x,
                            c: v * sumf * self.h2inv,
                            field: None,
                        };
                        len += 1;
                    }
                    Coef::Field(_) => {
                        for &(edge, fac) in nb.terms.as_slice() {
                            terms[len] = Term {
                                x,
                                c: fac * self.h2inv,
                                field: Some((b, self.bindex(b, outer, edge))),
                            };
                            len += 1;
                        }
                    }
                }
            }
        }
        (terms, len)
    }

    /// Off-diagonal sums `sum_q w_pq x_q` for the points `k = start + j * STEP` of the row at
    /// `outer` (`base` its flat start, `terms` its [`Level::row_terms`]), into `buf[j]` for
    /// every `j < buf.len()`.
    #[inline]
    fn row_off<const STEP: usize>(
        &self,
        x: &[f64],
        (outer, base, terms): (&[usize; 3], usize, &[Term]),
        start: usize,
        buf: &mut [f64],
    ) {
        let m = buf.len();
        if m == 0 {
            return;
        }
        let span = (m - 1) * STEP + 1;
        let last = self.nd - 1;
        let h2inv = self.h2inv;
        buf.fill(0.0);
        for t in terms {
            let xs = &x[t.x + start..][..span];
            match t.field {
                None => {
                    for (j, o) in buf.iter_mut().enumerate() {
                        *o += t.c * xs[j * STEP];
                    }
                }
                Some((b, f)) => {
                    let Coef::Field(fld) = &self.beta[b] else {
                        unreachable!("field term of a uniform coefficient")
                    };
                    let fs = &fld[f + start..][..span];
                    for (j, o) in buf.iter_mut().enumerate() {
                        *o += t.c * fs[j * STEP] * xs[j * STEP];
                    }
                }
            }
        }
        // The last axis: neighbours within the row; standard rows `j_lo..j_hi` without tables.
        let ax = &self.axes[last];
        let xr = &x[base..base + self.shape[last]];
        let (j_lo, j_hi) = point_range(ax.standard, start, STEP, m);
        let s_lo = start + j_lo * STEP;
        let general = |j: usize, beta: &dyn Fn(usize) -> f64| -> f64 {
            let e = &ax.tab[start + j * STEP];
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
        let ends = |head: &mut [f64], tail: &mut [f64], beta: &dyn Fn(usize) -> f64| {
            for (j, o) in head.iter_mut().enumerate() {
                *o += general(j, beta);
            }
            for (j, o) in tail.iter_mut().enumerate() {
                *o += general(j_hi + j, beta);
            }
        };
        let (head, rest) = buf.split_at_mut(j_lo);
        let (mid, tail) = rest.split_at_mut(j_hi - j_lo);
        let mspan = (mid.len() * STEP).saturating_sub(STEP - 1);
        match &self.beta[last] {
            Coef::Uniform(v) => {
                if !mid.is_empty() {
                    let c = v * h2inv;
                    let xl = &xr[s_lo - 1..][..mspan];
                    let xu = &xr[s_lo + 1..][..mspan];
                    for (j, o) in mid.iter_mut().enumerate() {
                        *o += c * (xl[j * STEP] + xu[j * STEP]);
                    }
                }
                let bfun = |_: usize| *v;
                ends(head, tail, &bfun);
            }
            Coef::Field(fld) => {
                let fb = self.bindex(last, outer, 0);
                let fr = &fld[fb..fb + ax.m];
                if !mid.is_empty() {
                    let xl = &xr[s_lo - 1..][..mspan];
                    let xu = &xr[s_lo + 1..][..mspan];
                    let fl = &fr[s_lo - ax.eo..][..mspan];
                    let fu = &fr[s_lo - ax.eo + 1..][..mspan];
                    for (j, o) in mid.iter_mut().enumerate() {
                        let i = j * STEP;
                        *o += h2inv * (fl[i] * xl[i] + fu[i] * xu[i]);
                    }
                }
                let bfun = |edge: usize| fr[edge];
                ends(head, tail, &bfun);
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
        if let Some(st) = &self.stencil {
            self.stencil_residual(st, b, x, out);
            return;
        }
        let nl = self.shape[self.nd - 1];
        let act = self.axes[self.nd - 1].active;
        let mut buf = [0.0; CHUNK];
        self.for_each_row(|outer, base, active| {
            let o = &mut out[base..base + nl];
            if !active {
                o.fill(0.0);
                return;
            }
            o[..act.0].fill(0.0);
            o[act.1..].fill(0.0);
            let (terms, nt) = self.row_terms(outer, base);
            for k0 in (act.0..act.1).step_by(CHUNK) {
                let k1 = (k0 + CHUNK).min(act.1);
                let buf = &mut buf[..k1 - k0];
                self.row_off::<1>(x, (outer, base, &terms[..nt]), k0, buf);
                let xr = &x[base + k0..base + k1];
                let dr = &self.dtot[base + k0..base + k1];
                let o = &mut o[k0..k1];
                match b {
                    None => {
                        for (((o, &d), &xv), &s) in o.iter_mut().zip(dr).zip(xr).zip(&*buf) {
                            *o = d * xv - s;
                        }
                    }
                    Some(b) => {
                        let br = &b[base + k0..base + k1];
                        for ((((o, &bv), &d), &xv), &s) in
                            o.iter_mut().zip(br).zip(dr).zip(xr).zip(&*buf)
                        {
                            *o = bv - (d * xv - s);
                        }
                    }
                }
            }
        });
    }

    /// One Gauss–Seidel half-sweep over the points of `color` (parity of the index sum),
    /// over-relaxed by `omega`.
    ///
    /// The off-diagonal sums are computed for every point of a chunk of the row (a stride-1
    /// loop the compiler vectorizes), then only the points of `color` are updated: cheaper
    /// than a stride-2 gather, and the same arithmetic point by point (the points of the other
    /// colour are read, not written, in a half-sweep).
    ///
    /// `reverse` marks a post-smoothing sweep; it matters only for Galerkin stencils, where
    /// points of one colour can be coupled (see `galerkin`).
    pub fn smooth_color(&self, b: &[f64], x: &mut [f64], color: usize, omega: f64, reverse: bool) {
        if let Some(st) = &self.stencil {
            self.stencil_smooth(st, b, x, color, omega, reverse);
            return;
        }
        let last = self.nd - 1;
        let act = self.axes[last].active;
        let mut buf = [0.0; CHUNK];
        let mut outer_shape = self.shape;
        outer_shape[last] = 1;
        for_each_index(&outer_shape, self.nd, |outer, _| {
            if !(0..last).all(|d| self.axes[d].tab[outer[d]].active) {
                return;
            }
            let base: usize = (0..last).map(|d| outer[d] * self.strides[d]).sum();
            let parity = ((0..last).map(|d| outer[d]).sum::<usize>() + color) % 2;
            let (terms, nt) = self.row_terms(outer, base);
            for k0 in (act.0..act.1).step_by(CHUNK) {
                let k1 = (k0 + CHUNK).min(act.1);
                let buf = &mut buf[..k1 - k0];
                self.row_off::<1>(x, (outer, base, &terms[..nt]), k0, buf);
                // The first point of this colour in the chunk.
                let first = (parity + 2 - k0 % 2) % 2;
                let xs = &mut x[base + k0..base + k1];
                let bs = &b[base + k0..base + k1];
                let ds = &self.dinv[base + k0..base + k1];
                for i in (first..buf.len()).step_by(2) {
                    xs[i] += omega * ((bs[i] + buf[i]) * ds[i] - xs[i]);
                }
            }
        });
    }
}

/// A transverse neighbour row in the stencil of a row: where its `x` values start, and its
/// coefficient `c` (times the `beta[axis]` row starting at `field.1` when stored).
#[derive(Clone, Copy, Debug, Default)]
struct Term {
    x: usize,
    c: f64,
    field: Option<(usize, usize)>,
}

/// At most 2 transverse axes, 2 neighbours each, 2 edge terms each.
const MAX_TERMS: usize = 8;

/// The points `j_lo..j_hi` among `k = start + j * step` (`j < count`) with `k` in `lo..hi`.
fn point_range(
    (lo, hi): (usize, usize),
    start: usize,
    step: usize,
    count: usize,
) -> (usize, usize) {
    let first = |k: usize| k.saturating_sub(start).div_ceil(step).min(count);
    let (j_lo, j_hi) = (first(lo), first(hi));
    (j_lo, j_hi.max(j_lo))
}
