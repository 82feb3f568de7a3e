//! Galerkin coarse operators `A_c = R A P` (`R = 2^-D P^T`) stored as full stencils of
//! `5^D` points (offsets -2..=2 per axis: 25 in 2D, 125 in 3D), and the kernels of a level
//! that carries one: operator, residual, and a `2^D`-colour smoother.
//!
//! On a cell-centred axis the linear interpolation `P` of
//! [`super::tables::Axis::prolongation`] spreads a coarse value over four fine cells, so `R A
//! P` of a 3-point fine stencil reaches two coarse neighbours each way (on a node axis one);
//! the hierarchy closes on 5-point-per-axis stencils. The smoother sweeps the `2^D` parity
//! classes of the index, each in flat order, so the pre-smoothing sweep is a plain
//! (over-relaxed) Gauss–Seidel sweep in one fixed ordering of the points (points of one
//! class are still coupled at offset 2). The post-smoothing sweep runs the exact reverse
//! ordering (classes in reverse, each in decreasing flat order), its adjoint in the energy
//! inner product, which keeps the V-cycle symmetric.

use super::level::{Level, for_each_index};
use super::tables::Terms;
use super::transfer::Transfer;

/// Stencil width per axis (offsets -2..=2).
const W: usize = 5;
/// Largest offset.
const R: i32 = 2;

/// Stencil entries per point: `5^nd`.
pub(crate) fn stencil_len(nd: usize) -> usize {
    W.pow(nd as u32)
}

/// Index of the offset `o` (entries in -2..=2) in a point's stencil.
#[inline]
fn slot(nd: usize, o: &[i32; 3]) -> usize {
    let mut s = 0;
    for d in 0..nd {
        s = W * s + (o[d] + R) as usize;
    }
    s
}

impl Level {
    /// The neighbour of index `i` along axis `d` at offset `o` (periodic wrap), if any.
    #[inline]
    fn neighbour(&self, d: usize, i: usize, o: i32) -> Option<usize> {
        let n = self.shape[d];
        let j = i as i64 + i64::from(o);
        if (0..n as i64).contains(&j) {
            Some(j as usize)
        } else if self.axes[d].periodic() {
            Some(((j + n as i64) % n as i64) as usize)
        } else {
            None
        }
    }

    /// Visits the stencil of point `idx`: `f(neighbour flat index, coefficient)` for every
    /// existing neighbour, the point itself included.
    #[inline]
    pub(crate) fn stencil_row(
        &self,
        st: &[f64],
        idx: &[usize; 3],
        p: usize,
        mut f: impl FnMut(usize, f64),
    ) {
        let nd = self.nd;
        let sl = stencil_len(nd);
        let row = &st[p * sl..(p + 1) * sl];
        let interior =
            (0..nd).all(|d| idx[d] >= R as usize && idx[d] + (R as usize) < self.shape[d]);
        if interior {
            // Flat offsets of the stencil slots, C order over (o_0, .., o_{nd-1}).
            let s = &self.strides;
            let mut k = 0;
            match nd {
                2 => {
                    for o0 in -R..=R {
                        let b0 = p as isize + o0 as isize * s[0] as isize;
                        for o1 in -R..=R {
                            f((b0 + o1 as isize) as usize, row[k]);
                            k += 1;
                        }
                    }
                }
                _ => {
                    for o0 in -R..=R {
                        let b0 = p as isize + o0 as isize * s[0] as isize;
                        for o1 in -R..=R {
                            let b1 = b0 + o1 as isize * s[1] as isize;
                            for o2 in -R..=R {
                                f((b1 + o2 as isize) as usize, row[k]);
                                k += 1;
                            }
                        }
                    }
                }
            }
            return;
        }
        let mut nb = [[usize::MAX; W]; 3];
        for d in 0..nd {
            for o in -R..=R {
                if let Some(j) = self.neighbour(d, idx[d], o) {
                    nb[d][(o + R) as usize] = j * self.strides[d];
                }
            }
        }
        for (s, &c) in row.iter().enumerate() {
            if c == 0.0 {
                continue;
            }
            let mut q = 0;
            let mut rem = s;
            let mut ok = true;
            for d in (0..nd).rev() {
                let k = nb[d][rem % W];
                rem /= W;
                if k == usize::MAX {
                    ok = false;
                    break;
                }
                q += k;
            }
            if ok {
                f(q, c);
            }
        }
    }

