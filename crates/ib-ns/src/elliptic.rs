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
    AxisBc, AxisSpec, Centering, Coefficient, Coefficients, Multigrid, MultigridError,
    MultigridParams, SideBc, SolveError, SolveParams, solve_bicgstab, solve_cg,
};
use ib_grid::{Boundary, Grid, Side};

/// Iteration cap of one Krylov solve.
const MAX_ITERATIONS: usize = 200;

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
    /// The diagonal coefficient when uniform (for `apply_laplacian`).
    diag_uniform: Option<f64>,
    /// A copy of the diagonal field when it is not uniform.
    diag_field: Vec<f64>,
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
            diag_uniform: Some(1.0),
            diag_field: Vec::new(),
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
        e.set_diag_uniform(0.0);
        Ok(e)
    }

    pub(crate) fn set_diag_uniform(&mut self, a: f64) {
        self.mg
            .update_diag(Coefficient::Uniform(a))
            .expect("a uniform non-negative diagonal is valid");
        self.diag_uniform = Some(a);
    }

    pub(crate) fn set_diag_field(&mut self, a: &[f64]) {
        self.mg
            .update_diag(Coefficient::Field(a))
            .expect("the diagonal field is checked positive by the solver");
        self.diag_uniform = None;
        self.diag_field.clear();
        self.diag_field.extend_from_slice(a);
    }

    pub(crate) fn set_beta_uniform(&mut self, b: f64) {
        if b <= 0.0 {
            return; // mu = 0: the Helmholtz operator is not used.
        }
        for axis in 0..D {
            self.mg
                .update_beta(axis, Coefficient::Uniform(b))
                .expect("a uniform positive beta is valid");
        }
    }

    pub(crate) fn set_beta_field(&mut self, axis: usize, b: &[f64]) {
        self.mg
            .update_beta(axis, Coefficient::Field(b))
            .expect("1/rho is positive where the density was checked");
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
        &self,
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
        let result = if self.mg.is_symmetric() {
            solve_cg(&self.mg, b, x, &params)
        } else {
            solve_bicgstab(&self.mg, b, x, &params)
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
