//! Parameters of the left-heart builder, their defaults (adult human, CGS) and their checks.

use crate::{SpringLaw, StructureError, TimeFunction};

/// Why [`left_heart`](super::left_heart) rejected its parameters or could not build the
/// geometry. Every variant names the offending field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HeartError {
    /// A parameter lies outside its allowed set.
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    InvalidParameter {
        /// The parameter, as its path in [`LeftHeartParams`] (`ventricle.radius`).
        field: String,
        /// The value found.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// The parameters are valid one by one but the parts do not fit together (the valve rings
    /// do not fit in the ventricle's base, a vein does not fit in the atrial roof...).
    #[error("{field} = {value} does not fit: {problem}")]
    Geometry {
        /// The parameter to change.
        field: String,
        /// Its value.
        value: f64,
        /// What does not fit, with the limit.
        problem: String,
    },
    /// A flat membrane could not be triangulated (a bug or a degenerate geometry).
    #[error("{part}: {problem}")]
    Mesh {
        /// The part and membrane.
        part: String,
        /// What went wrong.
        problem: String,
    },
    /// A force model rejected its input.
    #[error(transparent)]
    Structure(#[from] StructureError),
}

/// Stiffness and activation of a muscular wall (left ventricle or left atrium).
///
/// Each layer of the wall is a membrane: fibers with membrane stiffness `fiber_stiffness`
/// (tension per unit width per unit strain, dyn/cm) reinforced by weaker cross-fiber links.
/// With the activation level `a(t)` in `[0, 1]` (the chamber's `*_activation` time function) a
/// fiber spring of rest length `l0` and stiffness `k0` has
///
/// ```text
/// stiffness   k(t) = k0 (1 + (active_stiffness_factor - 1) a(t))
/// rest length r(t) = l0 (1 - active_shortening a(t))
/// ```
///
/// so at full activation and at its reference length a layer carries the active tension
/// `fiber_stiffness * active_stiffness_factor * active_shortening` per unit width.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct MuscleParams {
    /// Passive fiber membrane stiffness of one layer, dyn/cm, > 0.
    pub fiber_stiffness: f64,
    /// Cross-fiber membrane stiffness of one layer, dyn/cm, > 0.
    pub cross_stiffness: f64,
    /// Stiffness multiplier at full activation, >= 1.
    pub active_stiffness_factor: f64,
    /// Relative shortening of the fiber rest length at full activation, in `[0, 1)`.
    pub active_shortening: f64,
    /// Transverse (through-the-wall) modulus of the radial links tying the layers, dyn/cm^2,
    /// > 0: a link from a point of area `A` with length `l` has stiffness `modulus A / l`.
    pub radial_modulus: f64,
}

/// The left ventricle: nested truncated prolate spheroids, open at the base.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct VentricleParams {
    /// Endocardial equatorial semi-axis `a`, cm.
    pub radius: f64,
    /// Endocardial polar semi-axis `c` (centre to apex), cm, > `radius`.
    pub half_length: f64,
    /// Height of the base plane above the equator, as a fraction `xi` of `half_length`, in
    /// `(-0.5, 0.8)`.
    pub base_fraction: f64,
    /// Wall thickness, cm: layer `j` of `n` has semi-axes `a + j t/(n-1)`, `c + j t/(n-1)`.
    pub wall_thickness: f64,
    /// Number of layers through the wall, in `[3, 16]`.
    pub layers: usize,
    /// Fiber helix angle on the endocardium, degrees in `[-80, 80]`.
    pub helix_endocardium: f64,
    /// Fiber helix angle on the epicardium, degrees in `[-80, 80]`.
    pub helix_epicardium: f64,
    /// Radius of the apical caps (circumferential fibers) as a fraction of each layer's `a`,
    /// in `[0.2, 0.7]`.
    pub apex_cap_fraction: f64,
    /// Clearance between each valve ring and the base rim, cm, > 0.
    pub ring_margin: f64,
    /// Muscle stiffness and activation gain.
    pub muscle: MuscleParams,
    /// Membrane stiffness of the fibrous base plate around the rings, dyn/cm, > 0.
    pub base_stiffness: f64,
    /// Fiber stiffness of the mitral and aortic annuli (the ring loops in the base), dyn/cm.
    pub annulus_stiffness: f64,
    /// Total stiffness of the tethers holding every epicardial point at its initial position
    /// (the pericardium and the tissue around the heart), dyn/cm, >= 0 (0: a free ventricle).
    /// Soft: it keeps the ventricle from swinging on its vessels under the inflow jet's thrust
    /// (~1e4 dyn) while resisting the wall's systolic motion by well under 1 mmHg.
    pub support_stiffness: f64,
}

