//! What [`left_heart`](super::left_heart) returns: the parts, their sheets, the joints
//! between parts and the landmarks.

use crate::Structure;

/// The parts of the left heart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PartId {
    /// The left ventricle (muscle, with the base plate).
    Ventricle,
    /// The left atrium (muscle, with the roof).
    Atrium,
    /// The mitral valve (leaflets, chordae, papillary tips).
    MitralValve,
    /// The aortic valve (three cusps).
    AorticValve,
    /// The ascending aorta (capped).
    Aorta,
    /// The pulmonary veins (capped), all in one part.
    PulmonaryVeins,
}

impl PartId {
    /// The structure's name.
    pub fn name(&self) -> &'static str {
        match self {
            PartId::Ventricle => "left ventricle",
            PartId::Atrium => "left atrium",
            PartId::MitralValve => "mitral valve",
            PartId::AorticValve => "aortic valve",
            PartId::Aorta => "aorta",
            PartId::PulmonaryVeins => "pulmonary veins",
        }
    }
}

/// One triangulated fiber-reinforced membrane of a part (a wall layer, an apical cap, a
/// plate, a leaflet, a cusp, a vessel wall or cap). Indices refer to the part's points.
///
/// Every link of the part's springs that lies in a sheet is listed in exactly one sheet
/// (links on the border of two sheets belong to the first one built).
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    /// Name, such as `"layer 0 (endocardium)"` or `"anterior leaflet"`.
    pub name: String,
    /// The sheet's triangles (consistently oriented: outward for walls and caps, `+z` for
    /// plates).
    pub triangles: Vec<[usize; 3]>,
    /// Links along the fibers.
    pub fibers: Vec<[usize; 2]>,
    /// Links across the fibers.
    pub cross: Vec<[usize; 2]>,
    /// The prescribed helix angle of the fibers, degrees (ventricular wall layers only).
    pub helix_angle: Option<f64>,
    /// True if the fibers carry the chamber's activation.
    pub muscle: bool,
}

/// One part of the heart: its structure (points, triangles, force models) and the
/// classification of its links.
///
/// The structure's models are, in this order: the muscle fiber springs with the activation
/// (ventricle and atrium only), the passive springs (every other link), the tethers (the
/// anchored caps of the aorta and veins). Its topology is an open [`Surface`](crate::Topology::Surface) made of all the
/// sheets' triangles.
#[derive(Debug)]
pub struct HeartPart {
    /// Which part this is.
    pub id: PartId,
    /// Points, topology and force models.
    pub structure: Structure<3>,
    /// The part's membranes.
    pub sheets: Vec<Sheet>,
    /// Links tying neighbouring layers of a wall; for the mitral valve, the papillary muscles'
    /// links from each tip to its wall points.
    pub radial_links: Vec<[usize; 2]>,
    /// Chordae tendineae (mitral valve only): free-edge point to papillary tip.
    pub chordae: Vec<[usize; 2]>,
    /// Points tethered to fixed targets (the caps of the aorta and veins).
    pub tethered: Vec<usize>,
}

/// Points shared by two parts: `pairs[i] = [index in parts[0], index in parts[1]]` are
/// copies at bitwise identical positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The two parts.
    pub parts: [PartId; 2],
    /// Index pairs of coincident points.
    pub pairs: Vec<[usize; 2]>,
}

/// A valve ring (annulus).
///
/// The loops run counterclockwise seen from `+z` (from the atrium and the aorta). `valve`
/// and `vessel` are the ring's copies in the valve and in the atrium (mitral) or the aorta
/// (aortic), point `i` of one at the position of point `i` of the other; `ventricle` is the
/// loop as it bounds the base plate, which also holds the points the plate inserted between
/// the ring points (the ring points themselves are the [`Joint`]s).
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    /// Centre, cm.
    pub center: [f64; 3],
    /// Unit normal in the direction of forward flow (mitral: atrium to ventricle, `-z`;
    /// aortic: ventricle to aorta, `+z`).
    pub normal: [f64; 3],
    /// Radius, cm.
    pub radius: f64,
    /// Loop in the ventricle's points (refined by the base plate).
    pub ventricle: Vec<usize>,
    /// Loop in the valve's points.
    pub valve: Vec<usize>,
    /// Loop in the atrium's (mitral) or the aorta's (aortic) points.
    pub vessel: Vec<usize>,
}

/// Positions and indices the rest of a simulation needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Landmarks {
    /// The mitral ring.
    pub mitral_ring: Ring,
    /// The aortic ring.
    pub aortic_ring: Ring,
    /// A point inside the ventricular cavity, on its axis half-way between base and apex.
    pub ventricle_gauge: [f64; 3],
    /// A point inside the atrial cavity (the centre of its spherical body).
    pub atrium_gauge: [f64; 3],
    /// A point inside the aorta, half-way up, above the valve.
    pub aorta_gauge: [f64; 3],
    /// Inside the aorta's blind end (half a radius below the cap): where the sink goes.
    pub aorta_sink: [f64; 3],
    /// Inside each pulmonary vein's blind end: where the sources go.
    pub vein_sources: Vec<[f64; 3]>,
    /// The two papillary tips, indices in the mitral valve's points.
    pub papillary_tips: [usize; 2],
}

/// The built left heart.
#[derive(Debug)]
pub struct LeftHeart {
    /// Left ventricle.
    pub ventricle: HeartPart,
    /// Left atrium.
    pub atrium: HeartPart,
    /// Mitral valve.
    pub mitral_valve: HeartPart,
    /// Aortic valve.
    pub aortic_valve: HeartPart,
    /// Ascending aorta.
    pub aorta: HeartPart,
    /// Pulmonary veins.
    pub pulmonary_veins: HeartPart,
    /// Closed, outward triangles over the ventricle's points enclosing the cavity: the
    /// endocardial layer and its apical cap, the base plate, and fans over the two ring loops
    /// (only existing points). Use with [`cavity_volume`](super::cavity_volume).
    pub ventricle_cavity: Vec<[usize; 3]>,
    /// Closed, outward triangles over the atrium's points enclosing its cavity: the inner
    /// layer, the roof, and fans over the mitral ring and the vein openings.
    pub atrium_cavity: Vec<[usize; 3]>,
    /// Landmarks.
    pub landmarks: Landmarks,
    /// Coincident points of neighbouring parts.
    pub joints: Vec<Joint>,
}

impl LeftHeart {
    /// The six parts, in the order of [`PartId`].
    pub fn parts(&self) -> [&HeartPart; 6] {
        [
            &self.ventricle,
            &self.atrium,
            &self.mitral_valve,
            &self.aortic_valve,
            &self.aorta,
            &self.pulmonary_veins,
        ]
    }

    /// The part with this id.
    pub fn part(&self, id: PartId) -> &HeartPart {
        match id {
            PartId::Ventricle => &self.ventricle,
            PartId::Atrium => &self.atrium,
            PartId::MitralValve => &self.mitral_valve,
            PartId::AorticValve => &self.aortic_valve,
            PartId::Aorta => &self.aorta,
            PartId::PulmonaryVeins => &self.pulmonary_veins,
        }
    }

    /// The total number of points over all parts (joint copies counted in each part).
    pub fn point_count(&self) -> usize {
        self.parts().iter().map(|p| p.structure.len()).sum()
    }

    /// The six structures, in the order of [`PartId`].
    pub fn into_structures(self) -> Vec<Structure<3>> {
        vec![
            self.ventricle.structure,
            self.atrium.structure,
            self.mitral_valve.structure,
            self.aortic_valve.structure,
            self.aorta.structure,
            self.pulmonary_veins.structure,
        ]
    }
}
