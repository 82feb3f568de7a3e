//! Row-wise traversal of field arrays for stencil loops.
//!
//! Every operator in [`crate::ops`] walks its output array one *row* at a time, a row being a
//! run of the last (contiguous) axis. A stencil point `i + s` (with `s` in `{-2, ..., 2}^D`;
//! only the upwind advection forms reach 2) is reached in two parts: the shift along the outer
//! axes picks a neighbouring row (computed once per row by [`Rows::start`]), and the shift along
//! the last axis is an offset inside that row. [`row_apply`] runs the interior of a row on plain
//! sub-slices, so the inner loop has no index arithmetic and no wrap-around test, and handles
//! the end points (as many at each end as the widest shift) separately.
//!
//! Index wrapping asks the [`Boundary`] of the axis ([`wrap`]). This is the fast path of fully
//! periodic grids only; grids with a bounded axis go through [`super::general`].

use crate::grid::{Boundary, Grid, strides};
use crate::par::BLOCK;
use rayon::prelude::*;

/// Wraps index `i + s` on an axis of `n` points with boundary `b` (`|s| <= n`).
#[inline]
pub(crate) fn wrap(b: Boundary, i: usize, s: isize, n: usize) -> usize {
    match b {
        Boundary::Periodic => {
            let j = i as isize + s;
            if j < 0 {
                (j + n as isize) as usize
            } else if j as usize >= n {
                j as usize - n
            } else {
                j as usize
            }
        }
        Boundary::Bounded { .. } => {
            panic!("the row-wise stencil path runs on periodic axes only")
        }
    }
}

/// The rows of an array of a given shape on a grid.
#[derive(Clone, Debug)]
pub(crate) struct Rows<const D: usize> {
    shape: [usize; D],
    strides: [usize; D],
    boundary: [Boundary; D],
}

impl<const D: usize> Rows<D> {
    /// Rows of an array of `shape` living on `grid`.
    pub(crate) fn new(grid: &Grid<D>, shape: [usize; D]) -> Self {
        Self {
            shape,
            strides: strides(shape),
            boundary: grid.boundaries(),
        }
    }

    /// Length of a row (the size of the last axis).
    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.shape[D - 1]
    }

    /// Linear offset of the start of the row through `outer` shifted by `shift` along the outer
    /// axes (`outer[D - 1]` and `shift[D - 1]` are ignored).
    #[inline]
    pub(crate) fn start(&self, outer: [usize; D], shift: [isize; D]) -> usize {
        let mut k = 0;
        for d in 0..D - 1 {
            k += wrap(self.boundary[d], outer[d], shift[d], self.shape[d]) * self.strides[d];
        }
        k
    }

    /// The row of `x` through `outer` shifted by `shift`, with the last-axis shift: the input
    /// form [`row_apply`] takes.
    #[inline]
    pub(crate) fn row<'x>(
        &self,
        x: &'x [f64],
        outer: [usize; D],
        shift: [isize; D],
    ) -> (&'x [f64], isize) {
        let k = self.start(outer, shift);
        (&x[k..k + self.len()], shift[D - 1])
    }

    /// Calls `f(outer, start)` for every row, in memory order; `outer[D - 1]` is 0.
    pub(crate) fn for_each(&self, mut f: impl FnMut([usize; D], usize)) {
        let rows: usize = self.shape[..D - 1].iter().product();
        let mut outer = [0usize; D];
        for r in 0..rows {
            f(outer, r * self.len());
            for d in (0..D - 1).rev() {
                outer[d] += 1;
                if outer[d] < self.shape[d] {
                    break;
                }
                outer[d] = 0;
            }
        }
    }

    /// The outer index of row `r` (`outer[D - 1]` is 0): the inverse of `start / len`.
    #[inline]
    pub(crate) fn outer_of(&self, mut r: usize) -> [usize; D] {
        let mut outer = [0usize; D];
        for d in (0..D - 1).rev() {
            outer[d] = r % self.shape[d];
            r /= self.shape[d];
        }
        outer
    }

    /// Calls `f(outer, start, row)` for every row of `out` (an array of this shape), on the
    /// current rayon pool: blocks of about [`BLOCK`](crate::par::BLOCK) values, each block's
    /// rows in memory order.
    /// Every row is computed by the same call whatever the split, so a result that depends
    /// only on `(outer, start)` and the inputs is the same for any number of threads. Arrays
    /// under `2 BLOCK` values run on the calling thread.
    pub(crate) fn par_for_each_mut(
        &self,
        out: &mut [f64],
        f: impl Fn([usize; D], usize, &mut [f64]) + Sync,
    ) {
        let n = self.len();
        if n == 0 {
            return;
        }
        let run = |first: usize, block: &mut [f64]| {
            let mut outer = self.outer_of(first);
            for (k, row) in block.chunks_exact_mut(n).enumerate() {
                f(outer, (first + k) * n, row);
                for d in (0..D - 1).rev() {
                    outer[d] += 1;
                    if outer[d] < self.shape[d] {
                        break;
                    }
                    outer[d] = 0;
                }
            }
        };
        if out.len() < 2 * BLOCK {
            return run(0, out);
        }
        let rows = BLOCK.div_ceil(n);
        out.par_chunks_mut(rows * n)
            .enumerate()
            .for_each(|(b, block)| run(b * rows, block));
    }

    /// Boundary of the last axis.
    #[inline]
    pub(crate) fn last_boundary(&self) -> Boundary {
        self.boundary[D - 1]
    }
}