/// The left atrium: a sphere, truncated by a flat roof, on a neck that rises from the mitral
/// ring; two layers on the spherical body, one on the neck.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct AtriumParams {
    /// Radius of the spherical body (inner layer), cm.
    pub radius: f64,
    /// Radius of the body's lower section, where the neck joins it, cm, in `(ring, radius)`.
    pub neck_top_radius: f64,
    /// Height of the neck above the base plane, cm, > 0.
    pub neck_height: f64,
    /// Radius of the flat roof that carries the pulmonary veins, cm, < `radius`.
    pub roof_radius: f64,
    /// Wall thickness of the body (distance between the two layers), cm, > 0.
    pub wall_thickness: f64,
    /// Clearance between the outer layer and the aorta, cm, > 0.
    pub aorta_clearance: f64,
    /// Muscle stiffness and activation gain.
    pub muscle: MuscleParams,
    /// Membrane stiffness of the roof, dyn/cm, > 0.
    pub roof_stiffness: f64,
}

/// The mitral valve: an anterior and a posterior leaflet hanging from the mitral ring, tied by
/// chordae to two papillary tips.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct MitralValveParams {
    /// Ring (annulus) radius, cm.
    pub ring_radius: f64,
    /// Angular span of the anterior leaflet's attachment, degrees in `[60, 180]`.
    pub anterior_span: f64,
    /// Anterior leaflet length from the ring to the middle of its free edge, cm.
    pub anterior_length: f64,
    /// Posterior leaflet length from the ring to the middle of its free edge, cm.
    pub posterior_length: f64,
    /// Leaflet length at the commissures, cm, <= both lengths.
    pub commissure_length: f64,
    /// Free-edge radius as a fraction of the ring radius (the open funnel), in `[0.5, 1]`.
    pub free_edge_fraction: f64,
    /// Fraction of each leaflet's drop, at its free edge, that hangs straight down at the
    /// free-edge radius (a coaptation skirt), in `[0, 0.8]`; 0 (the default): the whole
    /// leaflet is the cone from the ring to the free edge. With a skirt the cone narrows over
    /// the first `1 - skirt` of the drop and the rest is a cylinder: closing folds the skirts
    /// of the two leaflets against each other face to face, lips `skirt` of the drop deep.
    pub skirt: f64,
    /// 0 (the default): the leaflets are built open, as the funnel above. `> 0`: they are
    /// built closed, both free edges on one circular arc (the coaptation line) from one
    /// commissure to the other, bowed towards the posterior leaflet, whose length is
    /// `coaptation_arc` times the distance between the commissures, in `[1.1, pi/2]` (`pi/2`:
    /// a half circle), and which must meet the ring at 10 degrees or more (refused otherwise:
    /// with `anterior_span` 180 and a half circle the posterior leaflet would have no width).
    /// The anterior leaflet's free edge lies half a `spacing` inside the arc, the posterior's
    /// half a spacing outside (near the commissures that can be up to half a spacing beyond
    /// the ring's radius), so a `skirt` makes them lips face to face, a spacing apart, as
    /// built. The free-edge radius is then not used, but `free_edge_fraction` still sets the
    /// angle by which the columns' ring ends drift from the commissures with depth (the
    /// slits, as for the funnel), and `commissure_gap` also insets each free edge's ends along
    /// the arc by half the gap. The arc being longer than the chord is what lets the valve
    /// open: the anterior free edge swings across to bow the other way without stretching.
    /// The chordae (also the `belly_chordae`) are at rest as built, or `chordae_slack`
    /// longer: they hold the free edges where they are built, against prolapse.
    pub coaptation_arc: f64,
    /// For a valve built closed (`coaptation_arc > 0`): each chorda's rest length is `1 +
    /// chordae_slack` times its built length, in `[0, 0.5]`; 0 (the default): at rest as
    /// built. Slack chordae leave the leaflets free until stretched by the slack, then hold
    /// them against prolapse. (Probed on the shipped heart, slack 0.2 did not let the
    /// posterior leaflet swing open in diastole: docs/heart_probes.md, session 26.) Needs the
    /// `Cable` law (a linear spring shorter than its rest length would push); unused for the
    /// funnel, whose chordae's slack `coaptation_depth` sets.
    pub chordae_slack: f64,
    /// Width of the commissural slits at the free edge, in units of `spacing`, in `[0, 4]`.
    pub commissure_gap: f64,
    /// Depth of the papillary tips below the base plane, cm, > the longer leaflet.
    pub papillary_depth: f64,
    /// Horizontal distance of the papillary tips from the mitral axis (under the commissures),
    /// as a fraction of the ring radius, in `[0, 1.5]`.
    pub papillary_offset: f64,
    /// Circumferential fiber membrane stiffness, dyn/cm.
    pub fiber_stiffness: f64,
    /// Radial fiber membrane stiffness, dyn/cm.
    pub cross_stiffness: f64,
    /// Total stiffness of all chordae together, dyn/cm (shared equally among them).
    pub chordae_stiffness: f64,
    /// Depth below the ring plane at which the chordae hold the closed valve's free edge, cm,
    /// in `(0, commissure_length]`. Each chorda's rest length is its length when its leaflet
    /// column, swung about the ring like a hinge, has its free edge at this depth (or the
    /// initial length if that is longer): slack while the valve opens and closes, taut
    /// against prolapse into the atrium. Unused for a valve built closed (`coaptation_arc >
    /// 0`), whose chordae are at rest as built.
    pub coaptation_depth: f64,
    /// Where a second row of chordae (the "strut" chordae of the leaflets' bellies) holds each
    /// leaflet, as a fraction of the way from the ring to the free edge, in `[0, 0.9]`; 0 (the
    /// default): none. Each of these chordae has the free-edge chordae's stiffness per chorda
    /// (`chordae_stiffness` over their number) and is slack until its leaflet column has
    /// swung shut as the free edge's does (the point is then `eta * coaptation_depth` below
    /// the ring plane, `eta` its row's fraction: the row nearest `belly_chordae`, strictly
    /// between the ring and the free edge), so it holds the belly against ballooning into the
    /// atrium.
    pub belly_chordae: f64,
    /// Total stiffness of the links that carry each papillary tip on the ventricular wall
    /// (the papillary muscle: links from the tip to its nearest endocardial points), dyn/cm.
    pub papillary_stiffness: f64,
    /// Law of the leaflets' links and the chordae: `Cable` (the default: slack when shorter
    /// than at rest, so the open funnel can fold shut) or `Linear`.
    pub fiber_law: SpringLaw,
}

