//! The left atrium: a neck rising from the mitral ring into a spherical body with a flat roof
//! that carries the pulmonary veins. Two muscular layers on the body (one on the neck) with
//! circumferential fibers, tied by radial links.

use std::f64::consts::PI;

use super::layout::{Layout, count_for};
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::plate::{PlateLoop, plate};
use super::rows::{arclength_rows, fan, nearest, strip, vertex_areas};
use super::{HeartError, LeftHeartParams, PartId};
use crate::vector::{norm, sub};

/// The built atrium before the final translation.
#[derive(Debug)]
pub(crate) struct AtriumBuild {
    pub part: PartBuilder,
    /// Closed, outward triangles over the atrial cavity.
    pub cavity: Vec<[usize; 3]>,
    /// The mitral ring copy (`RingGeom::points` order): the inner layer's bottom row.
    pub mitral: Vec<usize>,
    /// The vein ring copies in the roof, one per vein.
    pub veins: Vec<Vec<usize>>,
}

/// Rows of `count` points on horizontal circles `(centre x, radius, z)`, staggered by half a
/// step every other row (row 0 is given).
fn rows_on(
    pb: &mut PartBuilder,
    sections: &[[f64; 3]],
    count: usize,
    phase: f64,
    first: Option<Vec<usize>>,
) -> Vec<Vec<usize>> {
    let mut rows = Vec::with_capacity(sections.len());
    for (k, &[xc, r, z]) in sections.iter().enumerate() {
        if k == 0 {
            if let Some(f) = &first {
                rows.push(f.clone());
                continue;
            }
        }
        let off = phase + if k % 2 == 1 { PI / count as f64 } else { 0.0 };
        let row = (0..count).map(|m| {
            let t = off + 2.0 * PI * m as f64 / count as f64;
            [xc + r * t.cos(), r * t.sin(), z]
        });
        rows.push(pb.extend(row));
    }
    rows
}

/// A wall sheet over `rows` (bottom to top) on the circles `sections`: circumferential
/// fibers weighted by the local row spacing (width / length), staggered cross links.
fn wall(
    pb: &PartBuilder,
    rows: &[Vec<usize>],
    sections: &[[f64; 3]],
    name: &str,
    st: Stiffness,
) -> SheetBuilder {
    let mut sheet = SheetBuilder::new(name, true, st);
    // Meridional distance between the circles k and k + 1, averaged around.
    let gap = |k: usize| {
        let ([x0, r0, z0], [x1, r1, z1]) = (sections[k], sections[k + 1]);
        let n = 64;
        (0..n)
            .map(|i| {
                let (sn, cs) = (2.0 * PI * i as f64 / n as f64).sin_cos();
                ((x1 - x0 + (r1 - r0) * cs).powi(2) + ((r1 - r0) * sn).powi(2) + (z1 - z0).powi(2))
                    .sqrt()
            })
            .sum::<f64>()
            / n as f64
    };
    for k in 0..rows.len() {
        let n = rows[k].len();
        if k + 1 < rows.len() {
            sheet
                .triangles
                .extend(strip(&rows[k], &rows[k + 1], &pb.points));
        }
        let below = if k > 0 { gap(k - 1) } else { 0.0 };
        let above = if k + 1 < rows.len() { gap(k) } else { 0.0 };
        let w = 0.5 * (below + above);
        for m in 0..n {
            let (a, b) = (rows[k][m], rows[k][(m + 1) % n]);
            let l = norm(&sub(&pb.points[a], &pb.points[b]));
            sheet.mark(a, b, Kind::Fiber(w / l));
        }
    }
    sheet
}

/// The longest link between consecutive staggered rows of `count` points on the circles
/// `sections` (`(centre x, radius, z)`): `|P_k+1(phi +- pi/count) - P_k(phi)|` over `phi`.
fn longest_cross(sections: &[[f64; 3]], count: usize) -> f64 {
    let at = |[x, r, z]: [f64; 3], t: f64| [x + r * t.cos(), r * t.sin(), z];
    let delta = PI / count as f64;
    let mut longest: f64 = 0.0;
    for w in sections.windows(2) {
        for i in 0..256 {
            let t = 2.0 * PI * i as f64 / 256.0;
            for d in [-delta, delta] {
                longest = longest.max(norm(&sub(&at(w[1], t + d), &at(w[0], t))));
            }
        }
    }
    longest
}

