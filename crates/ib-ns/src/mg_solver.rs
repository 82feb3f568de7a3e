//! The solver for walls, inflow/outflow and variable density (see [`MultigridSolver`]).

use crate::boundary::{BoundaryVelocity, plane_index};
use crate::elliptic::{Elliptic, SolveKind};
use crate::error::FluidError;
use crate::params::FluidParams;
use crate::periodic::SOURCE_BALANCE_TOLERANCE;
use crate::solver::FluidSolver;
use crate::state::{FluidState, Forcing, StepInfo};
use ib_grid::ops::{advection, divergence, gradient};
use ib_grid::{Boundary, CellField, FaceVector, Grid, Side, linear_index};

/// Default relative residual of the linear solves.
pub const DEFAULT_TOLERANCE: f64 = 1e-10;

/// Incremental-pressure projection solver for any mix of periodic and bounded axes, uniform or
/// variable density; every linear solve is a Krylov method preconditioned by geometric
/// multigrid ([`crate::multigrid`]).
///
/// # The step
///
/// With `rho` the density on the faces (uniform, or [`Forcing::density`]), `a = rho/dt +
/// drag/2`, `L` the velocity Laplacian with the boundary closures of the grid's sides, and
/// `p^{n-1/2}` the pressure of the previous step (`state.p`):
///
/// ```text
///   1. (a - mu/2 L) u* = (rho/dt - drag/2) u^n + mu/2 L u^n - rho N^{n+1/2} - G p^{n-1/2} + f + body
///      u* = prescribed values on the boundary faces of walls and inflow sides (t^{n+1})
///   2. D (1/rho) G phi = (D u* - s) / dt
///   3. u^{n+1} = u* - dt/rho G phi,      p^{n+1/2} = p^{n-1/2} + phi
/// ```
///
/// This is the second-order incremental projection of Bell, Colella and Glaz for the velocity.
/// `D u^{n+1} = s` holds to the tolerance of the pressure solve. At a steady state `phi = 0`,
/// so the discrete steady equations hold exactly: plane Poiseuille flow is reproduced to
/// round-off, because the tangential velocity at a no-slip or inflow wall uses the quadratic
/// ghost closure `u_g = -2 u_0 + u_1 / 3`, exact for parabolic profiles. The pressure is first
/// order in time near boundaries (the usual splitting error), and is known only up to a
/// constant when no side is an outflow; it is then kept at zero mean.
///
/// `N^{n+1/2}` is Adams–Bashforth 2 with the history in [`FluidState`], as in
/// [`PeriodicFftSolver`](crate::PeriodicFftSolver); the first step with advection uses
/// `N(u^n)` (forward Euler, a local error `O(dt^2)` on one step only).
///
/// # Linear solves
///
/// Step 1 is one Helmholtz solve per component (BiCGStab, since the quadratic closure makes
/// the operator nonsymmetric; CG where it is symmetric), skipped for `mu = 0` where it is
/// diagonal. Step 2 is a Poisson solve with coefficient `1/rho` on the faces (CG,
/// preconditioned by one multigrid V-cycle with rediscretized coarse operators, or Galerkin
/// ones on request: [`MultigridSolver::set_pressure_coarsening`]). The Helmholtz solves are preconditioned
/// by Jacobi when the operator is diagonally dominant enough (`2 D (mu/2) / h^2 <= min(rho)/dt`,
/// the usual case for IB time steps), by the V-cycle otherwise. With a uniform density the
/// coefficients are set once per `dt`; a variable density resets them every step.
///
/// # Boundary conditions
///
/// See [`Side`]: walls and inflow prescribe the normal velocity (stored in the boundary faces:
/// zero, or [`Forcing::inflow`]), outflow sides leave it free with `p = 0` there.
/// Tangential velocities vanish on no-slip and inflow sides and have zero normal derivative on
/// free-slip and outflow sides. Without an outflow side the boundary inflow must balance the
/// sources ([`FluidError::UnbalancedFlux`]).
pub struct MultigridSolver<const D: usize> {
    grid: Grid<D>,
    params: FluidParams,
    tolerance: f64,
    velocity: [Elliptic<D>; D],
    pressure: Elliptic<D>,
    /// `(dt, uniform)` the coefficients were last set for.
    coefficients_for: Option<(f64, bool)>,
    rhs: FaceVector<D>,
    ustar: FaceVector<D>,
    adv: FaceVector<D>,
    grad: FaceVector<D>,
    beta: FaceVector<D>,
    diag: FaceVector<D>,
    div: CellField<D>,
    phi: CellField<D>,
    any_outflow: bool,
    check_div: bool,
}

