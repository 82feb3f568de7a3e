//! Discrete fields on the staggered grid: scalars at cell centres, scalars on the faces of one
//! normal direction, and vectors made of one face field per component.
//!
//! Every field owns an `ndarray` array in standard (C) layout whose shape is
//! [`Grid::shape`] of its [`Location`] (on a bounded axis `d` the faces normal to `d` number
//! `n + 1`, boundaries included); `as_slice` gives the contiguous data for hot loops.

use crate::grid::{Grid, Location, linear_index};
use ndarray::{ArrayD, ArrayViewD, ArrayViewMutD, IxDyn};

/// A scalar field at the cell centres (pressure, divergence, sources, density).
#[derive(Clone, Debug, PartialEq)]
pub struct CellField<const D: usize> {
    data: ArrayD<f64>,
    shape: [usize; D],
}

/// A scalar field on the faces normal to one axis (one velocity or force component).
#[derive(Clone, Debug, PartialEq)]
pub struct FaceField<const D: usize> {
    axis: usize,
    data: ArrayD<f64>,
    shape: [usize; D],
}

/// A vector field with component `d` on the faces normal to axis `d` (velocity, force density).
#[derive(Clone, Debug, PartialEq)]
pub struct FaceVector<const D: usize> {
    comps: [FaceField<D>; D],
}

macro_rules! scalar_field_common {
    ($t:ident) => {
        impl<const D: usize> $t<D> {
            /// Array shape.
            pub fn shape(&self) -> [usize; D] {
                self.shape
            }

            /// Contiguous data in C order.
            pub fn as_slice(&self) -> &[f64] {
                self.data
                    .as_slice()
                    .expect("fields are kept in standard layout")
            }

            /// Mutable contiguous data in C order.
            pub fn as_mut_slice(&mut self) -> &mut [f64] {
                self.data
                    .as_slice_mut()
                    .expect("fields are kept in standard layout")
            }

            /// The data as an `ndarray` view.
            pub fn view(&self) -> ArrayViewD<'_, f64> {
                self.data.view()
            }

            /// The data as a mutable `ndarray` view.
            pub fn view_mut(&mut self) -> ArrayViewMutD<'_, f64> {
                self.data.view_mut()
            }

            /// Value at a multi-index.
            #[inline]
            pub fn get(&self, idx: [usize; D]) -> f64 {
                self.as_slice()[linear_index(self.shape, idx)]
            }

            /// Mutable value at a multi-index.
            #[inline]
            pub fn get_mut(&mut self, idx: [usize; D]) -> &mut f64 {
                let k = linear_index(self.shape, idx);
                &mut self.as_mut_slice()[k]
            }

            /// Sets every value to `v` (block-parallel, see [`crate::par`]).
            pub fn fill(&mut self, v: f64) {
                crate::par::blocks_mut(self.as_mut_slice(), |x| x.fill(v));
            }

            /// Copies the values of `other` into `self` without reallocating
            /// (block-parallel, see [`crate::par`]).
            ///
            /// # Panics
            /// If the shapes differ.
            #[track_caller]
            pub fn assign(&mut self, other: &Self) {
                assert_eq!(
                    self.shape, other.shape,
                    "assign between fields of different shapes"
                );
                crate::par::zip_blocks_mut(self.as_mut_slice(), other.as_slice(), |x, y| {
                    x.copy_from_slice(y)
                });
            }

            /// Largest absolute value (0 for an empty field).
            pub fn max_abs(&self) -> f64 {
                self.as_slice().iter().fold(0.0, |m, v| m.max(v.abs()))
            }

            /// Sum of all values.
            pub fn sum(&self) -> f64 {
                self.as_slice().iter().sum()
            }

            /// `self += a * other`.
            ///
            /// # Panics
            /// If the shapes differ.
            #[track_caller]
            pub fn axpy(&mut self, a: f64, other: &Self) {
                assert_eq!(
                    self.shape, other.shape,
                    "axpy on fields of different shapes"
                );
                for (x, y) in self.as_mut_slice().iter_mut().zip(other.as_slice()) {
                    *x += a * y;
                }
            }
        }
    };
}

scalar_field_common!(CellField);
scalar_field_common!(FaceField);

fn zeros<const D: usize>(shape: [usize; D]) -> ArrayD<f64> {
    ArrayD::zeros(IxDyn(&shape))
}

impl<const D: usize> CellField<D> {
    /// A zero field on the cells of `grid`.
    pub fn zeros(grid: &Grid<D>) -> Self {
        let shape = grid.shape(Location::Cell);
        Self {
            data: zeros(shape),
            shape,
        }
    }

    /// A field sampled from `f(x)` at the cell centres.
    pub fn from_fn(grid: &Grid<D>, mut f: impl FnMut([f64; D]) -> f64) -> Self {
        let mut c = Self::zeros(grid);
        let shape = c.shape;
        for (k, v) in c.as_mut_slice().iter_mut().enumerate() {
            *v = f(grid.position(Location::Cell, crate::grid::multi_index(shape, k)));
        }
        c
    }

