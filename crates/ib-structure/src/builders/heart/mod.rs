//! Peskin's left heart: parametric geometry of a heart made entirely of elastic and
//! contractile fibers, to be immersed in a viscous incompressible fluid.
//!
//! [`left_heart`] builds, from [`LeftHeartParams`], six parts, each a [`Structure<3>`] with its
//! force models: the left ventricle, the left atrium, the mitral and aortic valves, the
//! ascending aorta and the pulmonary veins; plus the landmarks a simulation needs (valve rings,
//! pressure gauges, source and sink positions) and closed triangle lists over the ventricular
//! and atrial cavities. CGS units throughout (cm, g, s; forces in dyn, stiffnesses in dyn/cm).
//!
//! # Geometry
//!
//! ```text
//!                 veins (capped)      aorta (capped)
//!                   ||  ||              |    |
//!               .---roof---.            |    |
//!              /   atrium   \           |    |      z
//!              \            /           |    |      ^
//!               '-.  neck .'            |_AV_|      |
//!   base plane ====\==MV==/==== plate ==|====|===   +--> x
//!                  |\    /|                  |
//!                  | leaflets  chordae       |    left ventricle: nested
//!                  |   \ /     ...           |    truncated prolate spheroids
//!                   \   * papillary tips    /
//!                     '-.______________.-'
//!                            apex
//! ```
//!
//! - **Left ventricle.** `layers` (>= 3) nested prolate spheroids, layer `j` with semi-axes
//!   `a + j t/(n-1)`, `c + j t/(n-1)` about one centre (the endocardium `a`, `c`, wall `t`),
//!   all truncated by the base plane `z = xi c` above the equator. The endocardium's base disc
//!   is closed by a flat *base plate* (the fibrous skeleton) with two circular holes, the
//!   mitral ring (towards `-x`) and the aortic ring (towards `+x`), each `ring_margin` from the
//!   rim. The other layers end freely at the base plane. Radial links tie every point of a
//!   layer to the nearest point of the next. Near the apex (`rho < apex_cap_fraction a`) each
//!   layer is closed by a cap of circumferential rings. Every epicardial point is tethered
//!   where it starts (`support_stiffness` in all: the pericardium and the surrounding tissue),
//!   softly enough that the systolic wall motion feels well under 1 mmHg of it, but the
//!   ventricle no longer swings on its vessels under the thrust of the atrial jet.
//! - **Left atrium.** A neck rises `neck_height` from the mitral ring (a C1 cubic blend of
//!   centre and radius) into a spherical body, truncated by a flat roof that carries the
//!   pulmonary veins. The body's outer layer is the concentric sphere `wall_thickness` further
//!   out; the neck is a single layer. The body leans away from the aorta (`aorta_clearance`).
//! - **Mitral valve.** Two leaflets hang from the ring as an open funnel (free-edge radius
//!   `free_edge_fraction` of the ring; with a `skirt`, the last part of the drop hangs
//!   straight down at that radius, a coaptation zone): the anterior leaflet (towards the aorta, `anterior_span`
//!   degrees of the ring, longer) and the posterior leaflet (the rest). Their lengths vary as
//!   `commissure_length + (length - commissure_length) sin(pi xi)` across each leaflet; slits
//!   of `commissure_gap` spacings separate them at the commissures. Every free-edge point has a
//!   chorda to the nearer of two papillary tips, under the commissures at depth
//!   `papillary_depth`. Each tip is carried by the ventricular wall: a papillary muscle of
//!   links from the tip to copies (joints) of its 8 nearest endocardial points, so the tips
//!   follow the wall as it contracts. The chordae (cables) are slack while the valve is open:
//!   each one's rest length is its length once its leaflet column, swung about the ring like a
//!   hinge, has its free edge `coaptation_depth` below the ring plane, so they hold the closed
//!   leaflets there, against prolapse into the atrium. With `belly_chordae > 0` a second row
//!   of chordae holds each leaflet that fraction of the way down (slack in the same way,
//!   taut once the swung column puts the row `belly_chordae * coaptation_depth` below the
//!   ring), against the belly's ballooning. Or (`coaptation_arc > 0`) built closed: both
//!   free edges on one arc from commissure to commissure (the coaptation line, bowed towards
//!   the posterior leaflet and longer than the commissures' distance, so the anterior edge
//!   can swing across and open the valve without stretching), the anterior half a spacing
//!   inside it and the posterior half a spacing outside; with a `skirt` the two leaflets end
//!   in lips face to face. The chordae then hold the free edges where they are built, or,
//!   with `chordae_slack`, that fraction of their length further (slack until stretched by
//!   it, then taut against prolapse).
//! - **Aortic valve.** Three cusps in the aortic ring, closed: each free edge runs straight
//!   from a commissure to the cusp's apex near the centre and on to the next commissure (the
//!   apexes `coaptation_gap` spacings apart); the bellies sag towards the ventricle by
//!   `belly_depth` ring radii. Or (`open_radius > 0`) built open: the cusps stand in the
//!   aorta, their free edges hanging between three commissure posts on the aortic wall
//!   (`cusp_height` ring radii up) around a central orifice of `open_radius` ring radii, with
//!   a pocket behind each cusp that the backflow fills to close it (see `aortic`). Or
//!   (`coaptation_drop > 0`) built closed on the same posts: the free edges fall straight
//!   from the posts to apexes near the centre `coaptation_drop` ring radii below them, face
//!   to face with their neighbours', long enough to open against the wall.
//!   `commissure_angle` turns the cusps about the ring's axis.
//! - **Aorta and pulmonary veins.** Vertical tubes (the aorta of the aortic ring's radius,
//!   `count` veins on the roof) with flat caps: blind ends where the sink and the sources go.
//!   With `aorta.sinus_bulge > 0` the aorta's wall bulges out behind each cusp up to the
//!   cusps' height, as the sinuses of Valsalva (see `vessels::Sinus`).
//!   The caps are held at their initial positions by [`Tethers`] (`anchor_stiffness`, the
//!   great vessels fixed to the body): without them nothing holds the heart in place, and the
//!   momentum the sources and jets give the blood carries it away.
//!
//! The built state is late diastole: mitral valve open, aortic valve closed, muscle relaxed.
//! The long axis is vertical (apex down); rotate the points if another orientation is wanted.
//! Everything is finally translated so that the bounding box of all parts is centred on
//! [`LeftHeartParams::center`].
//!
//! # Fiber architecture
//!
//! Every layer and membrane is a triangulated *sheet* ([`Sheet`]) whose triangle edges are
//! fibers (strong) or cross-fiber links (weaker): each layer is a fiber-reinforced membrane.
//! All links are linear springs whose rest lengths are their initial lengths, so the built
//! state carries no force. A fiber link of length `l` representing a strip of width `w` has
//! stiffness `K w / l` for a membrane stiffness `K` (tension per unit width per unit strain),
//! so the membrane's response does not depend on the spacing; other links have stiffness `K`.
//!
//! - **Ventricle: helices.** On layer `j` the fibers make the helix angle
//!   `alpha_j = helix_endocardium + (helix_epicardium - helix_endocardium) j/(n-1)` with the
//!   circumferential direction: `e_f = cos(alpha) e_c + sin(alpha) e_l`, `e_c` counterclockwise
//!   seen from the base (`+z`), `e_l` along the meridian towards the base; positive angles are
//!   right-handed helices (the endocardium, after Streeter). The points lie on rows of
//!   constant latitude with `P` points each; row `k + 1` is turned with respect to row `k` by
//!   `(sigma_{k+1} - sigma_k) / tan(alpha)`, `sigma` the conformal latitude (`d sigma = du/rho`,
//!   `u` the meridian arclength), so the fiber links `(k, m) - (k + 1, m)` follow loxodromes,
//!   the curves of constant angle `alpha`. Rows are `f |sin alpha|` apart (fiber links of
//!   length `f`) and `P` makes the in-row chords `<= f`, with `f = s` for `|alpha| <= 60`
//!   degrees and `f = s / (2 sin(|alpha|/2))` beyond, so that the cells' short diagonals are
//!   `<= s` too; each quad is split along its shorter diagonal. A layer with `alpha = 0` has the rows
//!   as fibers, staggered by half a step and `(sqrt(3)/2) s` apart. Angles with
//!   `0 < |alpha| < 5` degrees are rejected (rows would be `1/sin|alpha|` times denser).
//!   The apical caps have circumferential fibers; the base plate is passive, with the ring
//!   loops as stiff annulus fibers.
//! - **Atrium**: circumferential fibers (the rows) on both layers; the roof is passive.
//! - **Valves**: circumferential fibers (leaflet rows of constant depth; cusp rows from
//!   commissure to commissure, about as long as the ring arc between them, so that the cusps
//!   open without stretching; resampled at `0.7 s`) joined by zippers, whose links are the
//!   radial fibers. The valves' links and the chordae are **cables** by default
//!   ([`SpringLaw::Cable`](crate::SpringLaw::Cable), `fiber_law`): they pull when stretched and
//!   go slack when shorter than at rest, so that the leaflets, built open, can fold shut and
//!   the cusps, built shut, can fold open, as real collagen does.
//!   **Vessels**: circumferential fibers with (zigzag) axial links; flat caps of rings.
//!
//! **Activation.** The fibers of the ventricle and of the atrium carry the chamber's
//! activation level `a(t)` ([`LeftHeartParams::ventricle_activation`],
//! [`LeftHeartParams::atrium_activation`], values in `[0, 1]`): stiffness
//! `k0 (1 + (kappa - 1) a(t))` and rest length `l0 (1 - epsilon a(t))` ([`MuscleParams`]). At
//! full activation and at its reference length a layer pulls with the tension
//! `K_f kappa epsilon` per unit width. The default curves are [`TimeFunction::Activation`]
//! raised-cosine pulses at 72 beats/min (period `60/72 = 0.8333` s): the atrium from `0.02` s
//! for `0.15` s (peak `0.095` s), the ventricle from `0.16` s for `0.40` s (peak `0.36` s,
//! relaxed from `0.56` s): the atrial pulse precedes the ventricular one by a PR interval of
//! `0.14` s, and ventricular systole lasts about 0.3–0.4 s. Both are 0 at `t = 0`.
//! Valves and vessels are passive. Nothing carries mass (neutrally buoyant).
//!
//! # Defaults (adult human) and why
//!
//! | quantity | default | physiology |
//! |---|---|---|
//! | LV endocardium `a`, `c`, base `xi` | 2.7, 5.4 cm, 0.25 | internal diameter 5.4 cm (normal end-diastolic 4.2–5.8); base-to-apex 6.75 cm |
//! | LV cavity | 112.7 mL (exact) | end-diastolic volume 100–150 mL |
//! | LV wall, layers, helix | 0.9 cm, 3, +60 / 0 / -60 deg | wall 0.6–1.1 cm; Streeter's transmural +60 to -60 |
//! | mitral, aortic ring radius | 1.3, 1.0 cm | annulus diameters 2.6–3.5 and 2.0–2.5 cm |
//! | atrium body, roof, wall | radius 2.1, 1.75, 0.25 cm | cavity 34.5 mL (normal maximum ~40–60, kept small for the point count); wall 2–3 mm |
//! | leaflets (anterior, posterior) | 2.0, 1.6 cm, anterior 120 deg of the ring | anterior ~2.3, posterior ~1.3 cm; anterior third of the annulus |
//! | aorta, veins | 4.5 cm; 4 × radius 0.55, 1.5 cm | ascending aorta ~5 cm; vein ostia 1.0–1.5 cm |
//!
//! Stiffnesses are membrane stiffnesses `K` (dyn/cm) of one layer; they will be tuned:
//!
//! - **Ventricle** `K_f = 3e5`, cross `7.5e4`, `kappa = 2`, `epsilon = 0.3`, so each layer
//!   pulls with `N = K_f kappa epsilon = 1.8e5` dyn/cm at full activation. Cutting a thick
//!   spherical wall in half balances `p pi R_0^2 = sum_j 2 pi R_j N_j`: the outer layers count
//!   with their larger radii; the helix angles share each tension between the hoop (`cos^2`)
//!   and meridional (`sin^2`) directions of the spheroid. The tests measure the pressure the
//!   active wall holds at its reference volume by virtual work (`-sum_k F_k . n_k` over the
//!   endocardial area): **1.53e5 dyn/cm^2 = 115 mmHg**, enough to eject against systolic
//!   pressure. Passively the tension is `K_f e` at fiber strain `e`, the fraction
//!   `e / (kappa epsilon)` of the active one: a 5% strain holds about `1.3e4` dyn/cm^2
//!   (10 mmHg, an end-diastolic pressure). Radial links:
//!   modulus `5e5` dyn/cm^2 (stiffer than passive myocardium, to keep the layers together).
//! - **Atrium** `K_f = 5e4`, cross `1.25e4`, same `kappa`, `epsilon`: measured isometric
//!   pressure **2.6e4 dyn/cm^2 = 20 mmHg**, above the 5–10 mmHg of the a-wave. Radial modulus
//!   `1e5` dyn/cm^2.
//! - **Valve leaflets** `2e6` circumferential, `5e5` radial: real leaflets have
//!   `E t ~ 2e6–1e7` dyn/cm (E of MPa, 1 mm thick); 120 mmHg on a cusp of curvature radius
//!   ~1 cm (`1.6e5` dyn/cm of tension) stretches them ~8%. Chordae `6e6` dyn/cm in total, so
//!   that the load on the closed mitral valve (`1.6e5 * 5.3 = 8.5e5` dyn) stretches them
//!   ~1.4 mm; papillary muscles `1e7` dyn/cm each (a displacement well below a spacing).
//! - **Base plate** `1e6`, **annuli** `2e6`: the fibrous skeleton is much stiffer than muscle.
//! - **Anchors**: aorta cap `2e6`, vein caps `1e6` in all; pericardial support `2e5` (an
//!   inflow jet's thrust `rho Q v ~ 1e4` dyn moves the ventricle by ~0.05 cm; 0.5 cm of
//!   systolic wall motion over ~200 cm^2 of epicardium costs ~0.4 mmHg).
//! - **Aorta** `1e6` / `5e5` (E ~0.5 MPa, 2 mm: ~13% hoop strain at 100 mmHg), **veins**
//!   `2e5` / `1e5` (4% at 10 mmHg), **roof** `2e5`.
//!
//! # Spacing and joints
//!
//! With `spacing = s` every link of every sheet, along or across the fibers, is at most `s`
//! (measured: `<= 1.000 s` for every spacing from 0.0625 to 0.275 cm; the base plate and
//! roof are Delaunay triangulations with boundary chords `<= 0.55 s`), so with `s = h/2` no
//! fluid leaks through at grid spacing `h`. Links between layers (radial) and chordae are
//! longer: they are not membranes. The parts are separate
//! structures; where they meet (the rings, the veins' bases) each part has its own copy of the
//! shared points at bitwise identical positions ([`Joint`]). In the IB method coincident
//! points interpolate the same velocity, so the copies move together.
//!
//! # Point counts and accuracy at the defaults (`s = 0.125` cm)
//!
//! | part | points |
//! |---|---|
//! | left ventricle (3 layers, caps, base plate) | 37 662 |
//! | left atrium | 8 829 |
//! | mitral valve | 2 095 |
//! | aortic valve | 1 683 |
//! | aorta | 2 637 |
//! | pulmonary veins | 2 184 |
//! | **total** | **55 090** |
//!
//! The bounding box is 8.1 x 7.2 x 12.3 cm (at least 1.8 cm from the faces of a 16 cm cube).
//! The polyhedral cavity is inscribed in the exact truncated spheroid: relative volume error
//! `-1.6e-3` at `s = 0.25`, `-4.0e-4` at `s = 0.125` (second order). The measured helix angles
//! of the fiber links deviate from the prescribed ones by at most 0.03 degrees. The build takes
//! about half a second (release).
//!
//! # Simplifications
//!
//! - Each ventricular layer has the same number of points on every row, so rows near the apex
//!   are denser than needed (about 25% more points than an ideal layout).
//! - Only the endocardium meets the base plate; the other layers end freely at the base
//!   plane. The apical caps have circumferential fibers, not the apical vortex.
//! - The atrial neck is a single layer; the roof and the base plate are passive.
//! - The mitral leaflets are separated by slits at the commissures; the papillary muscles
//!   are passive links, not contracting with the wall.
//!
//! # Example
//!
//! ```
//! use ib_structure::builders::heart::{LeftHeartParams, cavity_volume, left_heart};
//!
//! let mut p = LeftHeartParams::default();
//! p.spacing = 0.25; // coarse, for a quick look; a simulation uses h/2
//! let heart = left_heart(&p).unwrap();
//! let v = cavity_volume(heart.ventricle.structure.points(), &heart.ventricle_cavity);
//! let exact = p.ventricle_cavity_volume();
//! assert!(v < exact && v > 0.95 * exact);
//! assert!(heart.mitral_valve.structure.is_internal()); // carried by the wall
//! assert!(!heart.ventricle.structure.is_internal()); // the pericardial support
//! ```
//!
//! [`Structure<3>`]: crate::Structure
//! [`Tethers`]: crate::Tethers
//! [`TimeFunction::Activation`]: crate::TimeFunction::Activation

