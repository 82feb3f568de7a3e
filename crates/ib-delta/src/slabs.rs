//! Parallel spreading with a result that does not depend on the number of threads: a fixed
//! decomposition of the grid into slabs along axis 0, coloured so that the slabs of one
//! colour never write the same grid value.
//!
//! ## The decomposition
//!
//! Along axis 0 (`n` cells) the **key** of a point is `k = floor(g)`, `g = (X_0 - origin_0)/h`
//! its grid coordinate from the origin (computed as the stencils compute it), wrapped into
//! `0..n` on a periodic axis. The keys are cut into `m` slabs, slab `s` holding the keys
//! `floor(s n / m) .. floor((s + 1) n / m)`. Every location a point spreads to (cells, each
//! face component, whatever the stagger `0` or `1/2`) has its stencil along axis 0 inside the
//! planes `k - B ..= k + B`, `B = ceil(W/2) + 2`: the first index is
//! `floor(g - stagger - W/2) + 1` up to one (the contract of [`crate::Kernel::weights`]),
//! and the `W` planes from there lie between `k - W/2 - 1` and `k + W/2 + 1` (`W` even; one
//! more is left for odd `W` and for round-off). A slab's points therefore write only the
//! planes of its **window**, the slab widened by `B` on both sides. Slabs are at least
//! `2 B` keys wide and `m` is even, so with the colours `s mod 2` the windows of two slabs of
//! one colour never overlap, also across the periodic end (slab `m - 1` and slab `0` have
//! different colours).
//!
//! ```text
//!   keys:     |  slab 0  |  slab 1  |  slab 2  |  slab 3  | ...   colours 0, 1, 0, 1, ...
//!   window 0: |<--------------->|                                 (slab 0 and B more)
//!   window 2:               |<-------------------->|              (disjoint from window 0)
//!   window 1:        |<-------------------->|                     (runs after colour 0)
//! ```
//!
//! On a bounded axis 0 nothing wraps and the windows are clipped to the array: `n` planes for
//! cells and tangential face components, `n + 1` for the faces normal to axis 0 (the last
//! window ends on the wall face; the clearance rule keeps every stencil inside).
//!
//! On a periodic axis the points whose key is within `B` of the periodic end (`k < B` or
//! `k >= n - B`) may wrap there; they form the **seam**, spread by the plain loop on the whole
//! field after both colours (as do points with a non-finite or enormous coordinate, whose
//! stencil is not tied to their key). Every other window is then a contiguous range of planes,
//! that is of the C-order arrays, so each task gets its own `&mut` slice (split off with
//! `split_at_mut`, no unsafe code, no atomics, no per-thread copy of the field) and its
//! stencils are shifted into it ([`crate::stencil::AxisStencil::in_window`], which panics
//! rather than write outside).
//!
//! ## Determinism
//!
//! Points are bucketed by slab with a stable counting sort (each slab keeps the points in
//! their original order) of the runs of consecutive points that fall into one slab (points
//! stored in spatial order make few runs, and each run is spread as a contiguous slice).
//! Spreading runs all slabs of colour 0 in parallel (rayon `join`, divide and conquer over the
//! slabs), then colour 1, then the seam. A grid value receives
//! its additions from at most one slab per colour, in the order of that slab's points, so the
//! order of the additions into every value is fixed by the decomposition: colour by colour,
//! slab by slab, points in their original order. The decomposition depends on the kernel
//! width, the grid and the point count only, never on the thread count, hence the result is
//! bit-identical for any number of threads (it differs from the plain serial order at
//! round-off level).
//!
//! ## When it runs
//!
//! The plain serial loop runs when there are fewer than [`MIN_POINTS`] points, when axis 0
//! has room for fewer than [`MIN_SLABS`] slabs (`m = 2 floor(n / 4B)`, so fewer than `16 B`
//! cells: 64 for IB3 and IB4, 80 for IB6), or with more than `u32::MAX` points: decided from
//! the point count, the kernel width and the grid alone.
//!
//! ## Memory
//!
//! The buckets (a start, an end and a slab number per run of consecutive points in one slab,
//! one offset per slab, one slab number per cell of axis 0) live in a thread-local buffer that
//! is reused from call to call: after the first call of a given size spreading does not
//! allocate. A call made while the buffer is in use on the same
//! thread (a rayon worker that picks up another spread while it waits) takes a fresh one.

use crate::clearance::Geometry;
use crate::kernel::floor_split;
use crate::stencil::{AxisStencil, scatter};
use ib_grid::{Boundary, Grid};
use std::cell::Cell;
use std::ops::Range;

