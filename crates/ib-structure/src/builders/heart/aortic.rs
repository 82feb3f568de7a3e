//! The aortic valve: three cusps in the aortic ring, in the closed position.
//!
//! In the ring's plane (centre `O`), cusp `k` spans the ring between the commissures `A` and
//! `B`, ring points at `120 k` and `120 (k + 1)` degrees. Its free edge runs from `A` straight
//! to the cusp's apex and on to `B`; the apex lies on the sector's bisector,
//! `g / (2 sin 60)` from the centre (`g` the coaptation gap), so the three apexes form a
//! triangle of side `g` around the centre and neighbouring free edges open from 0 at their
//! commissure to `g` there.
//!
//! The fibers run **from commissure to commissure**, as the collagen of real cusps: row
//! `sigma` in `(0, 1]` is, in the plane, the blend `(1 - sigma) arc(lambda) + sigma
//! edge(lambda)` of the ring arc and the free edge (`lambda` in `[0, 1]` from `A` to `B`),
//! sagging towards the ventricle as
//!
//! ```text
//! z(sigma, lambda) = -D sin(pi sigma) sin(pi lambda)
//! ```
//!
//! Every row is about as long as the ring arc between the commissures (the arc is
//! `2 pi r_a / 3 = 2.09 r_a`, the free edge about `2 r_a`), so the cusps can open against the
//! aortic wall without stretching their fibers. (Arcs of constant radius about the centre, an
//! earlier layout, lock the valve shut: opening moves them outwards and stretches them.)
//! Rows share the commissure points and are joined by zippers (radial links).

use std::f64::consts::PI;

use super::layout::Layout;
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, resample, zip, zip_gap};
use super::{LeftHeartParams, PartId};

/// The built aortic valve before the final translation.
#[derive(Debug)]
pub(crate) struct AorticBuild {
    pub part: PartBuilder,
    /// The ring copy (`RingGeom::points` order).
    pub ring: Vec<usize>,
}

/// Builds the aortic valve in local coordinates.
pub(crate) fn aortic_valve(p: &LeftHeartParams, lay: &Layout) -> AorticBuild {
    let av = &p.aortic_valve;
    let g = &lay.aortic;
    let s = lay.s;
    let mut pb = PartBuilder::new(PartId::AorticValve);
    let ring = pb.extend(g.points());
    let gap = av.coaptation_gap * s;
    let r_a = g.radius;
    let r_apex = 0.5 * gap / (PI / 3.0).sin();
    let depth = av.belly_depth * r_a;
    let step = ZIP_ROW * s;
    let third = g.count / 3;
    let st = Stiffness {
        fiber: av.fiber_stiffness,
        cross: av.cross_stiffness,
    };
    let c = g.center;
    let at = |r: f64, psi: f64, z: f64| [c[0] + r * psi.cos(), c[1] + r * psi.sin(), c[2] + z];
    // Rows: as many as keep the gap between neighbouring rows at mid-span below the zipper's
    // limit (the first one below the limit next to the ring's chords).
    let ring_chord = 2.0 * r_a * (PI / g.count as f64).sin();
    let limit = (ZIP_GAP * s).min(zip_gap(ring_chord, step, s));
    let mid = |sigma: f64| {
        let r = r_a + sigma * (r_apex - r_a);
        [r, -depth * (PI * sigma).sin()]
    };
    let rows = (1..)
        .find(|&n: &usize| {
            (1..=n).all(|j| {
                let (a, b) = (mid((j - 1) as f64 / n as f64), mid(j as f64 / n as f64));
                (a[0] - b[0]).hypot(a[1] - b[1]) <= limit
            })
        })
        .expect("a finite row count reaches any positive gap");
    for k in 0..3 {
        let (ia, ib) = (k * third, ((k + 1) * third) % g.count);
        let (psi_a, span) = (g.angle(k * third), 2.0 * PI / 3.0);
        let (pa, pbb) = (g.points()[ia], g.points()[ib]);
        let apex = at(r_apex, psi_a + 0.5 * span, 0.0);
        let lerp = |u: [f64; 3], v: [f64; 3], t: f64| -> [f64; 3] {
            std::array::from_fn(|d| u[d] + t * (v[d] - u[d]))
        };
        let point = |sigma: f64, lam: f64| {
            let arc = at(r_a, psi_a + lam * span, 0.0);
            let edge = if lam <= 0.5 {
                lerp(pa, apex, 2.0 * lam)
            } else {
                lerp(apex, pbb, 2.0 * lam - 1.0)
            };
            let mut q = lerp(arc, edge, sigma);
            q[2] = c[2] - depth * (PI * sigma).sin() * (PI * lam).sin();
            q
        };
        let (a, b) = (ring[ia], ring[ib]);
        let mut sheet = SheetBuilder::new(format!("cusp {k}"), false, st);
        let mut top: Vec<usize> = (1..third)
            .map(|m| ring[(k * third + m) % g.count])
            .collect();
        let with_ends = |row: &[usize]| {
            let mut v = vec![a];
            v.extend_from_slice(row);
            v.push(b);
            v
        };
        sheet.mark_row(&with_ends(&top), false, Kind::Fiber(1.0));
        for j in 1..=rows {
            let sigma = j as f64 / rows as f64;
            let pts = resample(|lam| point(sigma, lam), step);
            let row = pb.extend(pts[1..pts.len() - 1].iter().copied());
            sheet.mark_row(&with_ends(&row), false, Kind::Fiber(1.0));
            sheet.triangles.push([a, top[0], row[0]]);
            sheet.triangles.extend(zip(&top, &row, &pb.points, false));
            sheet
                .triangles
                .push([top[top.len() - 1], b, row[row.len() - 1]]);
            top = row;
        }
        pb.sheets.push(sheet);
    }
    AorticBuild { part: pb, ring }
}
