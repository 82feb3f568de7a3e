//! The tensor-product stencil of one point and the scatter/gather loops over it.
//!
//! A point's stencil is `D` one-dimensional [`AxisStencil`]s: the first grid index and `W`
//! weights per axis. The loops run over the outer `D - 1` axes and touch contiguous rows of
//! `W` values along the last axis (C order). Whether an axis wraps is decided once per point
//! and axis, when its stencil is built ([`AxisStencil::from_weights`]); stencils that cross a periodic
//! end take a slower path that wraps every index, all others (every stencil on a bounded
//! axis) the contiguous one. Everything here works on raw slices and point ranges, so a
//! parallel driver can give each thread its own points and its own output buffer.
//!
//! ## Index range on a bounded axis
//!
//! Let `g = (X - origin)/h` be the point's grid coordinate from the origin and `n` the cells
//! of the axis. The clearance rule admits `W/2 <= g <= n - W/2`. A location with stagger `s`
//! (`0` for the faces normal to the axis, which have `n + 1` entries `0..=n`; `1/2` for cells
//! and the other face components, `n` entries `0..n`) sees the coordinate `c = g - s`, and
//! [`Kernel::weights`] gives the first index `i0 = floor(c - W/2) + 1`, the support
//! `i0..=i0 + W - 1`. At the two limits, exactly:
//!
//! ```text
//!   s = 0:    g = W/2      ->  i0 = 1              (index 0, the boundary face, untouched)
//!             g = n - W/2  ->  i0 + W - 1 = n      (the boundary face, weight phi(-W/2) = 0)
//!   s = 1/2:  g = W/2      ->  i0 = floor(-1/2) + 1 = 0
//!             g = n - W/2  ->  i0 + W - 1 = floor(n - W - 1/2) + W = n - 1
//! ```
//!
//! so the support stays in the array, touches no ghost, and reaches a boundary face only at
//! the upper limit and with weight zero (at the lower limit the face of index 0 is at distance
//! `W/2`, outside the open support `|r| < W/2`). Every kernel computes `i0` with monotone
//! operations (`floor_split` of `c`, of `c + 1/2` for IB3, of `c - W/2` for the B-splines,
//! each `c` rounded from `g - s` with `s` exact): for `g` inside the limits, `i0` lies between
//! its values at the limits, where all the arithmetic above is exact, so the bound holds in
//! floating point too. The stencil is then built exactly as on a periodic axis (the wrap
//! never triggers), so periodic and bounded axes share one code path; the spreading calls
//! test the clearance in a pass over the points before their loop, only when the grid has a
//! bounded axis, which leaves the periodic hot loop as it was.

/// The support of one point along one axis: first index and kernel weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AxisStencil<const W: usize> {
    /// First grid index of the support, wrapped into `0..n` on a periodic axis.
    pub start: usize,
    /// Kernel weights `phi` at `start, start + 1, ...` (modulo `n` on a periodic axis).
    pub w: [f64; W],
    /// True when the support runs past index `n - 1` and wraps to 0 (periodic axes only).
    pub wraps: bool,
}

impl<const W: usize> AxisStencil<W> {
    /// A placeholder (start 0, weights zero), overwritten before use.
    pub const EMPTY: Self = Self {
        start: 0,
        w: [0.0; W],
        wraps: false,
    };

    /// The stencil of a point whose support along an axis of `n` entries starts at `i0` with
    /// weights `w` ([`crate::Kernel::weights`] of the point's grid coordinate relative to index 0 of
    /// its location), the first index wrapped into `0..n`.
    ///
    /// The same code serves both boundary kinds. On a periodic axis the support may wrap. On
    /// a bounded axis the caller has checked the clearance rule, so `0 <= i0 <= n - W` (see
    /// the module documentation): `start = i0` and `wraps` is false, the contiguous path. (A
    /// [`crate::Kernel`] that broke the contract of [`crate::Kernel::weights`] would still index in range,
    /// through the wrapping path.)
    #[inline(always)]
    pub fn from_weights(i0: i64, w: [f64; W], n: usize) -> Self {
        let start = if i0 >= 0 && (i0 as u64) < n as u64 {
            i0 as usize
        } else {
            i0.rem_euclid(n as i64) as usize
        };
        Self {
            start,
            w,
            wraps: start + W > n,
        }
    }

    /// This stencil along axis 0 of a window of `planes` planes that starts at plane `lo` of
    /// the field: the first index relative to the window, never wrapping. The slabs of a
    /// parallel spread ([`crate::slabs`]) hand each task such a window; their decomposition
    /// guarantees that the support lies inside it.
    ///
    /// # Panics
    /// If the support does not lie inside the window (only a [`crate::Kernel`] that broke the
    /// contract of [`crate::Kernel::weights`] by more than one index could cause that).
    #[inline(always)]
    pub fn in_window(&self, lo: usize, planes: usize) -> Self {
        match self.start.checked_sub(lo) {
            Some(start) if !self.wraps && start + W <= planes => Self {
                start,
                w: self.w,
                wraps: false,
            },
            _ => outside_window(self.start, lo, planes),
        }
    }

    /// Index `j` of the support, wrapped into `0..n` (slow path only).
    #[inline(always)]
    fn index(&self, j: usize, n: usize) -> usize {
        (self.start + j) % n
    }
}

#[cold]
#[inline(never)]
fn outside_window(start: usize, lo: usize, planes: usize) -> ! {
    panic!(
        "ib-delta: a stencil starting at plane {start} leaves its slab window {lo}..{} \
         (the kernel's first index is further off than Kernel::weights allows)",
        lo + planes
    )
}

