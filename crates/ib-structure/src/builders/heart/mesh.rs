//! Building blocks: sheets (triangulated fiber-reinforced membranes) and parts (points,
//! sheets, extra links and tethers), finished into [`HeartPart`]s.

use std::collections::{HashMap, HashSet};

use super::{HeartError, HeartPart, PartId, Sheet};
use crate::vector::{norm, sub};
use crate::{
    ForceModel, Link, SpringLaw, Springs, Structure, TargetMotion, Tether, Tethers, TimeFunction,
    Topology,
};

/// How a sheet link is classified.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Kind {
    /// Along the fibers; the spring stiffness is `fiber * weight` (`weight = width / length`).
    Fiber(f64),
    /// Across the fibers.
    Cross,
}

/// Membrane stiffnesses of a sheet, dyn/cm.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stiffness {
    pub fiber: f64,
    pub cross: f64,
}

fn key(a: usize, b: usize) -> [usize; 2] {
    [a.min(b), a.max(b)]
}

/// A sheet under construction: triangles, and the kind of the links that are not `Cross`.
#[derive(Debug)]
pub(crate) struct SheetBuilder {
    pub name: String,
    pub triangles: Vec<[usize; 3]>,
    kinds: HashMap<[usize; 2], Kind>,
    pub muscle: bool,
    pub helix_angle: Option<f64>,
    pub stiffness: Stiffness,
}

impl SheetBuilder {
    pub fn new(name: impl Into<String>, muscle: bool, stiffness: Stiffness) -> Self {
        SheetBuilder {
            name: name.into(),
            triangles: Vec::new(),
            kinds: HashMap::new(),
            muscle,
            helix_angle: None,
            stiffness,
        }
    }

    pub fn mark(&mut self, a: usize, b: usize, kind: Kind) {
        self.kinds.insert(key(a, b), kind);
    }

    pub fn kind(&self, a: usize, b: usize) -> Kind {
        self.kinds.get(&key(a, b)).copied().unwrap_or(Kind::Cross)
    }

    /// Marks the links between consecutive points of `row` (closing it if `closed`).
    pub fn mark_row(&mut self, row: &[usize], closed: bool, kind: Kind) {
        let n = row.len();
        let links = if closed && n > 2 {
            n
        } else {
            n.saturating_sub(1)
        };
        for m in 0..links {
            self.mark(row[m], row[(m + 1) % n], kind);
        }
    }

    /// Splits boundary edges: for each `(p, q, mids)` (the points ordered from `p` to `q`), the
    /// triangle `[p, q, x]` on that edge becomes a fan `[p, m1, x], ..., [mk, q, x]`; the
    /// pieces of the edge keep its kind and the new links to `x` are `Cross`. Edges not in
    /// the sheet are ignored.
    pub fn split_edges(&mut self, splits: &[(usize, usize, Vec<usize>)]) {
        let mut owner: HashMap<[usize; 2], usize> = HashMap::new();
        for (t, tri) in self.triangles.iter().enumerate() {
            for i in 0..3 {
                owner.insert(key(tri[i], tri[(i + 1) % 3]), t);
            }
        }
        let mut removed = vec![false; self.triangles.len()];
        let mut added = Vec::new();
        for (p, q, mids) in splits {
            let Some(&t) = owner.get(&key(*p, *q)) else {
                continue;
            };
            let tri = self.triangles[t];
            let i = (0..3)
                .find(|&i| key(tri[i], tri[(i + 1) % 3]) == key(*p, *q))
                .unwrap_or(0);
            let (u, w, x) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
            let kind = self.kind(*p, *q);
            self.kinds.remove(&key(*p, *q));
            let mut chain = vec![u];
            if u == *p {
                chain.extend_from_slice(mids);
            } else {
                chain.extend(mids.iter().rev());
            }
            chain.push(w);
            for pair in chain.windows(2) {
                added.push([pair[0], pair[1], x]);
                self.mark(pair[0], pair[1], kind);
            }
            removed[t] = true;
        }
        let mut t = 0;
        self.triangles.retain(|_| {
            t += 1;
            !removed[t - 1]
        });
        self.triangles.extend(added);
    }
}

/// A part under construction.
#[derive(Debug)]
pub(crate) struct PartBuilder {
    pub id: PartId,
    pub points: Vec<[f64; 3]>,
    pub sheets: Vec<SheetBuilder>,
    /// Radial links between layers (and the papillary muscles' links): `(a, b, stiffness)`.
    pub radial: Vec<(usize, usize, f64)>,
    /// Chordae: `(a, b, stiffness, slack)`: the one kind of link whose rest length is its
    /// initial length plus `slack >= 0` (they are slack while the valve is open).
    pub chordae: Vec<(usize, usize, f64, f64)>,
    /// Tethered points and their stiffness (targets: the points' final positions, fixed).
    pub tethers: Vec<(usize, f64)>,
}

