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
//! With excess mass (see [`crate::mass`]) the density `rho = rho0 + S(X^{n+1/2}) M` is spread
//! at the half step and gravity adds `M g` to the Lagrangian force, or penalty ghost points
//! carry the mass and add `K (Y - X)`. On a bounded axis every structure point must keep the
//! kernel's clearance from the boundary (see [`ib_delta::check_clearance`]); a point that does
//! not stops the run with an error naming the structure, the point and the step.
//!
//! On a fully periodic grid nothing can carry the net weight of the excess mass, and the whole
//! system would accelerate forever; as in periodic sedimentation problems, the fluid then
//! feels the uniform body force `-(sum M) g / V` (the mean pressure gradient that supports the
//! suspension), so total momentum is conserved. With walls the walls carry the weight.
//!
//! Sources are spread at the half step, balanced by a uniform external sink; a pressure law
//! ([`crate::loads`]) reads the lagged pressure `p^{n-1/2}` at its source. Tracer markers
//! ([`crate::tracers`]) move by the same midpoint rule with no force. Only the stages in the
//! [`Plan`] run; [`StageCounts`] records how often each ran, so a test can prove that a
//! skipped stage never does.

use crate::cavity::Cavity;
use crate::loads::{Gauge, Meter, PointSource, reference_pressure};
use crate::mass::Mass;
use crate::plan::Plan;
use crate::tracers::Tracers;
use ib_delta::{KernelKind, interpolate_vector, spread_face, spread_vector};
use ib_grid::{CellField, FaceVector, Grid};
use ib_ns::{FluidError, FluidSolver, FluidState, Forcing, StepInfo};
use ib_structure::{Structure, TimeFunction};
use thiserror::Error;

mod access;
mod checkpoint;

/// A structure and its current configuration.
#[derive(Debug)]
pub struct Body<const D: usize> {
    /// The structure: topology and force models.
    pub structure: Structure<D>,
    /// Current positions X^n.
    pub x: Vec<[f64; D]>,
    /// Excess mass, if the structure is not neutrally buoyant.
    pub mass: Option<Mass<D>>,
    half: Vec<[f64; D]>,
    vel: Vec<[f64; D]>,
    force: Vec<[f64; D]>,
}

impl<const D: usize> Body<D> {
    /// A neutrally buoyant body at the structure's initial positions.
    pub fn new(structure: Structure<D>) -> Self {
        let x = structure.points().to_vec();
        let n = x.len();
        Self {
            structure,
            mass: None,
            half: x.clone(),
            x,
            vel: vec![[0.0; D]; n],
            force: vec![[0.0; D]; n],
        }
    }

    /// A body carrying excess mass.
    pub fn with_mass(structure: Structure<D>, mass: Mass<D>) -> Self {
        Self {
            mass: Some(mass),
            ..Self::new(structure)
        }
    }

