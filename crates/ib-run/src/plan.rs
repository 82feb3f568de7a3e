//! The scene plan: the stages a case needs, decided once before the first step.
//!
//! Only planned stages are built and run: without structures there is no spreading or
//! interpolation, a Stokes case computes no advection, a case without sources builds no source
//! field, the periodic FFT solver computes the pressure only at outputs unless a source law
//! reads it every step, and so on. The plan is logged at the start of a run and printed by
//! `ib run`.

use crate::case::{
    Case, ForceSpec, MassMethod, MeterSpec, SolverChoice, SourceLawSpec, SourceSpec,
    shape_point_count, sides, spreads_mass,
};
use crate::stability::DtCheck;
use ib_delta::KernelKind;
use ib_ns::Advection;
use std::fmt;

/// The fluid solver the plan picked, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FluidSolverKind {
    /// Uniform density, every axis periodic: the whole step is diagonal in Fourier space.
    PeriodicFft,
    /// Walls or a spread (variable) density: projection with multigrid-preconditioned
    /// Krylov solves.
    Multigrid,
}

/// When the fluid pressure is computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PressureSchedule {
    /// Only at output steps (diagnostics and VTK files, gauges): the velocity does not depend
    /// on it, and the periodic FFT solver skips its inverse transform in between.
    AtOutputs,
    /// Every step, for the reason given.
    EveryStep(&'static str),
}

/// One structure in the plan.
#[derive(Clone, Debug, PartialEq)]
pub struct StructurePlan {
    /// Name.
    pub name: String,
    /// Number of Lagrangian points.
    pub points: usize,
    /// Force model names.
    pub models: Vec<&'static str>,
    /// How its excess mass is modelled (`None`: neutrally buoyant).
    pub mass: Option<&'static str>,
}

/// The stages a case runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Dimension (2 or 3).
    pub dimension: usize,
    /// Cells per axis.
    pub cells: Vec<usize>,
    /// Fluid solver.
    pub solver: FluidSolverKind,
    /// Why that solver.
    pub solver_reason: String,
    /// Advection scheme (None: Stokes, the advection stage is skipped).
    pub advection: Advection,
    /// Kernel (used only if something is spread or interpolated).
    pub kernel: KernelKind,
    /// Structures (empty: no force spreading, no interpolation of structure velocities).
    pub structures: Vec<StructurePlan>,
    /// Whether excess mass is spread onto the grid (false: no density work at all).
    pub spread_mass: bool,
    /// Boundary of each axis, as text (`periodic`, `NoSlip/NoSlip`...).
    pub boundaries: Vec<String>,
    /// Whether a linear drag acts on the fluid.
    pub drag: bool,
    /// Whether gravity acts on excess mass (some structure has mass and gravity is nonzero).
    pub gravity: bool,
    /// Number of point sources (0: no source field is built; div u = 0).
    pub sources: usize,
    /// Each source as `NAME: law` (see [`crate::loads`]).
    pub source_laws: Vec<String>,
    /// When the pressure is computed.
    pub pressure: PressureSchedule,
    /// Gauge names (diagnostics columns `p_NAME`).
    pub gauges: Vec<String>,
    /// Each meter as `NAME: surface` (diagnostics columns `q_NAME`).
    pub meters: Vec<String>,
    /// Number of tracer markers (0: no tracer interpolation).
    pub tracers: usize,
    /// Markers released per burst, summed over the `Bursts` tracer specs (0: none).
    pub tracer_bursts: usize,
    /// Whether a uniform body force acts.
    pub body_force: bool,
    /// Number of time steps.
    pub steps: usize,
    /// Steps between outputs.
    pub output_interval: usize,
    /// Whether VTK files are written.
    pub vtk: bool,
    /// Steps between VTK outputs.
    pub vtk_interval: usize,
    /// The time step against the explicit elastic estimate (`None` without stiff structures).
    pub time_step: Option<DtCheck>,
}

impl Plan {
    /// Decides the plan of a checked case. A `heart` section is built to list its parts,
    /// loads and meters (if it cannot be built, the plan lists none of them; the build then
    /// reports why).
    pub fn new(case: &Case) -> Self {
        let heart = case
            .heart
            .as_ref()
            .and_then(|spec| crate::heart::expand(spec, case, 0).ok());
        match heart {
            None => Self::of(
                case,
                Vec::new(),
                crate::stability::check_with_heart(case, &[]),
            ),
            Some(e) => {
                let parts = e
                    .bodies
                    .iter()
                    .map(|b| StructurePlan {
                        name: b.structure.name().to_string(),
                        points: b.structure.len(),
                        models: b.structure.models().iter().map(|m| m.name()).collect(),
                        mass: None,
                    })
                    .collect();
                let time_step = crate::stability::check_with_heart(case, &e.bodies);
                Self::of(&e.with_loads(case), parts, time_step)
            }
        }
    }

