//! # ib-ns: incompressible Navier–Stokes solvers on the staggered grid
//!
//! The fluid part of the immersed boundary method, and nothing of the IB method itself: given
//! a velocity on the faces of an [`ib_grid::Grid`], an Eulerian force density, a uniform body
//! force and a volume source, a [`FluidSolver`] advances
//!
//! ```text
//!   rho (du/dt + N(u)) + grad p = mu lap u + f + body,     div u = s
//! ```
//!
//! by one step. Today there is one solver, [`PeriodicFftSolver`] (uniform density, every axis
//! periodic), which solves the Crank–Nicolson/projection system of a step exactly in Fourier
//! space.
//!
//! ## Conventions
//!
//! - **Pressure sign**: the momentum equation has `+ G p` on the left, so `p` is the physical
//!   pressure (a high `p` pushes fluid away). On a periodic domain `p` has zero mean.
//! - **Time levels**: a step maps `u^n` to `u^{n+1}`; the forcing passed to it is taken at
//!   `t^{n+1/2}`, and the pressure it returns is `p^{n+1/2}`.
//! - **Where the history lives**: in the [`FluidState`], never in the solver: `n_prev` holds
//!   `N(u^{n-1})` for Adams–Bashforth 2 and `dt_prev` the previous step length (`None` before the
//!   first advective step, which then uses a midpoint predictor). Saving `FluidState` is a full
//!   checkpoint.
//! - **Advection** ([`Advection`]): explicit, second order in time, with the MAC forms of
//!   [`ib_grid::ops::advection()`]: the centred ones (`SkewSymmetric`, the default, for resolved
//!   flows) or the upwind-biased `Upwind3` (QUICK) for under-resolved high-Reynolds flows;
//!   `Advection::None` is Stokes flow and skips the term entirely.
//! - **FFT normalization**: forward and inverse transforms are both unnormalized; the
//!   `1 / (n_0 ... n_{D-1})` factor is folded into the Fourier-space solve.
//! - **Mean flow**: the `k = 0` Fourier mode is not projected, so the mean velocity obeys
//!   `rho d<u>/dt = <f> + body` exactly (with no advective contribution for a
//!   divergence-free field).
//!
//! Exact solutions for verification (Taylor–Green, ABC flow) and exact discrete rates are in
//! [`exact`]; error norms are in [`ib_grid::norms`].
//!
//! ## Example
//!
//! A Stokes Taylor–Green vortex decays by exactly the Crank–Nicolson factor of its discrete
//! eigenvalue:
//!
//! ```
//! use ib_grid::{FaceVector, Grid};
//! use ib_ns::exact::{TaylorGreen2d, crank_nicolson_amplification, mac_laplacian_eigenvalue};
//! use ib_ns::{Advection, FluidParams, FluidSolver, FluidState, Forcing, PeriodicFftSolver};
//!
//! let n = 16;
//! let h = 2.0 * std::f64::consts::PI / n as f64;
//! let grid = Grid::<2>::periodic([n, n], h, [0.0, 0.0]).unwrap();
//! let params = FluidParams { rho: 1.0, mu: 0.1, drag: 0.0, advection: Advection::None };
//! let mut solver = PeriodicFftSolver::new(&grid, params).unwrap();
//! let tg = TaylorGreen2d { nu: 0.1, rho: 1.0 };
//! let u0 = FaceVector::from_fn(&grid, |x| tg.velocity(x, 0.0));
//! let mut state = FluidState::from_velocity(&grid, u0.clone());
//!
//! let dt = 0.05;
//! let info = solver.step(&mut state, &Forcing::none(), dt).unwrap();
//! assert!(info.max_div.unwrap() < 1e-12);
//!
//! let g = crank_nicolson_amplification(0.1, dt, mac_laplacian_eigenvalue([1.0, 1.0], h));
//! let mut expected = u0;
//! expected.axpy(g - 1.0, &expected.clone());
//! let mut diff = state.u.clone();
//! diff.axpy(-1.0, &expected);
//! assert!(diff.max_abs() < 1e-13);
//! ```
#![forbid(unsafe_code)]

mod boundary;
mod elliptic;
mod error;
pub mod exact;
mod mg_solver;
pub mod multigrid;
mod params;
mod periodic;
mod solver;
mod spectral;
mod state;
mod symbols;

pub use boundary::BoundaryVelocity;
pub use error::FluidError;
pub use ib_grid::AdvectionForm;
pub use mg_solver::{DEFAULT_TOLERANCE, MultigridSolver};
pub use params::{Advection, FluidParams};
#[doc(hidden)]
pub use periodic::phase_profile;
pub use periodic::{PeriodicFftSolver, SOURCE_BALANCE_TOLERANCE};
pub use solver::FluidSolver;
pub use state::{FluidState, Forcing, StepInfo};
