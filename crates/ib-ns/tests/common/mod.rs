//! Shared helpers of the ib-ns tests: a seeded generator, random fields, periodic boxes.
#![allow(dead_code)]

use ib_grid::{CellField, FaceVector, Grid};
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

/// The tests' seeded generator: portable, so a fixed seed gives the same data everywhere.
pub type Rng = rand::rngs::Xoshiro256PlusPlus;

/// The generator with the fixed `seed`.
pub fn seeded(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// Fills `x` with values uniform in `[-1, 1)`.
pub fn fill(rng: &mut Rng, x: &mut [f64]) {
    x.iter_mut().for_each(|v| *v = rng.random_range(-1.0..1.0));
}

pub fn random_vector<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> FaceVector<D> {
    let mut u = FaceVector::zeros(g);
    u.components_mut()
        .iter_mut()
        .for_each(|c| fill(rng, c.as_mut_slice()));
    u
}

/// A random cell field with its mean removed (a balanced source).
pub fn balanced_source<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> CellField<D> {
    let mut s = CellField::zeros(g);
    fill(rng, s.as_mut_slice());
    let mean = s.sum() / g.cell_count() as f64;
    s.as_mut_slice().iter_mut().for_each(|v| *v -= mean);
    s
}

/// The periodic box `[0, 2 pi]^D` with `n` cells per axis.
pub fn box_grid<const D: usize>(n: usize) -> Grid<D> {
    Grid::periodic([n; D], 2.0 * PI / n as f64, [0.0; D]).unwrap()
}

/// Observed orders between consecutive errors on grids refined by 2.
pub fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}
