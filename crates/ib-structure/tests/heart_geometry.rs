//! The left-heart builder's geometry: spacing (no leaks), the fiber helix law, cavity
//! volumes, placement in the box, rings and joints, clearances, point counts.

mod common;
mod heart_util;

use heart_util::*;
use ib_structure::builders::heart::{
    HeartPart, LeftHeart, LeftHeartParams, PartId, cavity_volume, cavity_volume_gradient,
    left_heart, truncated_spheroid_volume,
};
use ib_structure::{Topology, builders, closed_surface_volume};

#[test]
fn every_link_of_every_sheet_is_at_most_the_spacing() {
    let h = heart();
    let s = LeftHeartParams::default().spacing;
    let mut report = Vec::new();
    for part in h.parts() {
        let x = part.structure.points();
        let (mut fib, mut crs) = (0.0f64, 0.0f64);
        for sheet in &part.sheets {
            for e in &sheet.fibers {
                fib = fib.max(dist(x[e[0]], x[e[1]]) / s);
            }
            for e in &sheet.cross {
                crs = crs.max(dist(x[e[0]], x[e[1]]) / s);
            }
            // Every triangle edge is a fiber or a cross link of some sheet of the part.
            assert!(!sheet.triangles.is_empty(), "{}: empty sheet", sheet.name);
        }
        report.push(format!(
            "{}: fibers <= {fib:.3} s, cross <= {crs:.3} s",
            part.id.name()
        ));
        assert!(
            fib <= 1.05 && crs <= 1.05,
            "{}: fiber {fib} s, cross {crs} s",
            part.id.name()
        );
        let mut edges: Vec<[usize; 2]> = part.structure.edges();
        let mut listed: Vec<[usize; 2]> = part
            .sheets
            .iter()
            .flat_map(|sh| sh.fibers.iter().chain(&sh.cross).copied())
            .collect();
        edges.sort_unstable();
        listed.sort_unstable();
        assert_eq!(
            edges,
            listed,
            "{}: triangle edges vs classified links",
            part.id.name()
        );
    }
    eprintln!("spacing (default, s = {s}):\n  {}", report.join("\n  "));
}

#[test]
fn fibers_follow_the_transmural_helix_law() {
    let h = heart();
    let p = LeftHeartParams::default();
    let v = &p.ventricle;
    let lv = &h.ventricle;
    let x = lv.structure.points();
    let axis = h.landmarks.ventricle_gauge;
    let layers: Vec<_> = lv
        .sheets
        .iter()
        .filter(|sh| sh.helix_angle.is_some())
        .collect();
    assert_eq!(layers.len(), v.layers);
    for (j, sheet) in layers.iter().enumerate() {
        let law = v.helix_endocardium
            + (v.helix_epicardium - v.helix_endocardium) * j as f64 / (v.layers - 1) as f64;
        assert_eq!(sheet.helix_angle, Some(law));
        let normals = vertex_normals(x, &sheet.triangles);
        let (mut worst, mut sum, mut n) = (0.0f64, 0.0, 0);
        for &[a, b] in &sheet.fibers {
            let t = sub(x[b], x[a]);
            let mid: [f64; 3] = std::array::from_fn(|d| 0.5 * (x[a][d] + x[b][d]));
            let r = unit([mid[0] - axis[0], mid[1] - axis[1], 0.0]);
            let e_c = [-r[1], r[0], 0.0]; // z x r: counterclockwise seen from the base
            let nrm = unit(std::array::from_fn(|d| normals[a][d] + normals[b][d]));
            assert!(dot(nrm, r) > 0.0, "outward normals");
            let e_l = unit(cross(nrm, e_c)); // along the meridian, towards the base
            assert!(e_l[2] > -1e-9);
            let mut alpha = dot(t, e_l).atan2(dot(t, e_c)).to_degrees();
            if alpha > 90.0 {
                alpha -= 180.0;
            } else if alpha <= -90.0 {
                alpha += 180.0;
            }
            worst = worst.max((alpha - law).abs());
            sum += alpha;
            n += 1;
        }
        eprintln!(
            "layer {j}: prescribed {law} deg, measured mean {:.3} deg, max deviation {worst:.3} deg over {n} fibers",
            sum / n as f64
        );
        assert!(worst < 1.5, "layer {j}: helix angle off by {worst} deg");
        assert!((sum / n as f64 - law).abs() < 0.2);
    }
}