/// The aortic valve: three cusps in the aortic ring, closed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct AorticValveParams {
    /// Ring (annulus) radius, cm; also the aorta's radius.
    pub ring_radius: f64,
    /// Depth of each cusp's belly below the ring plane, as a fraction of the ring radius, in
    /// `[0, 1]`.
    pub belly_depth: f64,
    /// Gap between the free edges of neighbouring cusps, in units of `spacing`, in `(0, 4]`
    /// (the closed build).
    pub coaptation_gap: f64,
    /// 0 (the default): the cusps are built closed. In `(0, 0.9]`: built open, standing in
    /// the aorta with a central orifice of this fraction of the ring radius (see the
    /// builder's `aortic` module).
    pub open_radius: f64,
    /// Height of the commissure posts of cusps built open, as a fraction of the ring radius, in
    /// `(0, 3]`; rounded to an even row of the aorta's tube (without sinuses). It must leave
    /// the cusps long enough to reach the centre (the build says so if not). With sinuses
    /// (`aorta.sinus_bulge > 0`) it is also their height, exactly: the posts stand at the
    /// sinotubular junction.
    pub cusp_height: f64,
    /// Angle of the first commissure about the ring's centre, degrees in `[-180, 180]`, from
    /// `+x` (towards the ventricle's side away from the mitral ring) counterclockwise seen
    /// from above; the others follow at 120 and 240. At 0 a cusp faces the mitral ring; at 60
    /// a commissure does, as in the heart (where the aortic-mitral curtain joins the
    /// anterior mitral leaflet to the wall between the left and non-coronary cusps).
    pub commissure_angle: f64,
    /// How much longer the free edge of a cusp built open is than the `2 ring_radius` it needs
    /// to reach the centre and back, as a fraction in `[0, 1]` (unused when the cusps are built
    /// closed). More slack dips the free edge deeper, so it may need a larger `cusp_height`.
    pub free_edge_slack: f64,
    /// 0 (the default): unused. Above 0: the cusps are built closed on commissure posts
    /// `cusp_height` ring radii up, their free edges falling from the posts to meet near the
    /// centre (the apexes `coaptation_gap` spacings apart) this many ring radii below them
    /// (see the builder's `aortic` module); in `(0, cusp_height)`, and not with `open_radius`.
    pub coaptation_drop: f64,
    /// Circumferential fiber membrane stiffness, dyn/cm.
    pub fiber_stiffness: f64,
    /// Radial membrane stiffness, dyn/cm.
    pub cross_stiffness: f64,
    /// Law of the cusps' links: `Cable` (the default: slack when shorter than at rest) or
    /// `Linear`.
    pub fiber_law: SpringLaw,
}