/// Unit shift `s` along axis `d`.
#[inline]
pub(crate) fn unit<const D: usize>(d: usize, s: isize) -> [isize; D] {
    let mut e = [0; D];
    e[d] = s;
    e
}

/// Sum of shifts.
#[inline]
pub(crate) fn add<const D: usize>(a: [isize; D], b: [isize; D]) -> [isize; D] {
    std::array::from_fn(|d| a[d] + b[d])
}

/// Applies a point kernel along one output row.
///
/// `inputs[q] = (row, s)` names a whole input row and a shift `s` in `{-2, ..., 2}` along the
/// last axis; for each `j`, `f(&mut out[j], v)` is called with `v[q] = row[j + s]` (index
/// wrapped through `b`, the boundary of the last axis). All rows have the length of `out`.
/// The `r = max |s|` (at least 1) points at each end are the wrapped ones.
#[inline(always)]
pub(crate) fn row_apply<const K: usize>(
    b: Boundary,
    out: &mut [f64],
    inputs: [(&[f64], isize); K],
    mut f: impl FnMut(&mut f64, [f64; K]),
) {
    let n = out.len();
    let r = inputs.iter().fold(1, |r, q| r.max(q.1.unsigned_abs()));
    let mut end = |j: usize, out: &mut [f64]| {
        let v = std::array::from_fn(|q| inputs[q].0[wrap(b, j, inputs[q].1, n)]);
        f(&mut out[j], v);
    };
    if n <= 2 * r {
        for j in 0..n {
            end(j, out);
        }
        return;
    }
    for j in 0..r {
        end(j, out);
        end(n - 1 - j, out);
    }
    let m = n - 2 * r;
    let win: [&[f64]; K] = std::array::from_fn(|q| {
        let lo = (r as isize + inputs[q].1) as usize;
        &inputs[q].0[lo..lo + m]
    });
    let inner = &mut out[r..n - r];
    for w in &win {
        assert_eq!(w.len(), inner.len());
    }
    // Fixed-length blocks of `LANES` points: the block loop has a known trip count, so the
    // compiler packs the points of a block into vector lanes (a plain loop over `j` was
    // compiled one point at a time). The arithmetic per point is unchanged.
    let blocks = m / LANES;
    for (c, o) in inner.chunks_exact_mut(LANES).enumerate() {
        let o: &mut [f64; LANES] = o.try_into().expect("chunks are LANES long");
        let j0 = c * LANES;
        // Copies: with the block's inputs and output in locals, no store can alias a load.
        let v: [[f64; LANES]; K] = std::array::from_fn(|q| {
            win[q][j0..j0 + LANES]
                .try_into()
                .expect("windows are as long as the row")
        });
        let mut res = *o;
        for l in 0..LANES {
            f(&mut res[l], std::array::from_fn(|q| v[q][l]));
        }
        *o = res;
    }
    for j in blocks * LANES..m {
        let v = std::array::from_fn(|q| win[q][j]);
        f(&mut inner[j], v);
    }
}