#[test]
fn the_cavity_is_closed_and_its_volume_is_the_truncated_spheroid() {
    let p = LeftHeartParams::default();
    let h = heart();
    let x = h.ventricle.structure.points();
    let tris = &h.ventricle_cavity;
    Topology::Surface {
        triangles: tris.clone(),
        closed: true,
    }
    .validate(x.len(), 3)
    .unwrap();
    let exact = p.ventricle_cavity_volume();
    let v = p.ventricle;
    let z_b = v.base_fraction * v.half_length;
    assert_eq!(
        exact,
        truncated_spheroid_volume(v.radius, v.half_length, z_b)
    );
    assert!(
        (100.0..=150.0).contains(&exact),
        "default cavity {exact} mL"
    );
    let fine = cavity_volume(x, tris) / exact - 1.0;
    // The polyhedron is inscribed: a little smaller, by O(spacing^2).
    let mut coarse_p = p;
    coarse_p.spacing = 0.25;
    let coarse = left_heart(&coarse_p).unwrap();
    let c = cavity_volume(
        coarse.ventricle.structure.points(),
        &coarse.ventricle_cavity,
    ) / exact
        - 1.0;
    eprintln!(
        "cavity: exact {exact:.3} mL; relative error {c:.3e} (s = 0.25), {fine:.3e} (s = 0.125), ratio {:.2}",
        c / fine
    );
    assert!(fine < 0.0 && fine > -1e-3);
    assert!(
        c / fine > 2.5 && c / fine < 6.0,
        "second order: ratio {}",
        c / fine
    );
    // The atrial cavity is closed too, and the gauges are inside their cavities.
    let xa = h.atrium.structure.points();
    Topology::Surface {
        triangles: h.atrium_cavity.clone(),
        closed: true,
    }
    .validate(xa.len(), 3)
    .unwrap();
    let va = cavity_volume(xa, &h.atrium_cavity);
    eprintln!("atrial cavity {va:.2} mL");
    assert!(va > 25.0 && va < 80.0);
    let w = winding(x, tris, h.landmarks.ventricle_gauge);
    let wa = winding(xa, &h.atrium_cavity, h.landmarks.atrium_gauge);
    assert!(
        (w - 1.0).abs() < 1e-9 && (wa - 1.0).abs() < 1e-9,
        "winding {w}, {wa}"
    );
    assert!(winding(x, tris, h.landmarks.atrium_gauge).abs() < 1e-9);
}

#[test]
fn closed_surface_volume_is_the_structure_volume() {
    let shape = builders::ellipsoid([1.0, -2.0, 0.5], [1.0, 2.0, 3.0], 3).unwrap();
    let Topology::Surface { triangles, .. } = shape.topology.clone() else {
        unreachable!()
    };
    let x = shape.points.clone();
    let s = ib_structure::Structure::from_shape("e", shape, vec![]).unwrap();
    assert_eq!(
        s.enclosed_measure(&x),
        Some(closed_surface_volume(&x, &triangles))
    );
    // The gradient is the volume's derivative.
    let g = cavity_volume_gradient(&x, &triangles);
    let (k, d, eps) = (17, 1, 1e-6);
    let (mut xp, mut xm) = (x.clone(), x.clone());
    xp[k][d] += eps;
    xm[k][d] -= eps;
    let fd = (cavity_volume(&xp, &triangles) - cavity_volume(&xm, &triangles)) / (2.0 * eps);
    assert!((fd - g[k][d]).abs() < 1e-8 * g[k][d].abs().max(1.0));
}

