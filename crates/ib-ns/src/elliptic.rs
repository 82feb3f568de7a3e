//! The elliptic problems of the multigrid projection solver, set up from the grid's sides.
//!
//! - Velocity component `d` (Helmholtz, `a u - mu/2 L u`): node-centred along `d`, cell-centred
//!   along the others. Along `d`, walls and inflow fix the boundary node (Dirichlet), an outflow
//!   leaves it free with a mirror ghost (Neumann). Along a transverse bounded axis, no-slip and
//!   inflow sides use the quadratic Dirichlet closure, free-slip and outflow sides Neumann.
//! - Pressure (`-D beta G`): cell-centred; Neumann everywhere except `p = 0` (Dirichlet) at an
//!   outflow side.

use crate::error::FluidError;
use crate::multigrid::{
    AxisBc, AxisSpec, Centering, Coarsening, Coefficient, Coefficients, Multigrid, MultigridError,
    MultigridParams, Preconditioner, SideBc, SolveError, SolveParams, solve_bicgstab_with,
    solve_cg_with,
};
use ib_grid::{Boundary, Grid, Side};

/// Iteration cap of one Krylov solve.
const MAX_ITERATIONS: usize = 200;

/// Jacobi preconditioning is chosen when the Gershgorin bound `q` of the Jacobi iteration
/// matrix is at most this. Then the Jacobi-preconditioned condition number is at most
/// `(1 + q) / (1 - q) = 3` and CG reaches 1e-10 in about 18 iterations of one operator
/// application each, cheaper than two V-cycle iterations (a V-cycle costs about 30 operator
/// applications); for the small `mu dt / (rho h^2)` of typical runs `q` is far smaller and a
/// handful of iterations suffice.
const JACOBI_BOUND: f64 = 0.5;

/// Which solve, for error messages.
#[derive(Clone, Copy, Debug)]
pub(crate) enum SolveKind {
    /// The Helmholtz solve of velocity component `d`.
    Velocity(usize),
    /// The pressure Poisson solve.
    Pressure,
}

impl SolveKind {
    fn name(self) -> &'static str {
        match self {
            SolveKind::Velocity(0) => "x-velocity Helmholtz",
            SolveKind::Velocity(1) => "y-velocity Helmholtz",
            SolveKind::Velocity(_) => "z-velocity Helmholtz",
            SolveKind::Pressure => "pressure Poisson",
        }
    }
}

/// One multigrid-preconditioned elliptic problem.
pub(crate) struct Elliptic<const D: usize> {
    mg: Multigrid<D>,
    /// Grid spacing.
    h: f64,
    /// The diagonal coefficient when uniform (for `apply_laplacian`).
    diag_uniform: Option<f64>,
    /// A copy of the diagonal field when it is not uniform.
    diag_field: Vec<f64>,
    /// The uniform `beta` last set (`None`: a field, or never set).
    beta_uniform: Option<f64>,
    /// Jacobi preconditioning instead of the V-cycle (see [`JACOBI_BOUND`]).
    jacobi: bool,
}

fn mg_error(e: MultigridError) -> FluidError {
    FluidError::Multigrid(e.to_string())
}

impl<const D: usize> Elliptic<D> {
    fn build(grid: &Grid<D>, axes: [AxisSpec; D]) -> Result<Self, FluidError> {
        let coefficients = Coefficients {
            diag: Coefficient::Uniform(1.0),
            beta: [Coefficient::Uniform(1.0); D],
        };
        let mg = Multigrid::new(axes, grid.h(), &coefficients, &MultigridParams::default())
            .map_err(mg_error)?;
        Ok(Self {
            mg,
            h: grid.h(),
            diag_uniform: Some(1.0),
            diag_field: Vec::new(),
            beta_uniform: Some(1.0),
            jacobi: false,
        })
    }

    /// The Helmholtz problem of velocity component `d`.
    pub(crate) fn velocity(grid: &Grid<D>, d: usize) -> Result<Self, FluidError> {
        let axes = std::array::from_fn(|a| {
            let centering = if a == d {
                Centering::Node
            } else {
                Centering::Cell
            };
            let closure = |s: Side| match (a == d, s) {
                (true, Side::Outflow) => SideBc::Neumann,
                (true, _) => SideBc::Dirichlet,
                (false, Side::NoSlip | Side::Inflow) => SideBc::DirichletQuadratic,
                (false, _) => SideBc::Neumann,
            };
            AxisSpec {
                cells: grid.n()[a],
                centering,
                bc: axis_bc(grid.boundary(a), closure),
            }
        });
        Self::build(grid, axes)
    }

    /// The pressure Poisson problem.
    pub(crate) fn pressure(grid: &Grid<D>) -> Result<Self, FluidError> {
        let axes = std::array::from_fn(|a| AxisSpec {
            cells: grid.n()[a],
            centering: Centering::Cell,
            bc: axis_bc(grid.boundary(a), |s| match s {
                Side::Outflow => SideBc::Dirichlet,
                _ => SideBc::Neumann,
            }),
        });
        let mut e = Self::build(grid, axes)?;
        e.set_diag_uniform(0.0)?;
        Ok(e)
    }

    /// The Gershgorin bound of the Jacobi iteration matrix for a uniform `beta = b` and a
    /// diagonal at least `a_min`: every row's off-diagonal sum is at most `S = 2 D b / h^2`
    /// and at most its own `beta` part of the diagonal (interior rows, the quadratic and the
    /// node closures alike), so `q <= S / (a_min + S)`.
    fn jacobi_for(&self, a_min: f64) -> bool {
        let h = self.h;
        match self.beta_uniform {
            Some(b) => {
                let s = 2.0 * D as f64 * b / (h * h);
                a_min > 0.0 && s <= JACOBI_BOUND / (1.0 - JACOBI_BOUND) * a_min
            }
            None => false,
        }
    }