impl PartBuilder {
    pub fn new(id: PartId) -> Self {
        PartBuilder {
            id,
            points: Vec::new(),
            sheets: Vec::new(),
            radial: Vec::new(),
            chordae: Vec::new(),
            tethers: Vec::new(),
        }
    }

    pub fn push(&mut self, p: [f64; 3]) -> usize {
        self.points.push(p);
        self.points.len() - 1
    }

    pub fn extend(&mut self, ps: impl IntoIterator<Item = [f64; 3]>) -> Vec<usize> {
        ps.into_iter().map(|p| self.push(p)).collect()
    }

    /// Tethers every one of `points` to its initial position, sharing `total` stiffness
    /// (none if `total` is 0).
    pub fn anchor(&mut self, points: &[usize], total: f64) {
        if total > 0.0 {
            let k = total / points.len() as f64;
            self.tethers.extend(points.iter().map(|&i| (i, k)));
        }
    }

    pub fn translate(&mut self, shift: [f64; 3]) {
        for p in &mut self.points {
            for d in 0..3 {
                p[d] += shift[d];
            }
        }
    }

    /// The finished part: one `Springs` for the muscle fibers (with the time functions
    /// `muscle = (stiffness scale, rest scale)`), one for every other link, and the tethers.
    /// Every link but the chordae has its initial length (after the part's final translation)
    /// as rest length; a link shared by
    /// several sheets is kept once, by the first sheet.
    /// Assembles the part; `law` is the spring law of its passive links (sheets, radial links,
    /// chordae), the muscle fibers being linear.
    pub fn finish(
        self,
        muscle: Option<(TimeFunction, TimeFunction)>,
        law: SpringLaw,
    ) -> Result<HeartPart, HeartError> {
        let x = &self.points;
        let link = |a: usize, b: usize, k: f64| Link {
            a,
            b,
            stiffness: k,
            rest_length: norm(&sub(&x[b], &x[a])),
        };
        let mut seen: HashSet<[usize; 2]> = HashSet::new();
        let (mut active, mut passive) = (Vec::new(), Vec::new());
        let mut sheets = Vec::with_capacity(self.sheets.len());
        let mut all_triangles = Vec::new();
        for sb in &self.sheets {
            let mut sheet = Sheet {
                name: sb.name.clone(),
                triangles: sb.triangles.clone(),
                fibers: Vec::new(),
                cross: Vec::new(),
                helix_angle: sb.helix_angle,
                muscle: sb.muscle,
            };
            let mut edges: Vec<[usize; 2]> = sb
                .triangles
                .iter()
                .flat_map(|&[a, b, c]| [key(a, b), key(b, c), key(c, a)])
                .collect();
            edges.sort_unstable();
            edges.dedup();
            for e in edges {
                if !seen.insert(e) {
                    continue;
                }
                let st = &sb.stiffness;
                match sb.kind(e[0], e[1]) {
                    Kind::Fiber(w) => {
                        sheet.fibers.push(e);
                        let l = link(e[0], e[1], st.fiber * w);
                        if sb.muscle {
                            active.push(l)
                        } else {
                            passive.push(l)
                        }
                    }
                    Kind::Cross => {
                        sheet.cross.push(e);
                        passive.push(link(e[0], e[1], st.cross));
                    }
                }
            }
            all_triangles.extend_from_slice(&sb.triangles);
            sheets.push(sheet);
        }
        for &(a, b, k) in &self.radial {
            passive.push(link(a, b, k));
        }
        for &(a, b, k, slack) in &self.chordae {
            let mut l = link(a, b, k);
            l.rest_length += slack;
            passive.push(l);
        }
        let mut models: Vec<Box<dyn ForceModel<3>>> = Vec::new();
        if !active.is_empty() {
            let (ks, rs) = muscle.unwrap_or((TimeFunction::ONE, TimeFunction::ONE));
            let springs = Springs::new(active, SpringLaw::Linear)?
                .with_stiffness_scale(ks)?
                .with_rest_scale(rs)?;
            models.push(Box::new(springs));
        }
        if !passive.is_empty() {
            models.push(Box::new(Springs::new(passive, law)?));
        }
        if !self.tethers.is_empty() {
            let tethers = self
                .tethers
                .iter()
                .map(|&(index, stiffness)| Tether {
                    index,
                    target: x[index],
                    stiffness,
                })
                .collect();
            models.push(Box::new(Tethers::new(tethers, TargetMotion::Fixed)?));
        }
        let topology = Topology::Surface {
            triangles: all_triangles,
            closed: false,
        };
        let structure = Structure::new(self.id.name(), self.points, topology, models)?;
        Ok(HeartPart {
            id: self.id,
            structure,
            sheets,
            radial_links: self.radial.iter().map(|&(a, b, _)| [a, b]).collect(),
            chordae: self.chordae.iter().map(|&(a, b, _, _)| [a, b]).collect(),
            tethered: self.tethers.iter().map(|&(i, _)| i).collect(),
        })
    }
}
