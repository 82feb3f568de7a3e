//! A left heart in a case: the `heart` section expanded into structures, loads and cavities.
//!
//! [`ib_structure::builders::heart::left_heart`] builds the six parts from the section's
//! parameters (spacing `h/2` and the domain's centre unless given). The case gains:
//!
//! | what | names | from |
//! |---|---|---|
//! | structures | `lv`, `la`, `mitral_valve`, `aortic_valve`, `aorta`, `veins` | the parts, with their force models and activation |
//! | sink | `aorta` (law `heart.aorta`) | the aorta's blind end |
//! | sources | `vein_0`, `vein_1`, ... (law `heart.veins` each) | the veins' blind ends |
//! | gauges | `lv`, `la`, `aorta` | the chambers' and the aorta's landmarks |
//! | meters | `mitral`, `aortic` | rings on the valves' annuli, positive forward (atrium to ventricle, ventricle to aorta) |
//! | cavities | `lv`, `la` | the chambers' closed triangle lists |
//!
//! The sources and the sink are balanced by the uniform external sink of every case with
//! sources (see [`crate::loads`]): the total fluid volume is fixed, the heart's volume may
//! change, and the external sink sets the reference pressure. With `heart.sink_radius`
//! (`heart.vein_source_radius`) the sink (each vein source) is spread over a ball of that
//! radius instead of one point.
//!
//! Volume bookkeeping: the cavity `lv` is closed over the two ring loops, so
//! `v_lv(t) - v_lv(0) = vq_mitral(t) - vq_aortic(t) + vs_lv(t)` up to the flow through the
//! wall between its points (the IB leak) and the difference between the meters' fans and the
//! cavity's fans over the same loops. `vs_lv` is the uniform external sink's share: the sink
//! acts in every cell, inside the chambers too, so while the veins bring in more than the
//! aorta takes (total strength `S > 0`) it draws `S v_lv / V_domain` out of the ventricle
//! (2.5% of `S` for 100 mL in the 16 cm box; see [`crate::Simulation::cavity_sink_volume`]).

use crate::build::BuildError;
use crate::case::{Case, GaugeSpec, HeartSpec, MeterSpec, SourceSpec};
use crate::cavity::Cavity;
use crate::simulation::Body;
use ib_structure::builders::heart::{LeftHeartParams, PartId, left_heart};

/// The structure names of the parts, in the order of [`PartId`].
pub const PART_NAMES: [&str; 6] = ["lv", "la", "mitral_valve", "aortic_valve", "aorta", "veins"];

/// Gauge names.
pub const GAUGES: [&str; 3] = ["lv", "la", "aorta"];

/// Meter names: mitral, aortic.
pub const METERS: [&str; 2] = ["mitral", "aortic"];

/// Cavity names: ventricle, atrium.
pub const CAVITIES: [&str; 2] = ["lv", "la"];

/// The aortic sink's name.
pub const SINK: &str = "aorta";

/// The name of vein source `k`.
pub fn vein_source(k: usize) -> String {
    format!("vein_{k}")
}

/// The structure name of a part.
pub fn part_name(id: PartId) -> &'static str {
    let k = match id {
        PartId::Ventricle => 0,
        PartId::Atrium => 1,
        PartId::MitralValve => 2,
        PartId::AorticValve => 3,
        PartId::Aorta => 4,
        PartId::PulmonaryVeins => 5,
    };
    PART_NAMES[k]
}

/// The builder's parameters of a case's heart: the section's, with the spacing (`h/2` unless
/// given) and the centre (the domain's unless given).
pub fn params(spec: &HeartSpec, case: &Case) -> LeftHeartParams {
    let mut p = spec.params;
    p.spacing = spec.spacing.map_or(0.5 * case.h(), |s| s.get());
    p.center = match &spec.center {
        Some(c) if c.len() == 3 => [c[0], c[1], c[2]],
        _ => std::array::from_fn(|d| 0.5 * (case.grid.lower[d] + case.grid.upper[d])),
    };
    p
}

