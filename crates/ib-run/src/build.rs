//! Turning a checked case into a ready simulation: grid, solver, structures, sources, tracers.

use crate::case::{
    Case, End, ForceSpec, InflowProfile, InitialVelocity, MassAmount, MassMethod, ShapeSpec,
    SideSpec, TetherMotion, TracerSpec, sides,
};
use crate::initial::exact_velocity;
use crate::loads::Coupling;
use crate::mass::Mass;
use crate::plan::{FluidSolverKind, Plan};
use crate::simulation::{Body, Inflow, Setup, Simulation};
use crate::tracers::{Release, Tracers};
use ib_grid::{Boundary, FaceVector, Grid, Side};
use ib_ns::{FluidParams, FluidSolver, FluidState, MultigridSolver, PeriodicFftSolver};
use ib_structure::PenaltyMass;
use ib_structure::builders::{self, Shape};
use ib_structure::{BeamTarget, Beams, Springs, Structure, TargetMotion, Tethers, Topology};
use thiserror::Error;

/// A case that passed the file checks but could not be built.
#[derive(Debug, Error)]
pub enum BuildError {
    /// The grid was refused.
    #[error("grid: {0}")]
    Grid(#[from] ib_grid::GridError),
    /// The fluid solver was refused.
    #[error("fluid solver: {0}")]
    Fluid(#[from] ib_ns::FluidError),
    /// A structure was refused.
    #[error("structure `{name}`: {source}")]
    Structure {
        /// Structure name.
        name: String,
        /// Why.
        source: ib_structure::StructureError,
    },
    /// The kernel does not fit on the grid.
    #[error("kernel: {0}")]
    Kernel(#[from] ib_delta::DeltaError),
    /// A pressure-law source would be unstable with its coupling (see `crate::loads`).
    #[error(
        "source `{name}`: the {coupling:?} coupling is unstable (amplification {amplification:.3} >= 1): resistance {resistance} against the measured self-response dp/dQ = {now:.4e} (now), {previous:.4e} (previous step); {advice}"
    )]
    UnstableSource {
        /// Source name.
        name: String,
        /// The coupling asked for.
        coupling: Coupling,
        /// The amplification factor of the source's own mode.
        amplification: f64,
        /// `R` (reservoir) or `R_p` (Windkessel).
        resistance: f64,
        /// Measured `dp^{n+1/2}/dQ^{n+1/2}`.
        now: f64,
        /// Measured `dp^{n+1/2}/dQ^{n-1/2}`.
        previous: f64,
        /// What to change.
        advice: &'static str,
    },
    /// The heart builder refused its parameters.
    #[error("heart: {0}")]
    Heart(ib_structure::builders::heart::HeartError),
    /// A point of the built heart lies outside the domain (or too close to a bounded side).
    #[error(
        "heart: point {point} of `{part}` at {position:?} lies outside the domain {lower:?}..{upper:?} (or within the kernel's clearance of a bounded side): move `heart.center`, shrink the heart or enlarge the grid"
    )]
    HeartOutside {
        /// The part's structure name.
        part: &'static str,
        /// Point index in the part.
        point: usize,
        /// Its position.
        position: [f64; 3],
        /// Lower corner of the domain.
        lower: Vec<f64>,
        /// Upper corner of the domain.
        upper: Vec<f64>,
    },
    /// A meter cannot be placed.
    #[error("meter `{name}`: {problem}")]
    Meter {
        /// Meter name.
        name: String,
        /// What is wrong.
        problem: String,
    },
}

pub(crate) fn arr<const D: usize>(v: &[f64]) -> [f64; D] {
    std::array::from_fn(|d| v[d])
}

