//! Spreading and interpolation are bit-identical in rayon pools of 1, 2 and 3 threads, and
//! agree with the plain serial loop: to round-off for the spreads (the slab decomposition
//! fixes a different order of the additions), bit for bit for the interpolations (each point
//! is one sum whoever computes it). Every kernel, 2D and 3D, periodic axes and walls (axis 0,
//! the slab axis, among them), random points, many of them within a stencil of the periodic
//! seam or at the clearance limit of a wall, enough of them for the parallel paths.
#![allow(missing_docs)]

mod common;

use common::{Rng, assert_agrees, fill, run_all};
use ib_delta::{KernelKind, check_clearance, on_baseline};
use ib_grid::{Boundary, Grid, Side};
use rand::{RngExt, SeedableRng};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Points per test: above the size from which spreading runs slab by slab (2048) and
/// interpolation in chunks (1024).
const POINTS: usize = 3000;

/// Points per call of the serial reference: below both thresholds, so each call runs the
/// plain serial loop, and consecutive calls add in the order of one serial loop over all.
const SERIAL_BATCH: usize = 500;

/// Spreads whose result differs from the serial order in some bit (counted over the whole
/// test: proves that the slab decomposition ran at all).
static REORDERED: AtomicUsize = AtomicUsize::new(0);

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|a| a.to_bits()).collect()
}

fn in_pool<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    ib_grid::par::in_pool(threads, f).expect("a rayon pool")
}

/// Random points. Along a periodic axis: a third anywhere in three periods, a third within a
/// few cells of the periodic end (the seam and the first and last slabs), a third on or next
/// to integer and half-integer grid coordinates there. Along a wall-bounded axis: inside the
/// clearance limits, a third within a cell of them, some exactly on them.
fn random_points<const D: usize>(kind: KernelKind, grid: &Grid<D>, rng: &mut Rng) -> Vec<[f64; D]> {
    let half = kind.clearance();
    (0..POINTS)
        .map(|k| {
            std::array::from_fn(|e| {
                let n = grid.n()[e] as f64;
                let g = if grid.boundary(e) == Boundary::Periodic {
                    match k % 3 {
                        0 => rng.random_range(-n..2.0 * n),
                        1 => {
                            let end = if rng.random_bool(0.5) { 0.0 } else { n };
                            end + rng.random_range(-8.0..8.0)
                        }
                        _ => {
                            let i = rng.random_range(-16i32..=16) as f64 * 0.5;
                            let ulp = [0.0, 1e-15, -1e-15][rng.random_range(0..3usize)];
                            (if i < 0.0 { n + i } else { i }) + ulp
                        }
                    }
                } else {
                    match k % 3 {
                        0 => rng.random_range(half..=n - half),
                        1 if rng.random_bool(0.1) => {
                            if rng.random_bool(0.5) {
                                half
                            } else {
                                n - half
                            }
                        }
                        1 => half + rng.random_range(0.0..1.0),
                        _ => n - half - rng.random_range(0.0..1.0),
                    }
                };
                grid.origin()[e] + g * grid.h()
            })
        })
        .collect()
}

/// All the comparisons for every kernel on `grid`.
fn check<const D: usize>(grid: &Grid<D>, seed: u64) {
    for kind in KernelKind::ALL {
        let mut rng = Rng::seed_from_u64(seed);
        let x = random_points(kind, grid, &mut rng);
        check_clearance(kind, grid, &x).unwrap();
        let mut v = vec![[0.0; D]; x.len()];
        fill(&mut rng, v.as_flattened_mut());

        let serial = run_all(kind, grid, &x, &v, Some(SERIAL_BATCH));
        let one = in_pool(1, || run_all(kind, grid, &x, &v, None));
        for threads in [2, 3] {
            let many = in_pool(threads, || run_all(kind, grid, &x, &v, None));
            for (i, (a, b)) in one.iter().zip(&many).enumerate() {
                assert!(
                    bits(a) == bits(b),
                    "{kind} D={D} {:?}: output {i} differs between 1 and {threads} threads",
                    grid.n()
                );
            }
        }
        // The baseline instruction set reaches the tasks too (and gives the same bits).
        let baseline = in_pool(2, || on_baseline(|| run_all(kind, grid, &x, &v, None)));
        for (i, (a, b)) in one.iter().zip(&baseline).enumerate() {
            assert!(
                bits(a) == bits(b),
                "{kind} D={D}: output {i} differs between dispatch and baseline in a pool"
            );
        }

        let reordered = assert_agrees(kind, D, &one, &serial);
        REORDERED.fetch_add(reordered, Ordering::Relaxed);
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let walls = Boundary::walls(Side::NoSlip);
    let grid = Grid::<2>::periodic([96, 20], 1.0 / 32.0, [0.25, -0.5]).unwrap();
    check(&grid, 31);
    // Walls along the slab axis: the faces normal to it have one plane more.
    // (Spacings and origins exact in binary, so that points exactly at the clearance limit
    // are exactly there in grid units too.)
    let h = 1.0 / 16.0;
    let grid = Grid::<2>::new([90, 16], h, [0.0, 0.125], [walls, Boundary::Periodic]).unwrap();
    check(&grid, 32);
    let grid = Grid::<2>::new([85, 18], h, [0.5, 0.0], [Boundary::Periodic, walls]).unwrap();
    check(&grid, 33);
    let grid = Grid::<3>::periodic([84, 10, 9], 0.1, [-0.3, 0.0, 0.7]).unwrap();
    check(&grid, 34);
    let grid = Grid::<3>::new(
        [81, 9, 10],
        h,
        [-0.25, 0.0, 0.375],
        [walls, Boundary::Periodic, walls],
    )
    .unwrap();
    check(&grid, 35);
    let reordered = REORDERED.load(Ordering::Relaxed);
    eprintln!("{reordered} spreads differ from the serial order at round-off");
    assert!(
        reordered > 0,
        "every spread matched the serial loop bit for bit: the slab decomposition never ran"
    );
}
