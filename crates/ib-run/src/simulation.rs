//! The immersed boundary time step (formally second order; Peskin 2002, Lai & Peskin 2000):
//!
//! ```text
//! X^{n+1/2} = X^n + dt/2 J(X^n) u^n
//! F^{n+1/2} = F(X^{n+1/2}, t^{n+1/2});   f = S(X^{n+1/2}) F^{n+1/2}
//! fluid:      rho ((u^{n+1} - u^n)/dt + N^{n+1/2}) + G p = mu L (u^{n+1} + u^n)/2 + f + body,
//!             D u^{n+1} = s^{n+1/2}
//! X^{n+1} = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1})/2
//! ```
//!
//! Tracer markers move by the same midpoint rule with no force. Only the stages in the
//! [`Plan`] run; [`StageCounts`] records how often each ran, so a test can prove that a
//! skipped stage never does.

use crate::plan::Plan;
use ib_delta::{KernelKind, interpolate_vector, spread_cell, spread_vector};
use ib_grid::{CellField, FaceVector, Grid};
use ib_ns::{FluidError, FluidSolver, FluidState, Forcing, StepInfo};
use ib_structure::{Structure, TimeFunction};
use thiserror::Error;

/// A structure and its current configuration.
#[derive(Debug)]
pub struct Body<const D: usize> {
    /// The structure: topology and force models.
    pub structure: Structure<D>,
    /// Current positions X^n.
    pub x: Vec<[f64; D]>,
    half: Vec<[f64; D]>,
    vel: Vec<[f64; D]>,
    force: Vec<[f64; D]>,
}

impl<const D: usize> Body<D> {
    /// A body at the structure's initial positions.
    pub fn new(structure: Structure<D>) -> Self {
        let x = structure.points().to_vec();
        let n = x.len();
        Self {
            structure,
            half: x.clone(),
            x,
            vel: vec![[0.0; D]; n],
            force: vec![[0.0; D]; n],
        }
    }
}

/// A point source of fluid volume.
#[derive(Clone, Debug)]
pub struct PointSource<const D: usize> {
    /// Name for logs.
    pub name: String,
    /// Position.
    pub position: [f64; D],
    /// Strength Q(t) (volume per unit time).
    pub strength: TimeFunction,
}

/// How many times each optional stage has run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StageCounts {
    /// Velocity interpolations to Lagrangian points (structures and tracers).
    pub interpolate: u64,
    /// Force evaluations plus spreading.
    pub spread: u64,
    /// Source field constructions.
    pub sources: u64,
    /// Evaluations of the advection term, as the fluid solver reports them.
    pub advection: u64,
    /// Fluid steps.
    pub fluid: u64,
}