mod aortic;
mod atrium;
mod cavity;
mod layout;
mod mesh;
mod mitral;
mod params;
mod plate;
mod rows;
mod types;
mod validate;
mod ventricle;
mod vessels;

pub use cavity::{cavity_volume, cavity_volume_gradient, truncated_spheroid_volume};
pub use params::{
    AortaParams, AorticValveParams, AtriumParams, HEART_PERIOD, HeartError, LeftHeartParams,
    MitralValveParams, MuscleParams, PulmonaryVeinParams, VentricleParams,
};
pub use types::{HeartPart, Joint, Landmarks, LeftHeart, PartId, Ring, Sheet};

use crate::SpringLaw;
use layout::Layout;
use mesh::{PartBuilder, Stiffness};

/// Builds the left heart: see the [module documentation](self).
pub fn left_heart(p: &LeftHeartParams) -> Result<LeftHeart, HeartError> {
    p.validate()?;
    let lay = Layout::new(p)?;
    let s = lay.s;
    let mut lv = ventricle::ventricle(p, &lay)?;
    let mut la = atrium::atrium(p, &lay)?;
    let mut mv = mitral::mitral_valve(p, &lay, &lv.part.points, &lv.cavity);
    let mut av = aortic::aortic_valve(p, &lay)?;

    let mut ao = PartBuilder::new(PartId::Aorta);
    let ao_ring = ao.extend(lay.aortic.points());
    let st = Stiffness {
        fiber: p.aorta.fiber_stiffness,
        cross: p.aorta.cross_stiffness,
    };
    let aorta = vessels::capped_tube(&mut ao, &ao_ring, &lay.aortic, &lay.aorta, s, st, "aorta");
    ao.anchor(&aorta.cap, p.aorta.anchor_stiffness);
    let mut sink = aorta.inside;

    let mut pv = PartBuilder::new(PartId::PulmonaryVeins);
    let pvp = &p.pulmonary_veins;
    let st = Stiffness {
        fiber: pvp.fiber_stiffness,
        cross: pvp.cross_stiffness,
    };
    let mut vein_rings = Vec::new();
    let mut sources = Vec::new();
    for (i, g) in lay.veins.iter().enumerate() {
        let ring = pv.extend(g.points());
        let rows = vessels::TubeRows::new(g, pvp.length, s, None);
        let vein = vessels::capped_tube(&mut pv, &ring, g, &rows, s, st, &format!("vein {i}"));
        pv.anchor(&vein.cap, pvp.anchor_stiffness);
        sources.push(match pvp.source_depth {
            Some(depth) => vein.below_cap(depth),
            None => vein.inside,
        });
        vein_rings.push(ring);
    }

    // Centre the bounding box of everything on `center`.
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for part in [&lv.part, &la.part, &mv.part, &av.part, &ao, &pv] {
        for q in &part.points {
            for d in 0..3 {
                lo[d] = lo[d].min(q[d]);
                hi[d] = hi[d].max(q[d]);
            }
        }
    }
    let shift: [f64; 3] = std::array::from_fn(|d| p.center[d] - 0.5 * (lo[d] + hi[d]));
    let moved = |q: [f64; 3]| -> [f64; 3] { std::array::from_fn(|d| q[d] + shift[d]) };
    for part in [
        &mut lv.part,
        &mut la.part,
        &mut mv.part,
        &mut av.part,
        &mut ao,
        &mut pv,
    ] {
        part.translate(shift);
    }
    sink = moved(sink);
    for q in &mut sources {
        *q = moved(*q);
    }

    let muscle = |tf: &crate::TimeFunction, m: &MuscleParams| {
        (
            tf.affine(1.0, m.active_stiffness_factor - 1.0),
            tf.affine(1.0, -m.active_shortening),
        )
    };
    let lv_act = muscle(&p.ventricle_activation, &p.ventricle.muscle);
    let la_act = muscle(&p.atrium_activation, &p.atrium.muscle);

    let endo = &lay.layers[0];
    let pair =
        |a: &[usize], b: &[usize]| a.iter().zip(b).map(|(&i, &j)| [i, j]).collect::<Vec<_>>();
    let mut joints = vec![
        Joint {
            parts: [PartId::Ventricle, PartId::Atrium],
            pairs: pair(&lv.mitral, &la.mitral),
        },
        Joint {
            parts: [PartId::Ventricle, PartId::MitralValve],
            pairs: pair(&lv.mitral, &mv.ring)
                .into_iter()
                .chain(mv.wall.iter().copied())
                .collect(),
        },
        Joint {
            parts: [PartId::Atrium, PartId::MitralValve],
            pairs: pair(&la.mitral, &mv.ring),
        },
        Joint {
            parts: [PartId::Ventricle, PartId::AorticValve],
            pairs: pair(&lv.aortic, &av.ring),
        },
        Joint {
            parts: [PartId::Ventricle, PartId::Aorta],
            pairs: pair(&lv.aortic, &ao_ring),
        },
        Joint {
            parts: [PartId::AorticValve, PartId::Aorta],
            pairs: pair(&av.ring, &ao_ring)
                .into_iter()
                .chain(
                    av.posts
                        .iter()
                        .map(|post| [post.point, aorta.rows[post.row][post.column]]),
                )
                .collect(),
        },
    ];
    for (a, b) in la.veins.iter().zip(&vein_rings) {
        joints.push(Joint {
            parts: [PartId::Atrium, PartId::PulmonaryVeins],
            pairs: pair(a, b),
        });
    }
    let landmarks = Landmarks {
        mitral_ring: Ring {
            center: moved(lay.mitral.center),
            normal: [0.0, 0.0, -1.0],
            radius: lay.mitral.radius,
            ventricle: lv.mitral_loop.clone(),
            valve: mv.ring.clone(),
            vessel: la.mitral.clone(),
        },
        aortic_ring: Ring {
            center: moved(lay.aortic.center),
            normal: [0.0, 0.0, 1.0],
            radius: lay.aortic.radius,
            ventricle: lv.aortic_loop.clone(),
            valve: av.ring.clone(),
            vessel: ao_ring,
        },
        ventricle_gauge: moved([0.0, 0.0, 0.5 * (endo.z0 - endo.c)]),
        atrium_gauge: moved([lay.atrium.x_s, 0.0, lay.atrium.z_s]),
        aorta_gauge: moved([lay.aortic.center[0], 0.0, 0.5 * p.aorta.length]),
        aorta_sink: sink,
        vein_sources: sources,
        papillary_tips: mv.tips,
    };
    Ok(LeftHeart {
        ventricle: lv.part.finish(Some(lv_act), SpringLaw::Linear)?,
        atrium: la.part.finish(Some(la_act), SpringLaw::Linear)?,
        mitral_valve: mv.part.finish(None, p.mitral_valve.fiber_law)?,
        aortic_valve: av.part.finish(None, p.aortic_valve.fiber_law)?,
        aorta: ao.finish(None, SpringLaw::Linear)?,
        pulmonary_veins: pv.finish(None, SpringLaw::Linear)?,
        ventricle_cavity: lv.cavity,
        atrium_cavity: la.cavity,
        landmarks,
        joints,
    })
}