#[test]
fn the_heart_fits_in_the_box_and_the_landmarks_are_in_place() {
    let p = LeftHeartParams::default();
    let h = heart();
    let s = p.spacing;
    // Kernel support (2h = 4s) from the faces of [0, 16]^3.
    let (lo_lim, hi_lim) = (4.0 * s, 16.0 - 4.0 * s);
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for part in h.parts() {
        for q in part.structure.points() {
            for d in 0..3 {
                assert!(
                    q[d] > lo_lim && q[d] < hi_lim,
                    "{} at {q:?}",
                    part.id.name()
                );
                lo[d] = lo[d].min(q[d]);
                hi[d] = hi[d].max(q[d]);
            }
        }
    }
    for d in 0..3 {
        assert!((0.5 * (lo[d] + hi[d]) - p.center[d]).abs() < 1e-12);
    }
    eprintln!("bounding box {lo:?} .. {hi:?}");
    let lm = &h.landmarks;
    // The aorta gauge and sink, the vein sources: inside their tubes, below the caps.
    let ao = h.aorta.structure.points();
    let c = lm.aortic_ring.center;
    for q in [lm.aorta_gauge, lm.aorta_sink] {
        assert!(dist([q[0], q[1], 0.0], [c[0], c[1], 0.0]) < 0.5 * lm.aortic_ring.radius);
        let top = ao.iter().map(|a| a[2]).fold(f64::NEG_INFINITY, f64::max);
        assert!(q[2] > c[2] + s && q[2] < top - s);
    }
    assert_eq!(lm.vein_sources.len(), p.pulmonary_veins.count);
    let pv = h.pulmonary_veins.structure.points();
    for q in &lm.vein_sources {
        let near = pv.iter().filter(|a| {
            dist([a[0], a[1], 0.0], [q[0], q[1], 0.0]) < p.pulmonary_veins.radius + 1e-9
        });
        let top = near.map(|a| a[2]).fold(f64::NEG_INFINITY, f64::max);
        assert!(q[2] < top - 0.25 * p.pulmonary_veins.radius);
        assert!(
            q[2] > h
                .atrium
                .structure
                .points()
                .iter()
                .map(|a| a[2])
                .fold(f64::NEG_INFINITY, f64::max)
        );
    }
    // Every chorda runs from a free edge down to a tip; each tip hangs on 8 copies of
    // endocardial points below the base, joined to the ventricle.
    let mv = &h.mitral_valve;
    assert!(mv.tethered.is_empty());
    let xm = mv.structure.points();
    let joint = h
        .joints
        .iter()
        .find(|j| j.parts == [PartId::Ventricle, PartId::MitralValve])
        .unwrap();
    let base_z = lm.mitral_ring.center[2];
    for &tip in &lm.papillary_tips {
        let roots: Vec<usize> = mv
            .radial_links
            .iter()
            .filter(|l| l[0] == tip)
            .map(|l| l[1])
            .collect();
        assert_eq!(roots.len(), 8);
        for r in roots {
            let [v, _] = joint.pairs.iter().find(|pr| pr[1] == r).unwrap();
            assert_eq!(h.ventricle.structure.points()[*v], xm[r]);
            assert!(xm[r][2] < base_z - s);
        }
    }
    // The vessels' caps are anchored: every tethered point is on a cap (the flat tops).
    for part in [&h.aorta, &h.pulmonary_veins] {
        let x = part.structure.points();
        let top = x.iter().map(|a| a[2]).fold(f64::NEG_INFINITY, f64::max);
        assert!(!part.tethered.is_empty());
        for &i in &part.tethered {
            assert!((x[i][2] - top).abs() < 1e-9);
        }
    }
    for &[f, tip] in &mv.chordae {
        assert!(lm.papillary_tips.contains(&tip));
        assert!(xm[f][2] > xm[tip][2] + s && xm[f][2] < lm.mitral_ring.center[2]);
    }
    assert!(
        winding(
            h.ventricle.structure.points(),
            &h.ventricle_cavity,
            xm[lm.papillary_tips[0]]
        ) > 0.999
    );
}