impl<const D: usize> MultigridSolver<D> {
    /// Builds the multigrid hierarchies for `grid` (any boundaries).
    ///
    /// # Errors
    /// [`FluidError::BadParameter`] for invalid `params` or a grid the multigrid cannot coarsen.
    pub fn new(grid: &Grid<D>, params: FluidParams) -> Result<Self, FluidError> {
        params.validate()?;
        let velocity = std::array::from_fn(|d| Elliptic::velocity(grid, d));
        let velocity = transpose_result(velocity)?;
        let any_outflow = (0..D).any(|a| {
            [false, true]
                .iter()
                .any(|&u| grid.boundary(a).side(u) == Some(Side::Outflow))
        });
        Ok(Self {
            grid: grid.clone(),
            params,
            tolerance: DEFAULT_TOLERANCE,
            velocity,
            pressure: Elliptic::pressure(grid)?,
            coefficients_for: None,
            rhs: FaceVector::zeros(grid),
            ustar: FaceVector::zeros(grid),
            adv: FaceVector::zeros(grid),
            grad: FaceVector::zeros(grid),
            beta: FaceVector::zeros(grid),
            diag: FaceVector::zeros(grid),
            div: CellField::zeros(grid),
            phi: CellField::zeros(grid),
            any_outflow,
            check_div: true,
        })
    }

    /// The relative residual every linear solve is taken to (default [`DEFAULT_TOLERANCE`]).
    pub fn set_tolerance(&mut self, tolerance: f64) {
        self.tolerance = tolerance;
    }

    /// How the pressure solver's coarse operators are formed (default
    /// [`Coarsening::Rediscretize`](crate::multigrid::Coarsening::Rediscretize)).
    ///
    /// # Errors
    /// [`FluidError::Multigrid`] if the coarsest matrix of the new hierarchy cannot be factored.
    pub fn set_pressure_coarsening(
        &mut self,
        coarsening: crate::multigrid::Coarsening,
    ) -> Result<(), FluidError> {
        self.pressure.set_coarsening(coarsening)
    }

    /// Sets the coefficients of the Helmholtz and Poisson operators for this step.
    ///
    /// # Errors
    /// [`FluidError::Multigrid`] if a hierarchy refuses them (a viscosity so large against
    /// `rho/dt` that the Helmholtz operator is singular in floating point, say).
    fn set_coefficients(
        &mut self,
        density: Option<&FaceVector<D>>,
        dt: f64,
    ) -> Result<(), FluidError> {
        let uniform = density.is_none();
        if uniform && self.coefficients_for == Some((dt, true)) {
            return Ok(());
        }
        self.coefficients_for = None;
        let (rho, drag, mu) = (self.params.rho, self.params.drag, self.params.mu);
        match density {
            None => {
                for v in &mut self.velocity {
                    v.set_beta_uniform(0.5 * mu)?;
                    v.set_diag_uniform(rho / dt + 0.5 * drag)?;
                }
                self.pressure.set_diag_uniform(0.0)?;
                self.pressure.set_beta_uniform(1.0 / rho)?;
            }
            Some(r) => {
                for d in 0..D {
                    let rs = r.component(d).as_slice();
                    let diag = self.diag.component_mut(d).as_mut_slice();
                    let beta = self.beta.component_mut(d).as_mut_slice();
                    for ((a, b), &r) in diag.iter_mut().zip(beta.iter_mut()).zip(rs) {
                        *a = r / dt + 0.5 * drag;
                        *b = 1.0 / r;
                    }
                    self.velocity[d].set_beta_uniform(0.5 * mu)?;
                    self.velocity[d].set_diag_field(diag)?;
                }
                let betas = std::array::from_fn(|d| self.beta.component(d).as_slice());
                self.pressure.set_beta_fields(betas, 0.0)?;
            }
        }
        self.coefficients_for = Some((dt, uniform));
        Ok(())
    }