    /// The plan of a case whose loads include the heart's, with the heart's parts.
    fn of(case: &Case, heart_parts: Vec<StructurePlan>, time_step: Option<DtCheck>) -> Self {
        let mut structures: Vec<StructurePlan> = case
            .structures
            .iter()
            .map(|s| StructurePlan {
                name: s.name.clone(),
                points: shape_point_count(&s.shape),
                models: s
                    .forces
                    .iter()
                    .map(|f| match f {
                        ForceSpec::Springs { .. } => "springs",
                        ForceSpec::Beams { .. } => "beams",
                        ForceSpec::Tethers { .. } => "tethers",
                    })
                    .collect(),
                mass: s.mass.as_ref().map(|m| match m.method {
                    MassMethod::Spread => "mass spread onto the grid",
                    MassMethod::Penalty { .. } => "mass on penalty ghost points",
                }),
            })
            .collect();
        structures.extend(heart_parts);
        let tracers = case
            .tracers
            .iter()
            .map(|t| match t {
                crate::case::TracerSpec::Line { points, .. } => *points,
                crate::case::TracerSpec::Bursts { .. } => 0,
                crate::case::TracerSpec::Lattice { counts, .. } => counts.iter().product(),
            })
            .sum();
        let tracer_bursts = case
            .tracers
            .iter()
            .map(|t| match t {
                crate::case::TracerSpec::Bursts { points, .. } => *points,
                _ => 0,
            })
            .sum();
        let d = case.dimension();
        let boundaries: Vec<String> = (0..d)
            .map(|a| match sides(case, a) {
                None => "periodic".to_string(),
                Some((l, u)) => format!("{l:?}/{u:?}"),
            })
            .collect();
        let bounded = (0..d).any(|a| sides(case, a).is_some());
        let spread_mass = spreads_mass(case);
        let (solver, solver_reason) = match case.fluid.solver {
            SolverChoice::Auto if !bounded && !spread_mass => (
                FluidSolverKind::PeriodicFft,
                "every axis is periodic and the density is uniform (no structure spreads mass)"
                    .to_string(),
            ),
            SolverChoice::Auto => (
                FluidSolverKind::Multigrid,
                match (bounded, spread_mass) {
                    (true, true) => "the grid has walls and a structure spreads mass",
                    (true, false) => "the grid has a bounded axis, where the FFT does not apply",
                    _ => "a structure spreads its mass, so the density varies",
                }
                .to_string(),
            ),
            SolverChoice::PeriodicFft => (
                FluidSolverKind::PeriodicFft,
                "asked for by the case".to_string(),
            ),
            SolverChoice::Multigrid => (
                FluidSolverKind::Multigrid,
                "asked for by the case".to_string(),
            ),
        };
        let has_mass = case.structures.iter().any(|s| s.mass.is_some());
        let pressure = if case.sources.iter().any(|s| s.law.is_some()) {
            PressureSchedule::EveryStep("pressure-law sources read the lagged pressure p^{n-1/2}")
        } else if solver == FluidSolverKind::Multigrid {
            PressureSchedule::EveryStep("the multigrid projection is incremental in the pressure")
        } else {
            PressureSchedule::AtOutputs
        };
        Self {
            dimension: case.dimension(),
            cells: case.grid.cells.clone(),
            solver,
            solver_reason,
            boundaries,
            drag: case.fluid.drag.get() > 0.0,
            gravity: has_mass && case.gravity.iter().any(|g| *g != 0.0),
            advection: case.fluid.advection,
            kernel: case.kernel,
            structures,
            spread_mass,
            sources: case.sources.len(),
            source_laws: case.sources.iter().map(source_law).collect(),
            pressure,
            gauges: case.gauges.iter().map(|g| g.name.clone()).collect(),
            meters: case.meters.iter().map(meter).collect(),
            tracers,
            tracer_bursts,
            body_force: case.body_force.iter().any(|v| *v != 0.0),
            steps: case.steps(),
            output_interval: case.output.interval.max(1),
            vtk: case.output.vtk,
            vtk_interval: case
                .output
                .vtk_interval
                .unwrap_or(case.output.interval)
                .max(1),
            time_step,
        }
    }

    /// True if anything is spread to or interpolated from the grid for structures.
    pub fn has_structures(&self) -> bool {
        !self.structures.is_empty()
    }

    /// True if the advection term is computed.
    pub fn advects(&self) -> bool {
        self.advection != Advection::None
    }
}

