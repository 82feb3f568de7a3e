//! The vectorized paths are bit-identical to the plain ones: `Kernel::weights_lanes` to
//! `Kernel::weights` lane by lane, for every kernel, at random coordinates, integers,
//! half-integers and their neighbouring floats; and every spread and interpolation under the
//! runtime SIMD dispatch to the same call on the baseline instruction set
//! (`ib_delta::on_baseline`), for every kernel, 2D and 3D, periodic and bounded axes.
#![allow(missing_docs)]

mod common;

use common::{Rng, fill, random_cell, random_face, random_face_vector};
use ib_delta::{
    BSpline3, BSpline4, BSpline5, BSpline6, Bao6, Cosine4, Kernel, KernelKind, Peskin4, Roma3,
    check_clearance, interpolate_cell, interpolate_face, interpolate_vector, on_baseline,
    spread_cell, spread_face, spread_vector,
};
use ib_grid::{Boundary, CellField, FaceField, FaceVector, Grid, Side};
use rand::{RngExt, SeedableRng};

fn coordinates() -> Vec<f64> {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(7);
    let mut xs: Vec<f64> = (0..3000).map(|_| rng.random_range(-300.0..300.0)).collect();
    for i in -40..=40 {
        let y = 0.5 * i as f64;
        let ulp = f64::EPSILON * y.abs().max(f64::MIN_POSITIVE);
        xs.extend([y, y + ulp, y - ulp]);
    }
    xs.extend([0.0, -0.0, 1e-300, -1e-300, 1e12 + 0.25, -1e12 - 0.75]);
    xs
}

fn check_lanes<K: Kernel<W>, const W: usize, const L: usize>(xs: &[f64]) {
    for chunk in xs.chunks_exact(L) {
        let x: [f64; L] = std::array::from_fn(|l| chunk[l]);
        let (i0, w) = K::weights_lanes(x);
        for l in 0..L {
            let (i, wl) = K::weights(chunk[l]);
            assert_eq!(i0[l], i, "{} start at {} (L = {L})", K::NAME, chunk[l]);
            assert_eq!(
                std::array::from_fn::<_, W, _>(|j| w[j][l].to_bits()),
                wl.map(f64::to_bits),
                "{} at {} (L = {L})",
                K::NAME,
                chunk[l]
            );
        }
    }
}

fn check<K: Kernel<W>, const W: usize>() {
    let xs = coordinates();
    // 4 and 6: the lanes of one point's stencils in 2D and 3D; 8: a block of points.
    check_lanes::<K, W, 4>(&xs);
    check_lanes::<K, W, 6>(&xs);
    check_lanes::<K, W, 8>(&xs);
}

#[test]
fn lanes_are_bit_identical_to_single_weights() {
    check::<Roma3, 3>();
    check::<Peskin4, 4>();
    check::<Bao6, 6>();
    check::<Cosine4, 4>();
    check::<BSpline3, 3>();
    check::<BSpline4, 4>();
    check::<BSpline5, 5>();
    check::<BSpline6, 6>();
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|a| a.to_bits()).collect()
}

/// Every spread and interpolation of `kind` at `x`, all outputs flattened in one list.
fn run_all<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
    seed: u64,
) -> Vec<Vec<f64>> {
    let mut f = FaceVector::zeros(grid);
    spread_vector(kind, grid, x, v, &mut f);
    let u = random_face_vector(grid, seed);
    let mut ju = vec![[0.0; D]; x.len()];
    interpolate_vector(kind, grid, &u, x, &mut ju);
    let vs: Vec<f64> = v.iter().map(|a| a[0]).collect();
    let mut c = CellField::zeros(grid);
    spread_cell(kind, grid, x, &vs, &mut c);
    let mut jc = vec![0.0; x.len()];
    interpolate_cell(kind, grid, &random_cell(grid, seed + 1), x, &mut jc);
    let mut out = vec![
        f.components()
            .iter()
            .flat_map(|c| c.as_slice().to_vec())
            .collect(),
    ];
    out.extend([ju.as_flattened().to_vec(), c.as_slice().to_vec(), jc]);
    for axis in 0..D {
        let mut ff = FaceField::zeros(grid, axis);
        spread_face(kind, grid, x, &vs, &mut ff);
        let mut jf = vec![0.0; x.len()];
        interpolate_face(kind, grid, &random_face(grid, axis, seed + 2), x, &mut jf);
        out.extend([ff.as_slice().to_vec(), jf]);
    }
    out
}