/// Builds the simulation of a case whose dimension is `D`.
///
/// # Panics
/// If `case.dimension() != D` (the caller dispatches on the dimension).
#[track_caller]
pub fn build<const D: usize>(case: &Case) -> Result<Simulation<D>, BuildError> {
    assert_eq!(case.dimension(), D, "case dimension does not match D");
    let plan = Plan::new(case);
    let n: [usize; D] = std::array::from_fn(|d| case.grid.cells[d]);
    let side = |s: SideSpec| match s {
        SideSpec::NoSlip => Side::NoSlip,
        SideSpec::FreeSlip => Side::FreeSlip,
        SideSpec::Inflow => Side::Inflow,
        SideSpec::Outflow => Side::Outflow,
    };
    let boundary: [Boundary; D] = std::array::from_fn(|a| match sides(case, a) {
        None => Boundary::Periodic,
        Some((l, u)) => Boundary::Bounded {
            lower: side(l),
            upper: side(u),
        },
    });
    let grid = Grid::new(n, case.h(), arr(&case.grid.lower), boundary)?;
    ib_delta::check_support(case.kernel, &grid)?;
    let params = FluidParams {
        rho: case.fluid.density.get(),
        mu: case.fluid.viscosity.get(),
        advection: case.fluid.advection,
        drag: case.fluid.drag.get(),
    };
    let solver: Box<dyn FluidSolver<D>> = match plan.solver {
        FluidSolverKind::PeriodicFft => Box::new(PeriodicFftSolver::new(&grid, params)?),
        FluidSolverKind::Multigrid => Box::new(MultigridSolver::new(&grid, params)?),
    };
    let nu = params.mu / params.rho;
    let u = match &case.initial_velocity {
        InitialVelocity::Rest => FaceVector::zeros(&grid),
        init => FaceVector::from_fn(&grid, |x| {
            exact_velocity(init, nu, params.rho, x, 0.0).unwrap_or([0.0; D])
        }),
    };
    let fluid = FluidState::from_velocity(&grid, u);
    let mut bodies = Vec::with_capacity(case.structures.len());
    for s in &case.structures {
        let err = |source| BuildError::Structure {
            name: s.name.clone(),
            source,
        };
        let structure = build_structure::<D>(s).map_err(err)?;
        bodies.push(match &s.mass {
            None => Body::new(structure),
            Some(m) => {
                let np = structure.points().len();
                let per_point = match m.amount {
                    MassAmount::Total(t) => t.get() / np as f64,
                    MassAmount::PerPoint(p) => p.get(),
                };
                let mass = match m.method {
                    MassMethod::Spread => Mass::Spread {
                        masses: vec![per_point; np],
                    },
                    MassMethod::Penalty { stiffness } => Mass::Penalty(
                        PenaltyMass::new(structure.points(), vec![per_point; np], stiffness.get())
                            .map_err(err)?,
                    ),
                };
                Body::with_mass(structure, mass)
            }
        });
    }
    let inflow = case
        .inflow
        .iter()
        .map(|f| inflow_of::<D>(f, &grid))
        .collect();
    let mut solver = solver;
    // A heart adds its parts to the bodies and its loads to the case's (`crate::heart`).
    let mut cavities = Vec::new();
    let with_heart;
    let loads_case = match &case.heart {
        None => case,
        Some(spec) => {
            let e = crate::heart::expand(spec, case, bodies.len())?;
            with_heart = e.with_loads(case);
            let bodies3 = (&mut bodies as &mut dyn std::any::Any)
                .downcast_mut::<Vec<Body<3>>>()
                .expect("a heart case is 3D (checked on load)");
            bodies3.extend(e.bodies);
            cavities = e.cavities;
            &with_heart
        }
    };
    let sources = crate::build_loads::sources::<D>(loads_case, solver.as_mut(), &grid)?;
    let gauges = crate::build_loads::gauges::<D>(loads_case);
    let meters = crate::build_loads::meters::<D>(loads_case, &bodies, &grid)?;
    let markers = case
        .tracers
        .iter()
        .filter(|t| !matches!(t, TracerSpec::Bursts { .. }))
        .flat_map(tracer_points::<D>)
        .collect();
    let releases = case
        .tracers
        .iter()
        .filter_map(|t| match t {
            TracerSpec::Bursts { first, every, .. } => Some(Release {
                points: tracer_points::<D>(t),
                first: first.get(),
                every: every.get(),
            }),
            _ => None,
        })
        .collect();
    let tracers = Tracers::new(markers, releases);
    let vector = |v: &[f64]| if v.is_empty() { [0.0; D] } else { arr(v) };
    let body_force = vector(&case.body_force);
    let gravity = vector(&case.gravity);
    let mut sim = Simulation::new(Setup {
        grid,
        kernel: case.kernel,
        plan,
        solver,
        fluid,
        bodies,
        tracers,
        sources,
        gauges,
        meters,
        cavities,
        body_force,
        gravity,
        inflow,
        dt: case.time.dt.get(),
    });
    sim.set_case_hash(crate::checkpoint::case_hash(case));
    Ok(sim)
}

/// The prescribed velocity of one inflow side: uniform, or a parabola that vanishes at the
/// bounded transverse walls (product over those axes of `4 s (1 - s)`, `s` the fraction across).
fn inflow_of<const D: usize>(f: &crate::case::InflowSpec, grid: &Grid<D>) -> Inflow<D> {
    let v = f.velocity.get();
    let (lo, len) = (grid.origin(), grid.lengths());
    let walls: Vec<usize> = (0..D)
        .filter(|&a| a != f.axis && !grid.boundary(a).is_periodic())
        .collect();
    let profile: Box<dyn Fn([f64; D]) -> f64 + Send> = match f.profile {
        InflowProfile::Uniform => Box::new(move |_| v),
        InflowProfile::Parabolic => Box::new(move |x: [f64; D]| {
            walls.iter().fold(v, |acc, &a| {
                let s = (x[a] - lo[a]) / len[a];
                acc * 4.0 * s * (1.0 - s)
            })
        }),
    };
    Inflow {
        axis: f.axis,
        upper: f.side == End::Upper,
        profile,
        scale: f.scale,
    }
}