    /// See [`Multigrid::set_coarsening`].
    pub(crate) fn set_coarsening(&mut self, c: Coarsening) -> Result<(), FluidError> {
        self.mg.set_coarsening(c).map_err(mg_error)
    }

    ///
    /// # Errors
    /// [`FluidError::Multigrid`] if the hierarchy refuses the diagonal (negative or not
    /// finite, or a singular coarsest level).
    pub(crate) fn set_diag_uniform(&mut self, a: f64) -> Result<(), FluidError> {
        self.mg
            .update_diag(Coefficient::Uniform(a))
            .map_err(mg_error)?;
        self.diag_uniform = Some(a);
        self.jacobi = self.jacobi_for(a);
        Ok(())
    }

    /// Sets a positive diagonal field; when the operator is then diagonally dominant enough
    /// for Jacobi preconditioning, only the finest level is updated (no re-coarsening).
    ///
    /// # Errors
    /// As [`Self::set_diag_uniform`].
    pub(crate) fn set_diag_field(&mut self, a: &[f64]) -> Result<(), FluidError> {
        let a_min = a.iter().copied().fold(f64::INFINITY, f64::min);
        self.jacobi = self.jacobi_for(a_min);
        let c = Coefficient::Field(a);
        let r = if self.jacobi {
            self.mg.update_diag_finest(c)
        } else {
            self.mg.update_diag(c)
        };
        r.map_err(mg_error)?;
        self.diag_uniform = None;
        self.diag_field.clear();
        self.diag_field.extend_from_slice(a);
        Ok(())
    }

    /// Sets a uniform `beta` (skipped when unchanged). Call before the diagonal: the choice
    /// of preconditioner is made when the diagonal is set.
    ///
    /// # Errors
    /// [`FluidError::Multigrid`] if the hierarchy refuses it (not finite, or a singular
    /// coarsest level: a `beta` so large against the diagonal that the operator is singular
    /// in floating point).
    pub(crate) fn set_beta_uniform(&mut self, b: f64) -> Result<(), FluidError> {
        if b <= 0.0 || self.beta_uniform == Some(b) {
            return Ok(()); // mu = 0: the Helmholtz operator is not used.
        }
        // Forget the old value first, so a refused update is not skipped next time.
        self.beta_uniform = None;
        for axis in 0..D {
            self.mg
                .update_beta(axis, Coefficient::Uniform(b))
                .map_err(mg_error)?;
        }
        self.beta_uniform = Some(b);
        Ok(())
    }

    /// Sets `beta` on every axis from fields and a uniform diagonal `a`, re-coarsening once.
    ///
    /// # Errors
    /// As [`Self::set_beta_uniform`].
    pub(crate) fn set_beta_fields(&mut self, betas: [&[f64]; D], a: f64) -> Result<(), FluidError> {
        let c = Coefficients {
            diag: Coefficient::Uniform(a),
            beta: betas.map(Coefficient::Field),
        };
        self.mg.set_coefficients(&c).map_err(mg_error)?;
        self.diag_uniform = Some(a);
        self.beta_uniform = None;
        self.jacobi = false;
        Ok(())
    }

    /// `out = c L x` with the homogeneous closures, where the operator's `beta` is `c`:
    /// `c L x = a x - A x`.
    pub(crate) fn apply_laplacian(&self, x: &[f64], out: &mut [f64]) {
        self.mg.apply(x, out);
        match self.diag_uniform {
            Some(a) => {
                for (o, &x) in out.iter_mut().zip(x) {
                    *o = a * x - *o;
                }
            }
            None => {
                for ((o, &x), &a) in out.iter_mut().zip(x).zip(&self.diag_field) {
                    *o = a * x - *o;
                }
            }
        }
        for (k, o) in out.iter_mut().enumerate() {
            if !self.mg.is_unknown(k) {
                *o = 0.0;
            }
        }
    }

    /// Solves `A x = b` to relative residual `tol` from the initial guess in `x`; returns the
    /// iteration count.
    pub(crate) fn solve(
        &mut self,
        b: &[f64],
        x: &mut [f64],
        tol: f64,
        kind: SolveKind,
    ) -> Result<usize, FluidError> {
        if b.iter().all(|v| *v == 0.0) {
            // The solution of a zero right-hand side is zero (in the singular case, the
            // zero-mean one); Krylov methods would divide by a zero residual.
            x.fill(0.0);
            return Ok(0);
        }
        let params = SolveParams {
            rel_tolerance: tol,
            max_iterations: MAX_ITERATIONS,
        };
        let pc = if self.jacobi {
            Preconditioner::Jacobi
        } else {
            self.mg.refresh_coarse().map_err(mg_error)?;
            Preconditioner::VCycle
        };
        let result = if self.mg.is_symmetric() {
            solve_cg_with(&self.mg, b, x, &params, pc)
        } else {
            solve_bicgstab_with(&self.mg, b, x, &params, pc)
        };
        match result {
            Ok(info) => Ok(info.iterations),
            Err(SolveError::NotConverged {
                iterations,
                relative_residual,
                ..
            }) => Err(FluidError::NotConverged {
                what: kind.name(),
                iterations,
                residual: relative_residual,
                tolerance: tol,
            }),
            Err(e) => Err(FluidError::Multigrid(format!("{}: {e}", kind.name()))),
        }
    }
}

fn axis_bc(b: Boundary, closure: impl Fn(Side) -> SideBc) -> AxisBc {
    match b {
        Boundary::Bounded { lower, upper } => AxisBc::Bounded {
            lower: closure(lower),
            upper: closure(upper),
        },
        _ => AxisBc::Periodic,
    }
}
