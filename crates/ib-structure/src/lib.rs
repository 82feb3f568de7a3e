//! # ib-structure: Lagrangian structures of the immersed boundary method
//!
//! Points `X_k` in `D = 2` or `3` dimensions (`[f64; D]`, one generic code path), their
//! [`Topology`], builders of common shapes and of Peskin's left heart ([`builders`],
//! [`builders::heart`]) and elastic [`ForceModel`]s, each
//! defined by an energy `E(X, t)` whose negative gradient is the force. A [`Structure`] bundles
//! reference points, topology and models, and computes the diagnostics a run reports
//! (enclosed area or volume, extents).
//!
//! This crate knows nothing of grids, fluids or time stepping: it maps `(X, t)` to `(E, F)`.
//!
//! ## Conventions
//!
//! - **Sign:** `F = -dE/dX`. A stretched spring pulls its end points together; the force is
//!   what the structure exerts on the fluid at its points.
//! - **Nodal forces, not densities:** `F_k` has units of force (in 2D, force per unit depth).
//!   Spreading turns it into a density, `f(x) = sum_k F_k delta_h(x - X_k)`. A continuum
//!   force density `f_s` per unit arclength becomes `F_k = f_s ds`: for IBAMR's fiber model
//!   `F = kappa X_ss`, zero-rest-length springs of stiffness `kappa / ds` give exactly
//!   `F_k = kappa (X_{k+1} - 2 X_k + X_{k-1}) / ds`.
//! - **Stiffness units:** every stiffness of this crate (springs `k`, beams `kb`, tethers `k`)
//!   is energy per length squared, i.e. force per length. A bending rigidity `EI` maps to
//!   `kb = EI / ds^3` ([`bending_stiffness_from_rigidity`]).
//! - **Accumulation:** [`ForceModel::accumulate_force`] adds into the force buffer; zero it
//!   before summing the models of a step. It does not allocate.
//! - **Orientation:** closed curves from the builders run counterclockwise (positive shoelace
//!   area); closed surfaces have outward triangles (positive enclosed volume).
//! - **Indices** start at 0; lattice points are in C order (last axis fastest).
//! - **Time functions** ([`TimeFunction`]) modulate parameters (stiffness and rest length of
//!   springs); tether targets move with a [`TargetMotion`].
//!
//! ## The `ForceModel` contract
//!
//! `energy` and `accumulate_force` describe the same function (each model has a
//! finite-difference test of `F = -dE/dX` in 2D and 3D); `is_internal` promises zero net force
//! and zero net torque; `max_index` lets a [`Structure`] validate the model against its point
//! count once, at construction; `stiffness_bound` bounds the Hessian's spectrum for a later
//! explicit-stability estimate. See [`ForceModel`] for the details.
//!
//! ## Penalty mass
//!
//! A [`PenaltyMass`] gives a structure mass without spreading it to the grid (Kim and Peskin
//! 2007): each tied IB point is pulled by a stiff spring `K` towards a massive ghost point `Y`,
//! the fluid feels `F = K (Y - X)`, and the ghost obeys `M Y'' = -K (Y - X) + M g`. The object
//! owns the ghost state and splits its midpoint update into `predict`, `accumulate_force` and
//! `finish`; with `X` held fixed the update is stable iff `dt < 2 sqrt(M / K)`.
//!
//! Every constructor validates its input and returns a [`StructureError`] that names the
//! field, the value and what is allowed.
//!
//! ## Example
//!
//! A circle of radius `R` with zero-rest-length springs of stiffness `k` between neighbours:
//! each spring of length `l = 2 R sin(pi/N)` stores `k l^2 / 2`.
//!
//! ```
//! use ib_structure::{builders, ForceModel, RestLength, Springs, Structure};
//!
//! let (r, n, k) = (0.25, 64, 2.0);
//! let shape = builders::circle([0.5, 0.5], r, n).unwrap();
//! let springs = Springs::along_edges(&shape.edges(), &shape.points, k, RestLength::Zero).unwrap();
//! let circle = Structure::from_shape("membrane", shape, vec![Box::new(springs)]).unwrap();
//!
//! let x = circle.points().to_vec();
//! let l = 2.0 * r * (std::f64::consts::PI / n as f64).sin();
//! let e = circle.energy(&x, 0.0);
//! assert!((e - n as f64 * 0.5 * k * l * l).abs() < 1e-12 * e);
//!
//! let mut f = vec![[0.0; 2]; x.len()];
//! circle.accumulate_force(&x, 0.0, &mut f);
//! // The net force of internal forces vanishes; each node is pulled towards the centre.
//! let net: f64 = f.iter().map(|fk| fk[0] + fk[1]).sum();
//! assert!(net.abs() < 1e-12);
//! assert!(f[0][0] < 0.0);
//! let area = circle.enclosed_measure(&x).unwrap();
//! assert!((area - 0.5 * n as f64 * r * r * (2.0 * std::f64::consts::PI / n as f64).sin()).abs() < 1e-14);
//! ```
#![forbid(unsafe_code)]

mod beams;
pub mod builders;
mod error;
mod model;
mod penalty;
#[cfg(feature = "serde")]
mod serde_array;
mod springs;
mod structure;
mod tethers;
mod time_function;
mod topology;
mod vector;

pub use beams::{BeamTarget, Beams, Bend, bending_stiffness_from_rigidity};
pub use error::StructureError;
pub use model::ForceModel;
pub use penalty::{CurveEnds, Ghost, PenaltyMass};
pub use springs::{Link, RestLength, SpringLaw, Springs};
pub use structure::{Structure, closed_surface_volume, extents};
pub use tethers::{TargetMotion, Tether, Tethers};
pub use time_function::TimeFunction;
pub use topology::Topology;