    /// `(A x)_p` with the stored stencil (contiguous 5-point runs of the last axis in the
    /// interior, [`Level::stencil_row`] near the ends).
    #[inline]
    fn stencil_dot(&self, st: &[f64], idx: &[usize; 3], p: usize, x: &[f64]) -> f64 {
        let nd = self.nd;
        let interior =
            (0..nd).all(|d| idx[d] >= R as usize && idx[d] + (R as usize) < self.shape[d]);
        if !interior {
            let mut s = 0.0;
            self.stencil_row(st, idx, p, |q, c| s += c * x[q]);
            return s;
        }
        let sl = stencil_len(nd);
        let row = &st[p * sl..(p + 1) * sl];
        let r = R as usize;
        let mut s = 0.0;
        let mut run = |start: usize, coefs: &[f64]| {
            let xs = &x[start - r..start + r + 1];
            for (c, v) in coefs.iter().zip(xs) {
                s += c * v;
            }
        };
        match nd {
            2 => {
                let s0 = self.strides[0];
                for o0 in 0..W {
                    run(p + o0 * s0 - r * s0, &row[o0 * W..(o0 + 1) * W]);
                }
            }
            _ => {
                let (s0, s1) = (self.strides[0], self.strides[1]);
                for o0 in 0..W {
                    for o1 in 0..W {
                        let k = (o0 * W + o1) * W;
                        run(p + o0 * s0 + o1 * s1 - r * (s0 + s1), &row[k..k + W]);
                    }
                }
            }
        }
        s
    }

    /// `out = b - A x` (or `A x` when `b` is `None`) with the stored stencil.
    pub(crate) fn stencil_residual(
        &self,
        st: &[f64],
        b: Option<&[f64]>,
        x: &[f64],
        out: &mut [f64],
    ) {
        for_each_index(&self.shape, self.nd, |idx, p| {
            if !self.active(idx) {
                out[p] = 0.0;
                return;
            }
            let s = self.stencil_dot(st, idx, p, x);
            out[p] = match b {
                Some(b) => b[p] - s,
                None => s,
            };
        });
    }

    /// One over-relaxed Gauss–Seidel sweep over the points whose index parities (bit `d` of
    /// `color` for axis `d`) match `color`, in increasing flat order, or decreasing when
    /// `reverse` (the adjoint sweep: points of one class can still be coupled at offset 2).
    pub(crate) fn stencil_smooth(
        &self,
        st: &[f64],
        b: &[f64],
        x: &mut [f64],
        color: usize,
        omega: f64,
        reverse: bool,
    ) {
        let nd = self.nd;
        let mut visit = |idx: &[usize; 3], p: usize| {
            if (0..nd).any(|d| (idx[d] & 1) != ((color >> d) & 1)) || !self.active(idx) {
                return;
            }
            let s = self.stencil_dot(st, idx, p, x);
            // s includes the centre term: x += omega (b - A x) / a_pp.
            x[p] += omega * (b[p] - s) * self.dinv[p];
        };
        if reverse {
            for p in (0..self.len).rev() {
                let mut idx = [0usize; 3];
                for d in 0..nd {
                    idx[d] = (p / self.strides[d]) % self.shape[d];
                }
                visit(&idx, p);
            }
        } else {
            for_each_index(&self.shape, nd, visit);
        }
    }

    /// Off-diagonal entries from the stencil: `f(q, w)` with `A_pq = -w`.
    pub(crate) fn stencil_offdiag(
        &self,
        st: &[f64],
        idx: &[usize; 3],
        p: usize,
        mut f: impl FnMut(usize, f64),
    ) {
        if !self.active(idx) {
            return;
        }
        self.stencil_row(st, idx, p, |q, c| {
            if q != p {
                f(q, -c);
            }
        });
    }
}

