//! Blocks of points: the interpolations compute the stencils of [`LANES`] consecutive points
//! at once, each weight formula over all of them ([`crate::Kernel::weights_lanes`], vector
//! instructions), stored by lane ([`AxisBlock`]), then run the points one by one.
//!
//! A point's value is the same bits whether it is computed in a block or alone (the same
//! operations per lane; `tests/lanes.rs` checks it). The spreads stay one point at a time:
//! in blocks they ran no faster on a curve of closely spaced points and ~25% slower on
//! points 0.2–1.7 h apart (1e5 points on rings, 512^2, IB4). Why is not established:
//! visiting the lanes of a block in an order that keeps consecutive points four apart, so
//! that one point's rows are not read back by the next, did not change it.

use crate::kernel::Kernel;
use crate::stencil::AxisStencil;

/// Points per block of the point loops: their stencils are computed together, each weight
/// formula over all of them at once ([`Kernel::weights_lanes`], vector instructions). A 2D
/// scalar IB4 interpolation loop written for the comparison (1e5 points on a circle, 512^2)
/// ran at 101 M points/s with blocks of 4 and 118 with blocks of 8.
pub(crate) const LANES: usize = 8;

/// The stencils of a block of [`LANES`] points along one axis, by lane (the layout in which
/// their computation vectorizes).
pub(crate) struct AxisBlock<const W: usize> {
    /// First index of each lane's support, wrapped into `0..n` on a periodic axis.
    start: [usize; LANES],
    /// `w[j][l]`: weight `j` of lane `l`.
    w: [[f64; LANES]; W],
    /// Whether each lane's support wraps (see [`AxisStencil::wraps`]).
    wraps: [bool; LANES],
}

impl<const W: usize> AxisBlock<W> {
    /// The stencils along an axis of `n` entries of the points at coordinates `c`
    /// ([`AxisStencil::from_weights`] of every lane).
    #[inline(always)]
    pub fn new<K: Kernel<W>>(c: [f64; LANES], n: usize) -> Self {
        let (i0, w) = K::weights_lanes::<LANES>(c);
        // Branch-free over the lanes (so it vectorizes); a first index outside `0..n` (a
        // wrap on a periodic axis) takes the lane-by-lane path.
        let mut outside = false;
        for l in 0..LANES {
            outside |= i0[l] as u64 >= n as u64;
        }
        let mut start = [0; LANES];
        for l in 0..LANES {
            start[l] = i0[l] as usize;
        }
        if outside {
            for l in 0..LANES {
                start[l] = AxisStencil::<W>::from_weights(i0[l], [0.0; W], n).start;
            }
        }
        let mut wraps = [false; LANES];
        for l in 0..LANES {
            wraps[l] = start[l] + W > n;
        }
        Self { start, w, wraps }
    }

    /// A placeholder, overwritten before use.
    pub const EMPTY: Self = Self {
        start: [0; LANES],
        w: [[0.0; LANES]; W],
        wraps: [false; LANES],
    };

    /// The stencil of lane `l`.
    #[inline(always)]
    pub fn lane(&self, l: usize) -> AxisStencil<W> {
        let mut w = [0.0; W];
        for j in 0..W {
            w[j] = self.w[j][l];
        }
        AxisStencil {
            start: self.start[l],
            w,
            wraps: self.wraps[l],
        }
    }
}

/// `for $l in 0..$count $body` for the points of a block, with the loop over a full block
/// (`$count == LANES`) written with a constant bound: the compiler unrolls that one and
/// interleaves the points' work (the 2D scalar IB4 interpolation of 1e5 points on a circle,
/// 512^2: 83 against 51 M points/s with the loop with a variable bound alone).
macro_rules! each_lane {
    ($count:expr, |$l:ident| $body:block) => {
        if $count == $crate::block::LANES {
            for $l in 0..$crate::block::LANES $body
        } else {
            for $l in 0..$count $body
        }
    };
}
pub(crate) use each_lane;

/// The points of a slice in blocks of [`LANES`]: `(k, block, count)`, `k` the index of the
/// block's first point, `count` how many of the block's points are real (all but in the last
/// block, which is padded with copies of the last point).
///
/// An iterator rather than a function taking a closure: a closure called from a loop is
/// not reliably inlined, and one that is not is compiled for the baseline instruction set
/// outside the loop's [`crate::simd::Isa::run`] (that ran the 2D IB4 loops ~25% slower
/// than one point at a time).
pub(crate) struct Blocks<'a, const D: usize> {
    x: &'a [[f64; D]],
    k: usize,
}

/// [`Blocks`] of `x`.
#[inline(always)]
pub(crate) fn blocks<const D: usize>(x: &[[f64; D]]) -> Blocks<'_, D> {
    Blocks { x, k: 0 }
}

impl<const D: usize> Iterator for Blocks<'_, D> {
    type Item = (usize, [[f64; D]; LANES], usize);

    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        let k = self.k;
        let rest = self.x.get(k..).filter(|r| !r.is_empty())?;
        let count = rest.len().min(LANES);
        let mut block = [rest[count - 1]; LANES];
        block[..count].copy_from_slice(&rest[..count]);
        self.k += count;
        Some((k, block, count))
    }
}

/// Lane `l` of the stencils of a block of points, one [`AxisBlock`] per axis.
#[inline(always)]
pub(crate) fn lane<const W: usize, const D: usize>(
    axes: &[AxisBlock<W>; D],
    l: usize,
) -> [AxisStencil<W>; D] {
    let mut st = [AxisStencil::EMPTY; D];
    for e in 0..D {
        st[e] = axes[e].lane(l);
    }
    st
}