    /// The positions at the last half step `X^{n-1/2}` (where the last forces were evaluated).
    pub fn half_positions(&self) -> &[[f64; D]] {
        &self.half
    }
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
    /// Spreadings of excess mass onto the grid (density builds).
    pub density: u64,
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
    /// A structure point came closer to a bounded side than the kernel allows.
    #[error("structure `{structure}` at step {step}: {source}")]
    Boundary {
        /// Structure name.
        structure: String,
        /// The step at which it happened.
        step: usize,
        /// Which point, where, and the clearance required.
        source: ib_delta::DeltaError,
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
    density: Option<FaceVector<D>>,
    /// The cavities' volumes at the start of the step (for the external sink's share).
    cavity_volumes: Vec<f64>,
}

/// A running simulation: grid, fluid, bodies, tracers, sources and the clock.
pub struct Simulation<const D: usize> {
    grid: Grid<D>,
    kernel: KernelKind,
    plan: Plan,
    solver: Box<dyn FluidSolver<D>>,
    fluid: FluidState<D>,
    bodies: Vec<Body<D>>,
    tracers: Tracers<D>,
    sources: Vec<PointSource<D>>,
    gauges: Vec<Gauge<D>>,
    meters: Vec<Meter<D>>,
    /// `int_0^t q dt` of each meter (trapezoidal in time, every step).
    meter_volumes: Vec<f64>,
    /// The flux of each meter at the current time (the left end of the next trapezoid).
    meter_fluxes: Vec<f64>,
    cavities: Vec<Cavity>,
    /// `int_0^t s_ext V_k dt` of each cavity: the volume the uniform external sink (density
    /// `s_ext = -sum_k Q_k / V_domain`) has added inside it (trapezoidal in time, every step).
    cavity_sink_volumes: Vec<f64>,
    /// Some source law reads the pressure: it is computed every step.
    pressure_every_step: bool,
    /// Whether the solver was last asked to compute the pressure.
    pressure_on: bool,
    pressure_requests: u64,
    body_force: [f64; D],
    gravity: [f64; D],
    weight_balance: [f64; D],
    rho0: f64,
    inflow: Vec<Inflow<D>>,
    boundary_velocity: Option<ib_ns::BoundaryVelocity<D>>,
    dt: f64,
    t: f64,
    step: usize,
    counts: StageCounts,
    last_info: Option<StepInfo>,
    /// The hash of the case it was built from (0 if built by hand).
    case_hash: u64,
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
    /// Structures, with their excess mass.
    pub bodies: Vec<Body<D>>,
    /// Tracer markers and their releases.
    pub tracers: Tracers<D>,
    /// Point sources with their laws.
    pub sources: Vec<PointSource<D>>,
    /// Pressure gauges.
    pub gauges: Vec<Gauge<D>>,
    /// Flow meters (a ring names its structure by its index in `bodies`).
    pub meters: Vec<Meter<D>>,
    /// Cavities whose volumes are diagnostics (a cavity names its structure by its index in
    /// `bodies`).
    pub cavities: Vec<Cavity>,
    /// Uniform body force density.
    pub body_force: [f64; D],
    /// Gravitational acceleration acting on the excess mass of the structures.
    pub gravity: [f64; D],
    /// Prescribed normal velocities of the inflow sides.
    pub inflow: Vec<Inflow<D>>,
    /// Time step.
    pub dt: f64,
}

/// A prescribed normal velocity on one inflow side: `u_axis = scale(t) profile(x)`.
pub struct Inflow<const D: usize> {
    /// The axis the side bounds.
    pub axis: usize,
    /// The upper (`true`) or lower end.
    pub upper: bool,
    /// The velocity component `u_axis` at a face centre, at full strength.
    pub profile: Box<dyn Fn([f64; D]) -> f64 + Send>,
    /// Time modulation of the profile.
    pub scale: TimeFunction,
}

impl<const D: usize> Simulation<D> {
    /// Starts a simulation at t = 0.
    pub fn new(s: Setup<D>) -> Self {
        let work = Workspace {
            force: FaceVector::zeros(&s.grid),
            u_old: FaceVector::zeros(&s.grid),
            source: (!s.sources.is_empty()).then(|| CellField::zeros(&s.grid)),
            density: s.plan.spread_mass.then(|| FaceVector::zeros(&s.grid)),
            cavity_volumes: vec![0.0; s.cavities.len()],
        };
        let boundary_velocity =
            (!s.inflow.is_empty()).then(|| ib_ns::BoundaryVelocity::zeros(&s.grid));
        let rho0 = s.solver.params().rho;
        let excess: f64 = s
            .bodies
            .iter()
            .filter_map(|b| b.mass.as_ref())
            .map(Mass::total)
            .sum();
        let volume: f64 = s.grid.lengths().iter().product();
        let weight_balance = std::array::from_fn(|d| {
            if s.grid.is_periodic() {
                -excess * s.gravity[d] / volume
            } else {
                0.0
            }
        });
        let meter_fluxes: Vec<f64> = s
            .meters
            .iter()
            .map(|m| m.flux(s.kernel, &s.grid, &s.fluid.u, &s.bodies))
            .collect();
        Self {
            meter_volumes: vec![0.0; meter_fluxes.len()],
            meter_fluxes,
            cavity_sink_volumes: vec![0.0; s.cavities.len()],
            cavities: s.cavities,
            weight_balance,
            rho0,
            gravity: s.gravity,
            inflow: s.inflow,
            boundary_velocity,
            grid: s.grid,
            kernel: s.kernel,
            plan: s.plan,
            solver: s.solver,
            fluid: s.fluid,
            bodies: s.bodies,
            tracers: s.tracers,
            pressure_every_step: s.sources.iter().any(|q| q.law.reads_pressure()),
            pressure_on: true,
            pressure_requests: 0,
            sources: s.sources,
            gauges: s.gauges,
            meters: s.meters,
            body_force: s.body_force,
            dt: s.dt,
            t: 0.0,
            step: 0,
            counts: StageCounts::default(),
            last_info: None,
            case_hash: 0,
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
        self.tracers.positions()
    }

    /// Number of tracer markers dropped so far at outflow sides.
    pub fn tracers_dropped(&self) -> usize {
        self.tracers.dropped()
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
    /// depend on it, so a driver turns it off between outputs). A source law that reads the
    /// pressure keeps it on every step whatever is asked here.
    pub fn set_pressure_output(&mut self, on: bool) {
        self.pressure_on = on || self.pressure_every_step;
        self.solver.set_pressure_output(self.pressure_on);
    }

    /// Whether the next steps measure `max |D u - s|` into the step info (on at the start).
    /// It is a diagnostic that changes nothing in the run, so a driver turns it off between
    /// the steps whose diagnostics it writes.
    pub fn set_divergence_check(&mut self, on: bool) {
        self.solver.set_divergence_check(on);
    }

    /// Whether the next steps are output steps: on, they compute the pressure and measure the
    /// divergence; off (between outputs) they skip both where they can
    /// ([`set_pressure_output`](Self::set_pressure_output),
    /// [`set_divergence_check`](Self::set_divergence_check)). The velocity and the structures
    /// are the same either way.
    pub fn set_output_step(&mut self, on: bool) {
        self.set_pressure_output(on);
        self.set_divergence_check(on);
    }

    /// Total excess mass of all structures.
    pub fn excess_mass(&self) -> f64 {
        self.bodies
            .iter()
            .filter_map(|b| b.mass.as_ref())
            .map(Mass::total)
            .sum()
    }

    /// Total elastic energy of all structures at the current positions and time.
    pub fn elastic_energy(&self) -> f64 {
        // A fold from +0 (an empty `sum` of floats is -0, which prints as "-0").
        self.bodies
            .iter()
            .map(|b| b.structure.energy(&b.x, self.t))
            .fold(0.0, |a, e| a + e)
    }

    /// The sum over all points of the Lagrangian force spread in the last step (elastic,
    /// tethers, gravity on the excess mass, penalty), per axis: the net force on the fluid
    /// besides the body force. Internal elastic forces cancel in it, so with massless
    /// structures it is the pull of the tethers.
    pub fn net_lagrangian_force(&self) -> [f64; D] {
        let mut total = [0.0; D];
        for f in self.bodies.iter().flat_map(|b| &b.force) {
            for d in 0..D {
                total[d] += f[d];
            }
        }
        total
    }

    /// Advances one time step.
    pub fn step(&mut self) -> Result<StepInfo, StepError> {
        let _span = tracing::debug_span!("ib_step", step = self.step).entered();
        let (dt, t_half) = (self.dt, self.t + 0.5 * self.dt);
        let grid = &self.grid;
        let kernel = self.kernel;
        // The cavities' volumes at t^n, for the external sink's share inside them.
        let sink_in_cavities = self.work.source.is_some() && !self.cavities.is_empty();
        if sink_in_cavities {
            for (v, c) in self.work.cavity_volumes.iter_mut().zip(&self.cavities) {
                *v = c.volume(&self.bodies);
            }
        }
        // 1. Half step of the Lagrangian points with J(X^n) u^n.
        let moving = !self.bodies.is_empty() || !self.tracers.is_idle();
        let bounded = !grid.is_periodic();
        if moving {
            let _s = tracing::trace_span!("interpolate_n").entered();
            for b in &mut self.bodies {
                if bounded {
                    check_clearance(grid, kernel, b, &b.x, self.step)?;
                }
                interpolate_vector(kernel, grid, &self.fluid.u, &b.x, &mut b.vel);
                advance(&mut b.half, &b.x, &b.vel, 0.5 * dt);
                if bounded {
                    check_clearance(grid, kernel, b, &b.half, self.step)?;
                }
            }
            self.tracers.half_step(grid, kernel, &self.fluid.u, dt);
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
                match b.mass.as_mut() {
                    None => {}
                    Some(Mass::Spread { masses }) => {
                        for (f, m) in b.force.iter_mut().zip(masses.iter()) {
                            for d in 0..D {
                                f[d] += m * self.gravity[d];
                            }
                        }
                    }
                    Some(Mass::Penalty(p)) => {
                        p.predict(dt);
                        p.accumulate_force(&b.half, &mut b.force);
                        p.finish(&b.half, self.gravity, dt);
                    }
                }
                spread_vector(kernel, grid, &b.half, &b.force, &mut self.work.force);
            }
            self.counts.spread += 1;
        }
        // The density of the excess mass at the half step.
        if let Some(rho) = self.work.density.as_mut() {
            let _s = tracing::trace_span!("density").entered();
            rho.fill(self.rho0);
            for b in &self.bodies {
                if let Some(Mass::Spread { masses }) = &b.mass {
                    for d in 0..D {
                        spread_face(kernel, grid, &b.half, masses, rho.component_mut(d));
                    }
                }
            }
            self.counts.density += 1;
        }
        // Inflow velocities at the end of the step.
        if let Some(bv) = self.boundary_velocity.as_mut() {
            let t_next = self.t + dt;
            for inflow in &self.inflow {
                let c = inflow.scale.eval(t_next);
                bv.set_fn(grid, inflow.axis, inflow.upper, |x| c * (inflow.profile)(x));
            }
        }
        // 3. Sources at the half step, balanced by a uniform external sink; pressure laws read
        //    the lagged pressure p^{n-1/2} relative to the mean (see `crate::loads`).
        let mut sink = 0.0;
        if let Some(s) = self.work.source.as_mut() {
            let _s = tracing::trace_span!("sources").entered();
            s.fill(0.0);
            let mut total = 0.0;
            let p = &self.fluid.p;
            let p_ref = if self.pressure_every_step {
                reference_pressure(p)
            } else {
                0.0
            };
            for src in &mut self.sources {
                let p_src = if src.law.reads_pressure() {
                    src.read_pressure(kernel, grid, p, p_ref)
                } else {
                    0.0
                };
                let q = src.next_strength(p_src, t_half, dt);
                total += q;
                src.spread(kernel, grid, q, s);
            }
            sink = total / (grid.cell_count() as f64 * grid.cell_volume());
            for v in s.as_mut_slice() {
                *v -= sink;
            }
            self.counts.sources += 1;
        }
        // 4. The fluid step.
        if moving {
            self.work.u_old.assign(&self.fluid.u);
        }
        let info = {
            let _s = tracing::trace_span!("fluid").entered();
            let forcing = Forcing {
                force: (!self.bodies.is_empty()).then_some(&self.work.force),
                body: std::array::from_fn(|d| self.body_force[d] + self.weight_balance[d]),
                source: self.work.source.as_ref(),
                density: self.work.density.as_ref(),
                inflow: self.boundary_velocity.as_ref(),
            };
            // A velocity the solver found non-finite is the run's blow-up, not a refusal of
            // its input: reported as such, so that the driver diagnoses it (`crate::blowup`).
            self.solver
                .step(&mut self.fluid, &forcing, dt)
                .map_err(|e| match e {
                    FluidError::NonFinite { what: "velocity" } => StepError::NonFiniteVelocity {
                        step: self.step + 1,
                        t: (self.step + 1) as f64 * dt,
                    },
                    e => StepError::Fluid(e),
                })?
        };
        self.counts.fluid += 1;
        self.pressure_requests += u64::from(self.pressure_on);
        self.counts.advection += u64::from(info.advection_evaluations);
        // 5. Full step of the points with J(X^{n+1/2}) (u^n + u^{n+1})/2.
        if moving {
            let _s = tracing::trace_span!("interpolate_half").entered();
            let u_old = &mut self.work.u_old;
            average_into(u_old, &self.fluid.u);
            let u_mid: &FaceVector<D> = u_old;
            for b in &mut self.bodies {
                interpolate_vector(kernel, grid, u_mid, &b.half, &mut b.vel);
                for (x, v) in b.x.iter_mut().zip(&b.vel) {
                    for d in 0..D {
                        x[d] += dt * v[d];
                    }
                }
            }
            let t_end = (self.step + 1) as f64 * dt;
            self.tracers.full_step(grid, kernel, u_mid, dt, t_end);
            self.counts.interpolate += 1;
        }
        self.step += 1;
        self.t = self.step as f64 * dt;
        self.check_finite()?;
        for (k, m) in self.meters.iter().enumerate() {
            let q = m.flux(kernel, &self.grid, &self.fluid.u, &self.bodies);
            self.meter_volumes[k] += 0.5 * dt * (self.meter_fluxes[k] + q);
            self.meter_fluxes[k] = q;
        }
        if sink_in_cavities {
            let before = &self.work.cavity_volumes;
            for (k, c) in self.cavities.iter().enumerate() {
                let v1 = c.volume(&self.bodies);
                self.cavity_sink_volumes[k] -= 0.5 * dt * sink * (before[k] + v1);
            }
        }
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
            .positions()
            .iter()
            .position(|x| x.iter().any(|v| !v.is_finite()))
        {
            return Err(StepError::NonFinitePoint {
                structure: "tracers".into(),
                point,
                step: self.step,
            });
        }
        // The velocity needs no pass here: both solvers check it while they write it.
        Ok(())
    }
}

/// Refuses a configuration of `b` with a point too close to a bounded side.
fn check_clearance<const D: usize>(
    grid: &Grid<D>,
    kernel: KernelKind,
    b: &Body<D>,
    x: &[[f64; D]],
    step: usize,
) -> Result<(), StepError> {
    ib_delta::check_clearance(kernel, grid, x).map_err(|source| StepError::Boundary {
        structure: b.structure.name().to_string(),
        step,
        source,
    })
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
        ib_grid::par::zip_blocks_mut(a.component_mut(d).as_mut_slice(), bs, |a, b| {
            for (x, y) in a.iter_mut().zip(b) {
                *x = 0.5 * (*x + y);
            }
        });
    }
}
