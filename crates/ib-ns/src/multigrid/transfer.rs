//! Grid transfers between a level and the next coarser one, and coefficient coarsening.
//!
//! Prolongation `P` is the tensor product of the 1D linear interpolations of
//! [`Axis::prolongation`]; restriction is its scaled adjoint `R = 2^-D P^T`, so that the
//! V-cycle is symmetric whenever the level operators are.

use super::level::{Coef, Level, for_each_index};
use super::tables::{Axis, Terms};

/// Tables between one level (fine) and the next (coarse).
#[derive(Clone, Debug)]
pub(crate) struct Transfer {
    /// Per axis, per fine slot: coarse slots and weights of `P`.
    pub(crate) prol: Vec<Vec<Terms>>,
    /// Per axis, per coarse slot: fine slots and averaging weights (sum one).
    avg: Vec<Vec<[(usize, f64); 3]>>,
    /// Per axis, per coarse edge: the fine edges in series and their harmonic weights.
    series: Vec<Vec<[(usize, f64); 3]>>,
    /// `prol` of the last axis padded to two terms (missing ones: weight 0 on a valid slot).
    plast: Vec<[(usize, f64); 2]>,
}

/// Up to four `(flat offset, weight)` combinations over the axes before the last.
type Combos = ([(usize, f64); 4], usize);

impl Transfer {
    pub fn new(fine: &[Axis], coarse: &[Axis], series: bool) -> Self {
        let nd = fine.len();
        let prol: Vec<Vec<Terms>> = (0..nd).map(|d| fine[d].prolongation(&coarse[d])).collect();
        let plast = prol[nd - 1]
            .iter()
            .map(|t| {
                let mut p = [(0, 0.0); 2];
                for (q, &term) in p.iter_mut().zip(t.as_slice()) {
                    *q = term;
                }
                if t.len == 1 {
                    p[1].0 = p[0].0;
                }
                p
            })
            .collect();
        Self {
            plast,
            prol,
            avg: (0..nd).map(|d| fine[d].averaging(&coarse[d])).collect(),
            series: (0..nd)
                .map(|d| fine[d].series_edges(&coarse[d], series))
                .collect(),
        }
    }

    /// The combinations of prolongation terms of the fine row `outer` over the axes before the
    /// last: coarse flat offsets and weight products.
    fn combos(&self, coarse: &Level, outer: &[usize; 3], scale: f64) -> Combos {
        let mut c: Combos = ([(0, scale); 4], 1);
        for d in 0..coarse.nd - 1 {
            let t = &self.prol[d][outer[d]];
            let mut next: Combos = ([(0, 0.0); 4], 0);
            for &(off, w) in &c.0[..c.1] {
                for &(ci, wt) in t.as_slice() {
                    next.0[next.1] = (off + ci * coarse.strides[d], w * wt);
                    next.1 += 1;
                }
            }
            c = next;
        }
        c
    }

    /// `bc = R rf` with `R = 2^-D P^T`.
    pub fn restrict(&self, fine: &Level, coarse: &Level, rf: &[f64], bc: &mut [f64]) {
        bc.fill(0.0);
        let last = fine.nd - 1;
        let nl = fine.shape[last];
        let scale = 0.5f64.powi(fine.nd as i32);
        let pl = &self.plast;
        let mut outer_shape = fine.shape;
        outer_shape[last] = 1;
        for_each_index(&outer_shape, fine.nd, |outer, _| {
            let base: usize = (0..last).map(|d| outer[d] * fine.strides[d]).sum();
            let (cs, nc) = self.combos(coarse, outer, scale);
            let rr = &rf[base..base + nl];
            for &(cb, w) in &cs[..nc] {
                let row = &mut bc[cb..cb + coarse.shape[last]];
                for (&r, &[(c0, w0), (c1, w1)]) in rr.iter().zip(pl) {
                    let v = w * r;
                    row[c0] += w0 * v;
                    row[c1] += w1 * v;
                }
            }
        });
    }