/// Why a step failed.
#[derive(Debug, Error)]
pub enum StepError {
    /// The fluid solver refused or failed.
    #[error("fluid solver: {0}")]
    Fluid(#[from] FluidError),
    /// A Lagrangian position became NaN or infinite.
    #[error("structure `{structure}` point {point} is not finite at step {step}")]
    NonFinitePoint {
        /// Structure name (or "tracers").
        structure: String,
        /// Point index.
        point: usize,
        /// The step that produced it.
        step: usize,
    },
    /// The fluid velocity became NaN or infinite.
    #[error("the fluid velocity is not finite after step {step} (t = {t})")]
    NonFiniteVelocity {
        /// The step.
        step: usize,
        /// The time.
        t: f64,
    },
}

/// Per-step temporaries, allocated once.
#[derive(Debug)]
struct Workspace<const D: usize> {
    force: FaceVector<D>,
    u_old: FaceVector<D>,
    source: Option<CellField<D>>,
    tracer_half: Vec<[f64; D]>,
    tracer_vel: Vec<[f64; D]>,
}

/// A running simulation: grid, fluid, bodies, tracers, sources and the clock.
pub struct Simulation<const D: usize> {
    grid: Grid<D>,
    kernel: KernelKind,
    plan: Plan,
    solver: Box<dyn FluidSolver<D>>,
    fluid: FluidState<D>,
    bodies: Vec<Body<D>>,
    tracers: Vec<[f64; D]>,
    sources: Vec<PointSource<D>>,
    body_force: [f64; D],
    dt: f64,
    t: f64,
    step: usize,
    counts: StageCounts,
    last_info: Option<StepInfo>,
    work: Workspace<D>,
}

/// Everything needed to start a simulation.
pub struct Setup<const D: usize> {
    /// The grid.
    pub grid: Grid<D>,
    /// The kernel.
    pub kernel: KernelKind,
    /// The plan.
    pub plan: Plan,
    /// The fluid solver.
    pub solver: Box<dyn FluidSolver<D>>,
    /// The initial fluid state.
    pub fluid: FluidState<D>,
    /// Structures.
    pub structures: Vec<Structure<D>>,
    /// Tracer markers.
    pub tracers: Vec<[f64; D]>,
    /// Point sources.
    pub sources: Vec<PointSource<D>>,
    /// Uniform body force density.
    pub body_force: [f64; D],
    /// Time step.
    pub dt: f64,
}

impl<const D: usize> Simulation<D> {
    /// Starts a simulation at t = 0.
    pub fn new(s: Setup<D>) -> Self {
        let work = Workspace {
            force: FaceVector::zeros(&s.grid),
            u_old: FaceVector::zeros(&s.grid),
            source: (!s.sources.is_empty()).then(|| CellField::zeros(&s.grid)),
            tracer_half: s.tracers.clone(),
            tracer_vel: vec![[0.0; D]; s.tracers.len()],
        };
        Self {
            grid: s.grid,
            kernel: s.kernel,
            plan: s.plan,
            solver: s.solver,
            fluid: s.fluid,
            bodies: s.structures.into_iter().map(Body::new).collect(),
            tracers: s.tracers,
            sources: s.sources,
            body_force: s.body_force,
            dt: s.dt,
            t: 0.0,
            step: 0,
            counts: StageCounts::default(),
            last_info: None,
            work,
        }
    }

    /// The grid.
    pub fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The fluid state (u^n and the last pressure).
    pub fn fluid(&self) -> &FluidState<D> {
        &self.fluid
    }

    /// The fluid solver.
    pub fn solver(&self) -> &dyn FluidSolver<D> {
        self.solver.as_ref()
    }

    /// Structures and their current positions.
    pub fn bodies(&self) -> &[Body<D>] {
        &self.bodies
    }