    #[track_caller]
    fn check_shapes(&self, state: &FluidState<D>, forcing: &Forcing<'_, D>) {
        let g = &self.grid;
        let faces_ok =
            |u: &FaceVector<D>| (0..D).all(|d| u.component(d).shape() == g.face_shape(d));
        assert!(faces_ok(&state.u), "state.u does not match the solver grid");
        assert!(
            faces_ok(&state.n_prev),
            "state.n_prev does not match the grid"
        );
        assert_eq!(state.p.shape(), g.n(), "state.p does not match the grid");
        for (name, f) in [("force", forcing.force), ("density", forcing.density)] {
            if let Some(f) = f {
                assert!(faces_ok(f), "forcing.{name} does not match the solver grid");
            }
        }
        if let Some(s) = forcing.source {
            assert_eq!(s.shape(), g.n(), "forcing.source does not match the grid");
        }
    }

    /// Checks the inputs of a step that are data, not programming errors.
    fn check_inputs(&self, forcing: &Forcing<'_, D>, dt: f64) -> Result<(), FluidError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FluidError::BadParameter {
                name: "dt",
                value: dt,
                requirement: "positive and finite",
            });
        }
        if forcing.body.iter().any(|b| !b.is_finite()) {
            return Err(FluidError::NonFinite { what: "body force" });
        }
        // The Helmholtz diagonal `rho/dt + drag/2` and the Poisson coefficient `1/rho` must be
        // finite too (a huge density or a subnormal step would overflow them).
        let drag = self.params.drag;
        let usable = |r: f64| {
            r.is_finite() && r > 0.0 && (r / dt + 0.5 * drag).is_finite() && (1.0 / r).is_finite()
        };
        if forcing.density.is_none() && !usable(self.params.rho) {
            return Err(FluidError::BadParameter {
                name: "dt",
                value: dt,
                requirement: "such that rho/dt + drag/2 and 1/rho are finite",
            });
        }
        if let Some(r) = forcing.density {
            for d in 0..D {
                let rs = r.component(d).as_slice();
                if let Some(index) = rs.iter().position(|&v| !usable(v)) {
                    let value = rs[index];
                    return Err(FluidError::BadDensity {
                        axis: d,
                        index,
                        value,
                    });
                }
            }
        }
        let q_in = forcing.inflow.map_or(0.0, |b| b.net_inflow(&self.grid));
        let (s_sum, s_scale) = forcing.source.map_or((0.0, 0.0), |s| {
            let dv = self.grid.cell_volume();
            let abs: f64 = s.as_slice().iter().map(|v| v.abs()).sum();
            (s.sum() * dv, abs * dv)
        });
        if !(q_in.is_finite() && s_sum.is_finite() && s_scale.is_finite()) {
            return Err(FluidError::NonFinite {
                what: "source or inflow",
            });
        }
        if !self.any_outflow {
            let net = q_in - s_sum;
            let scale = s_scale + forcing.inflow.map_or(0.0, |b| b.abs_inflow(&self.grid));
            if net.abs() > SOURCE_BALANCE_TOLERANCE * scale.max(f64::MIN_POSITIVE) {
                return Err(if self.grid.is_periodic() {
                    FluidError::UnbalancedSource {
                        total: s_sum,
                        scale: s_scale,
                    }
                } else {
                    FluidError::UnbalancedFlux { net, scale }
                });
            }
        }
        Ok(())
    }
}