/// Random points: anywhere (and beyond) along periodic axes, inside the clearance limits of
/// bounded ones.
fn random_points<const D: usize>(kind: KernelKind, grid: &Grid<D>, rng: &mut Rng) -> Vec<[f64; D]> {
    let half = kind.clearance();
    (0..200)
        .map(|_| {
            std::array::from_fn(|e| {
                let n = grid.n()[e] as f64;
                let g = if grid.boundary(e) == Boundary::Periodic {
                    rng.random_range(-n..2.0 * n)
                } else {
                    rng.random_range(half + 1e-9..n - half - 1e-9)
                };
                grid.origin()[e] + g * grid.h()
            })
        })
        .collect()
}

fn check_dispatch<const D: usize>(grid: &Grid<D>, seed: u64) {
    for kind in KernelKind::ALL {
        let mut rng = Rng::seed_from_u64(seed);
        let x = random_points(kind, grid, &mut rng);
        check_clearance(kind, grid, &x).unwrap();
        let mut v = vec![[0.0; D]; x.len()];
        fill(&mut rng, v.as_flattened_mut());
        let fast = run_all(kind, grid, &x, &v, seed);
        let plain = on_baseline(|| run_all(kind, grid, &x, &v, seed));
        for (i, (a, b)) in fast.iter().zip(&plain).enumerate() {
            assert_eq!(
                bits(a),
                bits(b),
                "{kind} D={D}: output {i} differs between {} and baseline",
                ib_delta::instruction_set()
            );
        }
    }
}

#[test]
fn simd_dispatch_is_bit_identical_to_the_baseline() {
    eprintln!("dispatch picks {}", ib_delta::instruction_set());
    assert_eq!(on_baseline(ib_delta::instruction_set), "baseline");
    let walls = Boundary::walls(Side::NoSlip);
    let grid = Grid::<2>::periodic([32, 24], 1.0 / 32.0, [0.25, -0.5]).unwrap();
    check_dispatch(&grid, 21);
    let grid = Grid::<2>::new([24, 20], 0.05, [0.0, 0.1], [Boundary::Periodic, walls]).unwrap();
    check_dispatch(&grid, 22);
    let grid = Grid::<3>::periodic([12, 10, 14], 0.1, [-0.3, 0.0, 0.7]).unwrap();
    check_dispatch(&grid, 23);
    let grid = Grid::<3>::new(
        [12, 13, 12],
        0.1,
        [0.1; 3],
        [walls, Boundary::Periodic, walls],
    )
    .unwrap();
    check_dispatch(&grid, 24);
}

/// The interpolations compute their points' stencils in blocks of eight (the last one
/// padded): every value is the same bits as the point interpolated alone, for every count
/// up to three blocks and for every kernel.
#[test]
fn blocks_of_points_do_not_change_interpolated_values() {
    let grid = Grid::<2>::periodic([32, 24], 1.0 / 32.0, [0.25, -0.5]).unwrap();
    let grid3 = Grid::<3>::periodic([12, 10, 14], 0.1, [-0.3, 0.0, 0.7]).unwrap();
    for kind in KernelKind::ALL {
        let mut rng = Rng::seed_from_u64(31);
        let x = random_points(kind, &grid, &mut rng);
        let x3 = random_points(kind, &grid3, &mut rng);
        let u = random_face_vector(&grid, 5);
        let c = random_cell(&grid3, 6);
        for n in 1..=24 {
            let mut all = vec![[0.0; 2]; n];
            interpolate_vector(kind, &grid, &u, &x[..n], &mut all);
            let mut all3 = vec![0.0; n];
            interpolate_cell(kind, &grid3, &c, &x3[..n], &mut all3);
            for k in 0..n {
                let mut one = [[0.0; 2]];
                interpolate_vector(kind, &grid, &u, &x[k..=k], &mut one);
                assert_eq!(
                    all[k].map(f64::to_bits),
                    one[0].map(f64::to_bits),
                    "{kind}: point {k} of {n}"
                );
                let mut one3 = [0.0];
                interpolate_cell(kind, &grid3, &c, &x3[k..=k], &mut one3);
                assert_eq!(
                    all3[k].to_bits(),
                    one3[0].to_bits(),
                    "{kind} 3D: point {k} of {n}"
                );
            }
        }
    }
}