#[test]
fn rings_are_closed_loops_and_the_parts_are_joined_at_them() {
    let p = LeftHeartParams::default();
    let h = heart();
    let s = p.spacing;
    for joint in &h.joints {
        let (a, b) = (
            h.part(joint.parts[0]).structure.points(),
            h.part(joint.parts[1]).structure.points(),
        );
        assert!(!joint.pairs.is_empty());
        for &[i, j] in &joint.pairs {
            assert_eq!(a[i], b[j], "{:?}", joint.parts);
        }
    }
    assert_eq!(h.joints.len(), 6 + p.pulmonary_veins.count);
    for (ring, valve) in [
        (&h.landmarks.mitral_ring, &h.mitral_valve),
        (&h.landmarks.aortic_ring, &h.aortic_valve),
    ] {
        let lv = h.ventricle.structure.points();
        let loops = [
            (lv, &ring.ventricle),
            (valve.structure.points(), &ring.valve),
        ];
        for (x, lp) in loops {
            let n = lp.len();
            for i in 0..n {
                let (q0, q1) = (x[lp[i]], x[lp[(i + 1) % n]]);
                assert!(
                    dist(q0, q1) <= 1.05 * s,
                    "ring chord {} s",
                    dist(q0, q1) / s
                );
                assert!((dist(q0, ring.center) - ring.radius).abs() < 1e-12);
                assert!(dot(sub(q0, ring.center), ring.normal).abs() < 1e-12);
            }
            // Counterclockwise seen from +z.
            let turn = cross(sub(x[lp[0]], ring.center), sub(x[lp[n / 4]], ring.center));
            assert!(turn[2] > 0.0);
        }
        // The refined ventricular loop contains the valve's ring points, in order.
        let coarse: Vec<[f64; 3]> = ring
            .valve
            .iter()
            .map(|&i| valve.structure.points()[i])
            .collect();
        let mut it = ring.ventricle.iter().map(|&i| lv[i]);
        for q in coarse {
            assert!(it.any(|r| r == q));
        }
        // Every ring point of the valve belongs to a leaflet or cusp triangle.
        let used: std::collections::HashSet<usize> = valve
            .sheets
            .iter()
            .flat_map(|sh| sh.triangles.iter().flatten().copied())
            .collect();
        assert!(
            ring.valve.iter().all(|i| used.contains(i)),
            "{}",
            valve.id.name()
        );
    }
    // The cusps of the closed aortic valve nearly meet at the centre.
    let av = h.aortic_valve.structure.points();
    let c = h.landmarks.aortic_ring.center;
    let closest = av
        .iter()
        .map(|q| dist([q[0], q[1], 0.0], [c[0], c[1], 0.0]))
        .fold(f64::INFINITY, f64::min);
    assert!(closest < s, "cusps reach {closest} from the centre");
}

#[test]
fn parts_keep_clear_of_each_other() {
    let p = LeftHeartParams::default();
    let h = heart();
    let s = p.spacing;

    // The leaflets' free edges stay off the ventricular wall, and off the cusps.
    let mv = h.mitral_valve.structure.points();
    let free: Vec<[f64; 3]> = h.mitral_valve.chordae.iter().map(|&[f, _]| mv[f]).collect();
    let endo: Vec<[f64; 3]> = h.ventricle.sheets[0]
        .triangles
        .iter()
        .flatten()
        .map(|&i| h.ventricle.structure.points()[i])
        .collect();
    let d_wall = min_dist(&free, &endo);
    let d_cusp = min_dist(mv, h.aortic_valve.structure.points());
    let d_ao = min_dist(h.atrium.structure.points(), h.aorta.structure.points());
    // The atrium (off its mitral ring) and the ventricle (off its base plate) touch only at
    // the ring.
    let ring: std::collections::HashSet<usize> =
        h.landmarks.mitral_ring.vessel.iter().copied().collect();
    let la: Vec<[f64; 3]> = h
        .atrium
        .structure
        .points()
        .iter()
        .enumerate()
        .filter(|(i, _)| !ring.contains(i))
        .map(|(_, q)| *q)
        .collect();
    let walls: Vec<[f64; 3]> = h
        .ventricle
        .sheets
        .iter()
        .filter(|sh| sh.muscle)
        .flat_map(|sh| sh.triangles.iter().flatten())
        .map(|&i| h.ventricle.structure.points()[i])
        .collect();
    let d_lv = min_dist(&la, &walls);
    eprintln!(
        "clearances: free edge to endocardium {d_wall:.3}, leaflets to cusps {d_cusp:.3}, \
         atrium to aorta {d_ao:.3}, atrium to ventricular walls {d_lv:.3} cm"
    );
    assert!(d_wall > 2.0 * s);
    assert!(d_cusp > s);
    assert!(d_ao > 0.5 * p.atrium.aorta_clearance);
    assert!(d_lv > 0.5 * s, "atrium to ventricle {d_lv}");
}

