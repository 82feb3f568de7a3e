//! Shared helpers of the ib-ns tests: a seeded generator, random fields, periodic boxes.
#![allow(dead_code)]

use ib_grid::{CellField, FaceVector, Grid};
use std::f64::consts::PI;

/// SplitMix64: small, seeded, good enough for test data.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [-1, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    pub fn fill(&mut self, x: &mut [f64]) {
        x.iter_mut().for_each(|v| *v = self.uniform());
    }
}

pub fn random_vector<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> FaceVector<D> {
    let mut u = FaceVector::zeros(g);
    for c in u.components_mut() {
        rng.fill(c.as_mut_slice());
    }
    u
}

/// A random cell field with its mean removed (a balanced source).
pub fn balanced_source<const D: usize>(g: &Grid<D>, rng: &mut Rng) -> CellField<D> {
    let mut s = CellField::zeros(g);
    rng.fill(s.as_mut_slice());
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