/// Fewer points than this are spread by the plain serial loop (a parallel spread costs a pass
/// over the points to bucket them and a few task wake-ups).
pub(crate) const MIN_POINTS: usize = 2048;

/// Fewer slabs than this (that is, fewer than two per colour) and the plain serial loop runs.
pub(crate) const MIN_SLABS: usize = 4;

/// Beyond this distance from the origin, in cells, a point's key is not computed (its stencil
/// is not tied to it); it joins the seam. Below `2^51`, where `floor_split` is exact.
pub(crate) const FAR: f64 = 1_125_899_906_842_624.0; // 2^50

/// The slabs of axis 0 for a kernel of a given width on a grid.
#[derive(Clone, Copy, Debug)]
struct Slabs {
    /// Cells along axis 0.
    cells: usize,
    /// Number of slabs `m`, even and at least [`MIN_SLABS`].
    count: usize,
    /// `B`: how far a slab's stencils reach outside its keys, on either side.
    reach: usize,
    /// Whether axis 0 is periodic.
    periodic: bool,
}

impl Slabs {
    /// The decomposition for a `width`-point kernel on `grid`, or `None` when axis 0 has room
    /// for fewer than [`MIN_SLABS`] slabs.
    fn new<const D: usize>(grid: &Grid<D>, width: usize) -> Option<Self> {
        let cells = grid.n()[0];
        let reach = width.div_ceil(2) + 2;
        let count = 2 * (cells / (4 * reach));
        (count >= MIN_SLABS).then_some(Self {
            cells,
            count,
            reach,
            periodic: matches!(grid.boundary(0), Boundary::Periodic),
        })
    }

    /// The bucket of the seam (after the `count` slabs).
    fn seam(&self) -> usize {
        self.count
    }

    /// The first key of slab `s` (`s = count` gives `cells`).
    fn begin(&self, s: usize) -> usize {
        (s as u128 * self.cells as u128 / self.count as u128) as usize
    }

    /// The bucket of every key `0..cells`: its slab, or the seam (the keys within `reach` of
    /// a periodic end), written into `table`.
    fn key_table(&self, table: &mut Vec<u32>) {
        table.clear();
        table.resize(self.cells, self.seam() as u32);
        for s in 0..self.count {
            let keys = self.keys(s);
            table[keys.start as usize..keys.end as usize].fill(s as u32);
        }
    }

    /// The grid coordinates `g` along axis 0, not wrapped, of the points of bucket `b`
    /// (all of them for a slab, but on a periodic axis only those in the first period; none
    /// for the seam).
    fn keys(&self, b: usize) -> Range<f64> {
        if b == self.seam() {
            return 0.0..0.0;
        }
        let (lo, hi) = if self.periodic {
            (self.reach, self.cells - self.reach)
        } else {
            (0, self.cells)
        };
        self.begin(b).max(lo) as f64..self.begin(b + 1).min(hi) as f64
    }

    /// The key of a point with grid coordinate `g` along axis 0, `None` for the seam (a
    /// non-finite or enormous `g`, or on a bounded axis a key outside `0..cells`, which the
    /// clearance rule excludes).
    #[inline(always)]
    fn key(&self, g: f64) -> Option<usize> {
        if g.is_nan() || g.abs() >= FAR {
            return None;
        }
        let (k, _) = floor_split(g);
        let n = self.cells as i64;
        if (0..n).contains(&k) {
            Some(k as usize)
        } else if self.periodic {
            Some(k.rem_euclid(n) as usize)
        } else {
            None
        }
    }

    /// The planes that the points of slab `s` write, in an array of `planes` planes along
    /// axis 0 (`cells` or, for the faces normal to a bounded axis 0, `cells + 1`).
    fn window(&self, s: usize, planes: usize) -> Range<usize> {
        let lo = self.begin(s).saturating_sub(self.reach);
        let hi = (self.begin(s + 1) + self.reach).min(planes);
        lo..hi
    }
}

/// A run of consecutive points of one bucket: the points `start..end`.
#[derive(Clone, Copy, Debug, Default)]
struct Run {
    start: u32,
    end: u32,
    bucket: u32,
}

/// The reusable bucket arrays of [`with_plan`].
#[derive(Default)]
struct Buffers {
    /// The bucket of each key along axis 0 ([`Slabs::key_table`]).
    table: Vec<u32>,
    /// The maximal runs of consecutive points in one bucket, in point order.
    runs: Vec<Run>,
    /// The runs sorted by bucket, each bucket's runs in point order.
    order: Vec<Range<usize>>,
    /// `order[starts[b]..starts[b + 1]]` are the runs of bucket `b`.
    starts: Vec<usize>,
}

