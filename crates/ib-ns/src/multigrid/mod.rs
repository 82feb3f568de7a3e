//! # Geometric multigrid for variable-coefficient elliptic problems on tensor grids
//!
//! Pure linear algebra on `Vec<f64>` arrays in C order (last axis contiguous), independent of
//! the grid types: the caller maps its MAC arrays onto the layouts below one-to-one.
//!
//! ## The operator
//!
//! ```text
//!   (A x)_i = a_i x_i - sum_b [ beta_{i+1/2 e_b} (x_{i+e_b} - x_i)
//!                             - beta_{i-1/2 e_b} (x_i - x_{i-e_b}) ] / h^2
//! ```
//!
//! with `a >= 0` ([`Coefficients::diag`]) and `beta > 0` per axis ([`Coefficients::beta`]),
//! each [`Coefficient::Uniform`] (nothing stored) or a [`Coefficient::Field`]. One spacing `h`.
//!
//! ## Layouts (per axis, [`AxisSpec`])
//!
//! | centering | bc       | unknown slots | edge slots (`beta` along this axis)                 |
//! |-----------|----------|---------------|-----------------------------------------------------|
//! | `Cell`    | bounded  | `cells`       | `cells + 1`: edge `j` = face between cells `j-1`, `j` (0 and `cells` on the walls) |
//! | `Cell`    | periodic | `cells`       | `cells`: edge `j` between cells `j-1` and `j` (edge 0 wraps) |
//! | `Node`    | bounded  | `cells + 1`   | `cells`: edge `j` = cell `j`, between nodes `j` and `j+1` |
//! | `Node`    | periodic | `cells`       | `cells`: edge `j` = cell `j`, between nodes `j` and `j+1` (edge `cells-1` wraps) |
//!
//! Node `i` sits on the lower face of cell `i`. The `beta` field of axis `b` has the unknown
//! shape with axis `b` replaced by its edge count ([`Multigrid::beta_shape`]).
//!
//! ## Boundary rows (homogeneous; lift inhomogeneous values into `b` yourself)
//!
//! Written for the lower side (`i = 0`, wall edge `beta_0`); the upper side is the mirror.
//!
//! - **Cell + Neumann**: the wall flux is dropped: no `beta_0` term.
//! - **Cell + Dirichlet**: ghost `x_g = -x_0`, i.e. the row gets `+ 2 beta_0 x_0 / h^2`.
//!   For a wall value `g`: add `2 beta_0 g / h^2` to `b_0`.
//! - **Cell + DirichletQuadratic** (finest level only): ghost `x_g = -2 x_0 + x_1 / 3`, i.e.
//!   `+ beta_0 (3 x_0 - x_1 / 3) / h^2`. For a wall value `g` (ghost `8g/3 - 2 x_0 + x_1/3`):
//!   add `(8/3) beta_0 g / h^2` to `b_0`. Exact for quadratics; nonsymmetric.
//! - **Node + Dirichlet**: node 0 is not an unknown: `(A x)_0 = 0`, and row 1 uses
//!   `x_0 = 0` (keeping its `+ beta_0 x_1 / h^2` diagonal part). For a boundary value `g`:
//!   add `beta_0 g / h^2` to `b_1`. Solvers return 0 there ([`Multigrid::is_unknown`]).
//! - **Node + Neumann**: node 0 is an unknown with the mirror ghost `x_{-1} = x_1` (and the
//!   mirrored edge): `(A x)_0 = a_0 x_0 + 2 beta_0 (x_0 - x_1) / h^2`. Nonsymmetric.
//!
//! The operator is symmetric ([`Multigrid::is_symmetric`]) unless a DirichletQuadratic or a
//! Node + Neumann side is present; with Node + Dirichlet sides it is symmetric on the
//! subspace of vectors vanishing at the boundary nodes. It is singular
//! ([`Multigrid::is_singular`]) when no side is Dirichlet and `a = 0`: null space = constants.
//!
//! ## Hierarchy and transfers
//!
//! Every axis is halved while all cell counts are even and the halved counts stay `>= 4`
//! (and at most [`MultigridParams::max_levels`] levels); coarse levels rediscretize with
//! spacing `2h` and the same closures, except DirichletQuadratic -> Dirichlet. The coarsest
//! level is solved directly (dense LU, factored at build time and after each coefficient
//! update, at most [`MAX_COARSEST_UNKNOWNS`] unknowns; singular: bordered with the constant
//! vector, giving the zero-mean solution).
//!
//! - **Prolongation** `P`, tensor product of 1D linear interpolation: Cell axis
//!   `x_{2I} = 3/4 X_I + 1/4 X_{I-1}`, `x_{2I+1} = 3/4 X_I + 1/4 X_{I+1}`, the coarse ghost
//!   from the coarse closure (Dirichlet `X_g = -X_0`, Neumann `X_g = X_0`, periodic wrap);
//!   Node axis (coarse node `I` = fine node `2I`): `x_{2I} = X_I`,
//!   `x_{2I+1} = (X_I + X_{I+1}) / 2`.
//! - **Restriction** `R = 2^-D P^T`: full weighting `(1/4, 1/2, 1/4)` on node axes and
//!   `(1/8, 3/8, 3/8, 1/8)` on cell axes. (Not the two-child average: that is not the adjoint
//!   of linear interpolation, and the V-cycle would not be symmetric.)
//! - **Coefficients**: coarse `a` = tensor-product average of fine `a` (Cell: the two children;
//!   Node: `(1/4, 1/2, 1/4)`, mirrored at a bounded end). Coarse `beta` on axis `b`: along `b`
//!   the fine edges in series are combined harmonically (Node axis: edges `2E`, `2E+1`;
//!   Cell axis: the coarse face coincides with fine face `2E`, taken as is), then averaged
//!   arithmetically over the transverse children with the same averaging stencils. The
//!   alternative [`MultigridParams::series_coarsening`] (Cell axis: weighted harmonic mean of
//!   faces `2E-1, 2E, 2E+1`) measured clearly worse at density ratio 1000 (2D N = 256:
//!   38 PCG iterations against 17) and is off by default.
//! - **Galerkin coarse operators** ([`Coarsening`], [`MultigridParams::coarsening`]): instead
//!   of rediscretizing, `A_c = R A P` with the same transfers, stored as full stencils of 5
//!   points per axis (on a cell axis `P` spreads a coarse value over four fine cells, so the
//!   product reaches two coarse neighbours each way). Smoothed by Gauss–Seidel over the `2^D`
//!   index-parity classes, each in flat order before the coarse correction and in the exact
//!   reverse order after, so the V-cycle stays symmetric. PCG counts at density ratio 1000
//!   (2D N = 32..256) are 7, 9, 10, 10 against 9, 10, 12, 17 rediscretized, but a step
//!   costs 1.8x (2D) to 5x (3D) more (see [`Coarsening`]), so rediscretization is the default.
//! - **Smoother**: red–black Gauss–Seidel with over-relaxation `omega`
//!   ([`MultigridParams::relaxation`], default 1.15), `nu` sweeps
//!   ([`MultigridParams::smoothing_steps`], default 3): red then black before the coarse
//!   correction, black then red after. Each colour half-sweep is self-adjoint in the energy
//!   inner product, so when `A` is symmetric the V-cycle is a symmetric (positive definite)
//!   operator and a valid CG preconditioner. V(3,3) with `omega = 1.15` is the measured
//!   choice: V(2,2), `omega = 1` gives a residual reduction of 0.16 (2D) and 0.21 (3D) per
//!   cycle on Poisson; V(3,3), `omega = 1.15` gives 0.096 and 0.13.
//!
//! ## Krylov solvers
//!
//! [`Multigrid`] implements faer's [`LinOp`](faer::matrix_free::LinOp) (the operator) and
//! [`VCycle`] and [`Jacobi`] faer's [`Precond`](faer::matrix_free::Precond) (one V-cycle from
//! zero; the fine diagonal). [`solve_cg`] (symmetric configurations) runs a preconditioned
//! conjugate gradient with fused vector updates, [`solve_bicgstab`] (any) faer's `bicgstab`,
//! with the V-cycle, or with the preconditioner chosen in [`solve_cg_with`] /
//! [`solve_bicgstab_with`] ([`Preconditioner`]; Jacobi pays off when
//! [`Multigrid::jacobi_bound`] is well below 1), all scratch owned by the hierarchy. In the singular case the right-hand side is projected to zero mean (the mean
//! removed is reported in [`SolveInfo::removed_mean`]) and the solution returned has zero mean.
//!
//! ## Example
//!
//! A 2D Poisson problem with Neumann walls, solved by PCG:
//!
//! ```
//! use ib_ns::multigrid::{
//!     AxisBc, AxisSpec, Centering, Coefficient, Coefficients, Multigrid, MultigridParams,
//!     SideBc, SolveParams, solve_cg,
//! };
//!
//! let n = 32;
//! let wall = AxisBc::Bounded { lower: SideBc::Neumann, upper: SideBc::Neumann };
//! let axis = AxisSpec { cells: n, centering: Centering::Cell, bc: wall };
//! let coefs = Coefficients {
//!     diag: Coefficient::Uniform(0.0),
//!     beta: [Coefficient::Uniform(1.0); 2],
//! };
//! let mg = Multigrid::new([axis; 2], 1.0 / n as f64, &coefs, &MultigridParams::default())?;
//! assert!(mg.is_singular() && mg.is_symmetric());
//!
//! // b = A x_exact for a zero-mean x_exact.
//! let x_exact: Vec<f64> = (0..mg.len()).map(|p| ((p % n) as f64 - 15.5) / n as f64).collect();
//! let mut b = vec![0.0; mg.len()];
//! mg.apply(&x_exact, &mut b);
//!
//! let mut x = vec![0.0; mg.len()];
//! let info = solve_cg(&mg, &b, &mut x, &SolveParams::default())?;
//! assert!(info.iterations < 15);
//! let err = x.iter().zip(&x_exact).map(|(a, e)| (a - e).abs()).fold(0.0, f64::max);
//! assert!(err < 1e-8);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
mod coarse;
mod galerkin;
mod hierarchy;
mod krylov;
mod level;
mod spec;
mod tables;
mod transfer;

pub use hierarchy::Multigrid;
pub use krylov::{
    Jacobi, Preconditioner, SolveError, SolveInfo, SolveParams, VCycle, solve_bicgstab,
    solve_bicgstab_with, solve_cg, solve_cg_with,
};
pub use spec::{
    AxisBc, AxisSpec, Centering, Coarsening, Coefficient, Coefficients, MAX_COARSEST_UNKNOWNS,
    MultigridError, MultigridParams, SideBc,
};