/// Builds the atrium in local coordinates.
pub(crate) fn atrium(p: &LeftHeartParams, lay: &Layout) -> Result<AtriumBuild, HeartError> {
    let at = &p.atrium;
    let sh = &lay.atrium;
    let s = lay.s;
    let step = 0.5 * 3f64.sqrt() * s;
    let mut pb = PartBuilder::new(PartId::Atrium);
    let mitral = pb.extend(lay.mitral.points());
    let muscle = Stiffness {
        fiber: at.muscle.fiber_stiffness,
        cross: at.muscle.cross_stiffness,
    };

    // Inner layer: neck rows, then sphere rows up to the roof.
    // The neck's centre drifts, which lengthens the staggered links on the sides where the
    // drift and the stagger add up: shorten the neck's row step until they are <= s.
    let count = lay.mitral.count;
    let mut neck_step = step;
    let mut sections = loop {
        let us = arclength_rows(|u| sh.neck_speed(u), 0.0, 1.0, neck_step);
        let sections: Vec<[f64; 3]> = us.into_iter().map(|u| sh.neck(u).0).collect();
        if longest_cross(&sections, count) <= 0.99 * s || neck_step < 0.2 * s {
            break sections;
        }
        neck_step *= 0.93;
    };
    let betas = arclength_rows(|_| sh.r_s, sh.beta_n, sh.beta_top, step);
    sections.extend(betas[1..].iter().map(|&b| sh.sphere(sh.r_s, b)));
    let inner = rows_on(
        &mut pb,
        &sections,
        count,
        lay.mitral.phase,
        Some(mitral.clone()),
    );
    let neck_rows = sections.len() - betas.len() + 1;
    pb.sheets
        .push(wall(&pb, &inner, &sections, "inner layer", muscle));

    // Outer layer: the concentric sphere of radius r_s + t between the neck junction and the
    // roof planes.
    let r_o = sh.r_s + at.wall_thickness;
    let (b0, b1) = (
        ((sh.z_s - sh.h_n) / r_o).acos(),
        ((sh.z_s - sh.z_top) / r_o).acos(),
    );
    let outer_sections: Vec<[f64; 3]> = arclength_rows(|_| r_o, b0, b1, step)
        .into_iter()
        .map(|b| sh.sphere(r_o, b))
        .collect();
    let outer = rows_on(&mut pb, &outer_sections, count_for(r_o, s), 0.0, None);
    pb.sheets
        .push(wall(&pb, &outer, &outer_sections, "outer layer", muscle));

    // Roof: the inner top row with the vein rings as holes.
    let veins: Vec<Vec<usize>> = lay.veins.iter().map(|g| pb.extend(g.points())).collect();
    let top = inner[inner.len() - 1].clone();
    let mut loops = vec![PlateLoop {
        indices: top.clone(),
        center: [sh.x_s, 0.0],
        radius: sh.r_roof,
        hole: false,
    }];
    for (g, idx) in lay.veins.iter().zip(&veins) {
        loops.push(PlateLoop {
            indices: idx.clone(),
            center: [g.center[0], g.center[1]],
            radius: g.radius,
            hole: true,
        });
    }
    let mesh = plate(&mut pb.points, sh.z_top, &loops, s).map_err(|problem| HeartError::Mesh {
        part: "left atrium, roof".into(),
        problem,
    })?;
    // The roof refined the top row's chords: split the inner layer's triangles on them too.
    pb.sheets[0].split_edges(&mesh.splits);
    let mut roof = SheetBuilder::new(
        "roof",
        false,
        Stiffness {
            fiber: 2.0 * at.roof_stiffness,
            cross: at.roof_stiffness,
        },
    );
    roof.triangles = mesh.triangles;
    for lp in &mesh.loops[1..] {
        roof.mark_row(lp, true, Kind::Fiber(1.0));
    }

    // Cavity: inner layer, roof, fans over the vein openings (up) and the mitral ring (down).
    let mut cavity = pb.sheets[0].triangles.clone();
    cavity.extend_from_slice(&roof.triangles);
    for lp in &mesh.loops[1..] {
        cavity.extend(fan(lp, false));
    }
    cavity.extend(fan(&mitral, true));
    pb.sheets.push(roof);

    // Radial links from the outer layer to the inner layer's body (above the neck).
    let body: Vec<usize> = inner[neck_rows - 1..].iter().flatten().copied().collect();
    let area = vertex_areas(&pb.points, &pb.sheets[1].triangles);
    let from: Vec<usize> = outer.iter().flatten().copied().collect();
    for (a, b) in nearest(&pb.points, &from, &body, at.wall_thickness / 2.0) {
        let l = norm(&sub(&pb.points[a], &pb.points[b]));
        pb.radial
            .push((a, b, at.muscle.radial_modulus * area[&a] / l));
    }
    Ok(AtriumBuild {
        part: pb,
        cavity,
        mitral,
        veins,
    })
}
