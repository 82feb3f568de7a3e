//! Shared helpers of the spreading and interpolation tests: grids, point strategies, random
//! fields and a brute-force control implementation of delta_h.
#![allow(dead_code)]

use ib_delta::{
    KernelKind, interpolate_cell, interpolate_face, interpolate_vector, spread_cell, spread_face,
    spread_vector,
};
use ib_grid::{CellField, FaceField, FaceVector, Grid, Location, multi_index};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rand::{RngExt, SeedableRng};

/// The test grids: uneven cell counts, an offset origin, every kernel fits.
pub fn grid<const D: usize>() -> Grid<D> {
    match D {
        2 => Grid::periodic(
            std::array::from_fn(|d| [10, 12][d]),
            0.1,
            std::array::from_fn(|d| [-0.3, 0.2][d]),
        )
        .unwrap(),
        _ => Grid::periodic(
            std::array::from_fn(|d| [7, 8, 9][d]),
            0.125,
            std::array::from_fn(|d| [0.1, -0.2, 0.05][d]),
        )
        .unwrap(),
    }
}

/// A position along one axis as a fraction of the domain length: mostly uniform over
/// `[-1/2, 3/2]` (so through the periodic boundary), often exactly on or next to it.
pub fn fraction() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -0.5..1.5f64,
        1 => prop::sample::select(vec![0.0, 1.0, 1.0 - 1e-15, -1e-15, 1e-15, 0.5, 1.0 + 1e-15]),
    ]
}

/// Up to `max` points (as domain fractions) with values in [-1, 1] per component.
pub fn points_and_values<const D: usize>(
    max: usize,
) -> impl Strategy<Value = Vec<([f64; D], [f64; D])>> {
    prop::collection::vec(
        (
            prop::array::uniform::<_, D>(fraction()),
            prop::array::uniform::<_, D>(-1.0..1.0f64),
        ),
        1..=max,
    )
}

/// Maps domain fractions to positions on `grid`.
pub fn positions<const D: usize>(grid: &Grid<D>, t: &[([f64; D], [f64; D])]) -> Vec<[f64; D]> {
    let (o, l) = (grid.origin(), grid.lengths());
    t.iter()
        .map(|(f, _)| std::array::from_fn(|e| o[e] + l[e] * f[e]))
        .collect()
}

/// The values of a strategy's points.
pub fn values<const D: usize>(t: &[([f64; D], [f64; D])]) -> Vec<[f64; D]> {
    t.iter().map(|(_, v)| *v).collect()
}

/// Proptest configuration with the committed regression file of the spreading tests.
pub fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/spread.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// The tests' seeded generator: portable, so a fixed seed gives the same data everywhere.
pub type Rng = rand::rngs::Xoshiro256PlusPlus;

/// Fills `x` with values uniform in `[-1, 1)`.
pub fn fill(rng: &mut Rng, x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = rng.random_range(-1.0..1.0));
}

pub fn random_face_vector<const D: usize>(grid: &Grid<D>, seed: u64) -> FaceVector<D> {
    let mut rng = Rng::seed_from_u64(seed);
    let mut u = FaceVector::zeros(grid);
    u.components_mut()
        .iter_mut()
        .for_each(|c| fill(&mut rng, c.as_mut_slice()));
    u
}

pub fn random_cell<const D: usize>(grid: &Grid<D>, seed: u64) -> CellField<D> {
    let mut c = CellField::zeros(grid);
    fill(&mut Rng::seed_from_u64(seed), c.as_mut_slice());
    c
}

pub fn random_face<const D: usize>(grid: &Grid<D>, axis: usize, seed: u64) -> FaceField<D> {
    let mut c = FaceField::zeros(grid, axis);
    fill(&mut Rng::seed_from_u64(seed), c.as_mut_slice());
    c
}

/// `y` moved by whole periods to the image nearest `x` along axis `e`.
pub fn nearest_image<const D: usize>(grid: &Grid<D>, e: usize, y: f64, x: f64) -> f64 {
    let l = grid.lengths()[e];
    y + l * ((x - y) / l).round()
}

/// Brute-force control: `delta_h(y - X) h^D` at the point `y` of `loc`, from the definition,
/// summed over the periodic images of `X` (enough of them for any kernel on the test grids).
pub fn delta_weight<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    y: [f64; D],
    x: [f64; D],
) -> f64 {
    let (h, l) = (grid.h(), grid.lengths());
    (0..D)
        .map(|e| {
            (-3i32..=3)
                .map(|m| kind.phi((y[e] - x[e] - m as f64 * l[e]) / h))
                .sum::<f64>()
        })
        .product()
}