fn source_law(s: &SourceSpec) -> String {
    let coupling = s.coupling.unwrap_or_default();
    let law = match &s.law {
        None => "prescribed Q(t)".to_string(),
        Some(SourceLawSpec::Reservoir { resistance, .. }) => {
            format!(
                "Reservoir (R = {}), {coupling:?} coupling",
                resistance.get()
            )
        }
        Some(SourceLawSpec::Windkessel {
            proximal_resistance,
            distal_resistance,
            compliance,
            ..
        }) => format!(
            "Windkessel (R_p = {}, R_d = {}, C = {}), {coupling:?} coupling",
            proximal_resistance.get(),
            distal_resistance.get(),
            compliance.get()
        ),
    };
    match s.radius {
        Some(r) => format!(
            "{}: {law}, spread over a ball of radius {}",
            s.name,
            r.get()
        ),
        None => format!("{}: {law}", s.name),
    }
}

fn meter(m: &MeterSpec) -> String {
    match m {
        MeterSpec::Disc { name, radius, .. } => format!("{name}: Disc (radius {})", radius.get()),
        MeterSpec::Ring {
            name,
            structure,
            points,
        } => format!(
            "{name}: Ring on `{structure}` ({} points, moving with it)",
            points.len()
        ),
    }
}

fn on(b: bool) -> &'static str {
    if b { "yes" } else { "skipped" }
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let cells: Vec<String> = self.cells.iter().map(|n| n.to_string()).collect();
        writeln!(f, "plan: {}D, grid {}", self.dimension, cells.join(" x "))?;
        writeln!(f, "  boundaries     {}", self.boundaries.join(", "))?;
        writeln!(
            f,
            "  fluid solver   {:?} ({})",
            self.solver, self.solver_reason
        )?;
        writeln!(
            f,
            "  advection      {}",
            if self.advects() {
                format!("{:?}", self.advection)
            } else {
                "skipped (Stokes)".into()
            }
        )?;
        if self.structures.is_empty() {
            writeln!(
                f,
                "  structures     none: spreading and interpolation skipped"
            )?;
        } else {
            writeln!(
                f,
                "  structures     {} (kernel {:?})",
                self.structures.len(),
                self.kernel
            )?;
            for s in &self.structures {
                writeln!(
                    f,
                    "    {:<12} {} points, {}{}",
                    s.name,
                    s.points,
                    s.models.join(" + "),
                    s.mass.map_or(String::new(), |m| format!(", {m}"))
                )?;
            }
        }
        writeln!(f, "  mass spreading {}", on(self.spread_mass))?;
        writeln!(
            f,
            "  sources        {}",
            if self.sources > 0 {
                format!(
                    "{} sources + uniform external sink (load pressures relative to the mean pressure)",
                    self.sources
                )
            } else {
                "skipped".into()
            }
        )?;
        for s in &self.source_laws {
            writeln!(f, "    {s}")?;
        }
        writeln!(
            f,
            "  pressure       {}",
            match self.pressure {
                PressureSchedule::AtOutputs => "at outputs only".to_string(),
                PressureSchedule::EveryStep(why) => format!("every step ({why})"),
            }
        )?;
        writeln!(
            f,
            "  gauges         {}",
            if self.gauges.is_empty() {
                "none".to_string()
            } else {
                format!("{} (read at outputs)", self.gauges.join(", "))
            }
        )?;
        writeln!(
            f,
            "  meters         {}",
            if self.meters.is_empty() {
                "none".to_string()
            } else {
                self.meters.join("; ")
            }
        )?;
        writeln!(
            f,
            "  tracers        {}",
            match (self.tracers, self.tracer_bursts) {
                (0, 0) => "skipped".into(),
                (n, 0) => format!("{n} markers"),
                (n, b) => format!("{n} markers, bursts of {b} (dropped at outflow sides)"),
            }
        )?;
        writeln!(f, "  body force     {}", on(self.body_force))?;
        writeln!(f, "  drag           {}", on(self.drag))?;
        let periodic = self.boundaries.iter().all(|b| b == "periodic");
        writeln!(
            f,
            "  gravity        {}",
            match (self.gravity, periodic) {
                (false, _) => "skipped",
                (true, false) => "on the excess mass (the walls carry its weight)",
                (true, true) =>
                    "on the excess mass, its net weight balanced by a uniform mean pressure gradient (periodic domain)",
            }
        )?;
        match &self.time_step {
            None => writeln!(f, "  time step      no stiff structure: no elastic limit")?,
            Some(c) => {
                writeln!(f, "  time step      {c}")?;
                if let Some(w) = c.warning() {
                    writeln!(f, "  WARNING        {w}")?;
                }
            }
        }
        write!(
            f,
            "  steps          {} (output every {}, VTK {})",
            self.steps,
            self.output_interval,
            if !self.vtk {
                "off".to_string()
            } else if self.vtk_interval == self.output_interval {
                "on".to_string()
            } else {
                format!("every {}", self.vtk_interval)
            }
        )
    }
}