/// Points per block of the interior loop of [`row_apply`].
const LANES: usize = 4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn periodic_wrap() {
        let b = Boundary::Periodic;
        assert_eq!(wrap(b, 0, -1, 5), 4);
        assert_eq!(wrap(b, 4, 1, 5), 0);
        assert_eq!(wrap(b, 2, 1, 5), 3);
    }

    /// The parallel sweep hands every row its own outer index and start, as the serial one
    /// does, on shapes of several blocks whose rows do not divide a block.
    #[test]
    fn the_parallel_sweep_visits_the_rows_of_the_serial_one() {
        fn check<const D: usize>(shape: [usize; D]) {
            let g = Grid::<D>::periodic(shape, 1.0, [0.0; D]).unwrap();
            let rows = Rows::new(&g, shape);
            let mut serial = Vec::new();
            rows.for_each(|outer, start| serial.push((outer, start)));
            for (r, &(outer, _)) in serial.iter().enumerate() {
                assert_eq!(rows.outer_of(r), outer);
            }
            let n = rows.len();
            let mut out = vec![0.0; shape.iter().product()];
            let seen = std::sync::Mutex::new(Vec::new());
            rows.par_for_each_mut(&mut out, |outer, start, row| {
                assert_eq!(row.len(), n);
                row.fill(start as f64);
                seen.lock().unwrap().push((outer, start));
            });
            let mut seen = seen.into_inner().unwrap();
            seen.sort_by_key(|&(_, start)| start);
            assert_eq!(seen, serial);
            for (k, v) in out.iter().enumerate() {
                assert_eq!(*v, (k / n * n) as f64);
            }
        }
        check([300, 257]);
        check([7, 13, 999]);
        check([5, 3000, 7]);
        check([3, 4]);
    }

    #[test]
    fn rows_visit_every_row_once_with_wrapped_neighbours() {
        let g = Grid::<3>::periodic([2, 3, 4], 1.0, [0.0; 3]).unwrap();
        let rows = Rows::new(&g, [2, 3, 4]);
        let mut seen = Vec::new();
        rows.for_each(|outer, start| {
            assert_eq!(rows.start(outer, [0; 3]), start);
            seen.push(start);
        });
        assert_eq!(seen, (0..6).map(|r| 4 * r).collect::<Vec<_>>());
        assert_eq!(rows.start([0, 0, 0], [-1, -1, 0]), 12 + 8);
    }

    #[test]
    fn row_apply_wraps_the_last_axis() {
        for n in 2..6 {
            let x: Vec<f64> = (0..n).map(|j| j as f64).collect();
            let mut out = vec![0.0; n];
            row_apply(Boundary::Periodic, &mut out, [(&x, 1), (&x, -1)], |o, v| {
                *o = v[0] * 10.0 + v[1]
            });
            for j in 0..n {
                assert_eq!(
                    out[j],
                    ((j + 1) % n) as f64 * 10.0 + ((j + n - 1) % n) as f64
                );
            }
        }
    }

    #[test]
    fn row_apply_wraps_shifts_of_two() {
        for n in 2..9 {
            let x: Vec<f64> = (0..n).map(|j| j as f64).collect();
            let mut out = vec![0.0; n];
            let ins = [(&x[..], -2), (&x[..], 2), (&x[..], 0)];
            row_apply(Boundary::Periodic, &mut out, ins, |o, v| {
                *o = v[0] * 100.0 + v[1] * 10.0 + v[2]
            });
            for j in 0..n {
                let (m, p) = ((j + 2 * n - 2) % n, (j + 2) % n);
                assert_eq!(out[j], (m * 100 + p * 10 + j) as f64, "n {n} j {j}");
            }
        }
        assert_eq!(wrap(Boundary::Periodic, 0, -2, 2), 0);
        assert_eq!(wrap(Boundary::Periodic, 1, 2, 2), 1);
    }
}