thread_local! {
    /// The buckets of the last spread on this thread, kept for their capacity.
    static BUFFERS: Cell<Buffers> = Cell::default();
}

/// The points of a spread bucketed by slab: what [`Plan::spread`] runs.
pub(crate) struct Plan<'a> {
    slabs: Slabs,
    order: &'a [Range<usize>],
    starts: &'a [usize],
}

/// Runs `f` with the slab plan of spreading the points `x` with a `width`-point kernel on
/// `grid` (`geo` its geometry), or with `None` when the plain serial loop should run (see the
/// module documentation; decided from the point count and the grid only).
pub(crate) fn with_plan<const D: usize, R>(
    grid: &Grid<D>,
    geo: &Geometry<D>,
    width: usize,
    x: &[[f64; D]],
    f: impl FnOnce(Option<&Plan<'_>>) -> R,
) -> R {
    let slabs = match Slabs::new(grid, width) {
        Some(slabs) if x.len() >= MIN_POINTS && u32::try_from(x.len()).is_ok() => slabs,
        _ => return f(None),
    };
    let mut buf = BUFFERS.take();
    let Buffers {
        table,
        runs,
        order,
        starts,
    } = &mut buf;
    slabs.key_table(table);
    let seam = slabs.seam() as u32;
    // The runs: points stored in spatial order make few and long ones. While the points stay
    // in the slab of the current run (`keys`, as grid coordinates: `floor(g)` lies in
    // `a..b` exactly when `a <= g < b`) they cost two comparisons.
    runs.clear();
    let mut run = Run::default();
    let mut keys = 0.0..0.0;
    for (k, xk) in x.iter().enumerate() {
        let g = geo.coordinate(xk, 0);
        if keys.contains(&g) {
            continue;
        }
        let b = slabs.key(g).map_or(seam, |key| table[key]);
        keys = slabs.keys(b as usize);
        if b != run.bucket {
            run.end = k as u32;
            if run.end > run.start {
                runs.push(run);
            }
            run = Run {
                start: k as u32,
                end: 0,
                bucket: b,
            };
        }
    }
    run.end = x.len() as u32;
    runs.push(run);
    // A stable counting sort of the runs by bucket: counts to first positions, each
    // `starts[b]` then the cursor of bucket `b` (ending at the first position of `b + 1`),
    // shifted back at the end.
    starts.clear();
    starts.resize(slabs.count + 2, 0);
    for r in runs.iter() {
        starts[r.bucket as usize + 1] += 1;
    }
    for b in 1..starts.len() {
        starts[b] += starts[b - 1];
    }
    order.clear();
    order.resize(runs.len(), 0..0);
    for r in runs.iter() {
        let at = &mut starts[r.bucket as usize];
        order[*at] = r.start as usize..r.end as usize;
        *at += 1;
    }
    starts.rotate_right(1);
    starts[0] = 0;
    let out = f(Some(&Plan {
        slabs,
        order,
        starts,
    }));
    BUFFERS.set(buf);
    out
}

/// Where a point loop's arrays start along axis 0: the whole field, or a slab's window.
pub(crate) trait Placement: Copy {
    /// The axis-0 stencil `a` of a point relative to array `c`.
    fn axis0<const W: usize>(self, a: &AxisStencil<W>, c: usize) -> AxisStencil<W>;

    /// The shape of array `c`, whose field has the shape `shape`.
    fn shape<const D: usize>(self, shape: &[usize; D], c: usize) -> [usize; D];

    /// [`scatter`] of `v` over the stencil `ax` into array `c` (`data`, of a field shaped
    /// `shape`).
    #[inline(always)]
    fn scatter<const W: usize, const D: usize>(
        self,
        data: &mut [f64],
        shape: &[usize; D],
        ax: [&AxisStencil<W>; D],
        v: f64,
        c: usize,
    ) {
        let a0 = self.axis0(ax[0], c);
        let mut ax = ax;
        ax[0] = &a0;
        scatter(data, &self.shape(shape, c), ax, v);
    }
}

/// The arrays are the whole fields: the plain serial loop, and the seam.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Whole;

impl Placement for Whole {
    #[inline(always)]
    fn axis0<const W: usize>(self, a: &AxisStencil<W>, _c: usize) -> AxisStencil<W> {
        *a
    }

    #[inline(always)]
    fn shape<const D: usize>(self, shape: &[usize; D], _c: usize) -> [usize; D] {
        *shape
    }
}

/// The arrays are the planes `lo..lo + planes[c]` of the fields (a slab's window).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window<const C: usize> {
    lo: usize,
    planes: [usize; C],
}

