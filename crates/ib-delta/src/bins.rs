//! Bin sorting: points that are not stored in spatial order are visited tile by tile of the
//! grid, which keeps the stencil rows they touch in cache.
//!
//! ## The tiles
//!
//! The grid is cut into cubes (squares in 2D) of `E^D` cells, the **tiles**, `E` = [`EDGE`]
//! cells, doubled until there are no more tiles than `max(points, 4096)` (so the sort costs
//! O(points) on any grid). The tile of a point is given by its cell `k_e = floor(g_e)` along
//! every axis, `g_e = (X_e - origin_e)/h` computed as the stencils compute it, wrapped into
//! `0..n_e` on a periodic axis and clamped into it on a bounded one; the tiles are numbered in
//! C order (axis 0 slowest, like the arrays and the slabs of [`crate::slabs`]). A point with
//! a non-finite or enormous coordinate goes to one extra tile after all others.
//!
//! ## The order
//!
//! A stable counting sort of the point indices by tile gives the **order**: tile by tile, the
//! points of one tile in their original order. The spreads run on copies of the positions and
//! values permuted into that order (the slab decomposition then buckets the copies, so a
//! slab's points are visited tile by tile too); the interpolations compute the values of the
//! permuted positions and write each one back to its own point. The order depends on the
//! points and the grid only, never on the thread count, so every result stays bit-identical
//! for any number of threads; an interpolation is the same sums per point either way (bit
//! for bit), a sorted spread adds in another order than an unsorted one (round-off).
//!
//! ## When it sorts
//!
//! Every spread, and the interpolations in 3D, of at least [`crate::slabs::MIN_POINTS`]
//! points (and at most `u32::MAX`) whose points are **scattered**: of [`SAMPLES`] pairs of consecutive points `(k, k + 1)`, evenly
//! spaced through the list, more than half lie in different tiles. Points stored in spatial
//! order (a curve or a mesh in natural order) have almost all neighbours in one tile and are
//! visited as stored, at the cost of the sampled pairs only; a Fibonacci sphere or a shuffled
//! list is sorted. Decided from the points and the grid alone. In 2D an interpolation,
//! which only reads the grid, ran slower sorted than not (18 against 20 to 24 M points/s for
//! 1e5 shuffled points of a circle on 512^2, IB4, one core; spreading them ran at 16 against
//! 6 to 7), so it visits the points as stored.
//!
//! ## Memory
//!
//! The tile of each point, the tile offsets and the permutation live in a thread-local
//! buffer, the permuted copies in [`crate::scratch`]; both are reused from call to call, so
//! after the first call of a given size sorting does not allocate (a call nested in another
//! on the same thread, a rayon worker that picks up another spread while it waits, takes
//! fresh ones).

use crate::clearance::Geometry;
use crate::kernel::floor_split;
use crate::scratch::with_scratch;
use crate::slabs::{FAR, MIN_POINTS};
use ib_grid::{Boundary, Grid};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Cells along each edge of a tile before coarsening (on the 3D bench, 8 and 4 ran alike, 16
/// slower, a sort by cell slower for interpolation).
/// A power of two.
pub(crate) const EDGE: usize = 8;

/// Pairs of consecutive points sampled to decide whether the points are scattered.
pub(crate) const SAMPLES: usize = 64;

/// Tiles allowed beyond one per point (small calls on fine grids).
const MIN_TILES: usize = 4096;

/// The tiles of a grid for a given number of points.
#[derive(Clone, Copy, Debug)]
struct Tiles<const D: usize> {
    /// Cells per axis.
    cells: [usize; D],
    /// Whether each axis is periodic.
    periodic: [bool; D],
    /// Cells along a tile's edge: `2^shift`.
    shift: u32,
    /// Tiles per axis.
    per_axis: [usize; D],
}

impl<const D: usize> Tiles<D> {
    /// The tiles of `grid` for `points` points: edge [`EDGE`], doubled while there are more
    /// than `max(points, MIN_TILES)` tiles.
    fn new(grid: &Grid<D>, points: usize) -> Self {
        let cells = grid.n();
        let mut edge = EDGE;
        let count = |edge: usize| {
            cells
                .iter()
                .try_fold(1usize, |p, &n| p.checked_mul(n.div_ceil(edge)))
        };
        while count(edge).is_none_or(|c| c > points.max(MIN_TILES)) {
            edge *= 2;
        }
        Self {
            cells,
            periodic: std::array::from_fn(|e| matches!(grid.boundary(e), Boundary::Periodic)),
            shift: edge.trailing_zeros(),
            per_axis: cells.map(|n| n.div_ceil(edge)),
        }
    }

    /// Number of tiles, the extra one for non-finite points not counted.
    fn count(&self) -> usize {
        self.per_axis.iter().product()
    }

    /// The tile of the point `x` ([`Tiles::count`] for a non-finite or enormous coordinate).
    #[inline(always)]
    fn of(&self, geo: &Geometry<D>, x: &[f64; D]) -> usize {
        let mut tile = 0;
        for e in 0..D {
            let g = geo.coordinate(x, e);
            if g.is_nan() || g.abs() >= FAR {
                return self.count();
            }
            let (k, _) = floor_split(g);
            let n = self.cells[e] as i64;
            let k = if (0..n).contains(&k) {
                k
            } else if self.periodic[e] {
                k.rem_euclid(n)
            } else {
                k.clamp(0, n - 1)
            };
            tile = tile * self.per_axis[e] + (k as usize >> self.shift);
        }
        tile
    }

    /// Whether the points `x` are scattered (see the module documentation).
    fn scattered(&self, geo: &Geometry<D>, x: &[[f64; D]]) -> bool {
        let apart = (0..SAMPLES)
            .map(|j| j * (x.len() - 1) / SAMPLES)
            .filter(|&k| self.of(geo, &x[k]) != self.of(geo, &x[k + 1]))
            .count();
        2 * apart > SAMPLES
    }
}

/// The reusable arrays of [`with_order`].
#[derive(Default)]
struct Buffers {
    /// The tile of each point.
    tiles: Vec<u32>,
    /// Counts, then the cursor of each tile in the counting sort.
    starts: Vec<u32>,
    /// The point indices in tile order.
    perm: Vec<u32>,
}

thread_local! {
    /// The arrays of the last sort on this thread, kept for their capacity.
    static BUFFERS: Cell<Buffers> = Cell::default();
}

/// The points of a call in tile order: the permutation and the permuted positions.
pub(crate) struct Order<'a, const D: usize> {
    /// `perm[i]` is the original index of the `i`-th point in tile order.
    perm: &'a [u32],
    /// The positions in tile order, `x[i] = original x[perm[i]]`.
    x: &'a [[f64; D]],
}

