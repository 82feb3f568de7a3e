//! The mitral valve: two leaflets hanging from the mitral ring as an open funnel, chordae from
//! their free edges to two papillary tips held by tethers.

use std::f64::consts::PI;

use super::layout::Layout;
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::rows::{ZIP_GAP, ZIP_ROW, resample, zip, zip_gap};
use super::{LeftHeartParams, PartId};
use crate::vector::{norm, sub};

/// The built mitral valve before the final translation.
#[derive(Debug)]
pub(crate) struct MitralBuild {
    pub part: PartBuilder,
    /// The ring copy (`RingGeom::points` order).
    pub ring: Vec<usize>,
    /// The papillary tips.
    pub tips: [usize; 2],
}

/// One leaflet over the ring points `top` (counterclockwise, from one commissure to the
/// other), as rows of constant `eta` in `[0, 1]` across `xi` in `[0, 1]`:
///
/// ```text
/// angle  = phi0 + gamma eta + xi (span - 2 gamma eta)     (commissural slits open downwards)
/// radius = r (1 - (1 - free_edge_fraction) eta)           (the funnel narrows)
/// z      = -eta H(xi),  H(xi) = Hc + (Hmid - Hc) sin(pi xi)
/// ```
///
/// Rows are resampled at equal arclength (`0.7 s`) and zipped together; returns the sheet
/// and the free edge (the last row).
fn leaflet(
    pb: &mut PartBuilder,
    top: &[usize],
    lay: &Layout,
    p: &LeftHeartParams,
    mid_length: f64,
    name: &str,
) -> (SheetBuilder, Vec<usize>) {
    let mv = &p.mitral_valve;
    let g = &lay.mitral;
    let s = lay.s;
    // The ring copy is the part's first `count` points: `top[0]` is a ring index.
    let phi0 = g.angle(top[0]);
    let span = 2.0 * PI * (top.len() - 1) as f64 / g.count as f64;
    let r_free = mv.free_edge_fraction * g.radius;
    let gamma = 0.5 * mv.commissure_gap * s / r_free;
    let h = |xi: f64| mv.commissure_length + (mid_length - mv.commissure_length) * (PI * xi).sin();
    let point = |xi: f64, eta: f64| {
        let t = phi0 + gamma * eta + xi * (span - 2.0 * gamma * eta);
        let r = g.radius + (r_free - g.radius) * eta;
        [
            g.center[0] + r * t.cos(),
            g.center[1] + r * t.sin(),
            g.center[2] - eta * h(xi),
        ]
    };
    // Rows: the largest step `|dX/d eta| / K` below the zipper gap.
    let ring_chord = 2.0 * g.radius * (PI / g.count as f64).sin();
    let gap = (ZIP_GAP * s).min(zip_gap(ring_chord, ZIP_ROW * s, s));
    let speed = (0..=64)
        .map(|i| {
            let xi = i as f64 / 64.0;
            let (a, b) = (point(xi, 0.0), point(xi, 1.0));
            norm(&sub(&b, &a))
        })
        .fold(0.0, f64::max);
    let rows_k = ((speed / gap).ceil() as usize).max(1);
    let st = Stiffness {
        fiber: mv.fiber_stiffness,
        cross: mv.cross_stiffness,
    };
    let mut sheet = SheetBuilder::new(name, false, st);
    sheet.mark_row(top, false, Kind::Fiber(1.0));
    let mut prev = top.to_vec();
    for k in 1..=rows_k {
        let eta = k as f64 / rows_k as f64;
        let row = pb.extend(resample(|xi| point(xi, eta), ZIP_ROW * s));
        sheet.mark_row(&row, false, Kind::Fiber(1.0));
        // Rows go down: the lower row first, as for every other zipped sheet.
        sheet.triangles.extend(zip(&row, &prev, &pb.points, false));
        prev = row;
    }
    (sheet, prev)
}

/// Builds the mitral valve in local coordinates.
pub(crate) fn mitral_valve(p: &LeftHeartParams, lay: &Layout) -> MitralBuild {
    let mv = &p.mitral_valve;
    let g = &lay.mitral;
    let mut pb = PartBuilder::new(PartId::MitralValve);
    let ring = pb.extend(g.points());
    let c = lay.commissure;
    // Anterior: ring points 0..=c (towards the aorta); posterior: c..=count (wrapping to 0).
    let anterior: Vec<usize> = ring[..=c].to_vec();
    let mut posterior: Vec<usize> = ring[c..].to_vec();
    posterior.push(ring[0]);
    let (sa, free_a) = leaflet(
        &mut pb,
        &anterior,
        lay,
        p,
        mv.anterior_length,
        "anterior leaflet",
    );
    let (sp, free_p) = leaflet(
        &mut pb,
        &posterior,
        lay,
        p,
        mv.posterior_length,
        "posterior leaflet",
    );
    pb.sheets.push(sa);
    pb.sheets.push(sp);

    // Chordae: every free-edge point to its nearer papillary tip.
    let tips = [pb.push(lay.papillary[0]), pb.push(lay.papillary[1])];
    let free: Vec<usize> = free_a.iter().chain(&free_p).copied().collect();
    let k = mv.chordae_stiffness / free.len() as f64;
    for &f in &free {
        let d = |t: usize| norm(&sub(&pb.points[f], &pb.points[t]));
        let tip = if d(tips[0]) <= d(tips[1]) {
            tips[0]
        } else {
            tips[1]
        };
        pb.chordae.push((f, tip, k));
    }
    pb.tethers = tips.iter().map(|&t| (t, mv.papillary_stiffness)).collect();
    MitralBuild {
        part: pb,
        ring,
        tips,
    }
}
