//! Vessels: vertical tubes with a flat cap (a blind end), for the ascending aorta and the
//! pulmonary veins.
//!
//! A tube of radius `r` rises from an existing ring of `N` points: rows of `N` points,
//! staggered by half a step every other row, spaced `<= sqrt(s^2 - (d/2)^2)` apart (`d` the
//! in-row chord) so that the zigzag links are `<= s`. Fibers run around (the rows); the zigzag
//! links are the axial fibers (cross links). The cap is a flat disc of concentric rings
//! (`0.7 s` chords, `0.68 s` apart, the first closer to the tube), joined by zippers, down to a
//! centre point.
//!
//! The aorta may have sinuses ([`Sinus`]): below the sinotubular junction its rows are the
//! bulging sections, resampled at `0.7 s` chords and joined by zippers, their fibers weighted
//! by the width of wall each stands for; the straight rows above start again at the junction
//! (see [`TubeRows`]).

use std::f64::consts::PI;

use super::layout::{RingGeom, count_for};
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, resample, strip, zip, zip_gap};
use crate::vector::{norm, sub};

/// The sinuses of Valsalva: the aorta's wall bulging out behind each of the three cusps, from
/// the ring up to the sinotubular junction. At height `z` in `[0, H]` and angle `t` the wall
/// is
///
/// ```text
/// r = r_a (1 + b sin(pi z / H) sin^2(3 (t - phase) / 2))
/// ```
///
/// with `phase` the angle of the first commissure: `b` out at each cusp's middle halfway up,
/// none at the commissures (where the posts stand), at the ring or at the junction.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sinus {
    /// The bulge `b`, a fraction of the radius, > 0.
    pub bulge: f64,
    /// The junction's height `H` above the ring, cm.
    pub height: f64,
}

impl Sinus {
    /// The wall's radius at height `z` and angle `t` (see the type's documentation).
    pub fn radius(&self, ring: &RingGeom, z: f64, t: f64) -> f64 {
        if z <= 0.0 || z >= self.height {
            return ring.radius;
        }
        let w = (1.5 * (t - ring.phase)).sin().powi(2);
        ring.radius * (1.0 + self.bulge * (PI * z / self.height).sin() * w)
    }