    /// Where the values live.
    pub fn location(&self) -> Location {
        Location::Cell
    }
}

impl<const D: usize> FaceField<D> {
    /// A zero field on the faces normal to `axis`.
    ///
    /// # Panics
    /// If `axis >= D`.
    #[track_caller]
    pub fn zeros(grid: &Grid<D>, axis: usize) -> Self {
        let shape = grid.face_shape(axis);
        Self {
            axis,
            data: zeros(shape),
            shape,
        }
    }

    /// A field sampled from `f(x)` at the centres of the faces normal to `axis`, boundary faces
    /// of a bounded axis included.
    ///
    /// # Panics
    /// If `axis >= D`.
    #[track_caller]
    pub fn from_fn(grid: &Grid<D>, axis: usize, mut f: impl FnMut([f64; D]) -> f64) -> Self {
        let mut c = Self::zeros(grid, axis);
        let loc = Location::Face(axis);
        let shape = c.shape;
        for (k, v) in c.as_mut_slice().iter_mut().enumerate() {
            *v = f(grid.position(loc, crate::grid::multi_index(shape, k)));
        }
        c
    }

    /// The normal axis of the faces.
    pub fn axis(&self) -> usize {
        self.axis
    }

    /// Where the values live.
    pub fn location(&self) -> Location {
        Location::Face(self.axis)
    }
}

impl<const D: usize> FaceVector<D> {
    /// A zero vector field.
    pub fn zeros(grid: &Grid<D>) -> Self {
        Self {
            comps: std::array::from_fn(|d| FaceField::zeros(grid, d)),
        }
    }

    /// Component `d` sampled from `f(x)[d]` at its faces.
    pub fn from_fn(grid: &Grid<D>, mut f: impl FnMut([f64; D]) -> [f64; D]) -> Self {
        Self {
            comps: std::array::from_fn(|d| FaceField::from_fn(grid, d, |x| f(x)[d])),
        }
    }

    /// All components.
    pub fn components(&self) -> &[FaceField<D>; D] {
        &self.comps
    }

    /// All components, mutably.
    pub fn components_mut(&mut self) -> &mut [FaceField<D>; D] {
        &mut self.comps
    }

    /// Component `d`.
    pub fn component(&self, d: usize) -> &FaceField<D> {
        &self.comps[d]
    }

    /// Component `d`, mutably.
    pub fn component_mut(&mut self, d: usize) -> &mut FaceField<D> {
        &mut self.comps[d]
    }

    /// Sets every value of every component to `v`.
    pub fn fill(&mut self, v: f64) {
        for c in &mut self.comps {
            c.fill(v);
        }
    }

    /// Copies the values of `other` into `self`, component by component, without
    /// reallocating.
    ///
    /// # Panics
    /// If a component's shape differs.
    #[track_caller]
    pub fn assign(&mut self, other: &Self) {
        for (x, y) in self.comps.iter_mut().zip(&other.comps) {
            x.assign(y);
        }
    }

    /// Largest absolute value over all components.
    pub fn max_abs(&self) -> f64 {
        self.comps.iter().fold(0.0, |m, c| m.max(c.max_abs()))
    }

    /// `self += a * other`, component by component.
    pub fn axpy(&mut self, a: f64, other: &Self) {
        for (x, y) in self.comps.iter_mut().zip(&other.comps) {
            x.axpy(a, y);
        }
    }

    /// Plain inner product `sum_faces u . v dv`, every face weighing `dv` (the cell volume
    /// `h^D` on a periodic grid). On a grid with bounded axes the boundary faces of the normal
    /// components stand for half a volume: use [`crate::ops::inner_product`] there.
    pub fn dot(&self, other: &Self, dv: f64) -> f64 {
        self.comps
            .iter()
            .zip(&other.comps)
            .map(|(a, b)| {
                a.as_slice()
                    .iter()
                    .zip(b.as_slice())
                    .map(|(x, y)| x * y)
                    .sum::<f64>()
            })
            .sum::<f64>()
            * dv
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_sample_at_their_locations() {
        let g = Grid::<3>::periodic([2, 3, 4], 0.5, [0.0; 3]).unwrap();
        let u = FaceVector::from_fn(&g, |x| x);
        assert_eq!(u.component(0).get([1, 0, 0]), 0.5);
        assert_eq!(u.component(1).get([0, 2, 0]), 1.0);
        assert_eq!(u.component(2).get([0, 0, 3]), 1.5);
        assert_eq!(u.component(2).get([1, 0, 0]), 0.0);
        let c = CellField::from_fn(&g, |x| x[0] + x[1] + x[2]);
        assert_eq!(c.get([0, 0, 0]), 0.75);
        assert_eq!(c.view().shape(), &[2, 3, 4]);
    }
}