/// A capped vessel (the ascending aorta).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct AortaParams {
    /// Length from the aortic ring to the cap, cm.
    pub length: f64,
    /// Circumferential fiber membrane stiffness, dyn/cm.
    pub fiber_stiffness: f64,
    /// Axial membrane stiffness, dyn/cm.
    pub cross_stiffness: f64,
    /// Total stiffness of the tethers holding the cap's points at their initial positions
    /// (the great vessel fixed to the body), dyn/cm, >= 0 (0: a free cap).
    pub anchor_stiffness: f64,
    /// The sinuses of Valsalva: how far the wall bulges out behind the middle of each cusp,
    /// halfway up to the posts' height (`aortic_valve.cusp_height`), as a fraction of the
    /// ring radius in `[0, 1]` (0: a straight tube; the sinuses of the adult aortic root
    /// are about 1.4 times the annulus wide, a bulge of 0.4).
    pub sinus_bulge: f64,
}

/// The pulmonary veins: vertical capped tubes on the atrial roof.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct PulmonaryVeinParams {
    /// Number of veins, 2 or 4.
    pub count: usize,
    /// Radius, cm.
    pub radius: f64,
    /// Length from the roof to the cap, cm.
    pub length: f64,
    /// Circumferential fiber membrane stiffness, dyn/cm.
    pub fiber_stiffness: f64,
    /// Axial membrane stiffness, dyn/cm.
    pub cross_stiffness: f64,
    /// Total stiffness of the tethers holding each cap's points at their initial positions,
    /// dyn/cm, >= 0 (0: free caps).
    pub anchor_stiffness: f64,
    /// Depth of each vein's source below its cap on the vein's axis, cm, in `(0, length)`;
    /// `None` (the default): half a radius. The pressure a source's law reads is the
    /// kernel-weighted pressure at the source, so a source within a kernel's reach of the cap
    /// reads the cap's own pressure spike (the anchors and the tube's tension meet there)
    /// instead of the lumen's.
    pub source_depth: Option<f64>,
}

/// Parameters of [`left_heart`](super::left_heart). CGS units (cm, g, s; stiffness in dyn/cm,
/// moduli in dyn/cm^2), angles in degrees. The defaults and their justification are in the
/// [module documentation](super).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct LeftHeartParams {
    /// Target distance between neighbouring points along and across fibers, cm. Pass `h/2`
    /// for a grid of spacing `h` (Peskin's rule against leaks). Not part of the serialized
    /// form (a case file gives it beside the parameters, defaulting to `h/2`).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub spacing: f64,
    /// Centre of the heart's bounding box, cm. Not part of the serialized form (a case file
    /// gives it beside the parameters, defaulting to the domain's centre).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub center: [f64; 3],
    /// Left ventricle.
    pub ventricle: VentricleParams,
    /// Left atrium.
    pub atrium: AtriumParams,
    /// Mitral valve.
    pub mitral_valve: MitralValveParams,
    /// Aortic valve.
    pub aortic_valve: AorticValveParams,
    /// Ascending aorta.
    pub aorta: AortaParams,
    /// Pulmonary veins.
    pub pulmonary_veins: PulmonaryVeinParams,
    /// Ventricular activation level `a(t)`, with values in `[0, 1]`.
    pub ventricle_activation: TimeFunction,
    /// Atrial activation level `a(t)`, with values in `[0, 1]`.
    pub atrium_activation: TimeFunction,
}

/// The parts' defaults are those of [`LeftHeartParams::default`], so that a serialized form
/// may give only the fields it changes (except inside [`MuscleParams`], which is given whole:
/// the ventricle's and the atrium's defaults differ).
macro_rules! part_default {
    ($($ty:ident => $field:ident),* $(,)?) => {
        $(impl Default for $ty {
            fn default() -> Self {
                LeftHeartParams::default().$field
            }
        })*
    };
}