impl<const D: usize> FluidSolver<D> for MultigridSolver<D> {
    fn name(&self) -> &'static str {
        "multigrid projection"
    }

    fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    fn params(&self) -> &FluidParams {
        &self.params
    }

    /// The incremental scheme needs `p^{n-1/2}` every step, so the pressure is always updated;
    /// this switch has no effect here.
    fn set_pressure_output(&mut self, _on: bool) {}

    fn set_divergence_check(&mut self, on: bool) {
        self.check_div = on;
    }

    /// # Panics
    /// If a field of `state` or `forcing` does not match the solver grid.
    #[track_caller]
    fn step(
        &mut self,
        state: &mut FluidState<D>,
        forcing: &Forcing<'_, D>,
        dt: f64,
    ) -> Result<StepInfo, FluidError> {
        self.check_shapes(state, forcing);
        self.check_inputs(forcing, dt)?;
        self.set_coefficients(forcing.density, dt)?;
        let g = &self.grid;
        let (rho0, mu) = (self.params.rho, self.params.mu);
        let h2 = g.h() * g.h();

        // Advection at the half step.
        let form = self.params.advection.form();
        let mut advection_evaluations = 0;
        let adv_coef = match form {
            None => None,
            Some(form) => {
                advection(g, &state.u, form, &mut self.adv);
                advection_evaluations = 1;
                Some(match state.dt_prev {
                    Some(dt_prev) => (1.0 + 0.5 * dt / dt_prev, -0.5 * dt / dt_prev),
                    None => (1.0, 0.0),
                })
            }
        };

        // Step 1: the velocity right-hand sides and Helmholtz solves.
        gradient(g, &state.p, &mut self.grad);
        let mut linear_iterations = 0u32;
        for d in 0..D {
            let rho_d = forcing.density.map(|r| r.component(d).as_slice());
            let un = state.u.component(d).as_slice();
            let rhs = self.rhs.component_mut(d).as_mut_slice();
            // mu/2 L u^n (homogeneous closures; the inflow values are added below).
            if mu > 0.0 {
                self.velocity[d].apply_laplacian(un, rhs);
            } else {
                rhs.fill(0.0);
            }
            let gp = self.grad.component(d).as_slice();
            let f = forcing.force.map(|f| f.component(d).as_slice());
            let body = forcing.body[d];
            let drag_half = 0.5 * self.params.drag;
            for k in 0..rhs.len() {
                let rho = rho_d.map_or(rho0, |r| r[k]);
                let mut r = rhs[k] + (rho / dt - drag_half) * un[k] - gp[k] + body;
                if let Some((c0, c1)) = adv_coef {
                    let nh = c0 * self.adv.component(d).as_slice()[k]
                        + c1 * state.n_prev.component(d).as_slice()[k];
                    r -= rho * nh;
                }
                if let Some(f) = f {
                    r += f[k];
                }
                rhs[k] = r;
            }
            // Inflow faces: the explicit and implicit halves of the Laplacian both reach them.
            if mu > 0.0 {
                add_inflow_lifting(g, d, un, forcing.inflow, 0.5 * mu / h2, rhs);
            }
            let ustar = self.ustar.component_mut(d).as_mut_slice();
            if mu > 0.0 {
                ustar.copy_from_slice(un);
                let kind = SolveKind::Velocity(d);
                linear_iterations +=
                    self.velocity[d].solve(rhs, ustar, self.tolerance, kind)? as u32;
            } else {
                // Without viscosity the Helmholtz operator is the diagonal `a`.
                for k in 0..ustar.len() {
                    let rho = rho_d.map_or(rho0, |r| r[k]);
                    ustar[k] = rhs[k] / (rho / dt + drag_half);
                }
            }
            set_boundary_faces(g, d, forcing.inflow, ustar);
        }
        if form.is_some() {
            std::mem::swap(&mut self.adv, &mut state.n_prev);
            state.dt_prev = Some(dt);
        }

        // Step 2: the projection. The multigrid operator is -D beta G, so the sign flips.
        divergence(g, &self.ustar, &mut self.div);
        let idt = 1.0 / dt;
        let source = forcing.source.map(|s| s.as_slice());
        for (k, v) in self.div.as_mut_slice().iter_mut().enumerate() {
            let s = source.map_or(0.0, |s| s[k]);
            *v = -(*v - s) * idt;
        }
        self.phi.fill(0.0);
        let iters = self.pressure.solve(
            self.div.as_slice(),
            self.phi.as_mut_slice(),
            self.tolerance,
            SolveKind::Pressure,
        )?;
        linear_iterations += iters as u32;

        // Step 3: correct the velocity and the pressure.
        gradient(g, &self.phi, &mut self.grad);
        for d in 0..D {
            let rho_d = forcing.density.map(|r| r.component(d).as_slice());
            let gphi = self.grad.component(d).as_slice();
            let ustar = self.ustar.component(d).as_slice();
            let u = state.u.component_mut(d).as_mut_slice();
            for k in 0..u.len() {
                let rho = rho_d.map_or(rho0, |r| r[k]);
                u[k] = ustar[k] - dt / rho * gphi[k];
            }
        }
        for (p, phi) in state.p.as_mut_slice().iter_mut().zip(self.phi.as_slice()) {
            *p += phi;
        }
        if !self.any_outflow {
            let mean = state.p.sum() / g.cell_count() as f64;
            state.p.as_mut_slice().iter_mut().for_each(|p| *p -= mean);
        }

        let mut max_velocity = 0.0f64;
        let mut finite = true;
        for c in state.u.components() {
            for v in c.as_slice() {
                finite &= v.is_finite();
                max_velocity = max_velocity.max(v.abs());
            }
        }
        if !finite {
            return Err(FluidError::NonFinite { what: "velocity" });
        }
        let max_div = self.check_div.then(|| {
            divergence(g, &state.u, &mut self.div);
            let mut max_div = 0.0f64;
            for (k, v) in self.div.as_slice().iter().enumerate() {
                max_div = max_div.max((v - source.map_or(0.0, |s| s[k])).abs());
            }
            max_div
        });
        Ok(StepInfo {
            max_div,
            max_velocity,
            cfl: max_velocity * dt / g.h(),
            advection_evaluations,
            linear_iterations,
        })
    }
}