/// What a heart section adds to a case.
pub(crate) struct Expanded {
    /// The six parts, in the order of [`PART_NAMES`].
    pub bodies: Vec<Body<3>>,
    /// The sink and the vein sources.
    pub sources: Vec<SourceSpec>,
    /// The gauges.
    pub gauges: Vec<GaugeSpec>,
    /// The ring meters (they name the parts' structures).
    pub meters: Vec<MeterSpec>,
    /// The cavities; `structure` counts from `first_body`.
    pub cavities: Vec<Cavity>,
}

impl Expanded {
    /// A copy of `case` whose sources, gauges and meters include the heart's.
    pub fn with_loads(&self, case: &Case) -> Case {
        let mut c = case.clone();
        c.sources.extend(self.sources.iter().cloned());
        c.gauges.extend(self.gauges.iter().cloned());
        c.meters.extend(self.meters.iter().cloned());
        c
    }
}

/// Builds the heart of a case whose first `first_body` bodies are the case's own structures.
pub(crate) fn expand(
    spec: &HeartSpec,
    case: &Case,
    first_body: usize,
) -> Result<Expanded, BuildError> {
    let p = params(spec, case);
    let heart = left_heart(&p).map_err(BuildError::Heart)?;
    let (lo, hi) = (&case.grid.lower, &case.grid.upper);
    let bounded: Vec<bool> = (0..3)
        .map(|a| crate::case::sides(case, a).is_some())
        .collect();
    let gap = case.kernel.clearance() * case.h();
    for part in heart.parts() {
        for (i, x) in part.structure.points().iter().enumerate() {
            let bad = (0..3).any(|a| {
                let g = if bounded[a] { gap } else { 0.0 };
                x[a] < lo[a] + g || x[a] > hi[a] - g
            });
            if bad {
                return Err(BuildError::HeartOutside {
                    part: part_name(part.id),
                    point: i,
                    position: *x,
                    lower: lo.clone(),
                    upper: hi.clone(),
                });
            }
        }
    }
    let m = &heart.landmarks;
    let source =
        |name: String, position: [f64; 3], law: &crate::case::SourceLawSpec, radius| SourceSpec {
            name,
            position: position.to_vec(),
            strength: None,
            law: Some(law.clone()),
            coupling: spec.coupling,
            radius,
        };
    let mut sources = vec![source(
        SINK.into(),
        m.aorta_sink,
        &spec.aorta,
        spec.sink_radius,
    )];
    for (k, &x) in m.vein_sources.iter().enumerate() {
        sources.push(source(
            vein_source(k),
            x,
            &spec.veins,
            spec.vein_source_radius,
        ));
    }
    let gauges = [m.ventricle_gauge, m.atrium_gauge, m.aorta_gauge]
        .iter()
        .zip(GAUGES)
        .map(|(x, name)| GaugeSpec {
            name: name.into(),
            position: x.to_vec(),
        })
        .collect();
    // The loops run counterclockwise seen from +z, so their right-hand normal is +z: forward
    // for the aortic valve, backward for the mitral valve, whose loop is reversed.
    let mitral: Vec<usize> = m.mitral_ring.valve.iter().rev().copied().collect();
    let meters = vec![
        MeterSpec::Ring {
            name: METERS[0].into(),
            structure: part_name(PartId::MitralValve).into(),
            points: mitral,
        },
        MeterSpec::Ring {
            name: METERS[1].into(),
            structure: part_name(PartId::AorticValve).into(),
            points: m.aortic_ring.valve.clone(),
        },
    ];
    let cavities = vec![
        Cavity {
            name: CAVITIES[0].into(),
            structure: first_body,
            triangles: heart.ventricle_cavity.clone(),
        },
        Cavity {
            name: CAVITIES[1].into(),
            structure: first_body + 1,
            triangles: heart.atrium_cavity.clone(),
        },
    ];
    let bodies = heart
        .into_structures()
        .into_iter()
        .zip(PART_NAMES)
        .map(|(mut s, name)| {
            s.set_name(name);
            Body::new(s)
        })
        .collect();
    Ok(Expanded {
        bodies,
        sources,
        gauges,
        meters,
        cavities,
    })
}