impl<const C: usize> Placement for Window<C> {
    #[inline(always)]
    fn axis0<const W: usize>(self, a: &AxisStencil<W>, c: usize) -> AxisStencil<W> {
        a.in_window(self.lo, self.planes[c])
    }

    #[inline(always)]
    fn shape<const D: usize>(self, shape: &[usize; D], c: usize) -> [usize; D] {
        let mut s = *shape;
        s[0] = self.planes[c];
        s
    }
}

/// A spreading point loop over `C` output arrays (the `D` components of a face vector, or one
/// scalar field), as [`Plan::spread`] runs it on every slab.
pub(crate) trait SlabLoop<const C: usize>: Sync {
    /// Spreads the points of the ranges `points` (ranges of point indices, in this order)
    /// into `data` placed as `place`.
    fn run<I: Iterator<Item = Range<usize>>, P: Placement>(
        &self,
        points: I,
        data: [&mut [f64]; C],
        place: P,
    );
}

impl Plan<'_> {
    /// The points of bucket `b` as runs of consecutive points, in their original order.
    fn points(&self, b: usize) -> impl Iterator<Item = Range<usize>> + '_ {
        self.order[self.starts[b]..self.starts[b + 1]]
            .iter()
            .cloned()
    }

    /// Spreads every point with `lp` into the `C` arrays `data` (C order, `planes[c]` planes
    /// along axis 0): the slabs of colour 0 in parallel, then those of colour 1, then the seam.
    pub fn spread<const C: usize, L: SlabLoop<C>>(
        &self,
        mut data: [&mut [f64]; C],
        planes: [usize; C],
        lp: &L,
    ) {
        let strides: [usize; C] = std::array::from_fn(|c| data[c].len() / planes[c].max(1));
        for colour in 0..2 {
            let data = data.each_mut().map(|d| &mut **d);
            let colour = Colour {
                plan: self,
                colour,
                planes,
                strides,
            };
            colour.run(data, 0, 0..self.slabs.count / 2, lp);
        }
        lp.run(self.points(self.slabs.seam()), data, Whole);
    }
}

/// The slabs of one colour of a [`Plan`].
struct Colour<'p, 'a, const C: usize> {
    plan: &'p Plan<'a>,
    colour: usize,
    planes: [usize; C],
    strides: [usize; C],
}

impl<const C: usize> Colour<'_, '_, C> {
    /// Slab `j` of this colour.
    fn slab(&self, j: usize) -> usize {
        self.colour + 2 * j
    }

    /// Spreads the slabs `js` of this colour into `data`, the planes from `base` on of every
    /// array, splitting the slabs (and the arrays between their windows) in two halves run in
    /// parallel.
    fn run<L: SlabLoop<C>>(&self, data: [&mut [f64]; C], base: usize, js: Range<usize>, lp: &L) {
        let slabs = &self.plan.slabs;
        if js.len() == 1 {
            let s = self.slab(js.start);
            if self.plan.starts[s] == self.plan.starts[s + 1] {
                return;
            }
            let windows: [Range<usize>; C] =
                std::array::from_fn(|c| slabs.window(s, self.planes[c]));
            let lo = windows[0].start;
            let mut c = 0;
            let data = data.map(|d| {
                let w = &windows[c];
                let part =
                    &mut d[(w.start - base) * self.strides[c]..(w.end - base) * self.strides[c]];
                c += 1;
                part
            });
            let place = Window {
                lo,
                planes: windows.map(|w| w.len()),
            };
            lp.run(self.plan.points(s), data, place);
            return;
        }
        let mid = js.start + js.len() / 2;
        // The first plane of the right half's first window: past every window on the left.
        let split = slabs.window(self.slab(mid), self.planes[0]).start;
        let mut right: [&mut [f64]; C] = std::array::from_fn(|_| Default::default());
        let mut c = 0;
        let left = data.map(|d| {
            let (l, r) = d.split_at_mut((split - base) * self.strides[c]);
            right[c] = r;
            c += 1;
            l
        });
        rayon::join(
            || self.run(left, base, js.start..mid, lp),
            || self.run(right, split, mid..js.end, lp),
        );
    }
}