    /// How far the widest section reaches from the axis along the unit direction `dir` (in
    /// the ring's plane), in cm.
    pub fn reach(&self, ring: &RingGeom, dir: [f64; 2]) -> f64 {
        const M: usize = 7200;
        (0..M)
            .map(|i| {
                let t = 2.0 * PI * i as f64 / M as f64;
                let r = self.radius(ring, 0.5 * self.height, t);
                r * (t.cos() * dir[0] + t.sin() * dir[1])
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The rows of a tube of `length` over `ring` at spacing `s`: their number above the ring,
/// their heights, and the sinus rows.
///
/// Without sinuses the rows are straight (rings of the ring's `N` points, every other one
/// turned by half a step) and evenly spaced. With sinuses, rows `1..k_s` are the bulging
/// sections below the junction (closed curves resampled at `0.7 s` chords, so their point
/// counts differ), close enough for every zipper link to stay below `s` where the wall is
/// steepest; row `k_s` lies at the junction, and from there on the rows are straight again.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TubeRows {
    /// Rows above the ring (the ring is row 0).
    pub count: usize,
    /// Height between the straight rows, cm.
    pub dz: f64,
    /// The tube's length (the cap's height above the ring), cm.
    pub length: f64,
    /// The sinuses, the first straight row above them (`k_s`) and the height between the
    /// sinus rows.
    sinus: Option<(Sinus, usize, f64)>,
}

impl TubeRows {
    /// The rows of a tube of `length` over `ring`, with the `sinus` if any (its height below
    /// `length`).
    pub fn new(ring: &RingGeom, length: f64, s: f64, sinus: Option<Sinus>) -> Self {
        let chord = 2.0 * ring.radius * (PI / ring.count as f64).sin();
        let dz_max = (s * s - 0.25 * chord * chord).max(0.25 * s * s).sqrt();
        let Some(sn) = sinus else {
            let count = ((length / dz_max).ceil() as usize).max(1);
            return Self {
                count,
                dz: length / count as f64,
                length,
                sinus: None,
            };
        };
        // Along the wall, sinus rows are up to `sqrt(1 + r'^2)` further apart than in height;
        // the steepest slope is at the ring and at the junction, in a cusp's middle.
        let slope = PI * sn.bulge * ring.radius / sn.height;
        let gap = zip_gap(chord, ZIP_ROW * s, s) / (1.0 + slope * slope).sqrt();
        let k_s = ((sn.height / gap).ceil() as usize).max(2);
        let rest = length - sn.height;
        let straight = ((rest / dz_max).ceil() as usize).max(1);
        Self {
            count: k_s + straight,
            dz: rest / straight as f64,
            length,
            sinus: Some((sn, k_s, sn.height / k_s as f64)),
        }
    }

    /// The first straight row above the ring: the junction's row with sinuses, else row 0.
    pub fn first_straight(&self) -> usize {
        self.sinus.map_or(0, |(_, k_s, _)| k_s)
    }

    /// The height of row `k` above the ring, cm.
    pub fn z(&self, k: usize) -> f64 {
        match self.sinus {
            None => self.dz * k as f64,
            Some((_, k_s, dz_s)) if k < k_s => dz_s * k as f64,
            Some((sn, k_s, _)) => sn.height + self.dz * (k - k_s) as f64,
        }
    }

    /// Point `m` of the straight row `k >= 1` (every other row from the first straight one
    /// turned by half a step). Every part that shares a tube point computes it with this
    /// function, so the copies are bitwise identical.
    pub fn point(&self, ring: &RingGeom, k: usize, m: usize) -> [f64; 3] {
        let n = ring.count;
        let k0 = self.first_straight();
        debug_assert!(k >= k0, "row {k} is a sinus row");
        let off = ring.phase
            + if (k - k0) % 2 == 1 {
                PI / n as f64
            } else {
                0.0
            };
        let t = off + 2.0 * PI * m as f64 / n as f64;
        let [cx, cy, cz] = ring.center;
        let r = ring.radius;
        [cx + r * t.cos(), cy + r * t.sin(), cz + self.z(k)]
    }

    /// The wall's point at the height of row `k` and angle `t`.
    fn wall(&self, ring: &RingGeom, k: usize, t: f64) -> [f64; 3] {
        let z = self.z(k);
        let r = self
            .sinus
            .map_or(ring.radius, |(sn, _, _)| sn.radius(ring, z, t));
        let [cx, cy, cz] = ring.center;
        [cx + r * t.cos(), cy + r * t.sin(), cz + z]
    }

    /// The points of row `k >= 1`: a straight row, or a sinus row resampled at `0.7 s`
    /// chords from the first commissure round.
    pub fn row(&self, ring: &RingGeom, k: usize, s: f64) -> Vec<[f64; 3]> {
        if k >= self.first_straight() {
            return (0..ring.count).map(|m| self.point(ring, k, m)).collect();
        }
        let mut pts = resample(
            |u| self.wall(ring, k, ring.phase + 2.0 * PI * u),
            ZIP_ROW * s,
        );
        pts.pop();
        pts
    }

    /// The width of wall that row `k` stands for at angle `t`: half the way to each
    /// neighbouring row (to the one neighbour at the ring and at the top).
    fn width(&self, ring: &RingGeom, k: usize, t: f64) -> f64 {
        let here = self.wall(ring, k, t);
        let half = |j: usize| 0.5 * norm(&sub(&self.wall(ring, j, t), &here));
        let below = if k > 0 { half(k - 1) } else { 0.0 };
        let above = if k < self.count { half(k + 1) } else { 0.0 };
        below + above
    }
}

/// A built capped tube.
#[derive(Debug)]
pub(crate) struct Tube {
    /// A point inside the blind end (half a radius below the cap on the axis).
    pub inside: [f64; 3],
    /// The points of the cap (its rim, the tube's top row, included).
    pub cap: Vec<usize>,
    /// The rows of the wall, the ring copy first.
    pub rows: Vec<Vec<usize>>,
    /// Centre of the cap.
    pub cap_center: [f64; 3],
}

impl Tube {
    /// The point on the axis `depth` below the cap.
    pub fn below_cap(&self, depth: f64) -> [f64; 3] {
        let [x, y, z] = self.cap_center;
        [x, y, z - depth]
    }
}

/// Builds a capped tube over the ring copy `bottom` (points of `ring`, in order).
pub(crate) fn capped_tube(
    pb: &mut PartBuilder,
    bottom: &[usize],
    ring: &RingGeom,
    tube: &TubeRows,
    s: f64,
    st: Stiffness,
    name: &str,
) -> Tube {
    let n = ring.count;
    let r = ring.radius;
    let chord = 2.0 * r * (PI / n as f64).sin();
    let (rows_k, dz) = (tube.count, tube.dz);
    let [cx, cy, cz] = ring.center;
    let mut rows = vec![bottom.to_vec()];
    for k in 1..=rows_k {
        let row = pb.extend(tube.row(ring, k, s));
        rows.push(row);
    }
    let k0 = tube.first_straight();
    let mut wall = SheetBuilder::new(format!("{name} wall"), false, st);
    for k in 0..rows.len() {
        if k + 1 < rows.len() {
            wall.triangles.extend(if k >= k0 {
                strip(&rows[k], &rows[k + 1], &pb.points)
            } else {
                zip(&rows[k], &rows[k + 1], &pb.points, true)
            });
        }
        let nk = rows[k].len();
        for m in 0..nk {
            let (a, b) = (rows[k][m], rows[k][(m + 1) % nk]);
            let (pa, pb_) = (pb.points[a], pb.points[b]);
            let l = norm(&sub(&pa, &pb_));
            // The fibers' share of the wall: straight rows without sinuses are `dz` apart;
            // elsewhere the width is measured at the link's middle.
            let w = if k0 == 0 {
                if k == 0 || k == rows_k { 0.5 * dz } else { dz }
            } else {
                let t = (0.5 * (pa[1] + pb_[1]) - cy).atan2(0.5 * (pa[0] + pb_[0]) - cx);
                tube.width(ring, k, t)
            };
            wall.mark(a, b, Kind::Fiber(w / l));
        }
    }
    pb.sheets.push(wall);

    // Flat cap: rings from the top row inwards to the centre, the first one closer (the top
    // row's chords are up to `s`).
    let top_z = cz + tube.length;
    let step = ZIP_ROW * s;
    let first = zip_gap(chord, step, s).min(r);
    let rest = r - first;
    let n_rest = ((rest / (ZIP_GAP * s)).ceil() as usize).max(1);
    let mut radii = vec![r - first];
    radii.extend((1..=n_rest).map(|i| rest * (1.0 - i as f64 / n_rest as f64)));
    radii.dedup_by(|b, a| (*a - *b).abs() < 1e-12);
    let mut cap = SheetBuilder::new(format!("{name} cap"), false, st);
    let mut prev = rows[rows_k].clone();
    let mut cap_points = prev.clone();
    for &rj in &radii {
        let ring_j: Vec<usize> = if rj < 1e-12 {
            vec![pb.push([cx, cy, top_z])]
        } else {
            let nj = count_for(rj, step);
            let ids = pb.extend((0..nj).map(|m| {
                let t = 2.0 * PI * m as f64 / nj as f64;
                [cx + rj * t.cos(), cy + rj * t.sin(), top_z]
            }));
            cap.mark_row(&ids, true, Kind::Fiber(1.0));
            ids
        };
        cap.triangles.extend(zip(&prev, &ring_j, &pb.points, true));
        cap_points.extend_from_slice(&ring_j);
        prev = ring_j;
    }
    pb.sheets.push(cap);
    Tube {
        inside: [cx, cy, top_z - 0.5 * r],
        cap: cap_points,
        rows,
        cap_center: [cx, cy, top_z],
    }
}
