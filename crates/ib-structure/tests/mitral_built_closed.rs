//! The mitral valve built closed (`mitral_valve.coaptation_arc > 0`): the leaflets cover the
//! ring, their lips face each other a spacing apart, and the valve carries no force as built.

mod heart_util;

use heart_util::*;
use ib_structure::builders::heart::{HeartPart, LeftHeartParams, left_heart};

/// The points of the sheet named `name`.
fn sheet_points(part: &HeartPart, name: &str) -> Vec<[f64; 3]> {
    let x = part.structure.points();
    let sheet = part.sheets.iter().find(|s| s.name == name).unwrap();
    let mut idx: Vec<usize> = sheet.triangles.iter().flatten().copied().collect();
    idx.sort_unstable();
    idx.dedup();
    idx.into_iter().map(|i| x[i]).collect()
}

fn closed() -> LeftHeartParams {
    let mut p = LeftHeartParams::default();
    p.mitral_valve.coaptation_arc = 1.3;
    p.mitral_valve.skirt = 0.4;
    p
}

#[test]
fn a_mitral_valve_built_closed_covers_its_ring() {
    let (open, shut) = (heart(), left_heart(&closed()).unwrap());
    let c = shut.landmarks.mitral_ring.center;
    let r = shut.landmarks.mitral_ring.radius;
    let s = LeftHeartParams::default().spacing;
    // Seen from the atrium, every point of the ring's disc within 0.9 r of its centre has a
    // leaflet point within 0.75 s (horizontally): no passage a kernel could see. The funnel
    // built open leaves its orifice.
    let uncovered = |part: &HeartPart| {
        let x = part.structure.points();
        let mut holes = 0;
        let n = 40;
        for i in -n..=n {
            for j in -n..=n {
                let q = [0.9 * r * i as f64 / n as f64, 0.9 * r * j as f64 / n as f64];
                if q[0].hypot(q[1]) > 0.9 * r {
                    continue;
                }
                let near = x.iter().any(|p| {
                    (p[0] - c[0] - q[0]).hypot(p[1] - c[1] - q[1]) <= 0.75 * s
                        && p[2] <= c[2] + 1e-9
                });
                holes += usize::from(!near);
            }
        }
        holes
    };
    assert_eq!(uncovered(&shut.mitral_valve), 0);
    assert!(uncovered(&open.mitral_valve) > 1000, "the funnel's orifice");
    // The lips: every free-edge point (where a chorda starts) of the shorter, posterior
    // leaflet has a point of the anterior leaflet's skirt within 1.5 s and none closer than
    // 0.5 s: face to face, not touching. (The anterior leaflet hangs lower, 2.0 cm against
    // 1.6 at the middle.)
    let x = shut.mitral_valve.structure.points();
    let (ant, post) = (
        sheet_points(&shut.mitral_valve, "anterior leaflet"),
        sheet_points(&shut.mitral_valve, "posterior leaflet"),
    );
    let free: Vec<[f64; 3]> = shut
        .mitral_valve
        .chordae
        .iter()
        .map(|c| x[c[0]])
        .filter(|p| post.contains(p))
        .collect();
    assert!(free.len() > 20, "{} free-edge points", free.len());
    for p in &free {
        let g = ant
            .iter()
            .map(|q| dist(*p, *q))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (0.5 * s..=1.5 * s).contains(&g),
            "a free-edge point {g} cm from the other leaflet (spacing {s})"
        );
    }
    // Links within the spacing; no force as built (cables at rest, chordae without slack).
    assert_links_within(&shut.mitral_valve, 1.05 * s);
    let st = &shut.mitral_valve.structure;
    assert_eq!(st.energy(st.points(), 0.0), 0.0);
}

#[test]
fn a_coaptation_arc_out_of_range_is_refused_by_name() {
    for bad in [0.5, 1.0, 1.6, f64::NAN, -1.0] {
        let mut p = closed();
        p.mitral_valve.coaptation_arc = bad;
        let err = left_heart(&p).unwrap_err().to_string();
        assert!(err.contains("mitral_valve.coaptation_arc"), "{bad}: {err}");
    }
    for good in [0.0, 1.1, std::f64::consts::FRAC_PI_2] {
        let mut p = closed();
        p.mitral_valve.coaptation_arc = good;
        assert!(left_heart(&p).is_ok(), "{good}");
    }
}