part_default!(
    VentricleParams => ventricle,
    AtriumParams => atrium,
    MitralValveParams => mitral_valve,
    AorticValveParams => aortic_valve,
    AortaParams => aorta,
    PulmonaryVeinParams => pulmonary_veins,
);

/// Heart period at 72 beats per minute, s.
pub const HEART_PERIOD: f64 = 60.0 / 72.0;

impl Default for LeftHeartParams {
    fn default() -> Self {
        let ventricle_muscle = MuscleParams {
            fiber_stiffness: 3.0e5,
            cross_stiffness: 7.5e4,
            active_stiffness_factor: 2.0,
            active_shortening: 0.3,
            radial_modulus: 5.0e5,
        };
        let atrium_muscle = MuscleParams {
            fiber_stiffness: 5.0e4,
            cross_stiffness: 1.25e4,
            active_stiffness_factor: 2.0,
            active_shortening: 0.3,
            radial_modulus: 1.0e5,
        };
        LeftHeartParams {
            spacing: 0.125,
            center: [8.0; 3],
            ventricle: VentricleParams {
                radius: 2.7,
                half_length: 5.4,
                base_fraction: 0.25,
                wall_thickness: 0.9,
                layers: 3,
                helix_endocardium: 60.0,
                helix_epicardium: -60.0,
                apex_cap_fraction: 0.4,
                ring_margin: 0.15,
                muscle: ventricle_muscle,
                base_stiffness: 1.0e6,
                annulus_stiffness: 2.0e6,
                support_stiffness: 2.0e5,
            },
            atrium: AtriumParams {
                radius: 2.1,
                neck_top_radius: 1.6,
                neck_height: 0.6,
                roof_radius: 1.75,
                wall_thickness: 0.25,
                aorta_clearance: 0.25,
                muscle: atrium_muscle,
                roof_stiffness: 2.0e5,
            },
            mitral_valve: MitralValveParams {
                ring_radius: 1.3,
                anterior_span: 120.0,
                anterior_length: 2.0,
                posterior_length: 1.6,
                commissure_length: 0.6,
                free_edge_fraction: 0.75,
                skirt: 0.0,
                coaptation_arc: 0.0,
                chordae_slack: 0.0,
                commissure_gap: 1.0,
                papillary_depth: 3.3,
                papillary_offset: 0.9,
                fiber_stiffness: 2.0e6,
                cross_stiffness: 5.0e5,
                chordae_stiffness: 6.0e6,
                coaptation_depth: 0.6,
                belly_chordae: 0.0,
                papillary_stiffness: 1.0e7,
                fiber_law: SpringLaw::Cable,
            },
            aortic_valve: AorticValveParams {
                ring_radius: 1.0,
                belly_depth: 0.4,
                coaptation_gap: 1.0,
                open_radius: 0.0,
                cusp_height: 1.5,
                commissure_angle: 0.0,
                free_edge_slack: 0.01,
                coaptation_drop: 0.0,
                fiber_stiffness: 2.0e6,
                cross_stiffness: 5.0e5,
                fiber_law: SpringLaw::Cable,
            },
            aorta: AortaParams {
                length: 4.5,
                fiber_stiffness: 1.0e6,
                cross_stiffness: 5.0e5,
                anchor_stiffness: 2.0e6,
                sinus_bulge: 0.0,
            },
            pulmonary_veins: PulmonaryVeinParams {
                count: 4,
                radius: 0.55,
                length: 1.5,
                fiber_stiffness: 2.0e5,
                cross_stiffness: 1.0e5,
                anchor_stiffness: 1.0e6,
                source_depth: None,
            },
            ventricle_activation: TimeFunction::Activation {
                period: HEART_PERIOD,
                onset: 0.16,
                duration: 0.40,
                rest: 0.0,
                active: 1.0,
            },
            atrium_activation: TimeFunction::Activation {
                period: HEART_PERIOD,
                onset: 0.02,
                duration: 0.15,
                rest: 0.0,
                active: 1.0,
            },
        }
    }
}

/// The helix angle (degrees) of layer `j` of `n`, linear from endocardium to epicardium.
pub(crate) fn layer_helix(v: &VentricleParams, j: usize) -> f64 {
    let f = j as f64 / (v.layers - 1) as f64;
    v.helix_endocardium + (v.helix_epicardium - v.helix_endocardium) * f
}

/// Smallest nonzero helix angle magnitude, degrees (rows get `1/sin|alpha|` times denser).
pub(crate) const MIN_HELIX: f64 = 5.0;
