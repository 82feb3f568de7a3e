//! Discrete error norms of grid fields against exact solutions.
//!
//! All norms are volume weighted with the cell volume `h^D`, so they approximate the continuum
//! norms over the domain:
//!
//! ```text
//!   L1 = sum |e| h^D,   L2 = sqrt(sum e^2 h^D),   Linf = max |e|
//! ```
//!
//! For a [`FaceVector`] the sums run over the faces of every component (the discrete analogue
//! of `int |e|^2 dx` with `|e|^2 = sum_d e_d^2`), and `Linf` is the largest component error.
//!
//! On a bounded axis the two boundary faces of the normal component stand for half a control
//! volume: in the face norms ([`face_error`], [`vector_error`]) they weigh `h^D / 2` in L1 and
//! L2 (the trapezoid rule, the weights of [`crate::ops::inner_product`]); `Linf` includes them
//! at full weight. Cell norms are unchanged.

use crate::field::{CellField, FaceField, FaceVector};
use crate::grid::{Grid, Location, multi_index};

/// Volume-weighted L1, L2 and L-infinity norms of an error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorNorms {
    /// `sum |e| h^D`.
    pub l1: f64,
    /// `sqrt(sum e^2 h^D)`.
    pub l2: f64,
    /// `max |e|`.
    pub linf: f64,
}

/// Accumulates norms one value at a time.
#[derive(Clone, Copy, Debug, Default)]
struct Acc {
    l1: f64,
    l2sq: f64,
    linf: f64,
}

impl Acc {
    #[inline]
    fn push(&mut self, e: f64) {
        self.push_weighted(e, 1.0);
    }

    /// Adds `e`, standing for `w` times the volume of one value.
    #[inline]
    fn push_weighted(&mut self, e: f64, w: f64) {
        self.l1 += w * e.abs();
        self.l2sq += w * e * e;
        self.linf = self.linf.max(e.abs());
    }

    fn finish(self, dv: f64) -> ErrorNorms {
        ErrorNorms {
            l1: self.l1 * dv,
            l2: (self.l2sq * dv).sqrt(),
            linf: self.linf,
        }
    }
}

impl ErrorNorms {
    /// Norms of the values `e`, each standing for a volume `dv`.
    pub fn of(e: &[f64], dv: f64) -> Self {
        let mut acc = Acc::default();
        e.iter().for_each(|&x| acc.push(x));
        acc.finish(dv)
    }

    /// Norms of `a - b`, each value standing for a volume `dv`.
    ///
    /// # Panics
    /// If the slices have different lengths.
    #[track_caller]
    pub fn of_difference(a: &[f64], b: &[f64], dv: f64) -> Self {
        assert_eq!(
            a.len(),
            b.len(),
            "of_difference on slices of different lengths"
        );
        let mut acc = Acc::default();
        a.iter().zip(b).for_each(|(x, y)| acc.push(x - y));
        acc.finish(dv)
    }

    /// The norms of the union of two disjoint sets of values: L1 adds, L2 adds in quadrature,
    /// Linf takes the larger.
    pub fn combine(self, other: Self) -> Self {
        Self {
            l1: self.l1 + other.l1,
            l2: self.l2.hypot(other.l2),
            linf: self.linf.max(other.linf),
        }
    }
}

fn sample_error<const D: usize>(
    grid: &Grid<D>,
    loc: Location,
    values: &[f64],
    shift: f64,
    mut exact: impl FnMut([f64; D]) -> f64,
) -> ErrorNorms {
    let shape = grid.shape(loc);
    // The boundary faces of the normal component on a bounded axis weigh 1/2.
    let half_axis = match loc {
        Location::Face(a) if !grid.boundary(a).is_periodic() => Some(a),
        _ => None,
    };
    let mut acc = Acc::default();
    for (k, &v) in values.iter().enumerate() {
        let i = multi_index(shape, k);
        let w = match half_axis {
            Some(a) if i[a] == 0 || i[a] + 1 == shape[a] => 0.5,
            _ => 1.0,
        };
        acc.push_weighted(v - shift - exact(grid.position(loc, i)), w);
    }
    acc.finish(grid.cell_volume())
}

/// Error norms of a cell field against `exact(x)` sampled at the cell centres.
pub fn cell_error<const D: usize>(
    grid: &Grid<D>,
    field: &CellField<D>,
    exact: impl FnMut([f64; D]) -> f64,
) -> ErrorNorms {
    sample_error(grid, Location::Cell, field.as_slice(), 0.0, exact)
}

/// Error norms of a cell field against `exact(x)` after removing from the field the constant
/// that makes its mean equal the mean of the sampled exact values (for a pressure, which is
/// defined up to a constant on a periodic domain).
pub fn cell_error_modulo_constant<const D: usize>(
    grid: &Grid<D>,
    field: &CellField<D>,
    mut exact: impl FnMut([f64; D]) -> f64,
) -> ErrorNorms {
    let shape = grid.shape(Location::Cell);
    let n = field.as_slice().len() as f64;
    let exact_mean = (0..field.as_slice().len())
        .map(|k| exact(grid.position(Location::Cell, multi_index(shape, k))))
        .sum::<f64>()
        / n;
    let shift = field.sum() / n - exact_mean;
    sample_error(grid, Location::Cell, field.as_slice(), shift, exact)
}

/// Error norms of a face field against `exact(x)` sampled at its face centres.
pub fn face_error<const D: usize>(
    grid: &Grid<D>,
    field: &FaceField<D>,
    exact: impl FnMut([f64; D]) -> f64,
) -> ErrorNorms {
    sample_error(grid, field.location(), field.as_slice(), 0.0, exact)
}

/// Error norms of a face vector against `exact(x)`, component `d` sampled at its own faces;
/// the components are [combined](ErrorNorms::combine).
pub fn vector_error<const D: usize>(
    grid: &Grid<D>,
    u: &FaceVector<D>,
    mut exact: impl FnMut([f64; D]) -> [f64; D],
) -> ErrorNorms {
    (0..D)
        .map(|d| face_error(grid, u.component(d), |x| exact(x)[d]))
        .fold(ErrorNorms::default(), ErrorNorms::combine)
}

/// Observed order of convergence `log(e_coarse / e_fine) / log(ratio)` between two errors on
/// grids whose spacings differ by `ratio` (usually 2).
pub fn observed_order(e_coarse: f64, e_fine: f64, ratio: f64) -> f64 {
    (e_coarse / e_fine).ln() / ratio.ln()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norms_of_known_values() {
        let n = ErrorNorms::of(&[3.0, -4.0], 0.5);
        assert_eq!(n.l1, 3.5);
        assert_eq!(n.l2, (12.5f64).sqrt());
        assert_eq!(n.linf, 4.0);
        let c = ErrorNorms::of(&[3.0], 0.5).combine(ErrorNorms::of(&[-4.0], 0.5));
        assert!((c.l2 - n.l2).abs() < 1e-15 && c.l1 == n.l1 && c.linf == n.linf);
        assert!((observed_order(4.0, 1.0, 2.0) - 2.0).abs() < 1e-15);
    }

    #[test]
    fn modulo_constant_ignores_a_shift() {
        let g = Grid::<2>::periodic([4, 6], 0.5, [0.0; 2]).unwrap();
        let p = CellField::from_fn(&g, |x| x[0] * x[1] + 7.0);
        let e = cell_error_modulo_constant(&g, &p, |x| x[0] * x[1]);
        assert!(e.linf < 1e-13, "{e:?}");
        assert!(cell_error(&g, &p, |x| x[0] * x[1]).linf > 6.9);
    }
}
