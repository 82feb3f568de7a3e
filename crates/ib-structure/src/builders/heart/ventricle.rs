//! The left ventricle: helical fiber layers on nested truncated prolate spheroids, apical
//! caps, radial links between the layers, and the flat base plate around the valve rings.

use std::f64::consts::PI;

use super::layout::{Layout, SpheroidLayer, count_for};
use super::mesh::{Kind, PartBuilder, SheetBuilder, Stiffness};
use super::plate::{PlateLoop, plate};
use super::rows::{
    ZIP_GAP, ZIP_ROW, arclength_rows, fan, integrate, nearest, strip, vertex_areas, zip,
};
use super::{HeartError, LeftHeartParams, PartId};
use crate::vector::{norm, sub};

/// The built ventricle before the final translation.
#[derive(Debug)]
pub(crate) struct VentricleBuild {
    pub part: PartBuilder,
    /// Closed, outward triangles over the cavity (endocardium, base plate, ring fans).
    pub cavity: Vec<[usize; 3]>,
    /// The refined ring loops in the base plate (counterclockwise seen from `+z`).
    pub mitral_loop: Vec<usize>,
    pub aortic_loop: Vec<usize>,
    /// The ring copies (coarse, `RingGeom::points` order).
    pub mitral: Vec<usize>,
    pub aortic: Vec<usize>,
}

/// One helical layer: rows of constant `theta`, `P` points each, row `k + 1` turned by the
/// helix so that the links `(k, m) - (k + 1, m)` follow a loxodrome of angle `alpha`
/// (straight lines of slope `tan alpha` in the conformal coordinates `(phi, sigma)`,
/// `d sigma = du / rho`). With `alpha = 0` the rows are the fibers and are staggered by half a
/// step. Returns the rows, bottom (apex cut) to top (base rim).
fn helical_layer(
    pb: &mut PartBuilder,
    l: &SpheroidLayer,
    s: f64,
    st: Stiffness,
    name: String,
) -> Vec<Vec<usize>> {
    let alpha = l.alpha.to_radians();
    // Target lengths: the in-row chord and the fiber link, so that the quad diagonal is also
    // <= s (|a - f|^2 = a^2 + f^2 - 2 a f cos(alpha)).
    let (row_target, du) = if alpha == 0.0 {
        (s, 0.5 * 3f64.sqrt() * s)
    } else {
        let f = s * (1.0f64).min(1.0 / (2.0 * (0.5 * alpha.abs()).sin()));
        (f, f * alpha.sin().abs())
    };
    let rho_max = if l.theta_base >= 0.5 * PI {
        l.a
    } else {
        l.rho(l.theta_base)
    };
    let p = count_for(rho_max, row_target);
    let thetas = arclength_rows(|t| l.speed(t), l.theta_cut, l.theta_base, du);
    let mut offset = 0.0;
    let mut rows: Vec<Vec<usize>> = Vec::with_capacity(thetas.len());
    for (k, &th) in thetas.iter().enumerate() {
        if k > 0 {
            offset = if alpha == 0.0 {
                if k % 2 == 1 { PI / p as f64 } else { 0.0 }
            } else {
                let dsigma = integrate(|t| l.speed(t) / l.rho(t), thetas[k - 1], th);
                offset + dsigma / alpha.tan()
            };
        }
        let row = (0..p).map(|m| l.point(th, offset + 2.0 * PI * m as f64 / p as f64));
        rows.push(pb.extend(row));
    }
    let mut sheet = SheetBuilder::new(name, true, st);
    sheet.helix_angle = Some(l.alpha);
    let du_actual = {
        let u = integrate(|t| l.speed(t), l.theta_cut, l.theta_base);
        u / (thetas.len() - 1) as f64
    };
    let chord = |k: usize| 2.0 * l.rho(thetas[k]) * (PI / p as f64).sin();
    for k in 0..rows.len() {
        if k + 1 < rows.len() {
            let tris = strip(&rows[k], &rows[k + 1], &pb.points);
            sheet.triangles.extend(tris);
        }
        if alpha == 0.0 {
            // Fibers along the rows; an end row carries a half-width strip.
            let end = k == 0 || k + 1 == rows.len();
            let w = if end { 0.5 * du_actual } else { du_actual };
            for m in 0..p {
                let (a, b) = (rows[k][m], rows[k][(m + 1) % p]);
                sheet.mark(a, b, Kind::Fiber(w / dist(pb, a, b)));
            }
        } else if k + 1 < rows.len() {
            // Fibers between rows; the width between neighbouring fibers is chord sin(alpha).
            let w = 0.5 * (chord(k) + chord(k + 1)) * alpha.sin().abs();
            for m in 0..p {
                let (a, b) = (rows[k][m], rows[k + 1][m]);
                sheet.mark(a, b, Kind::Fiber(w / dist(pb, a, b)));
            }
        }
    }
    pb.sheets.push(sheet);
    rows
}

fn dist(pb: &PartBuilder, a: usize, b: usize) -> f64 {
    norm(&sub(&pb.points[a], &pb.points[b]))
}

