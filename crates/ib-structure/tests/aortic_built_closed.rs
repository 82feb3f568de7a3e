//! The aortic valve built closed on commissure posts (`aortic_valve.coaptation_drop > 0`):
//! the cusps cover the ring, their free edges fall from the posts to meet near the centre, and
//! they are long enough both to close and to open against the wall.

mod heart_util;

use heart_util::*;
use ib_structure::builders::heart::{LeftHeart, LeftHeartParams, left_heart};

/// The shipped case's aortic root (sinuses, posts 2.2 ring radii up) with the cusps built
/// closed, meeting `drop` ring radii below the posts.
fn closed(drop: f64) -> LeftHeartParams {
    let mut p = LeftHeartParams::default();
    let av = &mut p.aortic_valve;
    (av.cusp_height, av.commissure_angle, av.coaptation_drop) = (2.2, 60.0, drop);
    p.aorta.sinus_bulge = 0.3;
    p
}

/// Each cusp's free edge as a path of points, from one post to the other.
fn free_edges(h: &LeftHeart) -> Vec<Vec<[f64; 3]>> {
    let x = h.aortic_valve.structure.points();
    aortic_free_edges(h)
        .into_iter()
        .map(|edges| {
            // Walk the chain from an end that appears once.
            let mut degree = std::collections::HashMap::new();
            for e in &edges {
                for &i in e {
                    *degree.entry(i).or_insert(0) += 1;
                }
            }
            let mut at = *degree.iter().find(|(_, d)| **d == 1).unwrap().0;
            let mut chain = vec![at];
            let mut left = edges.clone();
            while let Some(k) = left.iter().position(|e| e.contains(&at)) {
                let e = left.swap_remove(k);
                at = if e[0] == at { e[1] } else { e[0] };
                chain.push(at);
            }
            assert_eq!(chain.len(), edges.len() + 1, "one chain of free edge");
            chain.into_iter().map(|i| x[i]).collect()
        })
        .collect()
}

fn length(path: &[[f64; 3]]) -> f64 {
    path.windows(2).map(|w| dist(w[0], w[1])).sum()
}