/// Runs `f` with the tile order of the points `x` on `grid` (`geo` its geometry), or with
/// `None` when they are visited as stored (see the module documentation).
fn with_order<const D: usize, R>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    x: &[[f64; D]],
    f: impl FnOnce(Option<&Order<'_, D>>) -> R,
) -> R {
    if x.len() < MIN_POINTS || u32::try_from(x.len()).is_err() {
        return f(None);
    }
    let tiles = Tiles::new(grid, x.len());
    if !tiles.scattered(geo, x) {
        return f(None);
    }
    SORTED_CALLS.fetch_add(1, Ordering::Relaxed);
    let mut buf = BUFFERS.take();
    let Buffers {
        tiles: of,
        starts,
        perm,
    } = &mut buf;
    of.clear();
    of.extend(x.iter().map(|xk| tiles.of(geo, xk) as u32));
    // A stable counting sort: counts to first positions, each `starts[t]` then the cursor of
    // tile `t`.
    starts.clear();
    starts.resize(tiles.count() + 1, 0);
    for &t in of.iter() {
        starts[t as usize] += 1;
    }
    let mut sum = 0;
    for s in starts.iter_mut() {
        (*s, sum) = (sum, sum + *s);
    }
    perm.clear();
    perm.resize(x.len(), 0);
    let out = with_scratch(|xs: &mut Vec<[f64; D]>| {
        xs.resize(x.len(), [0.0; D]);
        for (k, (&t, xk)) in of.iter().zip(x).enumerate() {
            let at = &mut starts[t as usize];
            perm[*at as usize] = k as u32;
            xs[*at as usize] = *xk;
            *at += 1;
        }
        f(Some(&Order { perm, x: xs }))
    });
    BUFFERS.set(buf);
    out
}

/// Runs `f` on the points `x` and their `values`, in tile order when they are scattered
/// (permuted copies of both), else as given: what the spreads run.
pub(crate) fn with_values<const D: usize, T: Copy + 'static, R>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    x: &[[f64; D]],
    values: &[T],
    f: impl FnOnce(&[[f64; D]], &[T]) -> R,
) -> R {
    with_order(grid, geo, x, |order| match order {
        None => f(x, values),
        Some(order) => with_scratch(|vs: &mut Vec<T>| {
            vs.extend(order.perm.iter().map(|&k| values[k as usize]));
            f(order.x, vs)
        }),
    })
}

/// Runs `f` on the points `x` and the outputs `out` (one per point), in 3D in tile order
/// when they are scattered (a permuted copy of `x`, and outputs written back to their own
/// points afterwards), else as given: what the interpolations run. (In 2D the sort costs
/// more than it saves: an interpolation only reads the grid.)
pub(crate) fn with_outputs<const D: usize, T: Copy + 'static>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    x: &[[f64; D]],
    out: &mut [T],
    f: impl FnOnce(&[[f64; D]], &mut [T]),
) {
    if D < 3 {
        return f(x, out);
    }
    with_order(grid, geo, x, |order| match order {
        None => f(x, out),
        Some(order) => with_scratch(|sorted: &mut Vec<T>| {
            sorted.extend_from_slice(out);
            f(order.x, sorted);
            for (&k, &v) in order.perm.iter().zip(sorted.iter()) {
                out[k as usize] = v;
            }
        }),
    })
}

/// How many calls have visited their points in tile order, in this process (for the tests,
/// which check that the sorted path runs at all).
#[doc(hidden)]
pub fn sorted_calls() -> usize {
    SORTED_CALLS.load(Ordering::Relaxed)
}

/// The counter of [`sorted_calls`].
static SORTED_CALLS: AtomicUsize = AtomicUsize::new(0);