    /// `xf += P xc`.
    pub fn prolong_add(&self, fine: &Level, coarse: &Level, xc: &[f64], xf: &mut [f64]) {
        let last = fine.nd - 1;
        let nl = fine.shape[last];
        let pl = &self.plast;
        let mut outer_shape = fine.shape;
        outer_shape[last] = 1;
        for_each_index(&outer_shape, fine.nd, |outer, _| {
            let base: usize = (0..last).map(|d| outer[d] * fine.strides[d]).sum();
            let (cs, nc) = self.combos(coarse, outer, 1.0);
            let xr = &mut xf[base..base + nl];
            for &(cb, w) in &cs[..nc] {
                let row = &xc[cb..cb + coarse.shape[last]];
                for (x, &[(c0, w0), (c1, w1)]) in xr.iter_mut().zip(pl) {
                    *x += w * (w0 * row[c0] + w1 * row[c1]);
                }
            }
        });
    }

    /// Coarse `diag` = tensor-product average of the fine one.
    pub fn coarsen_diag(&self, fine: &Level, coarse: &mut Level) {
        match (&fine.diag, &mut coarse.diag) {
            (Coef::Uniform(v), c) => *c = Coef::Uniform(*v),
            (Coef::Field(f), c) => {
                if !matches!(c, Coef::Field(_)) {
                    *c = Coef::Field(vec![0.0; coarse.len]);
                }
                let Coef::Field(cf) = c else { unreachable!() };
                let nd = fine.nd;
                for_each_index(&coarse.shape, nd, |idx, p| {
                    cf[p] = self.average(nd, idx, &fine.strides, None, |q| f[q]);
                });
            }
        }
    }

    /// Coarse `beta[b]`: along `b`, the harmonic mean of the fine edges in series (one edge on a
    /// cell axis, so that is the coincident face); across `b`, the average of the children.
    pub fn coarsen_beta(&self, fine: &Level, coarse: &mut Level, b: usize) {
        let blen = coarse.blen(b);
        match (&fine.beta[b], &mut coarse.beta[b]) {
            (Coef::Uniform(v), c) => *c = Coef::Uniform(*v),
            (Coef::Field(f), c) => {
                if !matches!(c, Coef::Field(_)) {
                    *c = Coef::Field(vec![0.0; blen]);
                }
                let Coef::Field(cf) = c else { unreachable!() };
                let nd = fine.nd;
                let fs = fine.bstrides[b];
                let cshape = coarse.bshape[b];
                for_each_index(&cshape, nd, |idx, p| {
                    let series = &self.series[b][idx[b]];
                    cf[p] = self.average(nd, idx, &fs, Some(b), |q| {
                        let mut r = 0.0;
                        for &(e, w) in series {
                            if w != 0.0 {
                                r += w / f[q + e * fs[b]];
                            }
                        }
                        1.0 / r
                    });
                });
            }
        }
    }

    /// `sum_combos w * g(q)` over the averaging stencils of every axis except `skip` (whose
    /// index contributes 0 to `q`; `g` handles it).
    fn average(
        &self,
        nd: usize,
        idx: &[usize; 3],
        fstrides: &[usize; 3],
        skip: Option<usize>,
        g: impl Fn(usize) -> f64,
    ) -> f64 {
        let one = [(0usize, 1.0f64), (0, 0.0), (0, 0.0)];
        let st = |d: usize| -> &[(usize, f64); 3] {
            if Some(d) == skip {
                &one
            } else {
                &self.avg[d][idx[d]]
            }
        };
        let mut s = 0.0;
        let ax0 = st(0);
        for &(i0, w0) in ax0 {
            if w0 == 0.0 {
                continue;
            }
            let q0 = i0 * fstrides[0];
            if nd == 1 {
                s += w0 * g(q0);
                continue;
            }
            for &(i1, w1) in st(1) {
                if w1 == 0.0 {
                    continue;
                }
                let q1 = q0 + i1 * fstrides[1];
                if nd == 2 {
                    s += w0 * w1 * g(q1);
                    continue;
                }
                for &(i2, w2) in st(2) {
                    if w2 == 0.0 {
                        continue;
                    }
                    s += w0 * w1 * w2 * g(q1 + i2 * fstrides[2]);
                }
            }
        }
        s
    }
}
