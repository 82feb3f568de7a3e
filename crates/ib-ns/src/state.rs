//! What a fluid step reads and writes: the state, the forcing and the step report.

use crate::boundary::BoundaryVelocity;
use ib_grid::{CellField, FaceVector, Grid};

/// The fluid state between steps.
///
/// Everything a step needs from the past lives here (and nothing in the solver), so saving
/// these fields is a complete checkpoint and a restart is bit-exact.
#[derive(Clone, Debug, PartialEq)]
pub struct FluidState<const D: usize> {
    /// Velocity `u^n` on the faces.
    pub u: FaceVector<D>,
    /// Pressure at the cell centres, at the half step `t^{n-1/2}` of the step that produced
    /// `u^n` (zero mean on a periodic domain).
    pub p: CellField<D>,
    /// The advection term `N(u^{n-1})` of the previous step (for Adams–Bashforth 2); meaningful
    /// only when `dt_prev` is `Some`.
    pub n_prev: FaceVector<D>,
    /// The length of the previous step when `n_prev` holds its advection term; `None` before
    /// the first step with advection (which then uses a midpoint predictor instead).
    pub dt_prev: Option<f64>,
}

impl<const D: usize> FluidState<D> {
    /// A fluid at rest with no advection history.
    pub fn new(grid: &Grid<D>) -> Self {
        Self::from_velocity(grid, FaceVector::zeros(grid))
    }

    /// A fluid with velocity `u`, zero pressure and no advection history.
    pub fn from_velocity(grid: &Grid<D>, u: FaceVector<D>) -> Self {
        Self {
            u,
            p: CellField::zeros(grid),
            n_prev: FaceVector::zeros(grid),
            dt_prev: None,
        }
    }
}

/// External forcing of one step, all at the half step `t^{n+1/2}`.
#[derive(Clone, Copy, Debug)]
pub struct Forcing<'a, const D: usize> {
    /// Eulerian force density `f` on the faces (for example spread from an immersed boundary).
    pub force: Option<&'a FaceVector<D>>,
    /// Uniform body force density (gravity times density, a driving pressure gradient...).
    pub body: [f64; D],
    /// Volume source `s` with `D u = s` (sources and sinks); must sum to zero when every axis is
    /// periodic.
    pub source: Option<&'a CellField<D>>,
    /// Mass density on the faces (component `d` at the faces of normal `d`), the uniform
    /// density plus the spread excess mass of the structures: `rho = rho0 + S M`. `None` means
    /// the uniform `FluidParams::rho`. Only solvers that handle variable density accept it.
    pub density: Option<&'a FaceVector<D>>,
    /// Prescribed normal velocity on the inflow sides of bounded axes, at `t^{n+1}`; `None`
    /// means zero there. Only solvers for bounded grids read it.
    pub inflow: Option<&'a BoundaryVelocity<D>>,
}

impl<const D: usize> Forcing<'_, D> {
    /// No forcing at all.
    pub fn none() -> Self {
        Self {
            force: None,
            body: [0.0; D],
            source: None,
            density: None,
            inflow: None,
        }
    }
}

impl<const D: usize> Default for Forcing<'_, D> {
    fn default() -> Self {
        Self::none()
    }
}

/// What a step reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInfo {
    /// `max |D u^{n+1} - s|` over the cells (round-off for an exact projection); `None` when
    /// the check was off for this step ([`FluidSolver::set_divergence_check`]).
    ///
    /// [`FluidSolver::set_divergence_check`]: crate::FluidSolver::set_divergence_check
    pub max_div: Option<f64>,
    /// Largest face velocity component, `max_d max |u_d^{n+1}|`.
    pub max_velocity: f64,
    /// Advective Courant number `max_velocity dt / h`.
    pub cfl: f64,
    /// How many times the advection term `N(u)` was evaluated in this step: 0 for Stokes,
    /// 1 for an Adams–Bashforth step, 2 for a first step with its midpoint predictor.
    pub advection_evaluations: u32,
    /// Krylov iterations of the linear solves of the step, summed over the velocity and
    /// pressure solves (0 for a direct solver such as the FFT one).
    pub linear_iterations: u32,
}
