//! A structure: initial points, their topology and the force models acting on them.

use crate::builders::Shape;
use crate::error::finite;
use crate::vector::{cross, sub, to3};
use crate::{ForceModel, StructureError, Topology};

/// One Lagrangian structure: a name, its points in the initial (reference) configuration, its
/// [`Topology`] and the [`ForceModel`]s whose energies add up to its elastic energy.
///
/// The structure holds no current positions: energies, forces and diagnostics take the
/// configuration `x` (one point per initial point) as an argument.
#[derive(Debug)]
pub struct Structure<const D: usize> {
    name: String,
    points: Vec<[f64; D]>,
    topology: Topology,
    models: Vec<Box<dyn ForceModel<D>>>,
}

impl<const D: usize> Structure<D> {
    /// Checks and assembles a structure: finite points, a topology consistent with the point
    /// count ([`Topology::validate`]), and models that refer only to existing points.
    pub fn new(
        name: impl Into<String>,
        points: Vec<[f64; D]>,
        topology: Topology,
        models: Vec<Box<dyn ForceModel<D>>>,
    ) -> Result<Self, StructureError> {
        for (i, p) in points.iter().enumerate() {
            for d in 0..D {
                finite(|| format!("points[{i}][{d}]"), p[d])?;
            }
        }
        topology.validate(points.len(), D)?;
        let mut s = Structure {
            name: name.into(),
            points,
            topology,
            models: Vec::with_capacity(models.len()),
        };
        for m in models {
            s.push_model(m)?;
        }
        Ok(s)
    }

    /// [`Structure::new`] from a built [`Shape`].
    pub fn from_shape(
        name: impl Into<String>,
        shape: Shape<D>,
        models: Vec<Box<dyn ForceModel<D>>>,
    ) -> Result<Self, StructureError> {
        Structure::new(name, shape.points, shape.topology, models)
    }

    /// Adds a force model after checking its indices against the point count.
    pub fn push_model(&mut self, model: Box<dyn ForceModel<D>>) -> Result<(), StructureError> {
        if let Some(max) = model.max_index() {
            if max >= self.points.len() {
                return Err(StructureError::IndexOutOfRange {
                    field: format!("models[{}] ({}) max_index", self.models.len(), model.name()),
                    index: max,
                    len: self.points.len(),
                });
            }
        }
        self.models.push(model);
        Ok(())
    }

    /// The structure's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Renames the structure (a driver gives built parts the names its outputs use).
    pub fn set_name(&mut self, name: impl Into<String>) {
        self.name = name.into();
    }