#[test]
fn point_counts_at_the_default_spacing() {
    let h = heart();
    let counts: Vec<String> = h
        .parts()
        .iter()
        .map(|p| format!("{} {}", p.id.name(), p.structure.len()))
        .collect();
    eprintln!("points: {}; total {}", counts.join(", "), h.point_count());
    assert!(h.point_count() < 60_000);
    assert!(h.parts().iter().all(|p| p.structure.len() > 100));
}

#[test]
fn aortic_cusps_built_open_stand_in_the_aorta_around_an_orifice() {
    let mut p = LeftHeartParams::default();
    p.aortic_valve.open_radius = 0.6;
    let h = left_heart(&p).unwrap();
    let s = p.spacing;
    let ring = &h.landmarks.aortic_ring;
    let (r_a, c) = (ring.radius, ring.center);
    let x = h.aortic_valve.structure.points();
    assert_links_within(&h.aortic_valve, 1.05 * s);
    assert_posts_copy_the_aorta(&h);
    // Above the ring, inside the aorta, around an orifice of 0.6 r_a.
    let radial = |q: [f64; 3]| (q[0] - c[0]).hypot(q[1] - c[1]);
    let mut r_min = f64::INFINITY;
    for &q in x {
        assert!(q[2] >= c[2] - 1e-12 && radial(q) <= r_a + 1e-9, "{q:?}");
        r_min = r_min.min(radial(q));
    }
    assert!(
        (r_min - 0.6 * r_a).abs() < 0.02 * r_a,
        "orifice radius {r_min}"
    );
    // Each free edge is long enough to reach the centre and back.
    for (k, length) in open_free_edges(&h).into_iter().enumerate() {
        assert!(length >= 2.0 * r_a, "cusp {k}: free edge {length}");
    }
    // With slack, the free edges are that much longer (the chords of the built curve).
    let mut slack = p;
    (
        slack.aortic_valve.free_edge_slack,
        slack.aortic_valve.cusp_height,
    ) = (0.3, 2.2);
    for length in open_free_edges(&left_heart(&slack).unwrap()) {
        let target = 2.0 * 1.3 * r_a;
        assert!(
            (length / target - 1.0).abs() < 0.02,
            "free edge {length}, target {target}"
        );
    }
    // Cusps taller than the aorta are refused, naming the field.
    p.aorta.length = 0.8;
    let err = left_heart(&p).unwrap_err().to_string();
    assert!(err.contains("aortic_valve.cusp_height"), "{err}");
}

/// The free-edge length of each aortic cusp built open.
fn open_free_edges(h: &LeftHeart) -> Vec<f64> {
    let x = h.aortic_valve.structure.points();
    aortic_free_edges(h)
        .iter()
        .map(|edges| edges.iter().map(|e| dist(x[e[0]], x[e[1]])).sum())
        .collect()
}

