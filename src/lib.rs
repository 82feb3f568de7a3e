//! # ib: Peskin's immersed boundary method in Rust
//!
//! A facade over the layers: [`grid`], [`delta`], [`structure`], [`ns`], [`run`].
#![forbid(unsafe_code)]

pub use ib_delta as delta;
pub use ib_grid as grid;
pub use ib_ns as ns;
pub use ib_run as run;
pub use ib_structure as structure;