    /// Tracer marker positions.
    pub fn tracers(&self) -> &[[f64; D]] {
        &self.tracers
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Steps taken.
    pub fn step_index(&self) -> usize {
        self.step
    }

    /// Time step.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// How often each stage has run.
    pub fn stage_counts(&self) -> StageCounts {
        self.counts
    }

    /// What the fluid solver reported for the last step.
    pub fn last_step_info(&self) -> Option<&StepInfo> {
        self.last_info.as_ref()
    }

    /// Whether the next steps compute the pressure (on at the start; the velocity does not
    /// depend on it, so a driver turns it off between outputs).
    pub fn set_pressure_output(&mut self, on: bool) {
        self.solver.set_pressure_output(on);
    }

    /// Total elastic energy of all structures at the current positions and time.
    pub fn elastic_energy(&self) -> f64 {
        self.bodies
            .iter()
            .map(|b| b.structure.energy(&b.x, self.t))
            .sum()
    }

    /// Advances one time step.
    pub fn step(&mut self) -> Result<StepInfo, StepError> {
        let _span = tracing::debug_span!("ib_step", step = self.step).entered();
        let (dt, t_half) = (self.dt, self.t + 0.5 * self.dt);
        let grid = &self.grid;
        let kernel = self.kernel;
        // 1. Half step of the Lagrangian points with J(X^n) u^n.
        let moving = !self.bodies.is_empty() || !self.tracers.is_empty();
        if moving {
            let _s = tracing::trace_span!("interpolate_n").entered();
            for b in &mut self.bodies {
                interpolate_vector(kernel, grid, &self.fluid.u, &b.x, &mut b.vel);
                advance(&mut b.half, &b.x, &b.vel, 0.5 * dt);
            }
            if !self.tracers.is_empty() {
                interpolate_vector(
                    kernel,
                    grid,
                    &self.fluid.u,
                    &self.tracers,
                    &mut self.work.tracer_vel,
                );
                advance(
                    &mut self.work.tracer_half,
                    &self.tracers,
                    &self.work.tracer_vel,
                    0.5 * dt,
                );
            }
            self.counts.interpolate += 1;
        }
        // 2. Forces at the half step, spread to the grid.
        if !self.bodies.is_empty() {
            let _s = tracing::trace_span!("force_spread").entered();
            self.work.force.fill(0.0);
            for b in &mut self.bodies {
                for f in &mut b.force {
                    *f = [0.0; D];
                }
                b.structure.accumulate_force(&b.half, t_half, &mut b.force);
                spread_vector(kernel, grid, &b.half, &b.force, &mut self.work.force);
            }
            self.counts.spread += 1;
        }
        // 3. Sources at the half step, balanced by a uniform external sink.
        if let Some(s) = self.work.source.as_mut() {
            let _s = tracing::trace_span!("sources").entered();
            s.fill(0.0);
            let mut total = 0.0;
            for src in &self.sources {
                let q = src.strength.eval(t_half);
                total += q;
                spread_cell(kernel, grid, &[src.position], &[q], s);
            }
            let sink = total / (grid.cell_count() as f64 * grid.cell_volume());
            for v in s.as_mut_slice() {
                *v -= sink;
            }
            self.counts.sources += 1;
        }
        // 4. The fluid step.
        if moving {
            self.work.u_old.clone_from(&self.fluid.u);
        }
        let info = {
            let _s = tracing::trace_span!("fluid").entered();
            let forcing = Forcing {
                force: (!self.bodies.is_empty()).then_some(&self.work.force),
                body: self.body_force,
                source: self.work.source.as_ref(),
            };
            self.solver.step(&mut self.fluid, &forcing, dt)?
        };
        self.counts.fluid += 1;
        self.counts.advection += u64::from(info.advection_evaluations);
        // 5. Full step of the points with J(X^{n+1/2}) (u^n + u^{n+1})/2.
        if moving {
            let _s = tracing::trace_span!("interpolate_half").entered();
            average_into(&mut self.work.u_old, &self.fluid.u);
            let u_mid = &self.work.u_old;
            for b in &mut self.bodies {
                interpolate_vector(kernel, grid, u_mid, &b.half, &mut b.vel);
                for (x, v) in b.x.iter_mut().zip(&b.vel) {
                    for d in 0..D {
                        x[d] += dt * v[d];
                    }
                }
            }
            if !self.tracers.is_empty() {
                interpolate_vector(
                    kernel,
                    grid,
                    u_mid,
                    &self.work.tracer_half,
                    &mut self.work.tracer_vel,
                );
                for (x, v) in self.tracers.iter_mut().zip(&self.work.tracer_vel) {
                    for d in 0..D {
                        x[d] += dt * v[d];
                    }
                }
            }
            self.counts.interpolate += 1;
        }
        self.step += 1;
        self.t = self.step as f64 * dt;
        self.check_finite()?;
        self.last_info = Some(info);
        Ok(info)
    }

    fn check_finite(&self) -> Result<(), StepError> {
        for b in &self.bodies {
            if let Some(point) = b.x.iter().position(|x| x.iter().any(|v| !v.is_finite())) {
                return Err(StepError::NonFinitePoint {
                    structure: b.structure.name().to_string(),
                    point,
                    step: self.step,
                });
            }
        }
        if let Some(point) = self
            .tracers
            .iter()
            .position(|x| x.iter().any(|v| !v.is_finite()))
        {
            return Err(StepError::NonFinitePoint {
                structure: "tracers".into(),
                point,
                step: self.step,
            });
        }
        if !self.fluid.u.max_abs().is_finite() {
            return Err(StepError::NonFiniteVelocity {
                step: self.step,
                t: self.t,
            });
        }
        Ok(())
    }
}

/// `out = x + a v`, point by point.
fn advance<const D: usize>(out: &mut [[f64; D]], x: &[[f64; D]], v: &[[f64; D]], a: f64) {
    for ((o, x), v) in out.iter_mut().zip(x).zip(v) {
        for d in 0..D {
            o[d] = x[d] + a * v[d];
        }
    }
}

/// `a = (a + b) / 2`, component by component.
fn average_into<const D: usize>(a: &mut FaceVector<D>, b: &FaceVector<D>) {
    for d in 0..D {
        let bs = b.component(d).as_slice();
        for (x, y) in a.component_mut(d).as_mut_slice().iter_mut().zip(bs) {
            *x = 0.5 * (*x + y);
        }
    }
}