/// The faces of normal `d` on the two ends of axis `d`, with their sides (bounded axes only):
/// `(upper, side, face index along d)`.
fn boundary_sides<const D: usize>(
    grid: &Grid<D>,
    d: usize,
) -> impl Iterator<Item = (bool, Side, usize)> {
    let ends = match grid.boundary(d) {
        Boundary::Bounded { lower, upper } => Some([(false, lower, 0), (true, upper, grid.n()[d])]),
        _ => None,
    };
    ends.into_iter().flatten()
}

/// Writes the prescribed normal velocity into the boundary faces of normal `d` (walls: 0,
/// inflow: the given values; outflow faces are unknowns and are left alone).
fn set_boundary_faces<const D: usize>(
    grid: &Grid<D>,
    d: usize,
    inflow: Option<&BoundaryVelocity<D>>,
    u: &mut [f64],
) {
    let shape = grid.face_shape(d);
    for (upper, side, index) in boundary_sides(grid, d) {
        if !side.normal_velocity_prescribed() {
            continue;
        }
        let values = inflow.and_then(|b| b.plane(d, upper));
        for k in 0..crate::boundary::plane_len(grid, d) {
            let idx = plane_index(shape, d, index, k);
            u[linear_index(shape, idx)] = values.map_or(0.0, |v| v[k]);
        }
    }
}

/// Adds `c (u_b^n + u_b^{n+1})` at the faces next to each inflow face of normal `d`: the
/// inhomogeneous part of `mu/2 L` on both time levels, which the homogeneous multigrid
/// operator (boundary nodes taken as zero) leaves out. `un` holds `u_b^n` in its boundary
/// faces; `inflow` gives `u_b^{n+1}`.
fn add_inflow_lifting<const D: usize>(
    grid: &Grid<D>,
    d: usize,
    un: &[f64],
    inflow: Option<&BoundaryVelocity<D>>,
    c: f64,
    rhs: &mut [f64],
) {
    let shape = grid.face_shape(d);
    for (upper, side, index) in boundary_sides(grid, d) {
        if side != Side::Inflow {
            continue;
        }
        let next = if upper { index - 1 } else { index + 1 };
        let values = inflow.and_then(|b| b.plane(d, upper));
        for k in 0..crate::boundary::plane_len(grid, d) {
            let b = linear_index(shape, plane_index(shape, d, index, k));
            let i = linear_index(shape, plane_index(shape, d, next, k));
            rhs[i] += c * (un[b] + values.map_or(0.0, |v| v[k]));
        }
    }
}

fn transpose_result<T, const D: usize>(
    a: [Result<T, FluidError>; D],
) -> Result<[T; D], FluidError> {
    let v: Vec<T> = a.into_iter().collect::<Result<_, _>>()?;
    Ok(v.try_into().unwrap_or_else(|_| unreachable!()))
}