/// The apical cap of a layer: rings of constant `theta` from the apex to the cut row, `0.68 s`
/// apart with `0.7 s` chords (so every zipper link is `<= s`), with circumferential fibers.
fn apex_cap(
    pb: &mut PartBuilder,
    l: &SpheroidLayer,
    cut_row: &[usize],
    s: f64,
    st: Stiffness,
    name: String,
) {
    let step = ZIP_ROW * s;
    let thetas = arclength_rows(|t| l.speed(t), 0.0, l.theta_cut, ZIP_GAP * s);
    let mut rows = vec![vec![pb.push(l.point(0.0, 0.0))]];
    for &th in &thetas[1..thetas.len() - 1] {
        let n = count_for(l.rho(th), step);
        let row = (0..n).map(|m| l.point(th, 2.0 * PI * m as f64 / n as f64));
        rows.push(pb.extend(row));
    }
    let mut sheet = SheetBuilder::new(name, true, st);
    for row in &rows[1..] {
        sheet.mark_row(row, true, Kind::Fiber(1.0));
    }
    rows.push(cut_row.to_vec());
    for k in 0..rows.len() - 1 {
        let tris = zip(&rows[k], &rows[k + 1], &pb.points, true);
        sheet.triangles.extend(tris);
    }
    pb.sheets.push(sheet);
}

/// Builds the ventricle in local coordinates.
pub(crate) fn ventricle(p: &LeftHeartParams, lay: &Layout) -> Result<VentricleBuild, HeartError> {
    let v = &p.ventricle;
    let s = lay.s;
    let mut pb = PartBuilder::new(PartId::Ventricle);
    let muscle = Stiffness {
        fiber: v.muscle.fiber_stiffness,
        cross: v.muscle.cross_stiffness,
    };
    let n = lay.layers.len();
    let mut layer_sheets = Vec::with_capacity(n);
    let mut rims = Vec::with_capacity(n);
    for (j, l) in lay.layers.iter().enumerate() {
        let label = match j {
            0 => "endocardium".to_string(),
            j if j + 1 == n => "epicardium".to_string(),
            j => format!("midwall {j}"),
        };
        let first = pb.sheets.len();
        let rows = helical_layer(&mut pb, l, s, muscle, format!("layer {j} ({label})"));
        apex_cap(&mut pb, l, &rows[0], s, muscle, format!("apex cap {j}"));
        layer_sheets.push([first, first + 1]);
        rims.push(rows[rows.len() - 1].clone());
    }

    // Base plate: the endocardial rim with the two rings as holes.
    let mitral = pb.extend(lay.mitral.points());
    let aortic = pb.extend(lay.aortic.points());
    let xy = |c: [f64; 3]| [c[0], c[1]];
    let loops = [
        PlateLoop {
            indices: rims[0].clone(),
            center: [0.0, 0.0],
            radius: lay.base_radius,
            hole: false,
        },
        PlateLoop {
            indices: mitral.clone(),
            center: xy(lay.mitral.center),
            radius: lay.mitral.radius,
            hole: true,
        },
        PlateLoop {
            indices: aortic.clone(),
            center: xy(lay.aortic.center),
            radius: lay.aortic.radius,
            hole: true,
        },
    ];
    let mesh = plate(&mut pb.points, 0.0, &loops, s).map_err(|problem| HeartError::Mesh {
        part: "left ventricle, base plate".into(),
        problem,
    })?;
    // The plate refined the rim's chords: split the endocardial triangles on them too.
    let endo = layer_sheets[0][0];
    pb.sheets[endo].split_edges(&mesh.splits);
    let mut base = SheetBuilder::new(
        "base plate",
        false,
        Stiffness {
            fiber: v.annulus_stiffness,
            cross: v.base_stiffness,
        },
    );
    base.triangles = mesh.triangles;
    base.mark_row(&mesh.loops[1], true, Kind::Fiber(1.0));
    base.mark_row(&mesh.loops[2], true, Kind::Fiber(1.0));

    // Cavity: endocardium, its cap, the plate and fans over the refined ring loops.
    let mut cavity = pb.sheets[endo].triangles.clone();
    cavity.extend_from_slice(&pb.sheets[endo + 1].triangles);
    cavity.extend_from_slice(&base.triangles);
    cavity.extend(fan(&mesh.loops[1], false));
    cavity.extend(fan(&mesh.loops[2], false));
    pb.sheets.push(base);

    // Radial links from every point of layer j to the nearest point of layer j + 1, with
    // stiffness modulus * area / length.
    let gap = v.wall_thickness / (n - 1) as f64;
    for j in 0..n - 1 {
        let tris = |k: usize| {
            let [h, c] = layer_sheets[k];
            let mut t = pb.sheets[h].triangles.clone();
            t.extend_from_slice(&pb.sheets[c].triangles);
            t
        };
        let (inner, outer) = (tris(j), tris(j + 1));
        let area = vertex_areas(&pb.points, &inner);
        let mut from: Vec<usize> = area.keys().copied().collect();
        from.sort_unstable();
        let mut to: Vec<usize> = outer.iter().flatten().copied().collect();
        to.sort_unstable();
        to.dedup();
        for (a, b) in nearest(&pb.points, &from, &to, gap / 2.0) {
            let l = dist(&pb, a, b);
            pb.radial
                .push((a, b, v.muscle.radial_modulus * area[&a] / l));
        }
    }
    // The pericardial support: every epicardial point tethered where it starts.
    let [h, c] = layer_sheets[n - 1];
    let mut epi: Vec<usize> = pb.sheets[h]
        .triangles
        .iter()
        .chain(&pb.sheets[c].triangles)
        .flatten()
        .copied()
        .collect();
    epi.sort_unstable();
    epi.dedup();
    pb.anchor(&epi, v.support_stiffness);
    Ok(VentricleBuild {
        part: pb,
        cavity,
        mitral_loop: mesh.loops[1].clone(),
        aortic_loop: mesh.loops[2].clone(),
        mitral,
        aortic,
    })
}