#[test]
fn aortic_sinuses_bulge_behind_the_cusps_and_keep_every_link_short() {
    let mut p = LeftHeartParams::default();
    let av = &mut p.aortic_valve;
    (av.open_radius, av.free_edge_slack, av.cusp_height) = (0.6, 0.3, 2.2);
    av.commissure_angle = 60.0;
    p.aorta.sinus_bulge = 0.4;
    let h = left_heart(&p).unwrap();
    let s = p.spacing;
    let ring = &h.landmarks.aortic_ring;
    let (r_a, c) = (ring.radius, ring.center);
    let height = 2.2 * r_a;
    let ao = h.aorta.structure.points();
    assert_links_within(&h.aorta, 1.05 * s);
    // The wall follows the sinus law below the junction and is straight above it; the
    // widest section is 1.4 r_a out behind each cusp's middle.
    let law = |q: [f64; 3]| {
        let z = q[2] - c[2];
        let t = (q[1] - c[1]).atan2(q[0] - c[0]);
        let w = (1.5 * (t - 60f64.to_radians())).sin().powi(2);
        let bulge = if z > 0.0 && z < height {
            0.4 * (std::f64::consts::PI * z / height).sin() * w
        } else {
            0.0
        };
        r_a * (1.0 + bulge)
    };
    let radial = |q: [f64; 3]| (q[0] - c[0]).hypot(q[1] - c[1]);
    let mut widest = 0.0f64;
    // (The cap's points lie at the top.)
    for &q in ao {
        if q[2] < c[2] + p.aorta.length - 1e-9 {
            assert!((radial(q) - law(q)).abs() < 1e-9, "{q:?}: {}", radial(q));
            widest = widest.max(radial(q));
        }
    }
    assert!((widest / r_a - 1.4).abs() < 0.01, "widest {widest}");
    // The posts stand at the junction, on the commissures at 60, 180 and 300 degrees.
    let joint = h
        .joints
        .iter()
        .find(|j| j.parts == [PartId::AorticValve, PartId::Aorta])
        .unwrap();
    let x = h.aortic_valve.structure.points();
    let posts: Vec<[f64; 3]> = joint.pairs[ring.valve.len()..]
        .iter()
        .map(|&[i, j]| {
            assert_eq!(x[i], ao[j]);
            x[i]
        })
        .collect();
    assert_eq!(posts.len(), 3);
    for (k, q) in posts.iter().enumerate() {
        let t = (q[1] - c[1])
            .atan2(q[0] - c[0])
            .to_degrees()
            .rem_euclid(360.0);
        assert!(
            (t - (60.0 + 120.0 * k as f64)).abs() < 1e-6,
            "post {k} at {t} deg"
        );
        assert!((q[2] - c[2] - height).abs() < 1e-9, "post {k} at {q:?}");
    }
    // The cusps stay inside the ring radius, the atrium clear of the aorta.
    assert!(x.iter().all(|&q| radial(q) <= r_a + 1e-9));
    let d_ao = min_dist(h.atrium.structure.points(), ao);
    assert!(
        d_ao > 0.5 * p.atrium.aorta_clearance,
        "atrium to aorta {d_ao}"
    );
    // A cusp facing the mitral ring would push its sinus into it: refused, naming the field.
    let mut facing = p;
    facing.aortic_valve.commissure_angle = 0.0;
    let err = left_heart(&facing).unwrap_err().to_string();
    assert!(err.contains("aorta.sinus_bulge"), "{err}");
    let mut wide = p;
    wide.aorta.sinus_bulge = 1.5;
    let err = left_heart(&wide).unwrap_err().to_string();
    assert!(err.contains("aorta.sinus_bulge"), "{err}");
    let mut turned = p;
    turned.aortic_valve.commissure_angle = 200.0;
    let err = left_heart(&turned).unwrap_err().to_string();
    assert!(err.contains("aortic_valve.commissure_angle"), "{err}");
}

#[test]
fn vein_sources_can_sit_deeper_below_the_caps() {
    let base = LeftHeartParams::default();
    let shallow = left_heart(&base).unwrap();
    let mut p = base;
    p.pulmonary_veins.source_depth = Some(0.75);
    let deep = left_heart(&p).unwrap();
    // The same heart: only the sources move, down the veins' axes.
    for (a, b) in shallow.parts().iter().zip(deep.parts().iter()) {
        assert_eq!(
            a.structure.points(),
            b.structure.points(),
            "{}",
            a.id.name()
        );
    }
    let r = base.pulmonary_veins.radius;
    let pv = deep.pulmonary_veins.structure.points();
    let pairs = shallow.landmarks.vein_sources.iter();
    for (a, b) in pairs.zip(&deep.landmarks.vein_sources) {
        assert_eq!([a[0], a[1]], [b[0], b[1]]);
        // Half a radius below the cap by default, 0.75 cm when asked.
        let cap = pv
            .iter()
            .filter(|q| dist([q[0], q[1], 0.0], [a[0], a[1], 0.0]) < r + 1e-9)
            .map(|q| q[2])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!((cap - a[2] - 0.5 * r).abs() < 1e-12, "{a:?} under {cap}");
        assert!((cap - b[2] - 0.75).abs() < 1e-12, "{b:?} under {cap}");
    }
    // Outside the vein (at or above the cap, at or below the roof): refused, naming the field.
    for bad in [0.0, -0.1, base.pulmonary_veins.length, f64::NAN] {
        let mut q = base;
        q.pulmonary_veins.source_depth = Some(bad);
        let err = left_heart(&q).unwrap_err().to_string();
        assert!(err.contains("pulmonary_veins.source_depth"), "{bad}: {err}");
    }
}

