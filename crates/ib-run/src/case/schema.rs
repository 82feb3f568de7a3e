//! The case-file schema: what a RON case file may say.
//!
//! Every struct denies unknown fields; kernels, solvers, laws and shapes are enum names. Vectors
//! are lists whose length must equal the dimension (the length of `grid.cells`). Numbers that
//! must be positive or finite are checked while the file is parsed, so the error carries the
//! line and column of the bad value.

use super::numbers::{AtLeast3, NonNegative, Positive};
use ib_delta::KernelKind;
use ib_ns::Advection;
use ib_structure::{RestLength, SpringLaw, TimeFunction};
use serde::Deserialize;

/// A whole simulation case.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Name of the case (used for the default output directory).
    pub name: String,
    /// The Eulerian grid and domain.
    pub grid: GridSpec,
    /// Fluid properties and solver.
    pub fluid: FluidSpec,
    /// Time step and duration.
    pub time: TimeSpec,
    /// Regularized delta kernel for spreading and interpolation.
    #[serde(default = "default_kernel")]
    pub kernel: KernelKind,
    /// Initial fluid velocity.
    #[serde(default)]
    pub initial_velocity: InitialVelocity,
    /// Uniform body force density (force per unit volume), one entry per axis; empty or
    /// left out: none.
    #[serde(default)]
    pub body_force: Vec<f64>,
    /// Immersed elastic structures.
    #[serde(default)]
    pub structures: Vec<StructureSpec>,
    /// Point sources and sinks of fluid (div u = s); their net strength is balanced by a
    /// uniform external sink spread over the whole domain.
    #[serde(default)]
    pub sources: Vec<SourceSpec>,
    /// Passive tracer markers carried by the flow.
    #[serde(default)]
    pub tracers: Vec<TracerSpec>,
    /// What to write and how often.
    #[serde(default)]
    pub output: OutputSpec,
}

fn default_kernel() -> KernelKind {
    KernelKind::Ib4
}

/// The grid: cell counts and the box they cover. The spacing must be the same on every axis.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// Cells per axis; its length (2 or 3) is the dimension of the case.
    pub cells: Vec<usize>,
    /// Lower corner of the domain.
    pub lower: Vec<f64>,
    /// Upper corner of the domain.
    pub upper: Vec<f64>,
}

/// Which fluid solver to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
pub enum SolverChoice {
    /// Let the scene plan choose (periodic and uniform density: FFT).
    #[default]
    Auto,
    /// The uniform-density periodic FFT solver.
    PeriodicFft,
}

/// Fluid properties.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Mass density rho.
    pub density: Positive,
    /// Dynamic viscosity mu.
    pub viscosity: NonNegative,
    /// Advection scheme; `None` solves the unsteady Stokes equations.
    pub advection: Advection,
    /// Fluid solver.
    #[serde(default)]
    pub solver: SolverChoice,
}

/// Time stepping.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// Time step.
    pub dt: Positive,
    /// Final time; the run takes `round(end_time / dt)` steps.
    pub end_time: Positive,
}

/// Initial fluid velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
pub enum InitialVelocity {
    /// Fluid at rest.
    #[default]
    Rest,
    /// The 2D Taylor–Green vortex `u = -cos x sin y, v = sin x cos y` (an exact Navier–Stokes
    /// solution, `ib_ns::exact::TaylorGreen2d`); the box must be `[0, 2 pi]^2`.
    TaylorGreen,
    /// The 3D Arnold–Beltrami–Childress flow with a = b = c = 1 (an exact Navier–Stokes
    /// solution, `ib_ns::exact::AbcFlow`); the box must be `[0, 2 pi]^3`.
    Abc,
}

/// An immersed structure: a shape that places the points and the force models acting on them.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureSpec {
    /// Unique name (used for output files and diagnostics columns).
    pub name: String,
    /// Where the points are and how they are connected.
    pub shape: ShapeSpec,
    /// Elastic force models.
    #[serde(default)]
    pub forces: Vec<ForceSpec>,
}

