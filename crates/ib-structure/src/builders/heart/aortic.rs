//! The aortic valve: three cusps in the aortic ring, in the closed position.
//!
//! In the ring's plane (centre `O`, angle `psi` from `+x`), cusp `k` spans the sector between
//! the commissures at `120 k` and `120 (k + 1)` degrees. Its free edges are the two lines
//! parallel to the sector's radii at distance `g/2` (`g` the coaptation gap), which meet at the
//! cusp's apex, `g / (2 sin 60)` from the centre on the sector's bisector: neighbouring free
//! edges are `g` apart and the three apexes form a triangle of side `g` around the centre.
//! The belly sags towards the ventricle:
//!
//! ```text
//! z(r, psi) = -D sin(pi lambda) sin(pi (r_a - r) / (r_a - r_apex))
//! ```
//!
//! with `lambda` in `[0, 1]` across the cusp between its free edges at radius `r`. The cusp is
//! meshed by arcs of constant `r` (circumferential fibers, as the collagen of real cusps)
//! joined by zippers (radial links).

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
    let slope = depth * PI / (r_a - r_apex);
    let stretch = (1.0 + slope * slope).sqrt();
    // Radii of the arcs: the first one closer (the ring's chords are up to `s`), then
    // uniform, down to the apex.
    let ring_chord = 2.0 * r_a * (PI / g.count as f64).sin();
    let first = (zip_gap(ring_chord, step, s) / stretch).min(r_a - r_apex);
    let rest = r_a - first - r_apex;
    let n_rest = ((rest * stretch / (ZIP_GAP * s)).ceil() as usize).max(1);
    let mut radii = vec![r_a - first];
    radii.extend((1..=n_rest).map(|i| r_a - first - rest * i as f64 / n_rest as f64));
    radii.dedup_by(|b, a| (*a - *b).abs() < 1e-12);
    let third = g.count / 3;
    let st = Stiffness {
        fiber: av.fiber_stiffness,
        cross: av.cross_stiffness,
    };
    for k in 0..3 {
        let psi_k = g.angle(k * third);
        let point = |r: f64, lam: f64| {
            let half = (0.5 * gap / r).min(1.0).asin();
            let psi = psi_k + half + lam * (2.0 * PI / 3.0 - 2.0 * half);
            let tr = (r_a - r) / (r_a - r_apex);
            let z = -depth * (PI * lam).sin() * (PI * tr).sin();
            [
                g.center[0] + r * psi.cos(),
                g.center[1] + r * psi.sin(),
                g.center[2] + z,
            ]
        };
        let mut top: Vec<usize> = (0..=third)
            .map(|m| ring[(k * third + m) % g.count])
            .collect();
        let mut sheet = SheetBuilder::new(format!("cusp {k}"), false, st);
        sheet.mark_row(&top, false, Kind::Fiber(1.0));
        for (j, &r) in radii.iter().enumerate() {
            let row: Vec<usize> = if j + 1 == radii.len() {
                vec![pb.push(point(r_apex, 0.5))]
            } else {
                let ids = pb.extend(resample(|lam| point(r, lam), step));
                sheet.mark_row(&ids, false, Kind::Fiber(1.0));
                ids
            };
            sheet.triangles.extend(zip(&top, &row, &pb.points, false));
            top = row;
        }
        pb.sheets.push(sheet);
    }
    AorticBuild { part: pb, ring }
}