/// `data[row..row + W] += c * w`: one contiguous row of the last axis.
#[inline(always)]
fn scatter_row<const W: usize>(data: &mut [f64], row: usize, w: &[f64; W], c: f64) {
    let dst = data[row..]
        .first_chunk_mut::<W>()
        .expect("stencil row inside the field");
    for j in 0..W {
        dst[j] += c * w[j];
    }
}

/// `acc += c * data[row..row + W]`: one contiguous row of the last axis, accumulated
/// element-wise (so the loop vectorizes; the row weights are applied once at the end).
#[inline(always)]
fn accumulate_row<const W: usize>(acc: &mut [f64; W], data: &[f64], row: usize, c: f64) {
    let src = data[row..]
        .first_chunk::<W>()
        .expect("stencil row inside the field");
    for j in 0..W {
        acc[j] += c * src[j];
    }
}

/// `sum_j w[j] acc[j]`.
#[inline(always)]
fn dot<const W: usize>(w: &[f64; W], acc: &[f64; W]) -> f64 {
    let mut s = 0.0;
    for j in 0..W {
        s += w[j] * acc[j];
    }
    s
}

/// Adds `v * prod_e w_e` to every point of the stencil `ax` in the C-order array `data` of
/// the given shape.
#[inline(always)]
pub(crate) fn scatter<const W: usize, const D: usize>(
    data: &mut [f64],
    shape: &[usize; D],
    ax: [&AxisStencil<W>; D],
    v: f64,
) {
    match (ax.as_slice(), shape.as_slice()) {
        ([a0, a1], &[n0, n1]) => {
            if !(a0.wraps || a1.wraps) {
                let w1 = a1.w;
                let mut row = a0.start * n1 + a1.start;
                for a in 0..W {
                    scatter_row(data, row, &w1, v * a0.w[a]);
                    row += n1;
                }
            } else {
                for a in 0..W {
                    let c = v * a0.w[a];
                    let row = a0.index(a, n0) * n1;
                    for j in 0..W {
                        data[row + a1.index(j, n1)] += c * a1.w[j];
                    }
                }
            }
        }
        ([a0, a1, a2], &[n0, n1, n2]) => {
            if !(a0.wraps || a1.wraps || a2.wraps) {
                let w2 = a2.w;
                let s0 = n1 * n2;
                let mut plane = (a0.start * n1 + a1.start) * n2 + a2.start;
                for a in 0..W {
                    let ca = v * a0.w[a];
                    let mut row = plane;
                    for b in 0..W {
                        scatter_row(data, row, &w2, ca * a1.w[b]);
                        row += n2;
                    }
                    plane += s0;
                }
            } else {
                for a in 0..W {
                    let ca = v * a0.w[a];
                    let ra = a0.index(a, n0) * n1;
                    for b in 0..W {
                        let c = ca * a1.w[b];
                        let row = (ra + a1.index(b, n1)) * n2;
                        for j in 0..W {
                            data[row + a2.index(j, n2)] += c * a2.w[j];
                        }
                    }
                }
            }
        }
        _ => unreachable!("ib-grid supports D = 2 and D = 3 only"),
    }
}

/// `sum over the stencil of prod_e w_e * data`, the transpose of [`scatter`] with `v = 1`.
#[inline(always)]
pub(crate) fn gather<const W: usize, const D: usize>(
    data: &[f64],
    shape: &[usize; D],
    ax: [&AxisStencil<W>; D],
) -> f64 {
    let mut s = 0.0;
    match (ax.as_slice(), shape.as_slice()) {
        ([a0, a1], &[n0, n1]) => {
            if !(a0.wraps || a1.wraps) {
                let mut acc = [0.0; W];
                let mut row = a0.start * n1 + a1.start;
                for a in 0..W {
                    accumulate_row(&mut acc, data, row, a0.w[a]);
                    row += n1;
                }
                s = dot(&a1.w, &acc);
            } else {
                for a in 0..W {
                    let row = a0.index(a, n0) * n1;
                    let mut sa = 0.0;
                    for j in 0..W {
                        sa += a1.w[j] * data[row + a1.index(j, n1)];
                    }
                    s += a0.w[a] * sa;
                }
            }
        }
        ([a0, a1, a2], &[n0, n1, n2]) => {
            if !(a0.wraps || a1.wraps || a2.wraps) {
                let mut acc = [0.0; W];
                let s0 = n1 * n2;
                let mut plane = (a0.start * n1 + a1.start) * n2 + a2.start;
                for a in 0..W {
                    let mut row = plane;
                    for b in 0..W {
                        accumulate_row(&mut acc, data, row, a0.w[a] * a1.w[b]);
                        row += n2;
                    }
                    plane += s0;
                }
                s = dot(&a2.w, &acc);
            } else {
                for a in 0..W {
                    let ra = a0.index(a, n0) * n1;
                    let mut sa = 0.0;
                    for b in 0..W {
                        let row = (ra + a1.index(b, n1)) * n2;
                        let mut sb = 0.0;
                        for j in 0..W {
                            sb += a2.w[j] * data[row + a2.index(j, n2)];
                        }
                        sa += a1.w[b] * sb;
                    }
                    s += a0.w[a] * sa;
                }
            }
        }
        _ => unreachable!("ib-grid supports D = 2 and D = 3 only"),
    }
    s
}