/// Structure shapes (parametric builders).
#[derive(Clone, Debug, Deserialize)]
pub enum ShapeSpec {
    /// Closed 2D curve `center + (a cos t, b sin t)` at `points` uniform parameter angles.
    Ellipse {
        /// Centre.
        center: Vec<f64>,
        /// Semi-axes (a, b).
        semi_axes: Vec<f64>,
        /// Number of points (at least 3).
        points: AtLeast3,
    },
    /// Closed 2D circle.
    Circle {
        /// Centre.
        center: Vec<f64>,
        /// Radius.
        radius: Positive,
        /// Number of points (at least 3).
        points: AtLeast3,
    },
    /// Open straight curve from `start` to `end` (2D or 3D).
    Segment {
        /// First point.
        start: Vec<f64>,
        /// Last point.
        end: Vec<f64>,
        /// Number of points (at least 2).
        points: usize,
    },
    /// Closed triangulated 3D ellipsoid (icosphere refinement level `refinement`).
    Ellipsoid {
        /// Centre.
        center: Vec<f64>,
        /// Semi-axes along x, y, z.
        radii: Vec<f64>,
        /// Icosphere subdivision level (0 = icosahedron).
        refinement: usize,
    },
    /// Closed triangulated 3D sphere.
    Sphere {
        /// Centre.
        center: Vec<f64>,
        /// Radius.
        radius: Positive,
        /// Icosphere subdivision level.
        refinement: usize,
    },
    /// Unconnected points given one by one.
    Points(Vec<Vec<f64>>),
}

/// Force models of a structure.
#[derive(Clone, Debug, Deserialize)]
pub enum ForceSpec {
    /// Springs along the edges of the structure's topology.
    Springs {
        /// Stiffness of each link (force per unit length).
        stiffness: Positive,
        /// Rest length of the links: `Zero`, `Initial` or `Fixed(r)`.
        #[serde(default = "zero_rest_length")]
        rest_length: RestLength,
        /// Spring law.
        #[serde(default = "linear_law")]
        law: SpringLaw,
        /// Time modulation of the stiffness (multiplies `stiffness`).
        #[serde(default)]
        stiffness_scale: Option<TimeFunction>,
        /// Time modulation of the rest length (multiplies the rest length).
        #[serde(default)]
        rest_scale: Option<TimeFunction>,
    },
    /// Bending resistance of a curve: `kb/2 |X_{i-1} - 2 X_i + X_{i+1}|^2` per interior point.
    Beams {
        /// Bending stiffness kb of each triple.
        stiffness: Positive,
        /// Keep the initial curvature as the rest shape (otherwise straight).
        #[serde(default)]
        initial_curvature: bool,
    },
    /// Points tied to fixed targets at their initial positions by springs.
    Tethers {
        /// Indices of the tethered points.
        points: Vec<usize>,
        /// Stiffness of each tether.
        stiffness: Positive,
    },
}

fn linear_law() -> SpringLaw {
    SpringLaw::Linear
}

fn zero_rest_length() -> RestLength {
    RestLength::Zero
}

/// A point source (positive) or sink (negative) of fluid volume.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SourceSpec {
    /// Name for logs.
    pub name: String,
    /// Position of the source; it is spread onto the cells with the case's kernel.
    pub position: Vec<f64>,
    /// Strength (volume per unit time) as a function of time.
    pub strength: TimeFunction,
}

/// Passive tracer markers.
#[derive(Clone, Debug, Deserialize)]
pub enum TracerSpec {
    /// `points` markers evenly spaced on the segment from `start` to `end`.
    Line {
        /// First marker.
        start: Vec<f64>,
        /// Last marker.
        end: Vec<f64>,
        /// Number of markers (at least 2).
        points: usize,
    },
    /// A lattice of markers filling the box from `lower` to `upper`, `counts` per axis.
    Lattice {
        /// Lower corner.
        lower: Vec<f64>,
        /// Upper corner.
        upper: Vec<f64>,
        /// Markers per axis.
        counts: Vec<usize>,
    },
}

/// What to write and how often.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Steps between two outputs (diagnostics rows and VTK files); the first and last steps
    /// are always written.
    #[serde(default = "default_interval")]
    pub interval: usize,
    /// Write VTK files for ParaView (fluid ImageData, structure and tracer PolyData).
    #[serde(default = "default_true")]
    pub vtk: bool,
}

fn default_interval() -> usize {
    100
}

fn default_true() -> bool {
    true
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            interval: default_interval(),
            vtk: true,
        }
    }
}
