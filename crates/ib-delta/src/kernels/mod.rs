//! The kernel types, one zero-sized type per kernel.

mod bao6;
mod bspline;
mod peskin;

pub use bao6::{BAO6_K, Bao6};
pub use bspline::{BSpline, BSpline3, BSpline4, BSpline5, BSpline6};
pub use peskin::{Cosine4, Peskin4, Roma3};