/// The offset `i - k` of coarse indices along axis `d`, wrapped on a periodic axis.
#[inline]
fn offset(coarse: &Level, d: usize, i: usize, k: usize) -> i32 {
    let n = coarse.shape[d] as i64;
    let mut off = i as i64 - k as i64;
    if off > i64::from(R) {
        off -= n;
    } else if off < -i64::from(R) {
        off += n;
    }
    assert!(off.abs() <= i64::from(R), "Galerkin stencil too wide");
    off as i32
}

impl Transfer {
    /// Sets `coarse.stencil` to `2^-D P^T A P` with `A` the operator of `fine` (rediscretized
    /// or itself a stencil) and updates `coarse.dtot` (its diagonal).
    pub(crate) fn galerkin(&self, fine: &Level, coarse: &mut Level) {
        let nd = fine.nd;
        let sl = stencil_len(nd);
        let mut st = coarse.stencil.take().unwrap_or_default();
        st.clear();
        st.resize(coarse.len * sl, 0.0);
        let scale = 0.5f64.powi(nd as i32);
        // Fine row entries (column, value), diagonal first.
        let mut entries: Vec<(usize, f64)> = Vec::with_capacity(sl);
        for_each_index(&fine.shape, nd, |kidx, k| {
            if !fine.active(kidx) {
                return;
            }
            entries.clear();
            match &fine.stencil {
                Some(fs) => fine.stencil_row(fs, kidx, k, |q, c| entries.push((q, c))),
                None => {
                    entries.push((k, fine.dtot[k]));
                    fine.offdiag_at(kidx, |q, w| entries.push((q, -w)));
                }
            }
            let one = Terms::one();
            let pk: [&Terms; 3] =
                std::array::from_fn(|d| if d < nd { &self.prol[d][kidx[d]] } else { &one });
            for &(i, a) in &entries {
                let mut iidx = [0usize; 3];
                for d in 0..nd {
                    iidx[d] = (i / fine.strides[d]) % fine.shape[d];
                }
                let pi: [&Terms; 3] =
                    std::array::from_fn(|d| if d < nd { &self.prol[d][iidx[d]] } else { &one });
                let v = scale * a;
                // Per axis: (coarse index of k, weight product, offset i - k) combinations.
                for &(k0, wk0) in pk[0].as_slice() {
                    for &(k1, wk1) in pk[1].as_slice() {
                        for &(k2, wk2) in pk[2].as_slice() {
                            let kc = [k0, k1, k2];
                            let ik: usize = (0..nd).map(|d| kc[d] * coarse.strides[d]).sum();
                            let base = ik * sl;
                            let vk = v * wk0 * wk1 * wk2;
                            for &(i0, wi0) in pi[0].as_slice() {
                                let o0 = offset(coarse, 0, i0, k0);
                                for &(i1, wi1) in pi[1].as_slice() {
                                    let o1 = if nd > 1 { offset(coarse, 1, i1, k1) } else { 0 };
                                    for &(i2, wi2) in pi[2].as_slice() {
                                        let o2 = if nd > 2 { offset(coarse, 2, i2, k2) } else { 0 };
                                        st[base + slot(nd, &[o0, o1, o2])] += vk * wi0 * wi1 * wi2;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        });
        let centre = slot(nd, &[0; 3]);
        let mut dtot = std::mem::take(&mut coarse.dtot);
        for_each_index(&coarse.shape, nd, |idx, p| {
            dtot[p] = if coarse.active(idx) {
                st[p * sl + centre]
            } else {
                1.0
            };
        });
        coarse.dtot = dtot;
        for (i, d) in coarse.dinv.iter_mut().zip(&coarse.dtot) {
            *i = 1.0 / d;
        }
        coarse.stencil = Some(st);
    }
}