/// Every index of the array at `loc` with its position.
pub fn points_of<const D: usize>(grid: &Grid<D>, loc: Location) -> Vec<(usize, [f64; D])> {
    let shape = grid.shape(loc);
    let count: usize = shape.iter().product();
    (0..count)
        .map(|k| (k, grid.position(loc, multi_index(shape, k))))
        .collect()
}

/// `sum_k |values_k|_1`, the scale of round-off in sums of spread values.
pub fn l1<const D: usize>(v: &[[f64; D]]) -> f64 {
    v.iter().flatten().map(|a| a.abs()).sum()
}

/// Every spread and interpolation of `kind` at `x`, in `batch`es of points (`None`: all at
/// once), all outputs as flat lists: spreads first (`SPREADS` of them), then interpolations.
pub fn run_all<const D: usize>(
    kind: KernelKind,
    grid: &Grid<D>,
    x: &[[f64; D]],
    v: &[[f64; D]],
    batch: Option<usize>,
) -> Vec<Vec<f64>> {
    let batch = batch.unwrap_or(x.len());
    let vs: Vec<f64> = v.iter().map(|a| a[0]).collect();
    let xb = || x.chunks(batch);
    let mut spreads = Vec::new();
    let mut interps = Vec::new();

    let mut f = FaceVector::zeros(grid);
    for (xb, vb) in xb().zip(v.chunks(batch)) {
        spread_vector(kind, grid, xb, vb, &mut f);
    }
    spreads.push(
        f.components()
            .iter()
            .flat_map(|c| c.as_slice().to_vec())
            .collect(),
    );
    let mut c = CellField::zeros(grid);
    for (xb, vb) in xb().zip(vs.chunks(batch)) {
        spread_cell(kind, grid, xb, vb, &mut c);
    }
    spreads.push(c.as_slice().to_vec());
    for axis in 0..D {
        let mut ff = FaceField::zeros(grid, axis);
        for (xb, vb) in xb().zip(vs.chunks(batch)) {
            spread_face(kind, grid, xb, vb, &mut ff);
        }
        spreads.push(ff.as_slice().to_vec());
    }

    let u = random_face_vector(grid, 5);
    let mut ju = vec![[0.0; D]; x.len()];
    for (xb, ob) in xb().zip(ju.chunks_mut(batch)) {
        interpolate_vector(kind, grid, &u, xb, ob);
    }
    interps.push(ju.as_flattened().to_vec());
    let cf = random_cell(grid, 6);
    let mut jc = vec![0.0; x.len()];
    for (xb, ob) in xb().zip(jc.chunks_mut(batch)) {
        interpolate_cell(kind, grid, &cf, xb, ob);
    }
    interps.push(jc);
    for axis in 0..D {
        let uf = random_face(grid, axis, 7 + axis as u64);
        let mut jf = vec![0.0; x.len()];
        for (xb, ob) in xb().zip(jf.chunks_mut(batch)) {
            interpolate_face(kind, grid, &uf, xb, ob);
        }
        interps.push(jf);
    }
    spreads.extend(interps);
    spreads
}

/// Spreads in the output of [`run_all`]: vector, cell, one face field per axis.
pub const fn spreads(d: usize) -> usize {
    2 + d
}

/// Asserts that the outputs `got` of [`run_all`] agree with `serial` (the plain serial loop):
/// the spreads to round-off (`1e-13` of the largest value), the interpolations bit for bit.
/// Returns how many spreads differ in some bit.
pub fn assert_agrees(kind: KernelKind, d: usize, got: &[Vec<f64>], serial: &[Vec<f64>]) -> usize {
    let mut reordered = 0;
    for (i, (a, b)) in got.iter().zip(serial).enumerate() {
        let same_bits = a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits());
        if i < spreads(d) {
            let scale = b.iter().fold(0.0f64, |m, y| m.max(y.abs()));
            assert!(scale > 0.0);
            for (j, (p, q)) in a.iter().zip(b).enumerate() {
                assert!(
                    (p - q).abs() <= 1e-13 * scale,
                    "{kind} D={d}: spread {i}[{j}] = {p}, serial {q}"
                );
            }
            reordered += usize::from(!same_bits);
        } else {
            assert!(
                same_bits,
                "{kind} D={d}: interpolation {i} differs from the serial loop"
            );
        }
    }
    reordered
}
