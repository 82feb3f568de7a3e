//! Bin sorting ([`ib_delta::sorted_calls`] counts the calls that take it): scattered points
//! are visited in tile order (by every spread, and by the interpolations in 3D), points stored in spatial order as stored, and a sorted spread
//! equals the plain serial loop over the points as given to round-off (an interpolation bit
//! for bit), for every kernel, in 2D and 3D, on periodic grids and with walls.
#![allow(missing_docs)]

mod common;

use common::{Rng, assert_agrees, fill, run_all, spreads};
use ib_delta::{KernelKind, check_clearance, interpolate_vector, sorted_calls, spread_vector};
use ib_grid::{Boundary, FaceVector, Grid, Side};
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;
use std::sync::Mutex;

/// Points per call: enough for the sorted path (from 2048 points on).
const POINTS: usize = 4000;

/// Points per call of the unsorted reference: below the size from which calls sort (and
/// spread slab by slab), so consecutive calls add in the order of one serial loop over all
/// points as given.
const BATCH: usize = 500;

/// The tests of this file read the process-wide counter of sorted calls: one at a time.
static COUNTER: Mutex<()> = Mutex::new(());

/// Points uniform inside the clearance limits of `kind` (anywhere in a period and a half
/// along a periodic axis): scattered, neighbours in the list far apart on the grid.
fn scattered<const D: usize>(kind: KernelKind, grid: &Grid<D>, rng: &mut Rng) -> Vec<[f64; D]> {
    let half = kind.clearance();
    (0..POINTS)
        .map(|_| {
            std::array::from_fn(|e| {
                let n = grid.n()[e] as f64;
                let g = if grid.boundary(e) == Boundary::Periodic {
                    rng.random_range(-0.25 * n..1.25 * n)
                } else {
                    rng.random_range(half..=n - half)
                };
                grid.origin()[e] + g * grid.h()
            })
        })
        .collect()
}

/// For every kernel: the sorted calls (all points at once) against the unsorted reference
/// (batches), and the sorted path taken by every one of them.
fn check<const D: usize>(grid: &Grid<D>, seed: u64) {
    for kind in KernelKind::ALL {
        let mut rng = Rng::seed_from_u64(seed);
        let x = scattered(kind, grid, &mut rng);
        check_clearance(kind, grid, &x).unwrap();
        let mut v = vec![[0.0; D]; x.len()];
        fill(&mut rng, v.as_flattened_mut());
        let before = sorted_calls();
        let sorted = run_all(kind, grid, &x, &v, None);
        // Every spread; the interpolations in 3D only.
        let calls = if D == 3 { 2 * spreads(D) } else { spreads(D) };
        assert_eq!(
            sorted_calls() - before,
            calls,
            "{kind} D={D}: not every call on scattered points sorted them"
        );
        let reference = run_all(kind, grid, &x, &v, Some(BATCH));
        assert_eq!(sorted_calls() - before, calls, "the batches sorted");
        assert_agrees(kind, D, &sorted, &reference);
    }
}

#[test]
fn sorted_spread_equals_unsorted_for_every_kernel() {
    let _one = COUNTER.lock().unwrap();
    let walls = Boundary::walls(Side::NoSlip);
    let h = 1.0 / 16.0;
    check(
        &Grid::<2>::periodic([96, 40], 1.0 / 32.0, [0.25, -0.5]).unwrap(),
        41,
    );
    check(
        &Grid::<2>::new([90, 36], h, [0.0, 0.125], [walls, Boundary::Periodic]).unwrap(),
        42,
    );
    check(
        &Grid::<3>::periodic([84, 20, 18], 0.1, [-0.3, 0.0, 0.7]).unwrap(),
        43,
    );
    check(
        &Grid::<3>::new(
            [81, 18, 20],
            h,
            [-0.25, 0.0, 0.375],
            [walls, Boundary::Periodic, walls],
        )
        .unwrap(),
        44,
    );
}

#[test]
fn only_scattered_points_are_sorted() {
    let _one = COUNTER.lock().unwrap();
    let kind = KernelKind::Ib4;
    let grid = Grid::<2>::periodic([128, 128], 1.0 / 128.0, [0.0; 2]).unwrap();
    let circle: Vec<[f64; 2]> = (0..POINTS)
        .map(|k| {
            let (s, c) = (2.0 * PI * k as f64 / POINTS as f64).sin_cos();
            [0.5 + 0.25 * c, 0.5 + 0.25 * s]
        })
        .collect();
    let v = vec![[1.0, -1.0]; POINTS];
    let mut f = FaceVector::zeros(&grid);
    let mut out = vec![[0.0; 2]; POINTS];
    let before = sorted_calls();
    spread_vector(kind, &grid, &circle, &v, &mut f);
    interpolate_vector(kind, &grid, &f, &circle, &mut out);
    assert_eq!(
        sorted_calls(),
        before,
        "a circle in natural order was sorted"
    );
    let shuffled: Vec<[f64; 2]> = (0..POINTS).map(|k| circle[k * 1031 % POINTS]).collect();
    spread_vector(kind, &grid, &shuffled, &v, &mut f);
    interpolate_vector(kind, &grid, &f, &shuffled, &mut out);
    // The same points shuffled (a stride coprime to the count) are sorted for spreading (not
    // for interpolation in 2D).
    assert_eq!(
        sorted_calls(),
        before + 1,
        "shuffled points were not sorted"
    );
    // Too few points: never sorted.
    spread_vector(kind, &grid, &shuffled[..2000], &v[..2000], &mut f);
    assert_eq!(sorted_calls(), before + 1, "2000 points were sorted");
}
