//! The case-file schema of a built left heart (3D only).
//!
//! ```ron
//! heart: (
//!     // Left out: h/2 and the domain's centre.
//!     spacing: 0.125,
//!     center: [8.0, 8.0, 8.0],
//!     // Any field of ib_structure::builders::heart::LeftHeartParams; left out: its default.
//!     params: (ventricle: (wall_thickness: 1.0)),
//!     // Each pulmonary vein: a reservoir at venous pressure (the law of every vein source).
//!     veins: Reservoir(pressure: Constant(1.0e4), resistance: 40.0),
//!     // The aorta's sink: a three-element Windkessel.
//!     aorta: Windkessel(proximal_resistance: 60.0, distal_resistance: 1300.0,
//!                       compliance: 1.1e-3, initial_pressure: 1.0e5),
//! ),
//! ```
//!
//! The section expands into six structures (`lv`, `la`, `mitral_valve`, `aortic_valve`,
//! `aorta`, `veins`), a sink `aorta` and sources `vein_0`, `vein_1`, ... with the laws above,
//! gauges `lv`, `la`, `aorta`, ring meters `mitral` and `aortic` on the valve rings (positive
//! for forward flow: atrium to ventricle, ventricle to aorta) and the cavity volumes `lv` and
//! `la` (diagnostics columns `v_lv`, `v_la`). See [`crate::heart`].

use super::numbers::Positive;
use super::schema_loads::SourceLawSpec;
use crate::loads::Coupling;
use ib_structure::builders::heart::LeftHeartParams;
use serde::Deserialize;

/// A left heart built by `ib_structure::builders::heart::left_heart`, with its loads.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeartSpec {
    /// Point spacing of the sheets; left out: `h/2`.
    #[serde(default, deserialize_with = "super::schema::some")]
    pub spacing: Option<Positive>,
    /// Centre of the heart's bounding box; left out: the domain's centre.
    #[serde(default, deserialize_with = "super::schema::some")]
    pub center: Option<Vec<f64>>,
    /// The builder's parameters (geometry, stiffnesses, activation); every field may be left
    /// out (its default), except that a `muscle` is given whole.
    #[serde(default)]
    pub params: LeftHeartParams,
    /// The law of each pulmonary-vein source.
    pub veins: SourceLawSpec,
    /// The law of the aortic sink.
    pub aorta: SourceLawSpec,
    /// How the laws read the pressure; left out: `SelfCorrected`.
    #[serde(default, deserialize_with = "super::schema::some")]
    pub coupling: Option<Coupling>,
    /// Radius of the ball the aortic sink is spread over, cm (see
    /// [`SourceSpec::radius`](super::SourceSpec)); left out: a point.
    #[serde(default, deserialize_with = "super::schema::some")]
    pub sink_radius: Option<Positive>,
    /// Radius of the ball each vein source is spread over, cm; left out: points. A ball
    /// whose kernel reaches a vein's cap puts the source's divergence on a stiff wall, which
    /// raises a pressure spike there that the law reads (docs/heart_probes.md, session 22).
    #[serde(default, deserialize_with = "super::schema::some")]
    pub vein_source_radius: Option<Positive>,
}