#[test]
fn belly_chordae_add_a_slack_row_partway_down_each_leaflet() {
    let base = LeftHeartParams::default();
    let plain = left_heart(&base).unwrap();
    let mut p = base;
    p.mitral_valve.belly_chordae = 0.5;
    let h = left_heart(&p).unwrap();
    // The same points; the free edges keep their chordae, in the same order, and a second row
    // hangs from the same tips.
    assert_eq!(
        plain.mitral_valve.structure.points(),
        h.mitral_valve.structure.points()
    );
    let (old, new) = (&plain.mitral_valve.chordae, &h.mitral_valve.chordae);
    assert_eq!(&new[..old.len()], &old[..]);
    let belly = &new[old.len()..];
    assert!(belly.len() > old.len() / 2, "{} belly chordae", belly.len());
    let x = h.mitral_valve.structure.points();
    let ring_z = h.landmarks.mitral_ring.center[2];
    let free_z = old
        .iter()
        .map(|&[f, _]| x[f][2])
        .fold(f64::INFINITY, f64::min);
    for &[b, tip] in belly {
        assert!(h.landmarks.papillary_tips.contains(&tip));
        assert!(old.iter().all(|&[f, _]| f != b), "point {b} held twice");
        // Halfway down: below the ring, well above the lowest free-edge point.
        let depth = ring_z - x[b][2];
        assert!(
            depth > 0.3 && depth < 0.6 * (ring_z - free_z),
            "depth {depth}"
        );
    }
    // Slack as built: the valve carries no force, with or without them.
    let e = |part: &HeartPart| part.structure.energy(part.structure.points(), 0.0);
    assert_eq!(e(&plain.mitral_valve), 0.0);
    assert_eq!(e(&h.mitral_valve), 0.0);
    // A fraction nearer the ring than the first row still gets a row (the first).
    let mut near = base;
    near.mitral_valve.belly_chordae = 0.01;
    let n = left_heart(&near).unwrap().mitral_valve.chordae.len();
    assert!(n > old.len(), "{n} chordae with belly_chordae 0.01");
    // Out of range: refused, naming the field.
    for bad in [-0.1, 0.95, f64::NAN] {
        let mut q = base;
        q.mitral_valve.belly_chordae = bad;
        let err = left_heart(&q).unwrap_err().to_string();
        assert!(err.contains("mitral_valve.belly_chordae"), "{bad}: {err}");
    }
}

#[test]
fn a_mitral_skirt_hangs_straight_down_at_the_free_edge_radius() {
    let base = LeftHeartParams::default();
    let mut p = base;
    p.mitral_valve.skirt = 0.4;
    let (plain, h) = (left_heart(&base).unwrap(), left_heart(&p).unwrap());
    let mv = &p.mitral_valve;
    let r_free = mv.free_edge_fraction * mv.ring_radius;
    // Below `(1 - skirt)` of the longest drop every leaflet point is on its column's skirt;
    // without one the funnel is still narrowing there.
    let deep = (1.0 - mv.skirt) * mv.anterior_length.max(mv.posterior_length) + 0.01;
    let radii_below = |h: &LeftHeart| -> Vec<f64> {
        let c = h.landmarks.mitral_ring.center;
        h.mitral_valve
            .structure
            .points()
            .iter()
            .filter(|x| (c[2] - x[2]) > deep && (c[2] - x[2]) < mv.anterior_length + 0.01)
            .map(|x| (x[0] - c[0]).hypot(x[1] - c[1]))
            .collect()
    };
    let skirt = radii_below(&h);
    assert!(skirt.len() > 50, "{} skirt points", skirt.len());
    for r in &skirt {
        assert!(
            (r - r_free).abs() < 1e-9,
            "a skirt point at radius {r}, not {r_free}"
        );
    }
    let cone = radii_below(&plain);
    assert!(
        cone.iter().any(|r| r - r_free > 0.01),
        "the plain funnel is a cone there"
    );
    // Its links stay within the spacing, and it is built slack (no force as built).
    assert_links_within(&h.mitral_valve, 1.05 * p.spacing);
    assert_eq!(
        h.mitral_valve
            .structure
            .energy(h.mitral_valve.structure.points(), 0.0),
        0.0
    );
    // Out of range: refused, naming the field.
    for bad in [-0.1, 0.85, f64::NAN] {
        let mut q = base;
        q.mitral_valve.skirt = bad;
        let err = left_heart(&q).unwrap_err().to_string();
        assert!(err.contains("mitral_valve.skirt"), "{bad}: {err}");
    }
}
