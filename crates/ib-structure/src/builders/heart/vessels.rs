//! Vessels: vertical tubes with a flat cap (a blind end), for the ascending aorta and the
//! pulmonary veins.
//!
//! A tube of radius `r` rises from an existing ring of `N` points: rows of `N` points,
//! staggered by half a step every other row, spaced `<= sqrt(s^2 - (d/2)^2)` apart (`d` the
//! in-row chord) so that the zigzag links are `<= s`. Fibers run around (the rows); the zigzag
//! links are the axial fibers (cross links). The cap is a flat disc of concentric rings
//! (`0.7 s` chords, `0.68 s` apart, the first closer to the tube), joined by zippers, down to a
//! centre point.

use std::f64::consts::PI;

use super::layout::{RingGeom, count_for};
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, strip, zip, zip_gap};
use crate::vector::{norm, sub};

/// The rows of a tube of `length` over `ring` at spacing `s`: their number above the ring
/// and the height between them.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TubeRows {
    /// Rows above the ring (the ring is row 0).
    pub count: usize,
    /// Height between rows, cm.
    pub dz: f64,
}

impl TubeRows {
    /// The rows of a tube of `length` over `ring`.
    pub fn new(ring: &RingGeom, length: f64, s: f64) -> Self {
        let chord = 2.0 * ring.radius * (PI / ring.count as f64).sin();
        let dz_max = (s * s - 0.25 * chord * chord).max(0.25 * s * s).sqrt();
        let count = ((length / dz_max).ceil() as usize).max(1);
        Self {
            count,
            dz: length / count as f64,
        }
    }

    /// Point `m` of row `k >= 1` (odd rows are turned by half a step). Every part that shares
    /// a tube point computes it with this function, so the copies are bitwise identical.
    pub fn point(&self, ring: &RingGeom, k: usize, m: usize) -> [f64; 3] {
        let n = ring.count;
        let off = ring.phase + if k % 2 == 1 { PI / n as f64 } else { 0.0 };
        let t = off + 2.0 * PI * m as f64 / n as f64;
        let [cx, cy, cz] = ring.center;
        let r = ring.radius;
        [cx + r * t.cos(), cy + r * t.sin(), cz + self.dz * k as f64]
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
}

/// Builds a capped tube over the ring copy `bottom` (points of `ring`, in order).
pub(crate) fn capped_tube(
    pb: &mut PartBuilder,
    bottom: &[usize],
    ring: &RingGeom,
    length: f64,
    s: f64,
    st: Stiffness,
    name: &str,
) -> Tube {
    let n = ring.count;
    let r = ring.radius;
    let chord = 2.0 * r * (PI / n as f64).sin();
    let tube = TubeRows::new(ring, length, s);
    let (rows_k, dz) = (tube.count, tube.dz);
    let [cx, cy, cz] = ring.center;
    let mut rows = vec![bottom.to_vec()];
    for k in 1..=rows_k {
        let row = pb.extend((0..n).map(|m| tube.point(ring, k, m)));
        rows.push(row);
    }
    let mut wall = SheetBuilder::new(format!("{name} wall"), false, st);
    for k in 0..rows.len() {
        if k + 1 < rows.len() {
            wall.triangles
                .extend(strip(&rows[k], &rows[k + 1], &pb.points));
        }
        let w = if k == 0 || k == rows_k { 0.5 * dz } else { dz };
        for m in 0..n {
            let (a, b) = (rows[k][m], rows[k][(m + 1) % n]);
            let l = norm(&sub(&pb.points[a], &pb.points[b]));
            wall.mark(a, b, Kind::Fiber(w / l));
        }
    }
    pb.sheets.push(wall);

    // Flat cap: rings from the top row inwards to the centre, the first one closer (the top
    // row's chords are up to `s`).
    let top_z = cz + length;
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
    }
}
