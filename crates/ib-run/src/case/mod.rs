//! Case files: the RON schema, checked numbers, loading and validation.
//!
//! A case file describes one simulation: grid, fluid, time stepping, kernel, structures,
//! sources, tracers and output. Bad input is refused with an error that names the file, the
//! line and column, the field, the value and what is allowed.

mod error;
mod load;
mod numbers;
mod schema;
mod schema_heart;
mod schema_loads;
mod text;
mod validate;
mod validate_flow;
mod validate_heart;
mod validate_loads;
mod validate_size;

pub use error::CaseError;
pub use load::{load, parse};
pub use numbers::{AtLeast3, Finite, NonNegative, Positive};
pub use schema::*;
pub use validate::shape_point_count;
pub use validate_flow::{sides, spreads_mass};
pub use validate_size::{MAX_CELLS, MAX_POINTS, MAX_STEPS};

impl Case {
    /// Dimension of the case (2 or 3): the length of `grid.cells`.
    pub fn dimension(&self) -> usize {
        self.grid.cells.len()
    }

    /// Number of time steps: `round(end_time / dt)`.
    pub fn steps(&self) -> usize {
        (self.time.end_time.get() / self.time.dt.get()).round() as usize
    }

    /// Grid spacing (the same on every axis, checked on load).
    pub fn h(&self) -> f64 {
        (self.grid.upper[0] - self.grid.lower[0]) / self.grid.cells[0] as f64
    }
}