    /// The initial (reference) positions.
    pub fn points(&self) -> &[[f64; D]] {
        &self.points
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True if the structure has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The topology.
    pub fn topology(&self) -> &Topology {
        &self.topology
    }

    /// The force models.
    pub fn models(&self) -> &[Box<dyn ForceModel<D>>] {
        &self.models
    }

    /// The topology's undirected links ([`Topology::edges`]).
    pub fn edges(&self) -> Vec<[usize; 2]> {
        self.topology.edges(self.points.len())
    }

    /// True if every model is internal (forces sum to zero, no net torque).
    pub fn is_internal(&self) -> bool {
        self.models.iter().all(|m| m.is_internal())
    }

    /// The sum of the models' stiffness bounds at time `t`.
    pub fn stiffness_bound(&self, t: f64) -> f64 {
        self.models.iter().map(|m| m.stiffness_bound(t)).sum()
    }

    #[track_caller]
    fn check_len(&self, n: usize, what: &str) {
        assert_eq!(
            n,
            self.points.len(),
            "{what} has {n} points, structure '{}' has {}",
            self.name,
            self.points.len()
        );
    }

    /// Total elastic energy `E(x, t)`.
    ///
    /// # Panics
    ///
    /// If `x.len()` differs from the number of points.
    #[track_caller]
    pub fn energy(&self, x: &[[f64; D]], t: f64) -> f64 {
        self.check_len(x.len(), "x");
        self.models.iter().map(|m| m.energy(x, t)).sum()
    }

    /// Adds the total force `-dE/dx` at `(x, t)` into `f`.
    ///
    /// # Panics
    ///
    /// If `x.len()` or `f.len()` differs from the number of points.
    #[track_caller]
    pub fn accumulate_force(&self, x: &[[f64; D]], t: f64, f: &mut [[f64; D]]) {
        self.check_len(x.len(), "x");
        self.check_len(f.len(), "f");
        for m in &self.models {
            m.accumulate_force(x, t, f);
        }
    }

    /// The measure enclosed by configuration `x`, if the topology encloses one:
    ///
    /// - a closed curve in 2D: the signed area by the shoelace formula,
    ///   `A = 1/2 sum_i (x_i y_{i+1} - x_{i+1} y_i)`, positive for a counterclockwise curve;
    /// - a closed surface in 3D: the signed volume by the divergence theorem,
    ///   `V = 1/6 sum_triangles X_a . (X_b x X_c)`, positive for outward-oriented triangles;
    /// - `None` for every other topology and dimension.
    ///
    /// Both are computed relative to `x[0]` (they are translation invariant), which limits
    /// cancellation for structures far from the origin.
    ///
    /// # Panics
    ///
    /// If `x.len()` differs from the number of points.
    #[track_caller]
    pub fn enclosed_measure(&self, x: &[[f64; D]]) -> Option<f64> {
        self.check_len(x.len(), "x");
        match &self.topology {
            Topology::ClosedCurve if D == 2 => {
                let o = x[0];
                let n = x.len();
                let mut a2 = 0.0;
                for i in 0..n {
                    let p = to3(&sub(&x[i], &o));
                    let q = to3(&sub(&x[(i + 1) % n], &o));
                    a2 += p[0] * q[1] - q[0] * p[1];
                }
                Some(0.5 * a2)
            }
            Topology::Surface {
                triangles,
                closed: true,
            } if D == 3 => Some(surface_volume(x, triangles)),
            _ => None,
        }
    }

    /// The extent `max - min` of configuration `x` along each axis (zero for no points).
    pub fn extents(&self, x: &[[f64; D]]) -> [f64; D] {
        extents(x)
    }
}

/// `1/6 sum_triangles (X_a - o) . ((X_b - o) x (X_c - o))` with `o = x[0]` (0 for no points).
fn surface_volume<const D: usize>(x: &[[f64; D]], triangles: &[[usize; 3]]) -> f64 {
    let Some(&o) = x.first() else {
        return 0.0;
    };
    let mut v6 = 0.0;
    for &[a, b, c] in triangles {
        let pa = to3(&sub(&x[a], &o));
        let pb = to3(&sub(&x[b], &o));
        let pc = to3(&sub(&x[c], &o));
        let bc = cross(pb, pc);
        v6 += pa[0] * bc[0] + pa[1] * bc[1] + pa[2] * bc[2];
    }
    v6 / 6.0
}

/// The signed volume enclosed by the triangles `[a, b, c]` over the points `x`, by the
/// divergence theorem: `V = 1/6 sum_triangles X_a . (X_b x X_c)`, positive when the triangles
/// form a closed surface oriented outward (counterclockwise seen from outside). The same
/// formula as [`Structure::enclosed_measure`] (computed relative to `x[0]`, which changes
/// nothing for a closed surface and limits cancellation); the triangles may use any subset of
/// the points. For a surface that is not closed the result depends on the origin and means
/// nothing.
///
/// Generic in `D` so that a simulation's `[[f64; D]]` positions need no copy; meaningful for
/// `D = 3` only (lower-dimensional points count as lying in the plane `z = 0`: volume 0).
///
/// # Panics
///
/// If a triangle refers to a point outside `x`.
#[track_caller]
pub fn closed_surface_volume<const D: usize>(x: &[[f64; D]], triangles: &[[usize; 3]]) -> f64 {
    surface_volume(x, triangles)
}

/// The extent `max - min` of the points `x` along each axis (zero for no points).
pub fn extents<const D: usize>(x: &[[f64; D]]) -> [f64; D] {
    let Some(first) = x.first() else {
        return [0.0; D];
    };
    let mut lo = *first;
    let mut hi = *first;
    for p in x {
        for d in 0..D {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    std::array::from_fn(|d| hi[d] - lo[d])
}