/// Builds one structure of a case (its shape and force models; its mass is the caller's).
pub(crate) fn build_structure<const D: usize>(
    s: &crate::case::StructureSpec,
) -> Result<Structure<D>, ib_structure::StructureError> {
    let shape: Shape<D> = match &s.shape {
        ShapeSpec::Ellipse {
            center,
            semi_axes,
            points,
        } => lift(builders::ellipse(
            arr(center),
            semi_axes[0],
            semi_axes[1],
            points.get(),
        )?),
        ShapeSpec::Circle {
            center,
            radius,
            points,
        } => lift(builders::circle(arr(center), radius.get(), points.get())?),
        ShapeSpec::Segment { start, end, points } => {
            builders::segment::<D>(arr(start), arr(end), *points)?
        }
        ShapeSpec::Ellipsoid {
            center,
            radii,
            refinement,
        } => lift(builders::ellipsoid(arr(center), arr(radii), *refinement)?),
        ShapeSpec::Sphere {
            center,
            radius,
            refinement,
        } => lift(builders::sphere(arr(center), radius.get(), *refinement)?),
        ShapeSpec::Points(p) => Shape {
            points: p.iter().map(|x| arr(x)).collect(),
            topology: Topology::Points,
        },
    };
    let points = &shape.points;
    let mut models: Vec<Box<dyn ib_structure::ForceModel<D>>> = Vec::new();
    for f in &s.forces {
        match f {
            ForceSpec::Springs {
                stiffness,
                rest_length,
                law,
                stiffness_scale,
                rest_scale,
            } => {
                let mut springs =
                    Springs::along_edges(&shape.edges(), points, stiffness.get(), *rest_length)?
                        .with_law(*law)?;
                if let Some(f) = stiffness_scale {
                    springs = springs.with_stiffness_scale(*f)?;
                }
                if let Some(f) = rest_scale {
                    springs = springs.with_rest_scale(*f)?;
                }
                models.push(Box::new(springs));
            }
            ForceSpec::Beams {
                stiffness,
                initial_curvature,
            } => {
                let target = if *initial_curvature {
                    BeamTarget::Initial
                } else {
                    BeamTarget::Straight
                };
                let closed = matches!(shape.topology, Topology::ClosedCurve);
                models.push(Box::new(Beams::along_curve(
                    points.len(),
                    closed,
                    stiffness.get(),
                    points,
                    target,
                )?));
            }
            ForceSpec::Tethers {
                points: idx,
                stiffness,
                motion,
            } => {
                let motion = match motion {
                    TetherMotion::Fixed => TargetMotion::Fixed,
                    TetherMotion::Shake {
                        amplitude,
                        period,
                        cycles,
                    } => TargetMotion::Shake {
                        amplitude: std::array::from_fn(|d| amplitude[d]),
                        period: period.get(),
                        cycles: cycles.get(),
                    },
                };
                models.push(Box::new(Tethers::at_points(
                    idx,
                    points,
                    stiffness.get(),
                    motion,
                )?));
            }
        }
    }
    Structure::from_shape(s.name.clone(), shape, models)
}

/// Converts a builder's fixed-dimension shape to the case dimension (checked on load).
fn lift<const E: usize, const D: usize>(s: Shape<E>) -> Shape<D> {
    assert_eq!(E, D, "shape dimension checked on load");
    Shape {
        points: s
            .points
            .into_iter()
            .map(|x| std::array::from_fn(|d| x[d]))
            .collect(),
        topology: s.topology,
    }
}

fn tracer_points<const D: usize>(t: &TracerSpec) -> Vec<[f64; D]> {
    match t {
        TracerSpec::Line { start, end, points }
        | TracerSpec::Bursts {
            start, end, points, ..
        } => {
            let n = (*points).max(1);
            (0..n)
                .map(|k| {
                    let s = if n == 1 {
                        0.0
                    } else {
                        k as f64 / (n - 1) as f64
                    };
                    std::array::from_fn(|d| start[d] + s * (end[d] - start[d]))
                })
                .collect()
        }
        TracerSpec::Lattice {
            lower,
            upper,
            counts,
        } => {
            let total: usize = counts.iter().product();
            (0..total)
                .map(|k| {
                    let mut rem = k;
                    let mut x = [0.0; D];
                    for d in (0..D).rev() {
                        let i = rem % counts[d];
                        rem /= counts[d];
                        let s = (i as f64 + 0.5) / counts[d] as f64;
                        x[d] = lower[d] + s * (upper[d] - lower[d]);
                    }
                    x
                })
                .collect()
        }
    }
}
