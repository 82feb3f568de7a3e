//! Shared helpers of the heart tests: the default heart built once, small vector algebra,
//! normals, winding numbers, forces.
#![allow(dead_code)]

use std::f64::consts::PI;
use std::sync::OnceLock;

use ib_structure::TimeFunction;
use ib_structure::builders::heart::{HeartPart, LeftHeart, LeftHeartParams, PartId, left_heart};

/// The default heart (spacing 0.125 cm, for h = 0.25 cm on 64^3 over 16 cm), built once.
pub fn heart() -> &'static LeftHeart {
    static HEART: OnceLock<LeftHeart> = OnceLock::new();
    HEART.get_or_init(|| left_heart(&LeftHeartParams::default()).unwrap())
}

pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    a.map(|v| v / n)
}
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

/// Activation peaks of the default curves (onset + duration / 2).
pub fn peak(tf: &TimeFunction) -> f64 {
    match *tf {
        TimeFunction::Activation {
            onset, duration, ..
        } => onset + 0.5 * duration,
        _ => unreachable!("the defaults are activation pulses"),
    }
}

/// Area-weighted outward vertex normals of a set of triangles.
pub fn vertex_normals(x: &[[f64; 3]], triangles: &[[usize; 3]]) -> Vec<[f64; 3]> {
    let mut n = vec![[0.0; 3]; x.len()];
    for &[a, b, c] in triangles {
        let t = cross(sub(x[b], x[a]), sub(x[c], x[a]));
        for v in [a, b, c] {
            for d in 0..3 {
                n[v][d] += t[d];
            }
        }
    }
    n
}

/// The winding number of a closed triangle list about `p` (1 inside, 0 outside), from the
/// solid angles of the triangles (Van Oosterom and Strackee).
pub fn winding(x: &[[f64; 3]], triangles: &[[usize; 3]], p: [f64; 3]) -> f64 {
    let mut omega = 0.0;
    for &[a, b, c] in triangles {
        let (ra, rb, rc) = (sub(x[a], p), sub(x[b], p), sub(x[c], p));
        let (la, lb, lc) = (norm(ra), norm(rb), norm(rc));
        let num = dot(ra, cross(rb, rc));
        let den = la * lb * lc + dot(ra, rb) * lc + dot(rb, rc) * la + dot(rc, ra) * lb;
        omega += 2.0 * num.atan2(den);
    }
    omega / (4.0 * PI)
}

pub fn force(part: &HeartPart, x: &[[f64; 3]], t: f64, internal_only: bool) -> Vec<[f64; 3]> {
    let mut f = vec![[0.0; 3]; x.len()];
    for m in part.structure.models() {
        if !internal_only || m.is_internal() {
            m.accumulate_force(x, t, &mut f);
        }
    }
    f
}

/// The smallest distance between a point of `a` and a point of `b`, or 1 cm if none is closer
/// (a grid of 1 cm cells).
pub fn min_dist(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let cell = |q: &[f64; 3]| q.map(|v| v.floor() as i64);
    let mut grid: std::collections::HashMap<[i64; 3], Vec<[f64; 3]>> = Default::default();
    for q in b {
        grid.entry(cell(q)).or_default().push(*q);
    }
    let mut best: f64 = 1.0;
    for q in a {
        let c = cell(q);
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    if let Some(list) = grid.get(&[c[0] + i, c[1] + j, c[2] + k]) {
                        for r in list {
                            best = best.min(dist(*q, *r));
                        }
                    }
                }
            }
        }
    }
    best
}

/// Every fiber and cross link of every sheet of `part` is at most `limit` long.
#[track_caller]
pub fn assert_links_within(part: &HeartPart, limit: f64) {
    let x = part.structure.points();
    for sheet in &part.sheets {
        for e in sheet.fibers.iter().chain(&sheet.cross) {
            let l = dist(x[e[0]], x[e[1]]);
            assert!(l <= limit, "{}: a link of {l} (limit {limit})", sheet.name);
        }
    }
}

/// The free edge of each aortic cusp: the boundary edges of its sheet (edges of one
/// triangle) with a point off the wall (the ring and the commissure lines lie on it, at the
/// ring radius), as point-index pairs.
pub fn aortic_free_edges(h: &LeftHeart) -> Vec<Vec<[usize; 2]>> {
    let ring = &h.landmarks.aortic_ring;
    let (r_a, c) = (ring.radius, ring.center);
    let radial = |q: [f64; 3]| (q[0] - c[0]).hypot(q[1] - c[1]);
    let x = h.aortic_valve.structure.points();
    h.aortic_valve
        .sheets
        .iter()
        .map(|sheet| {
            let mut count = std::collections::HashMap::new();
            for t in &sheet.triangles {
                for i in 0..3 {
                    let (a, b) = (t[i], t[(i + 1) % 3]);
                    *count.entry([a.min(b), a.max(b)]).or_insert(0) += 1;
                }
            }
            let mut edges: Vec<[usize; 2]> = count
                .into_iter()
                .filter(|(e, n)| *n == 1 && e.iter().any(|&i| radial(x[i]) < r_a - 1e-6))
                .map(|(e, _)| e)
                .collect();
            edges.sort_unstable();
            edges
        })
        .collect()
}

/// The aortic valve's ring and its three commissure posts are copies of the aorta's points,
/// joined to them.
#[track_caller]
pub fn assert_posts_copy_the_aorta(h: &LeftHeart) {
    let joint = h
        .joints
        .iter()
        .find(|j| j.parts == [PartId::AorticValve, PartId::Aorta])
        .unwrap();
    assert_eq!(joint.pairs.len(), h.landmarks.aortic_ring.valve.len() + 3);
    let (x, ao) = (
        h.aortic_valve.structure.points(),
        h.aorta.structure.points(),
    );
    for &[i, j] in &joint.pairs {
        assert_eq!(x[i], ao[j]);
    }
}