#[test]
fn cusps_built_closed_cover_the_ring_and_meet_below_the_posts() {
    let p = closed(0.5);
    let h = left_heart(&p).unwrap();
    let s = p.spacing;
    let ring = &h.landmarks.aortic_ring;
    let (r_a, c) = (ring.radius, ring.center);
    let height = 2.2 * r_a;
    assert_links_within(&h.aortic_valve, 1.05 * s);
    assert_posts_copy_the_aorta(&h);
    // Seen from the aorta, the cusps cover the ring's disc: every cell of a fine raster of
    // it holds a point of a cusp within 1.5 spacings (the open build leaves its orifice).
    let covered = |h: &LeftHeart| {
        let x = h.aortic_valve.structure.points();
        let n = 61;
        let mut open = 0;
        for i in 0..n {
            for j in 0..n {
                let (u, v) = (
                    (2.0 * i as f64 / (n - 1) as f64 - 1.0) * 0.95 * r_a,
                    (2.0 * j as f64 / (n - 1) as f64 - 1.0) * 0.95 * r_a,
                );
                if u.hypot(v) > 0.95 * r_a {
                    continue;
                }
                let near = x
                    .iter()
                    .any(|q| (q[0] - c[0] - u).hypot(q[1] - c[1] - v) < 1.5 * s);
                open += usize::from(!near);
            }
        }
        open
    };
    assert_eq!(covered(&h), 0);
    let mut built_open = closed(0.0);
    built_open.aortic_valve.open_radius = 0.45;
    built_open.aortic_valve.free_edge_slack = 0.3;
    assert!(covered(&left_heart(&built_open).unwrap()) > 100);
    // Each free edge runs from post to post, straight in the ring's plane to its apex on the
    // cusp's bisector (the three apexes a coaptation gap of one spacing apart, so half a
    // spacing from each commissure's radial plane) and back; its height falls linearly from
    // the posts to 0.5 r_a below them at the apex.
    let edges = free_edges(&h);
    let r_apex = 0.5 * s / (std::f64::consts::PI / 3.0).sin();
    for e in &edges {
        let (a, b) = (e[0], e[e.len() - 1]);
        for q in [a, b] {
            assert!((q[2] - c[2] - height).abs() < 1e-9, "post at {q:?}");
            assert!(((q[0] - c[0]).hypot(q[1] - c[1]) - r_a).abs() < 1e-9);
        }
        let mid = [a[0] + b[0] - 2.0 * c[0], a[1] + b[1] - 2.0 * c[1]];
        let m = mid[0].hypot(mid[1]);
        let apex = [c[0] + r_apex * mid[0] / m, c[1] + r_apex * mid[1] / m];
        for q in e {
            let post = if dist(*q, a) < dist(*q, b) { a } else { b };
            let t = (q[0] - post[0]).hypot(q[1] - post[1])
                / (apex[0] - post[0]).hypot(apex[1] - post[1]);
            assert!(t <= 1.0 + 1e-9, "{q:?} beyond the apex");
            let z = height - 0.5 * r_a * t;
            assert!((q[2] - c[2] - z).abs() < 1e-9, "{q:?}: expected height {z}");
            // Distance from the commissure's radial plane (through the axis and the post).
            let n = [-(post[1] - c[1]) / r_a, (post[0] - c[0]) / r_a];
            let off = ((q[0] - c[0]) * n[0] + (q[1] - c[1]) * n[1]).abs();
            assert!(
                (off - 0.5 * s * t).abs() < 1e-9,
                "{q:?}: {off} from the plane"
            );
        }
    }
    // Long enough to open: each free edge (its halves each as long as the hypotenuse of
    // the fall and the run from post to apex) is longer than the ring's arc between its
    // posts, so it can lie along the wall.
    for e in &edges {
        let l = length(e);
        let run = r_a - r_apex * (std::f64::consts::PI / 3.0).cos();
        let half = run
            .hypot(r_apex * (std::f64::consts::PI / 3.0).sin())
            .hypot(0.5 * r_a);
        // (The chords cut the corner at the apex, by less than a spacing.)
        assert!(
            l <= 2.0 * half + 1e-9 && l > 2.0 * half - s,
            "free edge {l}, expected {}",
            2.0 * half
        );
        assert!(l > 2.0 * std::f64::consts::PI / 3.0 * r_a, "free edge {l}");
    }
    // The cusps keep inside the wall and above the ring.
    let radial = |q: [f64; 3]| (q[0] - c[0]).hypot(q[1] - c[1]);
    for &q in h.aortic_valve.structure.points() {
        assert!(radial(q) <= r_a + 1e-9, "{q:?}");
        assert!(q[2] >= c[2] - 0.4 * r_a - 1e-9, "{q:?}");
    }
}

#[test]
fn a_closed_build_on_posts_is_refused_where_it_cannot_be_built() {
    for (drop, open, field) in [
        (2.2, 0.0, "aortic_valve.coaptation_drop"),
        (-0.1, 0.0, "aortic_valve.coaptation_drop"),
        (0.5, 0.45, "aortic_valve.coaptation_drop"),
    ] {
        let mut p = closed(drop);
        p.aortic_valve.open_radius = open;
        let err = left_heart(&p).unwrap_err().to_string();
        assert!(err.contains(field), "drop {drop}, open {open}: {err}");
    }
    // Posts rounded to a tube row below the drop (no sinuses): refused by the build.
    let mut p = closed(0.5);
    p.aorta.sinus_bulge = 0.0;
    p.aortic_valve.cusp_height = 0.52;
    let err = left_heart(&p).unwrap_err().to_string();
    assert!(err.contains("aortic_valve.coaptation_drop"), "{err}");
}
