//! Cavities: volumes enclosed by closed triangle lists over a structure's points (a heart
//! chamber bounded by its wall, its valve rings and its vessel openings), the diagnostics
//! columns `v_NAME`. The simulation also integrates, per cavity, the volume the uniform
//! external sink adds inside it (`vs_NAME`, [`crate::Simulation::cavity_sink_volume`]).
//!
//! The volume is the divergence-theorem sum `sum (X_a . (X_b x X_c)) / 6` over the outward
//! triangles at the points' current positions; the triangles need not be a face list of the
//! structure's topology (a chamber's closure fans over its rings use only existing points).

use crate::simulation::Body;
use ib_structure::closed_surface_volume;

/// A closed surface over the points of one body.
#[derive(Clone, Debug, PartialEq)]
pub struct Cavity {
    /// Name (diagnostics column `v_NAME`).
    pub name: String,
    /// Index of the structure among the simulation's bodies.
    pub structure: usize,
    /// Outward triangles over the structure's points.
    pub triangles: Vec<[usize; 3]>,
}

impl Cavity {
    /// The enclosed volume at the current positions (3D; `NAN` in 2D, where no cavity is
    /// built).
    ///
    /// # Panics
    /// If the body or a triangle's point does not exist.
    #[track_caller]
    pub fn volume<const D: usize>(&self, bodies: &[Body<D>]) -> f64 {
        if D != 3 {
            return f64::NAN;
        }
        closed_surface_volume(&bodies[self.structure].x, &self.triangles)
    }
}
