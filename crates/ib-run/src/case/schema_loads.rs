//! The case-file schema of the loads: pressure laws of sources, pressure gauges, flow meters.
//!
//! ```ron
//! sources: [
//!     // The old form: a prescribed strength Q(t).
//!     (name: "jet", position: [0.5, 0.5, 0.5], strength: Constant(0.1)),
//!     // A vein fed by a reservoir at venous pressure: Q = (P(t) - p) / R.
//!     (name: "vein", position: [0.3, 0.5, 0.5],
//!      law: Reservoir(pressure: Constant(10.0), resistance: 50.0)),
//!     // An aorta loaded by a three-element Windkessel.
//!     (name: "aorta", position: [0.7, 0.5, 0.5],
//!      law: Windkessel(proximal_resistance: 5.0, distal_resistance: 100.0,
//!                      compliance: 0.01, initial_pressure: 80.0)),
//! ],
//! gauges: [(name: "lv", position: [0.5, 0.4, 0.5])],
//! meters: [
//!     Disc(name: "mitral", center: [0.4, 0.5, 0.5], normal: [1.0, 0.0, 0.0], radius: 0.1),
//!     Ring(name: "valve", structure: "heart", points: [3, 4, 5, 6, 7, 8]),
//! ],
//! ```
//!
//! The meaning of every quantity (reference pressure, sign, time level) is in [`crate::loads`].

use super::numbers::{Finite, Positive};
use ib_structure::TimeFunction;
use serde::Deserialize;

/// A law that sets a source's strength from the fluid pressure at the source.
///
/// `p` below is the pressure interpolated at the source position (the same kernel as the
/// spreading) minus the reference pressure of the external sink, see [`crate::loads`].
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum SourceLawSpec {
    /// A reservoir at pressure `P(t)` behind a resistance `R`: `Q = (P(t) - p) / R`.
    Reservoir {
        /// Reservoir pressure `P(t)`.
        pressure: TimeFunction,
        /// Resistance `R` (pressure per volume rate).
        resistance: Positive,
    },
    /// A three-element Windkessel drawing fluid out: `Q = -(p - P_c) / R_p` and
    /// `C dP_c/dt = (p - P_c) / R_p - (P_c - P_venous(t)) / R_d`.
    Windkessel {
        /// Proximal (characteristic) resistance `R_p`.
        proximal_resistance: Positive,
        /// Distal (peripheral) resistance `R_d`.
        distal_resistance: Positive,
        /// Compliance `C` (volume per pressure).
        compliance: Positive,
        /// `P_c` at t = 0.
        initial_pressure: Finite,
        /// The pressure `R_d` drains into; left out: 0 (the reference pressure).
        #[serde(default = "zero_pressure")]
        venous_pressure: TimeFunction,
    },
}

fn zero_pressure() -> TimeFunction {
    TimeFunction::Constant(0.0)
}

/// A pressure gauge: the pressure at a fixed point, in the diagnostics column `p_NAME`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaugeSpec {
    /// Unique gauge name (letters, digits and '_').
    pub name: String,
    /// Where the pressure is read.
    pub position: Vec<f64>,
}

/// A flow meter: the volume flux through a surface, in the diagnostics column `q_NAME`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum MeterSpec {
    /// A fixed flat disc (in 2D a segment of half-length `radius`); flux counted along
    /// `normal`.
    Disc {
        /// Unique meter name (letters, digits and '_').
        name: String,
        /// Centre of the disc.
        center: Vec<f64>,
        /// Normal of the disc (any nonzero length); the flux along it counts positive.
        normal: Vec<f64>,
        /// Radius (half-length in 2D).
        radius: Positive,
    },
    /// The surface spanned by a loop of structure points, moving with them: in 3D the fan of
    /// triangles from the loop's centroid (flux positive along the right-hand normal of the
    /// loop order), in 2D the polyline through the points (flux positive to the right of the
    /// direction of travel).
    Ring {
        /// Unique meter name (letters, digits and '_').
        name: String,
        /// Name of the structure the points belong to.
        structure: String,
        /// Point indices in loop order (at least 3 in 3D, 2 in 2D).
        points: Vec<usize>,
    },
}

impl MeterSpec {
    /// The meter's name.
    pub fn name(&self) -> &str {
        match self {
            MeterSpec::Disc { name, .. } | MeterSpec::Ring { name, .. } => name,
        }
    }
}
